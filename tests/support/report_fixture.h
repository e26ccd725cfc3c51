// Stored sessions with known ranges for the report tests, the CLI's session-command tests and the
// report benchmark: a patient, node calibrations, and sessions recorded through the real
// RecordingWriter (angle series, markers, ranges), as the workstation stores them.
#pragma once

#include "rehab/motion/units.h"
#include "rehab/storage/database.h"
#include "rehab/storage/recording_writer.h"

#include <QDate>
#include <QDateTime>
#include <QString>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace rehab::testing {

/// The angles a fixture session moves, with the range each reaches: the curve of angle i runs
/// between minDeg and maxDeg as a raised cosine of period periodS.
struct FixtureAngle {
    motion::AngleChannel channel;
    double minDeg;
    double maxDeg;
    double periodS;
};

struct FixtureSession {
    QDateTime startedAtUtc;
    double durationS = 60.0;
    double rateHz = 100.0;
    storage::SessionKind kind = storage::SessionKind::PreTreatment;
    bool simulated = true;
    QString exercise = QStringLiteral("Elbow flexion and shoulder abduction");
    QString notes = QStringLiteral("Moved freely; slight pain at the end of elbow flexion.");
    std::vector<FixtureAngle> angles;
    std::vector<std::pair<double, QString>> markers;
    /// The recording protocol with its steps' times (none: recorded without one).
    std::vector<storage::ProtocolStep> protocol;
};

/// The default patient of the fixtures.
inline storage::PatientRecord fixturePatient(const QString& clinicId = QStringLiteral("P-4711")) {
    storage::PatientRecord p;
    p.clinicId = clinicId;
    p.displayName = QStringLiteral("Annegret Beispielfrau");
    p.dateOfBirth = QDate(1961, 4, 23);
    p.sex = storage::Sex::Female;
    p.heightM = 1.68;
    p.affectedSide = storage::AffectedSide::Right;
    p.diagnosis = QStringLiteral("Frozen shoulder, right");
    return p;
}

/// Angles of a "before" session and an "after" session that moves further.
inline std::vector<FixtureAngle> fixtureAngles(double gain) {
    return {
        {motion::AngleChannel::ElbowRFlexion, 4.0, 4.0 + 100.0 * gain, 4.0},
        {motion::AngleChannel::ShoulderRAbduction, 2.0, 2.0 + 70.0 * gain, 6.0},
        {motion::AngleChannel::ShoulderRFlexion, 1.0, 1.0 + 60.0 * gain, 5.0},
        {motion::AngleChannel::KneeRFlexion, 3.0, 3.0 + 40.0 * gain, 3.0},
    };
}

/// A node calibration as the workstation stores it.
inline motion::SensorCalibration fixtureCalibration(const std::string& nodeKey,
                                                    std::int64_t atUnixMs) {
    motion::SensorCalibration c;
    c.nodeKey = nodeKey;
    c.calibratedAtUnixMs = atUnixMs;
    c.gyro.estimated = true;
    c.gyro.biasRadPerS = Eigen::Vector3d(0.002, -0.001, 0.0015);
    c.gyro.restDurationS = 4.0;
    c.mag.fitted = true;
    c.mag.fieldStrengthMicroT = 48.0;
    c.mag.residualPercent = 1.4;
    c.mag.rawResidualPercent = 9.0;
    c.mag.coverageFraction = 0.82;
    c.mag.sampleCount = 900;
    return c;
}

/// Stores the session through a RecordingWriter: frames at rateHz with every fixture angle, the
/// markers, and the ranges. Returns the session id, or the error message.
inline Result<std::int64_t> storeFixtureSession(storage::Database& database, std::int64_t patientId,
                                                const FixtureSession& fixture) {
    std::vector<storage::SessionNode> nodes;
    const std::vector<std::pair<int, QString>> setup = {{3, QStringLiteral("upper_arm_r")},
                                                        {4, QStringLiteral("forearm_r")},
                                                        {1, QStringLiteral("thorax")},
                                                        {12, QStringLiteral("thigh_r")},
                                                        {13, QStringLiteral("shank_r")}};
    for (const auto& [nodeId, segment] : setup) {
        const std::string key = "sim-" + std::to_string(nodeId);
        const Result<std::int64_t> calibration = database.calibrations().add(
            fixtureCalibration(key, fixture.startedAtUtc.toMSecsSinceEpoch() - 600000));
        if (!calibration)
            return tl::unexpected(calibration.error());
        storage::SessionNode node;
        node.nodeId = static_cast<motion::NodeId>(nodeId);
        node.nodeKey = QString::fromStdString(key);
        node.segment = segment;
        node.calibrationId = *calibration;
        if (nodeId != 1)
            node.qSegmentFromSensor = std::array<double, 4>{1.0, 0.0, 0.0, 0.0};
        nodes.push_back(node);
    }
    storage::SessionRecord header;
    header.patientId = patientId;
    header.startedAtUtc = fixture.startedAtUtc;
    header.durationS = fixture.durationS;
    header.kind = fixture.kind;
    header.exercise = fixture.exercise;
    header.sourceDescription = fixture.simulated ? QStringLiteral("Simulated sensor suit (5 nodes)")
                                                 : QStringLiteral("Bluetooth LE (5 nodes)");
    header.simulated = fixture.simulated;
    header.clinician = QStringLiteral("Dr. Weiss");
    header.notes = fixture.notes;
    header.sampleRateHz = fixture.rateHz;
    header.nodes = nodes;
    header.protocol = fixture.protocol;

    storage::RecordingWriter writer(database.settings());
    const Result<std::int64_t> id = writer.start(header);
    if (!id)
        return id;
    std::vector<motion::AngleSummary> ranges;
    for (const FixtureAngle& a : fixture.angles) {
        motion::AngleSummary r;
        r.channel = a.channel;
        r.minRad = motion::degToRad(a.minDeg);
        r.maxRad = motion::degToRad(a.maxDeg);
        ranges.push_back(r);
    }
    const auto frameCount =
        static_cast<std::int64_t>(std::llround(fixture.durationS * fixture.rateHz));
    constexpr std::int64_t kBatch = 1000;
    constexpr double kPi = 3.14159265358979323846;
    std::vector<storage::AngleFrame> frames;
    for (std::int64_t i = 0; i < frameCount; ++i) {
        storage::AngleFrame frame;
        frame.timeS = static_cast<double>(i) / fixture.rateHz;
        frame.anglesRad.fill(0.0);
        for (std::size_t k = 0; k < fixture.angles.size(); ++k) {
            const FixtureAngle& a = fixture.angles[k];
            const double phase = 2.0 * kPi * frame.timeS / a.periodS;
            const double deg = a.minDeg + (a.maxDeg - a.minDeg) * 0.5 * (1.0 - std::cos(phase));
            frame.anglesRad[motion::index(a.channel)] = motion::degToRad(deg);
            ranges[k].sampleCount += 1;
        }
        frames.push_back(frame);
        if (static_cast<std::int64_t>(frames.size()) == kBatch) {
            writer.addAngleFrames(frames);
            frames.clear();
        }
    }
    writer.addAngleFrames(frames);
    for (const auto& [timeS, label] : fixture.markers)
        writer.addMarker(timeS, label);
    if (Result<void> r = writer.finish(fixture.durationS, ranges); !r)
        return tl::unexpected(r.error());
    return id;
}

} // namespace rehab::testing
