// Calibration as the user meets it: the "Sensors" dock lists the simulated suit's nodes with when
// each was last calibrated, and the magnetometer calibration dialog, fed synthetic captures through
// a source's samplesReady signal, accepts a full-sphere capture (stores and applies it) and refuses
// a capture turned in one plane (stores nothing, keeps the previous calibration, offers a retry).
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/ui/mag_calibration_dialog.h"
#include "rehab/ui/main_window.h"
#include "rehab/ui/node_panel.h"
#include "test_widgets.h"

#include <Eigen/Geometry>
#include <QAction>
#include <QFile>
#include <QLabel>
#include <QMenuBar>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

using namespace rehab;
using test::child;

namespace {

constexpr motion::NodeId kNode = 3;
constexpr motion::NodeId kOtherNode = 4;
const Eigen::Vector3d kHardIronMicroT(12.0, -7.0, 4.5);
constexpr double kFieldMicroT = 45.0;

/// A source whose samples the test emits; it declares two nodes.
class FakeSource : public acquisition::SensorSource {
public:
    explicit FakeSource(bool simulated)
        : m_simulated(simulated) {}
    QString description() const override { return QStringLiteral("Test source"); }
    bool isSimulated() const override { return m_simulated; }
    std::vector<acquisition::NodeDescriptor> nodes() const override {
        return {{kNode, motion::Segment::UpperArmR, QStringLiteral("Node 3")},
                {kOtherNode, motion::Segment::UpperArmL, QStringLiteral("Node 4")}};
    }
    double sampleRateHz() const override { return 100.0; }
    void start() override { setState(acquisition::SourceState::Streaming); }
    void stop() override { setState(acquisition::SourceState::Stopped); }
    void emitBatch(const acquisition::SampleBatch& batch) { Q_EMIT samplesReady(batch); }

private:
    bool m_simulated = false;
};

/// Raw readings of a 45 uT field seen from `count` sensor orientations spread over the whole
/// sphere (a spiral of directions), through a hard-iron offset and a mild soft-iron distortion,
/// with 0.2 uT of noise (about what an MPU-9150 shows at rest).
std::vector<Eigen::Vector3d> fullSphereCapture(int count) {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.2);
    const Eigen::Matrix3d distortion = Eigen::Vector3d(1.08, 0.95, 1.02).asDiagonal();
    std::vector<Eigen::Vector3d> readings;
    const double goldenAngle = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < count; ++i) {
        const double z = 1.0 - (2.0 * i + 1.0) / count;
        const double r = std::sqrt(1.0 - z * z);
        const double phi = goldenAngle * i;
        const Eigen::Vector3d direction(r * std::cos(phi), r * std::sin(phi), z);
        readings.push_back(distortion * (kFieldMicroT * direction) + kHardIronMicroT +
                           Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    }
    return readings;
}

/// The same field (inclined 60 deg, as in central Europe) while the node is only turned about its
/// own z axis: every reading lies on one circle.
std::vector<Eigen::Vector3d> onePlaneCapture(int count) {
    const double inclination = 60.0 * std::numbers::pi / 180.0;
    const Eigen::Vector3d fieldWorld(kFieldMicroT * std::cos(inclination), 0.0,
                                     -kFieldMicroT * std::sin(inclination));
    std::vector<Eigen::Vector3d> readings;
    for (int i = 0; i < count; ++i) {
        const double angle = 4.0 * std::numbers::pi * i / count; // two full turns
        const Eigen::Matrix3d rotation =
            Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        readings.push_back(rotation.transpose() * fieldWorld + kHardIronMicroT);
    }
    return readings;
}

acquisition::SampleBatch batchOf(motion::NodeId nodeId, std::span<const Eigen::Vector3d> mag) {
    acquisition::SampleBatch batch;
    for (const auto& reading : mag) {
        motion::NodeSample sample;
        sample.nodeId = nodeId;
        sample.sample.magMicroT = reading;
        batch.push_back(sample);
    }
    return batch;
}

class CalibrationUiTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        auto db = storage::Database::open(m_dir.filePath(QStringLiteral("calibration.sqlite")));
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_database = std::move(*db);
    }

    /// The calibration in use before the dialog: a tracked gyro bias, no magnetometer fit.
    static motion::SensorCalibration previousCalibration() {
        motion::SensorCalibration previous;
        previous.nodeKey = "test-3";
        previous.gyro.estimated = true;
        previous.gyro.biasRadPerS = Eigen::Vector3d(0.01, -0.02, 0.005);
        return previous;
    }

    std::size_t storedCount(const QString& key) {
        const auto history = m_database->calibrations().history(key);
        EXPECT_TRUE(history.has_value());
        return history ? history->size() : 0;
    }

    QTemporaryDir m_dir;
    std::unique_ptr<storage::Database> m_database;
};

QString cellText(const ui::NodeStatusModel& model, int row, int column) {
    return model.data(model.index(row, column)).toString();
}

TEST_F(CalibrationUiTest, NodePanelListsSimulatedNodesAndTheirLastCalibration) {
    acquisition::SimulatedSuit suit(acquisition::SimulatedSuitConfig::fullBody());
    ui::NodePanel panel(suit, session::CalibrationStore(*m_database),
                        [&suit](const acquisition::NodeDescriptor& node) {
                            return session::SessionController::nodeKeyOf(suit, node.nodeId);
                        });
    const ui::NodeStatusModel& model = *panel.model();
    ASSERT_EQ(model.rowCount(), 15);
    for (int row = 0; row < model.rowCount(); ++row) {
        EXPECT_EQ(cellText(model, row, ui::NodeStatusModel::CalibratedColumn),
                  QStringLiteral("never"))
            << "row " << row;
        EXPECT_EQ(model.nodeKeyAt(row), QStringLiteral("sim-%1").arg(model.nodeIdAt(row)));
    }
    EXPECT_FALSE(child<QPushButton>(panel, "nodePanelCalibrateButton")->isEnabled())
        << "no node selected yet";

    // A calibration stored for the third node shows its time; the others stay "never".
    const QDateTime calibratedAt(QDate(2026, 3, 4), QTime(10, 20), Qt::LocalTime);
    motion::SensorCalibration calibration;
    calibration.nodeKey = model.nodeKeyAt(2).toStdString();
    calibration.calibratedAtUnixMs = calibratedAt.toMSecsSinceEpoch();
    ASSERT_TRUE(m_database->calibrations().add(calibration).has_value());
    panel.reloadCalibrations();
    EXPECT_EQ(cellText(model, 2, ui::NodeStatusModel::CalibratedColumn),
              QStringLiteral("2026-03-04 10:20"));
    EXPECT_EQ(cellText(model, 1, ui::NodeStatusModel::CalibratedColumn), QStringLiteral("never"));
    EXPECT_EQ(cellText(model, 3, ui::NodeStatusModel::CalibratedColumn), QStringLiteral("never"));

    // The button asks for the selected node's calibration.
    QSignalSpy requested(&panel, &ui::NodePanel::magCalibrationRequested);
    ASSERT_TRUE(panel.selectNode(model.nodeIdAt(2)));
    ASSERT_TRUE(child<QPushButton>(panel, "nodePanelCalibrateButton")->isEnabled());
    QTest::mouseClick(child<QPushButton>(panel, "nodePanelCalibrateButton"), Qt::LeftButton);
    ASSERT_EQ(requested.count(), 1);
    EXPECT_EQ(requested.front().at(0).value<motion::NodeId>(), model.nodeIdAt(2));
    EXPECT_EQ(requested.front().at(1).toString(), model.nodeKeyAt(2));

    // Streaming, the link column follows the source's status snapshot.
    const QString streaming = acquisition::linkStateName(acquisition::NodeLinkState::Streaming);
    suit.start();
    QTRY_COMPARE_WITH_TIMEOUT(cellText(model, 0, ui::NodeStatusModel::LinkColumn), streaming,
                              10000);
    suit.stop();
}

TEST_F(CalibrationUiTest, FullSphereCaptureIsAcceptedStoredAndApplied) {
    FakeSource source(/*simulated=*/true);
    std::vector<motion::MagCalibration> applied;
    ui::MagCalibrationDialog dialog(
        source, kNode, QStringLiteral("Node 3"), previousCalibration(),
        session::CalibrationStore(*m_database),
        [&applied](const motion::MagCalibration& mag) { applied.push_back(mag); });
    dialog.show();
    EXPECT_FALSE(dialog.isModal());
    EXPECT_TRUE(dialog.windowTitle().contains(QStringLiteral("(simulated node)")));
    EXPECT_EQ(child<QProgressBar>(dialog, "magProgressBar")->value(), 0);

    // Interleaved with the capture: another node's readings and interpolated samples, both
    // nonsense for this node (a 300 uT constant); collected, they would spoil the fit.
    const std::vector<Eigen::Vector3d> capture = fullSphereCapture(3000);
    const std::vector<Eigen::Vector3d> junk(50, Eigen::Vector3d(300.0, 0.0, 0.0));
    for (std::size_t start = 0; start < capture.size(); start += 100) {
        source.emitBatch(batchOf(kNode, std::span(capture).subspan(start, 100)));
        source.emitBatch(batchOf(kOtherNode, junk));
        auto interpolated = batchOf(kNode, junk);
        for (auto& sample : interpolated) {
            sample.interpolated = true;
        }
        source.emitBatch(interpolated);
    }
    // The samples arrive queued and the bar moves on the dialog's timer.
    QTRY_COMPARE_WITH_TIMEOUT(child<QProgressBar>(dialog, "magProgressBar")->value(), 100, 10000);
    EXPECT_TRUE(child<QLabel>(dialog, "magCoverageLabel")->text().contains(QStringLiteral("%")));

    QTest::mouseClick(child<QPushButton>(dialog, "magFinishButton"), Qt::LeftButton);
    ASSERT_EQ(dialog.state(), ui::MagCalibrationDialog::State::Accepted)
        << child<QLabel>(dialog, "magMessageLabel")->text().toStdString();
    const motion::MagCalibration& mag = dialog.calibration().mag;
    EXPECT_TRUE(mag.fitted);
    // 1 uT: the noise is 0.2 uT per axis over ~3000 readings, so the centre is known far better;
    // the margin covers the algebraic fit's small bias with the soft-iron distortion.
    EXPECT_LT((mag.hardIronMicroT - kHardIronMicroT).norm(), 1.0);
    EXPECT_GT(mag.coverageFraction, 0.9) << "a full spiral covers every direction cell";
    EXPECT_LT(mag.residualPercent, mag.rawResidualPercent);
    EXPECT_TRUE(
        child<QLabel>(dialog, "magMessageLabel")->text().contains(QStringLiteral("Calibrated")));

    // Applied once, live, with the stored value; the previous gyro bias is kept.
    ASSERT_EQ(applied.size(), 1U);
    EXPECT_EQ(applied.front().hardIronMicroT, mag.hardIronMicroT);
    ASSERT_GT(dialog.storedCalibrationId(), 0);
    const auto latest = m_database->calibrations().latest(QStringLiteral("test-3"));
    ASSERT_TRUE(latest.has_value() && latest->has_value());
    const motion::SensorCalibration& stored = (*latest)->calibration;
    EXPECT_EQ((*latest)->id, dialog.storedCalibrationId());
    EXPECT_TRUE(stored.mag.fitted);
    EXPECT_EQ(stored.mag.hardIronMicroT, mag.hardIronMicroT);
    EXPECT_TRUE(stored.gyro.estimated);
    EXPECT_EQ(stored.gyro.biasRadPerS, previousCalibration().gyro.biasRadPerS);
    // Stamped with the time of the fit: within the last minute.
    EXPECT_LE(std::llabs(QDateTime::currentMSecsSinceEpoch() - stored.calibratedAtUnixMs), 60'000);

    // The dialog is done: more samples are ignored, Finish now closes it.
    const std::size_t kept = dialog.collector().sampleCount();
    dialog.addSamples(batchOf(kNode, capture));
    EXPECT_EQ(dialog.collector().sampleCount(), kept);
    QTest::mouseClick(child<QPushButton>(dialog, "magFinishButton"), Qt::LeftButton);
    EXPECT_FALSE(dialog.isVisible());
}

TEST_F(CalibrationUiTest, OnePlaneCaptureIsRefusedAndStoresNothing) {
    FakeSource source(/*simulated=*/false);
    int appliedCount = 0;
    ui::MagCalibrationDialog dialog(
        source, kNode, QStringLiteral("Node 3"), previousCalibration(),
        session::CalibrationStore(*m_database),
        [&appliedCount](const motion::MagCalibration&) { ++appliedCount; });
    dialog.show();
    EXPECT_FALSE(dialog.windowTitle().contains(QStringLiteral("simulated")));
    dialog.addSamples(batchOf(kNode, onePlaneCapture(2000)));
    ASSERT_GT(dialog.collector().sampleCount(), 100U);

    QTest::mouseClick(child<QPushButton>(dialog, "magFinishButton"), Qt::LeftButton);
    EXPECT_EQ(dialog.state(), ui::MagCalibrationDialog::State::Refused);
    const QString message = child<QLabel>(dialog, "magMessageLabel")->text();
    EXPECT_TRUE(message.contains(QStringLiteral("previous calibration is kept")))
        << message.toStdString();
    EXPECT_TRUE(
        child<QLabel>(dialog, "magMessageLabel")->styleSheet().contains(QStringLiteral("#b00020")));
    EXPECT_TRUE(child<QPushButton>(dialog, "magTryAgainButton")->isVisible());
    EXPECT_FALSE(child<QPushButton>(dialog, "magFinishButton")->isEnabled());
    EXPECT_EQ(appliedCount, 0);
    EXPECT_EQ(storedCount(QStringLiteral("test-3")), 0U);
    EXPECT_FALSE(dialog.calibration().mag.fitted);
    EXPECT_EQ(dialog.calibration().gyro.biasRadPerS, previousCalibration().gyro.biasRadPerS);

    // Try again starts a fresh capture, which this time covers the sphere.
    QTest::mouseClick(child<QPushButton>(dialog, "magTryAgainButton"), Qt::LeftButton);
    EXPECT_EQ(dialog.state(), ui::MagCalibrationDialog::State::Collecting);
    EXPECT_EQ(dialog.collector().sampleCount(), 0U);
    EXPECT_TRUE(child<QLabel>(dialog, "magMessageLabel")->text().isEmpty());
    dialog.addSamples(batchOf(kNode, fullSphereCapture(3000)));
    QTest::mouseClick(child<QPushButton>(dialog, "magFinishButton"), Qt::LeftButton);
    EXPECT_EQ(dialog.state(), ui::MagCalibrationDialog::State::Accepted)
        << child<QLabel>(dialog, "magMessageLabel")->text().toStdString();
    EXPECT_EQ(appliedCount, 1);
    EXPECT_EQ(storedCount(QStringLiteral("test-3")), 1U);
}

TEST_F(CalibrationUiTest, MainWindowHasSensorsDockAndCalibrationDoesNotBlockTheDisplay) {
    auto config = acquisition::SimulatedSuitConfig::fullBody();
    session::SessionController controller(std::make_unique<acquisition::SimulatedSuit>(config),
                                          1.75);
    ui::MainWindow window(controller, *m_database);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    controller.start();

    ui::NodePanel* panel = child<ui::NodePanel>(window, "sensorsDock");
    ASSERT_NE(panel, nullptr);
    EXPECT_EQ(panel->model()->rowCount(), 15);
    // Hidden by default (the Sensors page shows the nodes); View > Sensors shows it.
    QAction* toggle = panel->toggleViewAction();
    ASSERT_FALSE(toggle->isChecked());
    EXPECT_FALSE(panel->isVisible());
    toggle->trigger();
    EXPECT_TRUE(panel->isVisible());

    ASSERT_TRUE(panel->selectNode(panel->model()->nodeIdAt(0)));
    QTest::mouseClick(child<QPushButton>(panel, "nodePanelCalibrateButton"), Qt::LeftButton);
    ui::MagCalibrationDialog* dialog = window.magCalibrationDialog();
    ASSERT_NE(dialog, nullptr);
    EXPECT_TRUE(dialog->isVisible());
    EXPECT_FALSE(dialog->isModal());
    EXPECT_TRUE(dialog->windowTitle().contains(QStringLiteral("(simulated node)")));
    // While the dialog is open the window keeps drawing the live pose and the dialog collects the
    // node's raw readings from the running source.
    const std::uint64_t frames = window.displayedFrameCount();
    QTRY_VERIFY_WITH_TIMEOUT(window.displayedFrameCount() > frames + 5, 15000);
    QTRY_VERIFY_WITH_TIMEOUT(dialog->collector().sampleCount() > 0, 15000);
    QTest::mouseClick(child<QPushButton>(dialog, "magCancelButton"), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(window.magCalibrationDialog() == nullptr, 5000);
    controller.stop();
}

TEST_F(CalibrationUiTest, StoppingARecordingStoresTheTrackedGyroBias) {
    storage::PatientRecord patient;
    patient.clinicId = QStringLiteral("CAL-1");
    patient.displayName = QStringLiteral("Test Patient");
    patient.heightM = 1.75;
    const auto patientId = m_database->patients().add(patient);
    ASSERT_TRUE(patientId.has_value()) << patientId.error().message;

    auto config = acquisition::SimulatedSuitConfig::fullBody();
    config.simulator.exercise = motion::Exercise::ElbowFlexion;
    session::SessionController controller(std::make_unique<acquisition::SimulatedSuit>(config),
                                          1.75);
    ui::MainWindow window(controller, *m_database);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    ASSERT_TRUE(window.selectPatient(*patientId));
    controller.start();
    QTRY_VERIFY_WITH_TIMEOUT(controller.isStreaming(), 10000);
    child<QAction>(window, "recordAction")->trigger();
    ASSERT_TRUE(controller.isRecording());

    // Nodes on segments that hold still during elbow flexion rest long enough for a bias estimate.
    const auto estimatedKeys = [&controller] {
        std::vector<std::string> keys;
        for (const auto& calibration : controller.currentCalibrations()) {
            if (calibration.gyro.estimated) {
                keys.push_back(calibration.nodeKey);
            }
        }
        return keys;
    };
    QTRY_VERIFY_WITH_TIMEOUT(!estimatedKeys().empty(), 15000);
    // A magnetometer fit stored for every node just before the stop (as the dialog does) must
    // survive: the pipeline's snapshot may not carry it yet, the bias record keeps it.
    motion::SensorCalibration magOnly;
    magOnly.mag.fitted = true;
    magOnly.mag.hardIronMicroT = kHardIronMicroT;
    magOnly.calibratedAtUnixMs = QDateTime::currentMSecsSinceEpoch() - 1000;
    for (const auto& node : controller.source().nodes()) {
        magOnly.nodeKey =
            session::SessionController::nodeKeyOf(controller.source(), node.nodeId).toStdString();
        ASSERT_TRUE(m_database->calibrations().add(magOnly).has_value());
    }
    window.stopRecording();
    ASSERT_FALSE(controller.isRecording());
    controller.stop();

    // Every node whose bias was estimated has its latest record with that bias; the dock shows it.
    const std::vector<std::string> keys = estimatedKeys();
    ASSERT_FALSE(keys.empty());
    const ui::NodeStatusModel& model = *child<ui::NodePanel>(window, "sensorsDock")->model();
    for (const std::string& key : keys) {
        const QString nodeKey = QString::fromStdString(key);
        const auto latest = m_database->calibrations().latest(nodeKey);
        ASSERT_TRUE(latest.has_value() && latest->has_value()) << key;
        EXPECT_TRUE((*latest)->calibration.gyro.estimated) << key;
        EXPECT_TRUE((*latest)->calibration.mag.fitted) << key;
        EXPECT_EQ((*latest)->calibration.mag.hardIronMicroT, kHardIronMicroT) << key;
        EXPECT_EQ(storedCount(nodeKey), 2U) << key;
        for (int row = 0; row < model.rowCount(); ++row) {
            if (model.nodeKeyAt(row) == nodeKey) {
                EXPECT_NE(cellText(model, row, ui::NodeStatusModel::CalibratedColumn),
                          QStringLiteral("never"))
                    << key;
            }
        }
    }
}

/// The translated messages of a context in a .ts file, and how many of them are unfinished
/// (empty or marked type="unfinished").
struct ContextTranslations {
    int messages = 0;
    int unfinished = 0;
};

ContextTranslations readContext(const QString& tsPath, const QString& contextName) {
    QFile file(tsPath);
    EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << tsPath.toStdString();
    QXmlStreamReader xml(&file);
    ContextTranslations result;
    QString context;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement()) {
            continue;
        }
        if (xml.name() == QStringLiteral("name")) {
            context = xml.readElementText();
        } else if (xml.name() == QStringLiteral("translation") && context == contextName) {
            ++result.messages;
            const bool marked =
                xml.attributes().value(QStringLiteral("type")) == QStringLiteral("unfinished");
            const QString text =
                xml.readElementText(QXmlStreamReader::IncludeChildElements).trimmed();
            result.unfinished += marked || text.isEmpty() ? 1 : 0;
        }
    }
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    return result;
}

TEST(CalibrationUiTranslations, DockAndDialogAreTranslatedIntoChineseAndGerman) {
    for (const char* language : {"zh_CN", "de"}) {
        const QString path = QStringLiteral(REHAB_TRANSLATIONS_DIR "/rehabmotion_%1.ts")
                                 .arg(QLatin1String(language));
        for (const char* context : {"rehab::ui::NodeStatusModel", "rehab::ui::NodePanel",
                                    "rehab::ui::MagCalibrationDialog"}) {
            const ContextTranslations found = readContext(path, QLatin1String(context));
            EXPECT_GT(found.messages, 0) << language << " " << context << ": run lupdate";
            EXPECT_EQ(found.unfinished, 0) << language << " " << context;
        }
    }
}

} // namespace
