// The batch path from a raw recording to clinical angles (see the header).
#include "rehab/motion/recording_angles.h"

#include "rehab/motion/units.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

namespace rehab::motion {
EstimatorInput estimatorInputOf(const RawRecording& recording,
                                const PostureCalibration& calibration,
                                const RecordingAnglesParams& params) {
    EstimatorInput input;
    input.sampleRateHz = recording.sampleRateHz;
    input.settings.filterKind = params.filter;
    input.settings.useMagnetometer = params.useMagnetometer;
    input.settings.hingeHeadingCorrection = params.hingeHeadingCorrection;
    input.settings.hingeHeading = params.hingeHeading;
    for (const RawNode& node : recording.nodes) {
        EstimatorNode entry;
        entry.nodeId = node.id;
        entry.segment = node.segment;
        entry.calibration.nodeKey = "imported-" + std::to_string(node.id);
        if (const NodeMounting* mounting = calibration.find(node.id)) {
            entry.qSegmentFromSensor = mounting->qSegmentFromSensor;
            if (params.removeStaticGyroBias && mounting->hasStaticPose) {
                entry.calibration.gyro.estimated = true;
                entry.calibration.gyro.biasRadPerS = mounting->gyrBiasRadPerS;
            }
        }
        input.nodes.push_back(std::move(entry));
    }
    // At the store's precision (float32 values, times to the microsecond), so that a file and the
    // session imported from it give the estimator the same numbers.
    input.samples = recording.samples;
    for (NodeSample& row : input.samples) {
        ImuSample& s = row.sample;
        s.timeS = std::round(s.timeS * 1e6) / 1e6;
        for (Eigen::Vector3d* v : {&s.gyrRadPerS, &s.accMPerS2, &s.magMicroT}) {
            *v = v->cast<float>().cast<double>();
        }
    }
    // In time order, as a stored session is read back (nodes' clocks may interleave differently
    // from the file's rows).
    std::stable_sort(
        input.samples.begin(), input.samples.end(),
        [](const NodeSample& a, const NodeSample& b) { return a.sample.timeS < b.sample.timeS; });
    // Six-axis: the nodes' headings are aligned at the end of the N-pose (the last instant of the
    // pose, when the filters have settled on it), or at the first sample without an N-pose.
    if (!params.useMagnetometer && params.alignHeadingsAtNeutralPose) {
        for (const RawPhase& phase : recording.phases) {
            if (phase.kind == RawPhaseKind::NPose) {
                input.neutralPoseS = phase.t1S;
                break;
            }
        }
        if (!input.neutralPoseS && !input.samples.empty()) {
            input.neutralPoseS = input.samples.front().sample.timeS;
        }
        input.bodyHeadingRad = calibration.bodyHeadingRad;
    }
    return input;
}

RecordingAngles anglesOfEstimate(const EstimatedRecording& estimate,
                                 const std::array<bool, kSegmentCount>& segmentTracked,
                                 double exerciseStartS, const AngleLimits& limits,
                                 const RepetitionParams& repetitions,
                                 bool keepSegmentOrientations) {
    RecordingAngles out;
    out.exerciseStartS = exerciseStartS;
    for (std::size_t s = 0; s < kSegmentCount; ++s) {
        out.segmentMeasured[s] = segmentTracked[s];
    }
    // The head is rigid on the neck, so a head node carries the neck segment.
    out.segmentMeasured[index(Segment::Neck)] =
        segmentTracked[index(Segment::Neck)] || segmentTracked[index(Segment::Head)];
    for (const AngleChannelInfo& info : angleChannelTable()) {
        if (estimate.measured[index(info.channel)]) {
            out.channels.push_back(info.channel);
        }
    }
    out.timesS.reserve(estimate.frames.size());
    for (const BodyFrame& frame : estimate.frames) {
        out.timesS.push_back(frame.timeS);
    }
    for (AngleChannel c : out.channels) {
        std::vector<double>& values = out.anglesRad[index(c)];
        values.reserve(estimate.frames.size());
        for (const BodyFrame& frame : estimate.frames) {
            values.push_back(frame.anglesRad[index(c)]);
        }
    }
    if (keepSegmentOrientations) {
        out.qWorldFromSegment.reserve(estimate.frames.size());
        for (const BodyFrame& frame : estimate.frames) {
            out.qWorldFromSegment.push_back(frame.pose.qWorldFromSegment);
        }
    }
    out.summary = summarizeExercise(out.timesS, out.anglesRad, exerciseStartS, limits, repetitions);
    return out;
}

std::array<AngleSummary, kAngleChannelCount>
summarizeExercise(std::span<const double> timesS,
                  const std::array<std::vector<double>, kAngleChannelCount>& anglesRad,
                  double exerciseStartS, const AngleLimits& limits,
                  const RepetitionParams& repetitions) {
    // The summary covers the exercise, not the calibration movements before it.
    const double startS = std::round(exerciseStartS * 1e6) / 1e6 - 0.5e-6;
    const auto first = static_cast<std::size_t>(
        std::lower_bound(timesS.begin(), timesS.end(), startS) - timesS.begin());
    std::array<std::vector<double>, kAngleChannelCount> exercise;
    for (std::size_t c = 0; c < kAngleChannelCount; ++c) {
        if (anglesRad[c].size() == timesS.size()) {
            exercise[c].assign(anglesRad[c].begin() + static_cast<std::ptrdiff_t>(first),
                               anglesRad[c].end());
        }
    }
    return summarizeAngles(timesS.subspan(first), exercise, limits, repetitions);
}

Result<RecordingAngles> computeRecordingAngles(const RawRecording& recording,
                                               const RecordingAnglesParams& params) {
    Result<PostureCalibration> calibration = calibratePosture(recording, params.calibration);
    if (!calibration) {
        return tl::unexpected(calibration.error());
    }
    double exerciseStartS = 0.0;
    for (const RawPhase& phase : recording.phases) {
        exerciseStartS = std::max(exerciseStartS, phase.t1S);
    }
    std::array<bool, kSegmentCount> tracked{};
    for (const RawNode& node : recording.nodes) {
        tracked[index(node.segment)] = true;
    }
    bool anyAngle = false;
    for (const AngleChannelInfo& info : angleChannelTable()) {
        anyAngle = anyAngle || angleMeasurable(info.channel, tracked);
    }
    if (!anyAngle) {
        return fail("No joint angle can be measured: no joint of the body model has nodes on both "
                    "of its segments (e.g. upper_arm_r and forearm_r for the right elbow).");
    }
    OfflineParams offline;
    offline.smoothStart = params.smoothStart;
    Result<EstimatedRecording> estimate =
        estimateRecording(estimatorInputOf(recording, *calibration, params), offline);
    if (!estimate) {
        return tl::unexpected(estimate.error());
    }
    RecordingAngles out = anglesOfEstimate(*estimate, tracked, exerciseStartS, params.limits,
                                           params.repetitions, params.keepSegmentOrientations);
    out.calibration = std::move(*calibration);
    out.neutralHeadingOffsetRad = estimate->neutralHeadingOffsetRad;
    out.hingeOffsetRmsRad = estimate->hingeOffsetRmsRad;
    out.hingeOffsetMaxRad = estimate->hingeOffsetMaxRad;
    if (!params.useMagnetometer && params.alignHeadingsAtNeutralPose &&
        std::none_of(recording.phases.begin(), recording.phases.end(),
                     [](const RawPhase& phase) { return phase.kind == RawPhaseKind::NPose; })) {
        out.calibration.notes.push_back(
            "Six-axis fusion without an N-pose: the nodes' headings are aligned at the first "
            "sample, so the subject is taken to stand in the neutral pose there.");
    }
    return out;
}

void writeAnglesCsv(std::ostream& out, const RecordingAngles& angles) {
    out << "time_s";
    for (AngleChannel c : angles.channels) {
        out << ',' << angleChannelInfo(c).name;
    }
    out << '\n';
    std::array<char, 32> buffer{};
    for (std::size_t f = 0; f < angles.timesS.size(); ++f) {
        std::snprintf(buffer.data(), buffer.size(), "%.4f", angles.timesS[f]);
        out << buffer.data();
        for (AngleChannel c : angles.channels) {
            out << ',';
            const double valueRad = angles.anglesRad[index(c)][f];
            if (std::isfinite(valueRad)) {
                std::snprintf(buffer.data(), buffer.size(), "%.4f", radToDeg(valueRad));
                // A value that rounds to zero from below is zero to a reader.
                out << (std::string_view(buffer.data()) == "-0.0000" ? "0.0000" : buffer.data());
            }
        }
        out << '\n';
    }
}

Result<void> writeAnglesCsvFile(const std::string& path, const RecordingAngles& angles) {
    std::ofstream out(path);
    if (!out) {
        return fail("Cannot open '" + path + "' for writing.");
    }
    writeAnglesCsv(out, angles);
    out.flush();
    if (!out) {
        return fail("Writing the angles to '" + path + "' failed (disk full?).");
    }
    return {};
}

} // namespace rehab::motion
