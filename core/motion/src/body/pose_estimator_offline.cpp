// The one estimator's offline mode (see pose_estimator.h): the causal pass over a finished
// recording, the backward-smoothed start, the neutral-pose alignment and heading anchors of the
// tracks, and the frames from them.
#include "pose_estimator_internal.h"
#include "rehab/motion/input_limits.h"
#include "rehab/motion/pose_estimator.h"
#include "rehab/motion/posture_calibration.h"
#include "rehab/motion/units.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace rehab::motion {

using estimator_detail::correctedHingeParent;
using estimator_detail::neutralHeadingOffsetRad;

// Offline mode --------------------------------------------------------------------------------

namespace {

/// One node's forward track: per input sample of the node, its fused orientation (NaN while the
/// filter has none) and whether the filter started again there.
struct ForwardTrack {
    std::vector<std::size_t> sampleIndex; ///< into EstimatorInput::samples; dropped ones left out
    std::vector<Eigen::Quaterniond> q;
    std::vector<char> restarted;
};

Eigen::Quaterniond nanQuaternion() {
    return Eigen::Quaterniond(kNaN, kNaN, kNaN, kNaN);
}

/// The backward pass over the start of one node's track: the same calibration (with the bias the
/// forward pass ended with, no longer tracked) and filter, from `startK` down to the first
/// sample, on the reversed clock (t -> -t) with the gyroscope's sign reversed, so that the filter
/// integrates the motion backwards. Fills qBackward[0..startK].
void backwardPass(const EstimatorInput& input, const ForwardTrack& track, std::size_t startK,
                  const SensorCalibration& calibration, const NodeCalibratorParams& params,
                  std::vector<Eigen::Quaterniond>& qBackward) {
    NodeCalibratorParams frozen = params;
    frozen.trackGyroBias = false;
    NodeCalibrator calibrator(calibration, frozen);
    std::unique_ptr<OrientationFilter> filter =
        makeOrientationFilter(input.settings.filterKind, input.settings.useMagnetometer);
    qBackward.assign(startK + 1, nanQuaternion());
    std::optional<double> lastReversedS;
    for (std::size_t k = startK + 1; k-- > 0;) {
        ImuSample s = calibrator.process(input.samples[track.sampleIndex[k]].sample);
        s.timeS = -s.timeS;
        s.gyrRadPerS = -s.gyrRadPerS;
        const double dtS = lastReversedS ? s.timeS - *lastReversedS : 1.0 / input.sampleRateHz;
        filter->update(s, dtS);
        lastReversedS = s.timeS;
        if (filter->isInitialised()) {
            qBackward[k] = filter->qWorldFromSensor();
        }
    }
}

/// Replaces the start of the forward track by the backward pass where the forward filter is
/// still settling: the backward orientation alone over the first half of the settle time, then a
/// linear blend (slerp) to the forward one, which alone holds from the settle time on.
void smoothTrackStart(const EstimatorInput& input, ForwardTrack& track,
                      const SensorCalibration& finalCalibration,
                      const NodeCalibratorParams& calibratorParams, const OfflineParams& params) {
    if (track.q.empty()) {
        return;
    }
    const double firstS = input.samples[track.sampleIndex.front()].sample.timeS;
    const double settleEndS = firstS + kFilterSettleS;
    const double leadEndS = settleEndS + params.backwardLeadS;
    std::size_t startK = 0;
    while (startK + 1 < track.q.size() &&
           input.samples[track.sampleIndex[startK + 1]].sample.timeS <= leadEndS) {
        ++startK;
        // A restart or gap in the window: the two passes would not describe one stretch of
        // motion, so the start is left as the forward pass has it.
        if (track.restarted[startK] != 0 || input.samples[track.sampleIndex[startK]].afterGap) {
            return;
        }
    }
    std::vector<Eigen::Quaterniond> qBackward;
    backwardPass(input, track, startK, finalCalibration, calibratorParams, qBackward);
    for (std::size_t k = 0; k <= startK; ++k) {
        const double timeS = input.samples[track.sampleIndex[k]].sample.timeS;
        if (timeS >= settleEndS) {
            break;
        }
        const Eigen::Quaterniond& b = qBackward[k];
        if (!b.coeffs().allFinite()) {
            continue;
        }
        const double share =
            std::clamp((timeS - firstS - 0.5 * kFilterSettleS) / (0.5 * kFilterSettleS), 0.0, 1.0);
        const Eigen::Quaterniond& f = track.q[k];
        track.q[k] = !f.coeffs().allFinite() || share <= 0.0 ? b : b.slerp(share, f).normalized();
    }
}

/// The track's orientation at timeS: slerp between the samples around it, the end samples beyond
/// the track; nullopt where the filter had no estimate.
std::optional<Eigen::Quaterniond> trackAt(const EstimatorInput& input, const ForwardTrack& track,
                                          double timeS) {
    const auto timeOf = [&](std::size_t k) {
        return input.samples[track.sampleIndex[k]].sample.timeS;
    };
    if (track.q.empty()) {
        return std::nullopt;
    }
    std::size_t k = 0;
    while (k + 1 < track.q.size() && timeOf(k + 1) <= timeS) {
        ++k;
    }
    const Eigen::Quaterniond& a = track.q[k];
    if (!a.coeffs().allFinite()) {
        return std::nullopt;
    }
    if (k + 1 >= track.q.size() || timeS <= timeOf(k) || !track.q[k + 1].coeffs().allFinite()) {
        return a;
    }
    const double share = (timeS - timeOf(k)) / (timeOf(k + 1) - timeOf(k));
    return a.slerp(share, track.q[k + 1]).normalized();
}

/// The neutral-pose alignment of the offline mode: every node's whole track turned about the
/// vertical by the offset captureNeutralPose() would have found at input.neutralPoseS.
void alignTracksAtNeutralPose(const EstimatorInput& input, const PoseEstimator& estimator,
                              std::vector<ForwardTrack>& tracks, const std::vector<bool>& anchored,
                              EstimatedRecording& out) {
    for (std::size_t n = 0; n < tracks.size(); ++n) {
        if (anchored[n]) {
            continue; // the live heading, from its anchors
        }
        const std::optional<Eigen::Quaterniond> qNeutral =
            trackAt(input, tracks[n], *input.neutralPoseS);
        const auto node =
            std::find_if(input.nodes.begin(), input.nodes.end(),
                         [&](const EstimatorNode& e) { return e.nodeId == estimator.nodeIdAt(n); });
        if (!qNeutral || node == input.nodes.end()) {
            continue;
        }
        const double offsetRad = neutralHeadingOffsetRad(
            *qNeutral, node->qSegmentFromSensor.normalized().conjugate(), input.bodyHeadingRad);
        const Eigen::Quaterniond turn = headingRotation(offsetRad);
        for (Eigen::Quaterniond& q : tracks[n].q) {
            if (q.coeffs().allFinite()) {
                q = (turn * q).normalized();
            }
        }
        out.neutralHeadingOffsetRad[index(node->segment)] = offsetRad;
    }
}

/// The heading anchors of a live six-axis session: each node's track turned about the vertical so
/// that it agrees with the live estimator at every anchor (EstimatorInput::headingAnchors). Returns
/// the nodes it turned, by position.
std::vector<bool> alignTracksToAnchors(const EstimatorInput& input, const PoseEstimator& estimator,
                                       std::vector<ForwardTrack>& tracks, EstimatedRecording& out) {
    std::vector<bool> anchored(tracks.size(), false);
    for (std::size_t n = 0; n < tracks.size(); ++n) {
        const NodeId id = estimator.nodeIdAt(n);
        // (time, turn): the turn about the vertical from this pass's orientation to the live one.
        std::vector<std::pair<double, double>> turns;
        for (const HeadingAnchor& anchor : input.headingAnchors) {
            if (anchor.nodeId != id || !std::isfinite(anchor.timeS) ||
                !anchor.qWorldFromSensor.coeffs().allFinite() ||
                anchor.qWorldFromSensor.norm() < 0.5) {
                continue;
            }
            const std::optional<Eigen::Quaterniond> q = trackAt(input, tracks[n], anchor.timeS);
            if (!q) {
                continue;
            }
            // Both orientations share their inclination (the filters see the same gravity): the
            // difference is a turn about the vertical, its twist about z (swing-twist).
            const Eigen::Quaterniond d = (anchor.qWorldFromSensor.normalized() * q->conjugate());
            turns.emplace_back(anchor.timeS, 2.0 * std::atan2(d.z(), d.w()));
        }
        if (turns.empty()) {
            continue;
        }
        std::sort(turns.begin(), turns.end());
        // Unwrapped, so that the interpolation between two anchors takes the short way round.
        for (std::size_t a = 1; a < turns.size(); ++a) {
            turns[a].second = turns[a - 1].second +
                              std::remainder(turns[a].second - turns[a - 1].second, 2.0 * kPi);
        }
        std::size_t a = 0;
        for (std::size_t k = 0; k < tracks[n].q.size(); ++k) {
            Eigen::Quaterniond& q = tracks[n].q[k];
            if (!q.coeffs().allFinite()) {
                continue;
            }
            const double t = input.samples[tracks[n].sampleIndex[k]].sample.timeS;
            while (a + 1 < turns.size() && turns[a + 1].first <= t) {
                ++a;
            }
            double turnRad = turns[a].second;
            if (a + 1 < turns.size() && t > turns[a].first) {
                const double share = (t - turns[a].first) / (turns[a + 1].first - turns[a].first);
                turnRad += share * (turns[a + 1].second - turns[a].second);
            }
            q = (headingRotation(turnRad) * q).normalized();
        }
        anchored[n] = true;
        const auto node = std::find_if(input.nodes.begin(), input.nodes.end(),
                                       [&](const EstimatorNode& e) { return e.nodeId == id; });
        if (node != input.nodes.end()) {
            out.neutralHeadingOffsetRad[index(node->segment)] = turns.back().second;
        }
    }
    return anchored;
}

void refreshFrames(const BodyModel& body, EstimatedRecording& out);

/// The live (past-only) hinge heading correction of the causal pass, frame by frame, applied to
/// the frames of the smoothed tracks: the offsets come from the orientations the live pipeline
/// had, so that the smoothed start does not carry into the correction's window and the stored
/// result is the live curve after the settle time. `offsets` holds, per causal frame time, each
/// segment's offset (PoseEstimator::hingeOffsetsRad()).
/// The rms and largest absolute value of each segment's causal hinge correction over the frames
/// it was applied in (EstimatedRecording::hingeOffsetRmsRad, hingeOffsetMaxRad).
void hingeOffsetStats(const std::vector<std::array<double, kSegmentCount>>& offsets,
                      EstimatedRecording& out) {
    for (std::size_t s = 0; s < kSegmentCount; ++s) {
        double sumSquares = 0.0;
        std::size_t count = 0;
        for (const auto& frame : offsets) {
            if (frame[s] != 0.0) {
                sumSquares += frame[s] * frame[s];
                ++count;
                out.hingeOffsetMaxRad[s] = std::max(out.hingeOffsetMaxRad[s], std::abs(frame[s]));
            }
        }
        if (count > 0) {
            out.hingeOffsetRmsRad[s] = std::sqrt(sumSquares / static_cast<double>(count));
        }
    }
}

void applyCausalHingeOffsets(const BodyModel& body, const std::vector<double>& offsetTimesS,
                             const std::vector<std::array<double, kSegmentCount>>& offsets,
                             EstimatedRecording& out) {
    std::size_t k = 0;
    for (BodyFrame& frame : out.frames) {
        while (k < offsetTimesS.size() && offsetTimesS[k] < frame.timeS) {
            ++k;
        }
        if (k == offsetTimesS.size() || offsetTimesS[k] != frame.timeS) {
            continue; // no causal frame at this instant: left uncorrected
        }
        for (std::size_t s = 0; s < kSegmentCount; ++s) {
            if (offsets[k][s] != 0.0 && frame.segmentLive[s]) {
                Eigen::Quaterniond& q = frame.pose.qWorldFromSegment[s];
                q = (headingRotation(offsets[k][s]) * q).normalized();
            }
        }
    }
    refreshFrames(body, out);
}

/// The hinge heading correction windowed on both sides of each frame (hingeHeadingOffsets()),
/// parents before children (the table's order), each child against its parent as already
/// corrected; then the segments without a node, the skeleton and the angles of every frame again.
void correctHingeHeadings(const BodyModel& body, const HingeHeadingParams& params,
                          bool useMagnetometer, EstimatedRecording& out) {
    std::vector<BodyFrame>& frames = out.frames;
    bool corrected = false;
    for (const SegmentInfo& info : segmentTable()) {
        const std::optional<Segment> parent = correctedHingeParent(info, useMagnetometer);
        if (!parent) {
            continue;
        }
        const std::size_t p = index(*parent);
        const std::size_t c = index(info.segment);
        std::vector<std::size_t> used;
        std::vector<double> times;
        std::vector<Eigen::Quaterniond> parentQ;
        std::vector<Eigen::Quaterniond> childQ;
        for (std::size_t f = 0; f < frames.size(); ++f) {
            if (frames[f].segmentLive[p] && frames[f].segmentLive[c]) {
                used.push_back(f);
                times.push_back(frames[f].timeS);
                parentQ.push_back(frames[f].pose.qWorldFromSegment[p]);
                childQ.push_back(frames[f].pose.qWorldFromSegment[c]);
            }
        }
        if (used.empty()) {
            continue;
        }
        const std::vector<double> offsets = hingeHeadingOffsets(times, parentQ, childQ, params);
        double sumSquares = 0.0;
        for (std::size_t k = 0; k < used.size(); ++k) {
            Eigen::Quaterniond& q = frames[used[k]].pose.qWorldFromSegment[c];
            q = (headingRotation(offsets[k]) * q).normalized();
            sumSquares += offsets[k] * offsets[k];
            out.hingeOffsetMaxRad[c] = std::max(out.hingeOffsetMaxRad[c], std::abs(offsets[k]));
        }
        out.hingeOffsetRmsRad[c] = std::sqrt(sumSquares / static_cast<double>(used.size()));
        corrected = true;
    }
    if (corrected) {
        refreshFrames(body, out);
    }
}

/// After the segments below the hinges were turned: the segments without a node, the skeleton
/// and the angles of every frame again.
void refreshFrames(const BodyModel& body, EstimatedRecording& out) {
    for (BodyFrame& frame : out.frames) {
        Pose& pose = frame.pose;
        const bool headLive = frame.segmentLive[index(Segment::Head)];
        // As assemblePose(): a segment without a live node moves with its parent, the neck with
        // a live head.
        for (const SegmentInfo& info : segmentTable()) {
            if (!frame.segmentLive[index(info.segment)] && info.parent &&
                !(info.segment == Segment::Neck && headLive)) {
                pose.qWorldFromSegment[index(info.segment)] =
                    pose.qWorldFromSegment[index(*info.parent)];
            }
        }
        if (headLive) {
            pose.qWorldFromSegment[index(Segment::Neck)] =
                pose.qWorldFromSegment[index(Segment::Head)];
        }
        frame.points = forwardKinematics(body, pose);
        const AngleValues angles = clinicalAngles(pose);
        for (std::size_t i = 0; i < kAngleChannelCount; ++i) {
            if (!std::isnan(frame.anglesRad[i])) {
                frame.anglesRad[i] = angles[i];
            }
        }
    }
}

/// Keeps, per frame, the causal hinge correction the framer applied, and the frames themselves
/// when given somewhere to put them.
class OffsetSink final : public FrameSink {
public:
    explicit OffsetSink(const PoseEstimator& framer, std::vector<BodyFrame>* frames = nullptr)
        : m_framer(framer)
        , m_frames(frames) {}
    void onFrame(const BodyFrame& frame) override {
        timesS.push_back(frame.timeS);
        offsetsRad.push_back(m_framer.hingeOffsetsRad());
        if (m_frames != nullptr) {
            m_frames->push_back(frame);
        }
    }
    std::vector<double> timesS;
    std::vector<std::array<double, kSegmentCount>> offsetsRad;

private:
    const PoseEstimator& m_framer;
    std::vector<BodyFrame>* m_frames;
};

} // namespace

Result<EstimatedRecording> estimateRecording(const EstimatorInput& input,
                                             const OfflineParams& params) {
    if (input.nodes.empty() || input.samples.empty()) {
        return fail("The recording holds no sensor nodes or no samples; there is nothing to "
                    "process.");
    }
    PoseEstimator estimator;
    if (auto configured = estimator.configure(input.nodes, input.sampleRateHz, input.subjectHeightM,
                                              input.settings);
        !configured) {
        return tl::unexpected(configured.error());
    }
    const auto cancelled = [&](double share) {
        return params.progress && !params.progress(share);
    };
    const auto cancelledError = [] {
        return fail("Processing the recording was cancelled.");
    };

    // Forward: every configured node's calibration and fusion over its own samples. A node's
    // filter sees only its own samples, so this is what the causal mode computes for it.
    const std::size_t nodeCount = estimator.nodeCount();
    std::vector<ForwardTrack> tracks(nodeCount);
    const double periodS = 1.0 / input.sampleRateHz;
    for (std::size_t i = 0; i < input.samples.size(); ++i) {
        const NodeSample& sample = input.samples[i];
        std::size_t n = 0;
        while (n < nodeCount && estimator.nodeIdAt(n) != sample.nodeId) {
            ++n;
        }
        if (n == nodeCount) {
            continue;
        }
        NodeFusion& fusion = estimator.fusionAt(n);
        if (!fusion.update(sample, periodS)) {
            continue;
        }
        tracks[n].sampleIndex.push_back(i);
        tracks[n].q.push_back(fusion.hasOrientation() ? fusion.qWorldFromSensor()
                                                      : nanQuaternion());
        tracks[n].restarted.push_back(fusion.restarted() ? 1 : 0);
        if (i % 16384 == 0 &&
            cancelled(0.5 * static_cast<double>(i) / static_cast<double>(input.samples.size()))) {
            return cancelledError();
        }
    }
    EstimatedRecording out;
    for (std::size_t n = 0; n < nodeCount; ++n) {
        out.finalCalibrations.push_back(estimator.fusionAt(n).calibrator().calibration());
    }
    const bool smoothing = params.smoothStart && input.settings.useMagnetometer &&
                           estimator.fusionAt(0).filter().usesMagnetometer();
    // The live hinge correction is computed from the live orientations (the causal tracks) and
    // applied to the smoothed ones (applyCausalHingeOffsets()).
    const bool causalHinge =
        smoothing && input.settings.hingeHeadingCorrection && !params.hingeBothSides;
    std::vector<ForwardTrack> causalTracks;
    if (causalHinge) {
        causalTracks = tracks;
    }
    if (smoothing) {
        for (std::size_t n = 0; n < nodeCount; ++n) {
            smoothTrackStart(input, tracks[n], out.finalCalibrations[n],
                             estimator.calibratorParams(), params);
        }
    }
    if (!input.settings.useMagnetometer) {
        const std::vector<bool> anchored = alignTracksToAnchors(input, estimator, tracks, out);
        if (input.neutralPoseS) {
            alignTracksAtNeutralPose(input, estimator, tracks, anchored, out);
        }
    }
    if (cancelled(0.6)) {
        return cancelledError();
    }

    // Framing: the (smoothed) orientations through the causal estimator's framing, in the order
    // the samples came, so that frames fall where the live pipeline put them.
    // Both sides: the framer's past-only hinge correction is off, the windowed one below runs.
    EstimatorSettings framing = input.settings;
    framing.hingeHeadingCorrection =
        input.settings.hingeHeadingCorrection && !params.hingeBothSides && !causalHinge;
    PoseEstimator framer;
    if (auto configured =
            framer.configure(input.nodes, input.sampleRateHz, input.subjectHeightM, framing);
        !configured) {
        return tl::unexpected(configured.error());
    }
    std::vector<std::size_t> nodeOfSample(input.samples.size(), nodeCount);
    std::vector<std::size_t> kOfSample(input.samples.size(), 0);
    for (std::size_t n = 0; n < nodeCount; ++n) {
        for (std::size_t k = 0; k < tracks[n].sampleIndex.size(); ++k) {
            nodeOfSample[tracks[n].sampleIndex[k]] = n;
            kOfSample[tracks[n].sampleIndex[k]] = k;
        }
    }
    out.frames.reserve(input.samples.size() / nodeCount + 1);
    OffsetSink sink(framer, &out.frames);
    std::uint64_t dropped = 0;
    for (std::size_t i = 0; i < input.samples.size(); ++i) {
        const std::size_t n = nodeOfSample[i];
        if (n == nodeCount) {
            ++dropped;
            continue;
        }
        const Eigen::Quaterniond& q = tracks[n].q[kOfSample[i]];
        framer.processFused(input.samples[i].nodeId, input.samples[i].sample.timeS,
                            q.coeffs().allFinite() ? std::optional<Eigen::Quaterniond>(q)
                                                   : std::nullopt,
                            tracks[n].restarted[kOfSample[i]] != 0, sink);
        if (i % 16384 == 0 && cancelled(0.6 + 0.4 * static_cast<double>(i) /
                                                  static_cast<double>(input.samples.size()))) {
            return cancelledError();
        }
    }
    if (out.frames.empty()) {
        return fail("No sample of the recording belongs to one of its nodes; there is nothing to "
                    "process.");
    }
    if (input.settings.hingeHeadingCorrection && params.hingeBothSides) {
        correctHingeHeadings(*BodyModel::fromHeight(input.subjectHeightM),
                             input.settings.hingeHeading, input.settings.useMagnetometer, out);
    }
    if (causalHinge) {
        // The causal tracks through a framer with the live correction, for its offsets alone.
        PoseEstimator live;
        if (auto configured = live.configure(input.nodes, input.sampleRateHz, input.subjectHeightM,
                                             input.settings);
            !configured) {
            return tl::unexpected(configured.error());
        }
        OffsetSink offsets(live);
        for (std::size_t i = 0; i < input.samples.size(); ++i) {
            const std::size_t n = nodeOfSample[i];
            if (n == nodeCount) {
                continue;
            }
            const Eigen::Quaterniond& q = causalTracks[n].q[kOfSample[i]];
            live.processFused(input.samples[i].nodeId, input.samples[i].sample.timeS,
                              q.coeffs().allFinite() ? std::optional<Eigen::Quaterniond>(q)
                                                     : std::nullopt,
                              causalTracks[n].restarted[kOfSample[i]] != 0, offsets);
        }
        applyCausalHingeOffsets(*BodyModel::fromHeight(input.subjectHeightM), offsets.timesS,
                                offsets.offsetsRad, out);
        hingeOffsetStats(offsets.offsetsRad, out);
    } else if (framing.hingeHeadingCorrection) {
        hingeOffsetStats(sink.offsetsRad, out); // the framer applied the live correction itself
    }
    if (params.progress) {
        params.progress(1.0);
    }
    out.measured = framer.measuredAngles();
    out.droppedSampleCount = dropped + framer.droppedSampleCount();
    return out;
}

std::string estimatorDescription(const EstimatorSettings& settings, const OfflineParams& params) {
    const std::string_view filter = filterKindName(settings.filterKind);
    std::string text = "estimator " + std::to_string(kEstimatorVersion) + ", " +
                       std::string(filter) + " filter, " +
                       (settings.useMagnetometer ? "nine-axis" : "six-axis");
    if (params.smoothStart && settings.useMagnetometer) {
        text += ", start smoothed backwards";
    }
    if (settings.hingeHeadingCorrection) {
        text += params.hingeBothSides ? ", hinge headings corrected both sides"
                                      : ", hinge headings corrected causally";
    }
    return text;
}

} // namespace rehab::motion
