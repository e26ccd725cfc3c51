// The normal values the window draws. The truth is resources/normative/rom_normative.txt read
// here with its own small reader (not the core's parser): for every angle channel the curves'
// band and the range bars' range are the file's AAOS normal range in both directions (a direction
// marked '-' unbounded), named "normal range, AAOS"; the paper's Table 1 activity limits are
// dashed lines the user turns on, never a band and never called normal; an angle with no value
// reads "not measured", and its curve breaks instead of bridging the gap. A patient's own target
// range set in the dialog replaces the band and the warning; a target the joint cannot do is
// refused with the core's message and changes nothing; a bad target
// in a hand-edited settings file is named and the good ones are kept.
#include "rehab/acquisition/simulated_suit.h"
#include "rehab/motion/units.h"
#include "rehab/session/session_controller.h"
#include "rehab/storage/database.h"
#include "rehab/ui/angle_chart.h"
#include "rehab/ui/range_bars.h"
#include "rehab/ui/target_range_dialog.h"
#include "rehab/ui/target_ranges.h"
#include "rehab/ui/workstation_context.h"
#include "test_widgets.h"

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTextStream>
#include <QValueAxis>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <map>

using namespace rehab;
using motion::AngleChannel;
using test::child;

namespace {

struct FileRange {
    double minDeg = 0.0; ///< NaN for '-'
    double maxDeg = 0.0;
    double possibleMinDeg = 0.0;
    double possibleMaxDeg = 0.0;
};

/// rom_normative.txt's 'range' lines by motion ("hip_flexion"), read independently of the core.
std::map<QString, FileRange> readNormativeFile() {
    std::map<QString, FileRange> out;
    QFile file(QStringLiteral(REHAB_RESOURCES_DIR "/normative/rom_normative.txt"));
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        return out;
    }
    const auto number = [](const QString& token) {
        return token == QStringLiteral("-") ? std::numeric_limits<double>::quiet_NaN()
                                            : token.toDouble();
    };
    QTextStream in(&file);
    while (!in.atEnd()) {
        const QStringList t = in.readLine().simplified().split(u' ');
        if (t.size() >= 7 && t[0] == QStringLiteral("range")) {
            out[t[1]] = {number(t[2]), number(t[3]), number(t[4]), number(t[5])};
        }
    }
    return out;
}

/// "hip_r_flexion" -> "hip_flexion" (the file names a motion without its side).
QString motionOf(AngleChannel channel) {
    QString name = QString::fromLatin1(motion::angleChannelInfo(channel).name.data(),
                                       motion::angleChannelInfo(channel).name.size());
    return name.replace(QStringLiteral("_l_"), QStringLiteral("_"))
        .replace(QStringLiteral("_r_"), QStringLiteral("_"));
}

/// The line series of the chart with at least one point.
int drawnLineSeries(ui::AngleChart& chart) {
    const auto* view = chart.findChild<QChartView*>(QStringLiteral("angleChartView"));
    int n = 0;
    for (QAbstractSeries* series : view->chart()->series()) {
        const auto* line = qobject_cast<QLineSeries*>(series);
        n += line != nullptr && line->count() > 0 ? 1 : 0;
    }
    return n;
}

// The bands are drawn from degrees converted to radians and back: exact to rounding.
constexpr double kDegTolerance = 1e-9;

TEST(NormalRangesUi, EveryChannelsBandIsTheAaosRangeOfTheFileInBothDirections) {
    const auto file = readNormativeFile();
    ASSERT_EQ(file.size(), 24u) << "the 24 motions of rom_normative.txt";
    ui::AngleChart chart;
    chart.resize(600, 400);
    for (const auto& info : motion::angleChannelTable()) {
        const auto it = file.find(motionOf(info.channel));
        ASSERT_NE(it, file.end()) << info.name;
        const FileRange& expected = it->second;
        chart.setChannel(info.channel);
        const auto band = chart.bandDeg(info.channel);
        SCOPED_TRACE(std::string(info.name));
        if (std::isnan(expected.minDeg) && std::isnan(expected.maxDeg)) {
            EXPECT_FALSE(band.has_value()) << "no published value: no band";
            EXPECT_TRUE(chart.title().contains(QStringLiteral("no published normal range")));
            continue;
        }
        ASSERT_TRUE(band.has_value());
        // The title names the source, never Table 1.
        EXPECT_TRUE(chart.title().contains(QStringLiteral("normal range, AAOS")))
            << chart.title().toStdString();
        EXPECT_FALSE(chart.title().contains(QStringLiteral("Table 1")));
        // Both directions: the extension-type bound is negative where the file says so.
        const auto* view = chart.findChild<QChartView*>(QStringLiteral("angleChartView"));
        const auto* axis = qobject_cast<QValueAxis*>(view->chart()->axes(Qt::Vertical).front());
        ASSERT_NE(axis, nullptr);
        if (std::isnan(expected.minDeg)) {
            EXPECT_NEAR(band->first, axis->min(), kDegTolerance) << "unbounded to the edge";
        } else {
            EXPECT_NEAR(band->first, expected.minDeg, kDegTolerance);
            EXPECT_GT(band->first, axis->min()) << "the bound itself is in view";
        }
        if (std::isnan(expected.maxDeg)) {
            EXPECT_NEAR(band->second, axis->max(), kDegTolerance);
        } else {
            EXPECT_NEAR(band->second, expected.maxDeg, kDegTolerance);
            EXPECT_LT(band->second, axis->max());
        }

        ui::RangeBars bars;
        bars.setChannels({info.channel});
        const auto [barMin, barMax] = bars.shownRangeDeg(info.channel);
        EXPECT_TRUE(std::isnan(expected.minDeg)
                        ? std::isnan(barMin)
                        : std::abs(barMin - expected.minDeg) < kDegTolerance);
        EXPECT_TRUE(std::isnan(expected.maxDeg)
                        ? std::isnan(barMax)
                        : std::abs(barMax - expected.maxDeg) < kDegTolerance);
        EXPECT_TRUE(bars.toolTipText(info.channel).contains(QStringLiteral("(AAOS)")));
    }
}

TEST(NormalRangesUi, ExtensionInsideTheNormalRangeIsNotFlaggedAndPastItIs) {
    const auto file = readNormativeFile();
    const FileRange hip = file.at(QStringLiteral("hip_flexion"));
    ASSERT_LT(hip.minDeg, 0.0) << "hip extension is a normal movement";
    ui::RangeBars bars;
    bars.setChannels({AngleChannel::HipRFlexion});
    motion::AngleValues values{};
    values.fill(std::numeric_limits<double>::quiet_NaN());
    // The flag's tolerance is 3 deg past the limit (clinical_angles.h): test well inside and
    // well past it, at both ends.
    for (const auto& [deg, flagged] :
         {std::pair{hip.minDeg + 5.0, false}, std::pair{hip.minDeg - 10.0, true},
          std::pair{hip.maxDeg - 5.0, false}, std::pair{hip.maxDeg + 10.0, true},
          std::pair{0.0, false}}) {
        values[motion::index(AngleChannel::HipRFlexion)] = motion::degToRad(deg);
        bars.setValues(values);
        EXPECT_EQ(bars.isOutOfRange(AngleChannel::HipRFlexion), flagged) << deg;
    }
}

TEST(NormalRangesUi, TableOneIsDashedLinesTheUserTurnsOnNeverABand) {
    ui::AngleChart chart;
    chart.setChannel(AngleChannel::HipRFlexion);
    EXPECT_FALSE(chart.tableOneShown());
    EXPECT_FALSE(chart.tableOneLinesDeg(AngleChannel::HipRFlexion).has_value());
    child<QCheckBox>(chart, "tableOneCheck")->click();
    ASSERT_TRUE(chart.tableOneShown());
    const auto lines = chart.tableOneLinesDeg(AngleChannel::HipRFlexion);
    ASSERT_TRUE(lines.has_value());
    const auto& info = motion::angleChannelInfo(AngleChannel::HipRFlexion);
    EXPECT_NEAR(lines->first, motion::radToDeg(info.limitMinRad), kDegTolerance);
    EXPECT_NEAR(lines->second, motion::radToDeg(info.limitMaxRad), kDegTolerance);
    // The band stays the normal range; the lines are labelled as the paper's activity limits.
    const auto file = readNormativeFile();
    EXPECT_NEAR(chart.bandDeg(AngleChannel::HipRFlexion)->first,
                file.at(QStringLiteral("hip_flexion")).minDeg, kDegTolerance);
    EXPECT_TRUE(child<QCheckBox>(chart, "tableOneCheck")
                    ->text()
                    .contains(QStringLiteral("activity limits")));
    EXPECT_FALSE(
        child<QCheckBox>(chart, "tableOneCheck")->text().contains(QStringLiteral("normal")));
    child<QCheckBox>(chart, "tableOneCheck")->click();
    EXPECT_FALSE(chart.tableOneLinesDeg(AngleChannel::HipRFlexion).has_value());
}

TEST(NormalRangesUi, AnAngleWithoutAValueIsNotMeasuredNotZeroAndItsCurveBreaks) {
    ui::AngleChart chart;
    chart.setChannel(AngleChannel::ShoulderRFlexion);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<session::AngleFrame> samples;
    // Defined, then not defined (an arm out sideways has no flexion), then defined again; 5 s,
    // longer than the filters' settle time, within which a missing value is still coming.
    for (int i = 0; i < 50; ++i) {
        session::AngleFrame s;
        s.timeS = 0.1 * i;
        s.anglesRad.fill(nan);
        s.anglesRad[motion::index(AngleChannel::ShoulderRFlexion)] =
            i >= 10 && i < 20 ? nan : motion::degToRad(40.0);
        samples.push_back(s);
    }
    chart.showSamples(samples, 0.0, 5.0);
    EXPECT_TRUE(chart.isMeasured(AngleChannel::ShoulderRFlexion));
    EXPECT_EQ(chart.points(AngleChannel::ShoulderRFlexion).size(), 40);
    for (const QPointF& p : chart.points(AngleChannel::ShoulderRFlexion)) {
        EXPECT_NEAR(p.y(), 40.0, 1e-9) << "no sample drawn at 0 for a missing value";
    }
    EXPECT_EQ(drawnLineSeries(chart), 2) << "two stretches, no line across the gap";

    for (auto& s : samples) {
        s.anglesRad[motion::index(AngleChannel::ShoulderRFlexion)] = nan;
    }
    chart.showSamples(samples, 0.0, 5.0);
    EXPECT_FALSE(chart.isMeasured(AngleChannel::ShoulderRFlexion));
    EXPECT_TRUE(chart.title().contains(QStringLiteral("not measured")))
        << chart.title().toStdString();
    EXPECT_EQ(drawnLineSeries(chart), 0);

    ui::RangeBars bars;
    bars.setChannels({AngleChannel::ShoulderRFlexion});
    motion::AngleValues values{};
    values.fill(nan);
    bars.setValues(values);
    EXPECT_TRUE(std::isnan(bars.valueDeg(AngleChannel::ShoulderRFlexion)));
    EXPECT_FALSE(bars.isOutOfRange(AngleChannel::ShoulderRFlexion));
}

class TargetRangeTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        auto db = storage::Database::open(m_dir.filePath(QStringLiteral("targets.sqlite")));
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_database = std::move(*db);
        storage::PatientRecord patient;
        patient.clinicId = QStringLiteral("T-1");
        patient.displayName = QStringLiteral("Target Test");
        patient.heightM = 1.70;
        auto id = m_database->patients().add(patient);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        m_patientId = *id;
        m_settings =
            std::make_unique<session::AppSettings>(m_dir.filePath(QStringLiteral("settings.ini")));
        m_controller = std::make_unique<session::SessionController>(
            std::make_unique<acquisition::SimulatedSuit>(
                acquisition::SimulatedSuitConfig::fullBody()),
            1.70);
        m_context = std::make_unique<ui::WorkstationContext>(*m_controller, *m_database);
        m_context->setSettings(m_settings.get());
        m_context->setCurrentPatient(m_patientId);
    }

    QTemporaryDir m_dir;
    std::unique_ptr<storage::Database> m_database;
    std::int64_t m_patientId = 0;
    std::unique_ptr<session::AppSettings> m_settings;
    std::unique_ptr<session::SessionController> m_controller;
    std::unique_ptr<ui::WorkstationContext> m_context;
};

TEST_F(TargetRangeTest, ATargetSetInTheDialogReplacesTheBandAndTheWarning) {
    ui::TargetRangeDialog dialog(*m_context, AngleChannel::KneeRFlexion);
    // A patient after a knee replacement: 0-90 deg is the goal, not the norm's 0-135.
    child<QDoubleSpinBox>(dialog, "targetMinSpin")->setValue(0.0);
    child<QDoubleSpinBox>(dialog, "targetMaxSpin")->setValue(90.0);
    child<QPushButton>(dialog, "setTargetButton")->click();
    EXPECT_TRUE(child<QLabel>(dialog, "targetRangeMessage")
                    ->text()
                    .startsWith(QStringLiteral("Target set")))
        << child<QLabel>(dialog, "targetRangeMessage")->text().toStdString();
    const auto target = m_context->targetRanges().target(AngleChannel::KneeRFlexion);
    ASSERT_TRUE(target.has_value());
    EXPECT_NEAR(motion::radToDeg(target->maxRad), 90.0, kDegTolerance);

    ui::AngleChart chart;
    chart.setChannel(AngleChannel::KneeRFlexion);
    chart.setTargetRanges(m_context->targetRanges());
    EXPECT_NEAR(chart.bandDeg(AngleChannel::KneeRFlexion)->second, 90.0, kDegTolerance);
    EXPECT_TRUE(chart.bandIsTarget(AngleChannel::KneeRFlexion));
    EXPECT_TRUE(chart.title().contains(QStringLiteral("target range")));
    ui::RangeBars bars;
    bars.setChannels({AngleChannel::KneeRFlexion});
    bars.setTargetRanges(m_context->targetRanges());
    motion::AngleValues values{};
    values.fill(std::numeric_limits<double>::quiet_NaN());
    // 110 deg is normal (AAOS 0-135) but 20 deg past this patient's target.
    values[motion::index(AngleChannel::KneeRFlexion)] = motion::degToRad(110.0);
    bars.setValues(values);
    EXPECT_TRUE(bars.isOutOfRange(AngleChannel::KneeRFlexion));
    EXPECT_TRUE(bars.toolTipText(AngleChannel::KneeRFlexion).contains(QStringLiteral("target")));

    // Kept per patient in the settings file: read back, as the next start of the program does.
    const auto reread = ui::TargetRanges::load(m_settings->filePath(), m_patientId);
    ASSERT_TRUE(reread.target(AngleChannel::KneeRFlexion).has_value());
    EXPECT_NEAR(motion::radToDeg(reread.target(AngleChannel::KneeRFlexion)->maxRad), 90.0, 1e-6);
    EXPECT_FALSE(ui::TargetRanges::load(m_settings->filePath(), m_patientId + 1)
                     .target(AngleChannel::KneeRFlexion)
                     .has_value());

    child<QPushButton>(dialog, "clearTargetButton")->click();
    EXPECT_FALSE(m_context->targetRanges().target(AngleChannel::KneeRFlexion).has_value());
    chart.setTargetRanges(m_context->targetRanges());
    EXPECT_FALSE(chart.bandIsTarget(AngleChannel::KneeRFlexion));
}

TEST_F(TargetRangeTest, ATargetTheJointCannotDoIsRefusedWithTheCoresMessage) {
    const auto file = readNormativeFile();
    const FileRange knee = file.at(QStringLiteral("knee_flexion"));
    ui::TargetRangeDialog dialog(*m_context, AngleChannel::KneeRFlexion);
    // 10 deg past what the file gives as possible at all, over the whole direction: both ends.
    for (const auto& [minDeg, maxDeg] :
         {std::pair{0.0, knee.possibleMaxDeg + 10.0}, std::pair{knee.possibleMinDeg - 10.0, 90.0},
          std::pair{90.0, 10.0}}) {
        child<QDoubleSpinBox>(dialog, "targetMinSpin")->setValue(minDeg);
        child<QDoubleSpinBox>(dialog, "targetMaxSpin")->setValue(maxDeg);
        child<QPushButton>(dialog, "setTargetButton")->click();
        const QString message = child<QLabel>(dialog, "targetRangeMessage")->text();
        EXPECT_TRUE(message.startsWith(QStringLiteral("Not set: "))) << message.toStdString();
        EXPECT_TRUE(message.contains(QStringLiteral("knee_r_flexion"))) << message.toStdString();
        EXPECT_TRUE(message.contains(minDeg < maxDeg
                                         ? QStringLiteral("outside what the joint can do")
                                         : QStringLiteral("minimum below the maximum")))
            << message.toStdString();
        EXPECT_FALSE(m_context->targetRanges().target(AngleChannel::KneeRFlexion).has_value())
            << "nothing changed";
    }
}

} // namespace

TEST_F(TargetRangeTest, ABadTargetInTheSettingsFileIsNamedAndTheOthersAreKept) {
    // A hand-edited settings file: one good target, one that is not two numbers, one the joint
    // cannot do (knee flexion to 250 deg).
    {
        QSettings settings(m_settings->filePath(), QSettings::IniFormat);
        settings.beginGroup(QStringLiteral("targetRanges/%1").arg(m_patientId));
        settings.setValue(QStringLiteral("hip_r_flexion"), QStringLiteral("-10 100"));
        settings.setValue(QStringLiteral("elbow_r_flexion"), QStringLiteral("abc"));
        settings.setValue(QStringLiteral("knee_r_flexion"), QStringLiteral("0 250"));
    }
    QString problems;
    const auto loaded = ui::TargetRanges::load(m_settings->filePath(), m_patientId, &problems);
    ASSERT_TRUE(loaded.target(AngleChannel::HipRFlexion).has_value());
    EXPECT_NEAR(motion::radToDeg(loaded.target(AngleChannel::HipRFlexion)->minRad), -10.0, 1e-9);
    EXPECT_FALSE(loaded.target(AngleChannel::ElbowRFlexion).has_value());
    EXPECT_FALSE(loaded.target(AngleChannel::KneeRFlexion).has_value());
    EXPECT_TRUE(problems.contains(QStringLiteral("elbow_r_flexion"))) << problems.toStdString();
    EXPECT_TRUE(problems.contains(QStringLiteral("knee_r_flexion")));
    EXPECT_FALSE(problems.contains(QStringLiteral("hip_r_flexion")));

    // Choosing the patient again says so, and keeps the good target.
    QSignalSpy errors(m_context.get(), &ui::WorkstationContext::errorRaised);
    m_context->setCurrentPatient(std::nullopt);
    m_context->setCurrentPatient(m_patientId);
    ASSERT_EQ(errors.count(), 1);
    EXPECT_TRUE(errors.front().front().toString().contains(QStringLiteral("knee_r_flexion")));
    EXPECT_TRUE(m_context->targetRanges().target(AngleChannel::HipRFlexion).has_value());
}

TEST(ShownDegrees, RoundsToATenthAndNeverShowsMinusZero) {
    // What a reading of each value must look like on the range bars and the Capture readout.
    EXPECT_EQ(QString::number(rehab::ui::shownDegrees(-0.04), 'f', 1), QStringLiteral("0.0"));
    EXPECT_FALSE(std::signbit(rehab::ui::shownDegrees(-0.04)));
    EXPECT_EQ(QString::number(rehab::ui::shownDegrees(-0.06), 'f', 1), QStringLiteral("-0.1"));
    EXPECT_EQ(QString::number(rehab::ui::shownDegrees(179.96), 'f', 1), QStringLiteral("180.0"));
    EXPECT_EQ(QString::number(rehab::ui::shownDegrees(-12.34), 'f', 1), QStringLiteral("-12.3"));
}
