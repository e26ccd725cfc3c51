// Import of raw recordings into a patient's sessions and the exports of stored sessions, on a
// temporary SQLite database: a simulated recording imported gives the angles the batch path gives
// (stored to 0.01 deg); a bad file is refused with its line and stores nothing; the raw export
// re-imported reproduces the joint angles; every export of the session reads back with values of
// the session, and the pseudonymised ones hold neither the patient's name nor their birth date.
#include "rehab/motion/motion_simulator.h"
#include "rehab/motion/units.h"
#include "rehab/session/session_export.h"
#include "rehab/session/session_import.h"
#include "rehab/session/session_playback.h"
#include "rehab/storage/recording_writer.h"

#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>

using namespace rehab;
using motion::AngleChannel;
using motion::Segment;

namespace {

/// A short simulated elbow exercise with random mountings and the functional calibration in
/// front, with nodes on the pelvis, thorax, arms and hands.
motion::SimulatedRecording simulatedElbow() {
    motion::SimulatedRecordingParams params;
    params.simulator.exercise = motion::Exercise::ElbowFlexion;
    params.simulator.seed = 5;
    params.simulator.headingRad = motion::degToRad(30.0);
    params.segments = {Segment::Pelvis,    Segment::Thorax,   Segment::UpperArmL,
                       Segment::UpperArmR, Segment::ForearmL, Segment::ForearmR};
    params.exerciseDurationS = 6.0;
    params.simulator.calibration.enabled = true;
    for (Segment s : params.segments) {
        params.simulator.calibration.functionalSegments.push_back(s);
    }
    params.simulator.qSegmentFromSensor = motion::randomMountings(77, motion::degToRad(60.0));
    return motion::simulateRecording(params);
}

QByteArray readAll(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

class SessionImportTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        auto db = storage::Database::open(m_dir.filePath(QStringLiteral("import.sqlite")));
        ASSERT_TRUE(db.has_value()) << db.error().message;
        m_db = std::move(*db);
        storage::PatientRecord patient;
        patient.clinicId = QStringLiteral("IMP-7");
        patient.displayName = QStringLiteral("Ingrid Importova");
        patient.dateOfBirth = QDate(1958, 11, 23);
        patient.heightM = 1.68;
        auto id = m_db->patients().add(patient);
        ASSERT_TRUE(id.has_value()) << id.error().message;
        m_patientId = *id;
        m_rawPath = m_dir.filePath(QStringLiteral("elbow.csv"));
        m_simulated = simulatedElbow();
        ASSERT_TRUE(motion::writeRawCsvFile(m_rawPath.toStdString(), m_simulated.raw).has_value());
    }

    /// Exports the session in `format` to "<prefix>-<format>-<0|1>.<suffix>"; returns the path
    /// (empty when the export failed, with the failure recorded).
    QString exportAs(std::int64_t sessionId, reporting::ExportFormat format, bool pseudonymise,
                     const QString& prefix, session::SessionExportResult* exported = nullptr) {
        const QString path = m_dir.filePath(QStringLiteral("%1-%2-%3.%4")
                                                .arg(prefix, reporting::exportFormatName(format))
                                                .arg(pseudonymise ? 1 : 0)
                                                .arg(reporting::exportFileSuffix(format)));
        session::SessionExportOptions options;
        options.format = format;
        options.pseudonymise = pseudonymise;
        options.softwareVersion = QStringLiteral("test");
        auto result = session::exportSession(*m_db, sessionId, path, options);
        EXPECT_TRUE(result.has_value()) << (result ? std::string() : result.error().message);
        if (!result)
            return {};
        if (exported != nullptr)
            *exported = *result;
        return path;
    }

    session::ImportResult importFile(const QString& path) {
        session::ImportOptions options;
        options.kind = storage::SessionKind::PreTreatment;
        auto result = session::importRawRecording(*m_db, m_patientId, path, options);
        EXPECT_TRUE(result.has_value()) << (result ? std::string() : result.error().message);
        return result ? *result : session::ImportResult{};
    }

    QTemporaryDir m_dir;
    std::unique_ptr<storage::Database> m_db;
    std::int64_t m_patientId = 0;
    QString m_rawPath;
    motion::SimulatedRecording m_simulated;
};

TEST_F(SessionImportTest, StoresTheSamplesAnglesAndRangesTheBatchPathGives) {
    const session::ImportResult imported = importFile(m_rawPath);
    ASSERT_GT(imported.sessionId, 0);
    EXPECT_TRUE(imported.simulated);
    auto session = m_db->sessions().get(imported.sessionId);
    ASSERT_TRUE(session.has_value()) << session.error().message;
    EXPECT_TRUE(session->simulated);
    EXPECT_EQ(session->kind, storage::SessionKind::PreTreatment);
    EXPECT_EQ(session->status, storage::SessionStatus::Complete);
    EXPECT_EQ(session->nodes.size(), m_simulated.raw.nodes.size());
    EXPECT_TRUE(session->nodes.front().qSegmentFromSensor.has_value());
    EXPECT_DOUBLE_EQ(session->sampleRateHz, 100.0);

    // The stored result: the session processed again from what was stored.
    EXPECT_TRUE(imported.resultStored) << imported.storedResultError.toStdString();
    ASSERT_TRUE(session->result.has_value());
    EXPECT_EQ(session->result->status, storage::StoredResultStatus::Stored);
    EXPECT_EQ(session->result->estimatorVersion, motion::kEstimatorVersion);

    // What `rehabmotion-cli angles` computes for the file, against the stored result.
    auto expected = motion::computeRecordingAngles(m_simulated.raw);
    ASSERT_TRUE(expected.has_value());
    EXPECT_EQ(session->result->frameCount, static_cast<std::int64_t>(expected->timesS.size()));
    auto series =
        m_db->recordings().angleSeries(imported.sessionId, QStringLiteral("elbow_r_flexion"));
    ASSERT_TRUE(series.has_value());
    const auto& truth = expected->anglesRad[motion::index(AngleChannel::ElbowRFlexion)];
    ASSERT_EQ(series->valuesRad.size(), truth.size());
    // Tolerance 0.006 deg: the store keeps angles in steps of 0.01 deg (rounding <= 0.005).
    for (std::size_t i = 0; i < truth.size(); ++i) {
        if (std::isfinite(truth[i])) {
            EXPECT_NEAR(motion::radToDeg(series->valuesRad[i]), motion::radToDeg(truth[i]), 0.006);
        }
    }
    // The range summary is the exercise's (after the calibration phases).
    bool found = false;
    for (const storage::AngleSummary& s : session->summaries) {
        if (s.channelName() == "elbow_r_flexion") {
            found = true;
            const motion::AngleSummary& e =
                expected->summary[motion::index(AngleChannel::ElbowRFlexion)];
            ASSERT_TRUE(s.maxDeg().has_value() && s.minDeg().has_value());
            // 1e-5 deg: both run the same estimator on the same float32 sample values and times
            // rounded to the microsecond (measured: 1.0e-6 deg at most, far below the 0.01 deg
            // the store and the CSV keep; a last difference between the two inputs remains).
            EXPECT_NEAR(*s.maxDeg(), motion::radToDeg(e.maxRad), 1e-5);
            EXPECT_NEAR(*s.minDeg(), motion::radToDeg(e.minRad), 1e-5);
            std::printf(
                "[ cli      ] elbow_r_flexion: stored %.6f..%.6f deg, file %.6f..%.6f deg\n",
                *s.minDeg(), *s.maxDeg(), motion::radToDeg(e.minRad), motion::radToDeg(e.maxRad));
            EXPECT_GT(s.rangeDeg(), 90.0); // the simulated exercise flexes 0-120 deg
        }
    }
    EXPECT_TRUE(found);
    // The calibration lines of the header are kept with the session.
    auto markers = m_db->recordings().markers(imported.sessionId);
    ASSERT_TRUE(markers.has_value());
    int phases = 0;
    for (const storage::Marker& m : *markers) {
        phases += m.label.startsWith(QStringLiteral("# phase")) ? 1 : 0;
    }
    EXPECT_EQ(phases, static_cast<int>(m_simulated.raw.phases.size()));
    // ... but they are the file's lines, not moments anyone marked: Replay lists none of them.
    auto timeline = session::playStoredSession(*m_db, imported.sessionId);
    ASSERT_TRUE(timeline.has_value()) << timeline.error().message;
    EXPECT_TRUE(timeline->markers.empty())
        << "a header line listed as a marker: " << timeline->markers.front().label.toStdString();
}

TEST_F(SessionImportTest, ABadFileIsRefusedWithItsLineAndStoresNothing) {
    std::ifstream in(m_rawPath.toStdString());
    std::stringstream text;
    text << in.rdbuf();
    std::string content = text.str();
    // Corrupt the 3rd data row's gyr_y.
    std::size_t at = content.find("time_s,node");
    for (int row = 0; row < 3; ++row) {
        at = content.find('\n', at) + 1;
    }
    const std::size_t comma = content.find(',', content.find(',', at) + 1);
    content.replace(comma + 1, content.find(',', comma + 1) - comma - 1, "abc");
    const QString bad = m_dir.filePath(QStringLiteral("bad.csv"));
    std::ofstream(bad.toStdString()) << content;

    auto result = session::importRawRecording(*m_db, m_patientId, bad);
    ASSERT_FALSE(result.has_value());
    EXPECT_NE(result.error().message.find("bad.csv"), std::string::npos) << result.error().message;
    EXPECT_NE(result.error().message.find("Line "), std::string::npos) << result.error().message;
    EXPECT_NE(result.error().message.find("abc"), std::string::npos) << result.error().message;

    // A recording whose calibration fails (no N-pose, no identity mounting) is refused too.
    motion::RawRecording noPose = m_simulated.raw;
    noPose.phases.clear();
    const QString uncalibrated = m_dir.filePath(QStringLiteral("nopose.csv"));
    ASSERT_TRUE(motion::writeRawCsvFile(uncalibrated.toStdString(), noPose).has_value());
    EXPECT_FALSE(session::importRawRecording(*m_db, m_patientId, uncalibrated).has_value());
    EXPECT_FALSE(session::importRawRecording(*m_db, 9999, m_rawPath).has_value());

    // The crafted rate of issue 18, and values past the sensors' full scale (input_limits.h): the
    // simulated recording with one header value or one sample changed.
    const auto refusedAt = [&](motion::RawRecording crafted, const char* name, const char* what) {
        const QString path = m_dir.filePath(QString::fromLatin1(name));
        ASSERT_TRUE(motion::writeRawCsvFile(path.toStdString(), crafted).has_value());
        auto refused = session::importRawRecording(*m_db, m_patientId, path);
        ASSERT_FALSE(refused.has_value()) << name;
        EXPECT_NE(refused.error().message.find(what), std::string::npos) << refused.error().message;
        EXPECT_NE(refused.error().message.find("Line "), std::string::npos)
            << refused.error().message;
    };
    motion::RawRecording crafted = m_simulated.raw;
    crafted.sampleRateHz = 1e12;
    refusedAt(crafted, "rate.csv", "1e+12 Hz is outside 10-2000 Hz");
    crafted = m_simulated.raw;
    crafted.samples[40].sample.accMPerS2.y() = 400.0; // 41 g
    refusedAt(crafted, "acc.csv", "acc_y = 400");
    crafted = m_simulated.raw;
    crafted.samples[7].sample.magMicroT.z() = -9000.0;
    refusedAt(crafted, "mag.csv", "mag_z = -9000");

    auto sessions = m_db->sessions().ofPatient(m_patientId);
    ASSERT_TRUE(sessions.has_value());
    EXPECT_TRUE(sessions->empty());
}

TEST_F(SessionImportTest, RawExportReimportedReproducesTheJointAngles) {
    const session::ImportResult first = importFile(m_rawPath);
    ASSERT_GT(first.sessionId, 0);
    const QString exported = m_dir.filePath(QStringLiteral("exported.csv"));
    session::SessionExportOptions options;
    options.format = reporting::ExportFormat::RawCsv;
    auto written = session::exportSession(*m_db, first.sessionId, exported, options);
    ASSERT_TRUE(written.has_value()) << written.error().message;
    EXPECT_TRUE(readAll(exported).contains("# simulated"));
    const session::ImportResult second = importFile(exported);
    ASSERT_GT(second.sessionId, 0);
    EXPECT_TRUE(second.simulated);

    auto a = session::storedAnglesOfSession(*m_db, first.sessionId);
    auto b = session::storedAnglesOfSession(*m_db, second.sessionId);
    ASSERT_TRUE(a.has_value() && b.has_value());
    EXPECT_EQ(a->channels, b->channels);
    ASSERT_EQ(a->timesS.size(), b->timesS.size());
    // Tolerance 0.02 deg: both sessions store angles to 0.01 deg (0.005 each way), and the second
    // import starts from the stored float32 samples (relative 6e-8), which moves an angle by
    // thousandths of a degree at most.
    double worst = 0.0;
    for (AngleChannel c : a->channels) {
        for (std::size_t i = 0; i < a->timesS.size(); ++i) {
            const double x = a->anglesRad[motion::index(c)][i];
            const double y = b->anglesRad[motion::index(c)][i];
            if (std::isfinite(x) || std::isfinite(y)) {
                ASSERT_TRUE(std::isfinite(x) && std::isfinite(y));
                worst = std::max(worst, std::abs(motion::radToDeg(x - y)));
            }
        }
        EXPECT_NEAR(a->timesS.back(), b->timesS.back(), 1e-6);
    }
    EXPECT_LT(worst, 0.02);
    std::cout << "raw export re-import: largest angle difference " << worst << " deg\n";
}

TEST_F(SessionImportTest, EveryExportCarriesTheSessionsValuesAndPseudonymisedOnesNoIdentity) {
    const session::ImportResult imported = importFile(m_rawPath);
    ASSERT_GT(imported.sessionId, 0);
    auto stored = session::storedAnglesOfSession(*m_db, imported.sessionId);
    ASSERT_TRUE(stored.has_value());

    for (reporting::ExportFormat format : reporting::allExportFormats()) {
        for (bool pseudonymise : {false, true}) {
            session::SessionExportResult exported;
            const QString path = exportAs(imported.sessionId, format, pseudonymise,
                                          QStringLiteral("out"), &exported);
            ASSERT_FALSE(path.isEmpty());
            const QByteArray bytes = readAll(path);
            ASSERT_FALSE(bytes.isEmpty());
            if (pseudonymise) {
                EXPECT_FALSE(bytes.contains("Ingrid")) << path.toStdString();
                EXPECT_FALSE(bytes.contains("Importova")) << path.toStdString();
                EXPECT_FALSE(bytes.contains("1958-11-23")) << path.toStdString();
                EXPECT_FALSE(bytes.contains("23.11.1958")) << path.toStdString();
            } else if (format != reporting::ExportFormat::Bvh) {
                EXPECT_TRUE(bytes.contains("Importova")) << path.toStdString();
            }
            // Simulated data says so in each file.
            EXPECT_TRUE(bytes.contains("SIMULATED") || bytes.contains("simulated"))
                << path.toStdString();
            // Frames: one per stored angle frame (raw: one row per sample).
            if (format != reporting::ExportFormat::RawCsv) {
                EXPECT_EQ(exported.frameCount, stored->timesS.size());
            } else {
                EXPECT_EQ(exported.frameCount, m_simulated.raw.samples.size());
            }
        }
    }

    // The .mot's elbow_flex_r is the session's stored elbow_r_flexion. Tolerance 0.006 deg: the
    // store's 0.01 deg steps; the file's 4 decimals add nothing worth counting.
    std::ifstream mot(m_dir.filePath(QStringLiteral("out-mot-1.mot")).toStdString());
    std::string line;
    while (std::getline(mot, line) && line != "endheader") {
    }
    std::getline(mot, line);
    std::vector<std::string> columns;
    {
        std::istringstream cells(line);
        std::string cell;
        while (std::getline(cells, cell, '\t')) {
            columns.push_back(cell);
        }
    }
    const auto column = static_cast<std::size_t>(
        std::find(columns.begin(), columns.end(), "elbow_flex_r") - columns.begin());
    ASSERT_LT(column, columns.size());
    const auto& elbow = stored->anglesRad[motion::index(AngleChannel::ElbowRFlexion)];
    std::size_t row = 0;
    std::size_t compared = 0;
    while (std::getline(mot, line)) {
        std::istringstream cells(line);
        std::string cell;
        for (std::size_t k = 0; k <= column; ++k) {
            std::getline(cells, cell, '\t');
        }
        ASSERT_LT(row, elbow.size());
        if (cell != "NaN" && std::isfinite(elbow[row])) {
            EXPECT_NEAR(std::stod(cell), motion::radToDeg(elbow[row]), 0.006) << "row " << row;
            ++compared;
        }
        ++row;
    }
    EXPECT_EQ(row, elbow.size());
    EXPECT_GT(compared, elbow.size() / 2);

    // The .sto names the IMUs OpenSense's way, one per node.
    const QByteArray sto = readAll(m_dir.filePath(QStringLiteral("out-sto-1.sto")));
    EXPECT_TRUE(sto.contains("DataType=Quaternion"));
    EXPECT_TRUE(sto.contains("\tradius_r_imu"));
    EXPECT_TRUE(sto.contains("\thumerus_l_imu"));
    EXPECT_FALSE(sto.contains("femur_r_imu")); // no leg nodes

    // The BVH has one frame line per frame.
    const QByteArray bvh = readAll(m_dir.filePath(QStringLiteral("out-bvh-1.bvh")));
    EXPECT_TRUE(bvh.contains(QByteArray("Frames: ") +
                             QByteArray::number(static_cast<qulonglong>(stored->timesS.size()))));
    EXPECT_TRUE(bvh.startsWith("HIERARCHY\nROOT SIMULATED_pelvis"));
}

// Exports that can leave the clinic (docs/reliability.md): a recording imported from a file a
// clinic named after the patient, with an exercise and notes typed in, exported pseudonymised in
// every format. No file holds any identifying field: name, birth date (three spellings), clinic
// id, the file's name, the exercise and notes (free text), the session's date (the year only);
// each carries a random pseudonym of its own; every export, identified or not, is 0600.
TEST_F(SessionImportTest, PseudonymisedExportsOfEveryFormatHoldNoIdentifyingField) {
    const QString named = m_dir.filePath(QStringLiteral("Importova_Ingrid_1958-11-23.csv"));
    ASSERT_TRUE(QFile::copy(m_rawPath, named));
    session::ImportOptions importOptions;
    importOptions.exercise = QStringLiteral("Ingrid's elbow after the fall");
    importOptions.notes = QStringLiteral("Lives alone at Lindenweg 12");
    auto imported = session::importRawRecording(*m_db, m_patientId, named, importOptions);
    ASSERT_TRUE(imported.has_value()) << imported.error().message;
    const QDate today = QDateTime::currentDateTimeUtc().date();

    QSet<QString> pseudonyms;
    for (reporting::ExportFormat format : reporting::allExportFormats()) {
        for (bool pseudonymise : {false, true}) {
            const QString path =
                exportAs(imported->sessionId, format, pseudonymise, QStringLiteral("leave"));
            ASSERT_FALSE(path.isEmpty());
            EXPECT_EQ(QFileInfo(path).permissions(),
                      QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ReadUser |
                          QFileDevice::WriteUser)
                << path.toStdString();
            if (!pseudonymise) {
                continue;
            }
            const QByteArray bytes = readAll(path);
            ASSERT_FALSE(bytes.isEmpty());
            for (const QByteArray& secret :
                 {QByteArray("Ingrid"), QByteArray("Importova"), QByteArray("1958-11-23"),
                  QByteArray("23.11.1958"), QByteArray("11/23/58"), QByteArray("19581123"),
                  QByteArray("IMP-7"), QByteArray(".csv"), QByteArray("after the fall"),
                  QByteArray("Lindenweg"), today.toString(Qt::ISODate).toUtf8(),
                  today.toString(QStringLiteral("dd.MM.yyyy")).toUtf8()}) {
                EXPECT_FALSE(bytes.contains(secret))
                    << path.toStdString() << " holds " << secret.toStdString();
            }
            if (format != reporting::ExportFormat::Bvh) { // BVH has no place for a subject
                const QRegularExpressionMatch found =
                    QRegularExpression(QStringLiteral("PSN-[0-9A-Z]{16}"))
                        .match(QString::fromLatin1(bytes));
                ASSERT_TRUE(found.hasMatch()) << path.toStdString();
                pseudonyms.insert(found.captured());
            }
            EXPECT_TRUE(bytes.contains("SIMULATED") || bytes.contains("simulated"));
        }
    }
    // A pseudonym of its own per export: the files cannot be linked by it.
    EXPECT_EQ(pseudonyms.size(), 5);
}

TEST_F(SessionImportTest, ALiveSessionExportsThroughTheLivePipelineWithItsMountings) {
    // A session as the capture page stores it: nodes with their live posture calibration, raw
    // samples, no calibration lines.
    const auto mountings = motion::randomMountings(77, motion::degToRad(60.0));
    storage::SessionRecord header;
    header.patientId = m_patientId;
    header.startedAtUtc = QDateTime::currentDateTimeUtc();
    header.exercise = QStringLiteral("Elbow flexion");
    header.sourceDescription = QStringLiteral("Simulated sensor suit");
    header.simulated = true;
    header.sampleRateHz = 100.0;
    for (const motion::RawNode& node : m_simulated.raw.nodes) {
        storage::SessionNode setup;
        setup.nodeId = node.id;
        setup.nodeKey = QStringLiteral("sim-%1").arg(node.id);
        setup.segment = QString::fromLatin1(motion::segmentName(node.segment).data());
        const Eigen::Quaterniond& q = mountings[motion::index(node.segment)];
        setup.qSegmentFromSensor = std::array<double, 4>{q.w(), q.x(), q.y(), q.z()};
        header.nodes.push_back(setup);
    }
    storage::RecordingWriter writer(m_db->settings());
    auto id = writer.start(header);
    ASSERT_TRUE(id.has_value()) << id.error().message;
    writer.addSamples(m_simulated.raw.samples);
    ASSERT_TRUE(writer.finish(m_simulated.raw.endTimeS(), {}).has_value());

    session::SessionExportOptions options;
    options.format = reporting::ExportFormat::C3d;
    auto motion = session::motionOfSession(*m_db, *id, options);
    ASSERT_TRUE(motion.has_value()) << motion.error().message;
    EXPECT_GT(motion->frames.size(), 1000U);
    EXPECT_TRUE(motion->segmentMeasured[motion::index(Segment::ForearmR)]);
    EXPECT_FALSE(motion->segmentMeasured[motion::index(Segment::ThighR)]);
    // With the mountings applied the elbow follows the simulated exercise (0-120 deg): its
    // largest flexion in the exercise lies near 120 deg. Tolerance 10 deg: the live pipeline's
    // filter converges from the first sample and this checks the mountings are used, not its
    // accuracy (docs/validation.md has that).
    double maxElbowDeg = -1e9;
    for (const reporting::BodyFrame& f : motion->frames) {
        const double v = f.anglesRad[motion::index(AngleChannel::ElbowRFlexion)];
        if (f.timeS > m_simulated.exerciseStartS && std::isfinite(v)) {
            maxElbowDeg = std::max(maxElbowDeg, motion::radToDeg(v));
        }
    }
    EXPECT_NEAR(maxElbowDeg, 120.0, 10.0);
    EXPECT_TRUE(
        std::isnan(motion->frames.back().anglesRad[motion::index(AngleChannel::KneeRFlexion)]))
        << "no leg nodes: no knee angle";

    // Its raw export cannot say "mounting identity": the mountings are written as notes.
    const QString raw = m_dir.filePath(QStringLiteral("live.csv"));
    options.format = reporting::ExportFormat::RawCsv;
    ASSERT_TRUE(session::exportSession(*m_db, *id, raw, options).has_value());
    const QByteArray bytes = readAll(raw);
    EXPECT_FALSE(bytes.contains("# mounting identity"));
    EXPECT_TRUE(bytes.contains("# note: live calibration of node"));
}

TEST_F(SessionImportTest, AMissingSessionOrFormatProblemIsAMessage) {
    session::SessionExportOptions options;
    options.format = reporting::ExportFormat::Bvh;
    auto result =
        session::exportSession(*m_db, 4242, m_dir.filePath(QStringLiteral("x.bvh")), options);
    ASSERT_FALSE(result.has_value());
    EXPECT_NE(result.error().message.find("4242"), std::string::npos) << result.error().message;
    EXPECT_FALSE(QFile::exists(m_dir.filePath(QStringLiteral("x.bvh"))));
}

} // namespace

// Issue 18, item 5: an import and every export to a file are in the audit log: the export with
// its format and absolute destination, the import by the file's size and SHA-256 (its path may
// name the patient, and the entry outlives them). The hash is recomputed here from the file.
TEST_F(SessionImportTest, TheImportAndEveryExportAreAuditedWithFormatAndDestination) {
    m_db->setClinician(QStringLiteral("Dr. Import"));
    const session::ImportResult imported = importFile(m_rawPath);
    ASSERT_GT(imported.sessionId, 0);
    QFile raw(m_rawPath);
    ASSERT_TRUE(raw.open(QIODevice::ReadOnly));
    const QByteArray rawBytes = raw.readAll();
    const QString sha256 =
        QString::fromLatin1(QCryptographicHash::hash(rawBytes, QCryptographicHash::Sha256).toHex());

    auto log = m_db->audit().entries(m_patientId);
    ASSERT_TRUE(log.has_value()) << log.error().message;
    const auto importEntry = std::find_if(log->begin(), log->end(), [](const auto& e) {
        return e.action == QStringLiteral("import");
    });
    ASSERT_NE(importEntry, log->end());
    EXPECT_EQ(importEntry->clinician, QStringLiteral("Dr. Import"));
    EXPECT_TRUE(importEntry->detail.contains(sha256)) << importEntry->detail.toStdString();
    EXPECT_TRUE(importEntry->detail.contains(QString::number(rawBytes.size())));
    EXPECT_FALSE(importEntry->detail.contains(QStringLiteral("elbow.csv")));

    for (const reporting::ExportFormat format :
         {reporting::ExportFormat::AnglesCsv, reporting::ExportFormat::RawCsv,
          reporting::ExportFormat::Bvh, reporting::ExportFormat::C3d, reporting::ExportFormat::Sto,
          reporting::ExportFormat::Mot}) {
        SCOPED_TRACE(reporting::exportFormatName(format).toStdString());
        const QString path = exportAs(imported.sessionId, format, true, QStringLiteral("audit"));
        ASSERT_FALSE(path.isEmpty());
        log = m_db->audit().entries(m_patientId);
        ASSERT_TRUE(log.has_value());
        const storage::AuditEntry& newest = log->front();
        EXPECT_EQ(newest.action, QStringLiteral("export"));
        EXPECT_EQ(newest.clinician, QStringLiteral("Dr. Import"));
        EXPECT_TRUE(newest.detail.contains(
            QStringLiteral(" as %1 (pseudonymised) to ").arg(reporting::exportFormatName(format))))
            << newest.detail.toStdString();
        EXPECT_TRUE(newest.detail.endsWith(QFileInfo(path).absoluteFilePath()))
            << newest.detail.toStdString();
    }
    auto verified = m_db->audit().verifyChain();
    ASSERT_TRUE(verified.has_value());
    EXPECT_TRUE(verified->intact()) << verified->problem.toStdString();
}
