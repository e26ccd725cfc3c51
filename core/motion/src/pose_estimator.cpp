// The one estimator, causal and offline (see the header).
#include "rehab/motion/pose_estimator.h"

#include "rehab/motion/input_limits.h"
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

namespace {

/// A node that has sent nothing for this long while others have (a dropout, a node far behind)
/// no longer holds the frames back: the frames go on without it until it is back.
constexpr double kMaxNodeLagS = 0.25;
/// A frame takes a node's newest orientation for instants at most this many sampling periods
/// after it (a sample stands for its own period); a frame later than that is out of the node's
/// reach. Only a node that no longer holds the frames back can be that far behind a frame (every
/// frame waits for the others), and its last orientation is then stale: held for the 0.25 s
/// before the pipeline gave up on a node, it put single frames of the soak up to 70 deg off (the
/// left ankle, walking, as the shank's node dropped out).
constexpr double kMaxHoldPeriods = 0.5;
/// After a gap longer than this the node's orientation is unknown: a nine-axis filter starts
/// again from the next sample's gravity and field instead of turning on from where it was.
constexpr double kRestartAfterGapS = 0.5;
/// A frame covers at most this much catching up on the sampling grid (e.g. after every node was
/// out); beyond it the frames jump to the present.
constexpr double kMaxCatchUpS = 1.0;

/// The turn about the vertical (its angle) that makes a segment of a node seen at qNeutralSensor
/// in the neutral pose face bodyHeadingRad (joint_heading.h, step 1).
double neutralHeadingOffsetRad(const Eigen::Quaterniond& qNeutralSensor,
                               const Eigen::Quaterniond& qSensorFromSegment,
                               double bodyHeadingRad) {
    return std::remainder(bodyHeadingRad - headingOfRad(qNeutralSensor * qSensorFromSegment),
                          2.0 * kPi);
}

/// Whether the segment's proximal joint is a hinge whose heading the correction aligns, with
/// its parent segment.
/// The parent of a segment whose heading the hinge correction keeps to its parent's: below the
/// elbows and knees always, below the ankles in six-axis mode only. The ankle moves about two axes
/// (dorsiflexion and inversion), so a hinge constraint takes inversion for heading drift (1 deg
/// RMSE of inversion in the full-range test); with the field every heading is observed and the
/// constraint is not needed there, without it the foot has no other heading information.
std::optional<Segment> correctedHingeParent(const SegmentInfo& info, bool useMagnetometer) {
    const std::optional<Joint> joint = proximalJoint(info.segment);
    if (!joint || !hasAlignableHingeAxis(*joint)) {
        return std::nullopt;
    }
    if (useMagnetometer && (*joint == Joint::AnkleL || *joint == Joint::AnkleR)) {
        return std::nullopt;
    }
    const Segment parent = jointInfo(*joint).parent;
    return parent != info.segment ? std::optional<Segment>(parent) : std::nullopt;
}

} // namespace

bool angleMeasurable(AngleChannel channel, const std::array<bool, kSegmentCount>& segmentTracked) {
    const JointInfo& joint = jointInfo(angleChannelInfo(channel).joint);
    const auto tracked = [&](Segment s) {
        if (s == Segment::Neck) {
            return segmentTracked[index(Segment::Neck)] || segmentTracked[index(Segment::Head)];
        }
        return segmentTracked[index(s)];
    };
    return tracked(joint.parent) && tracked(joint.child);
}

// NodeFusion ----------------------------------------------------------------------------------

NodeFusion::NodeFusion(SensorCalibration calibration, const NodeCalibratorParams& calibratorParams,
                       const EstimatorSettings& settings)
    : m_params(calibratorParams)
    , m_filter(makeOrientationFilter(settings.filterKind, settings.useMagnetometer)) {
    m_calibrator.emplace(std::move(calibration), m_params);
}

void NodeFusion::setCalibration(const SensorCalibration& calibration) {
    m_calibrator.emplace(calibration, m_params);
}

bool NodeFusion::update(const NodeSample& sample, double nominalPeriodS) {
    const double timeS = sample.sample.timeS;
    m_restarted = false;
    if (!std::isfinite(timeS) || (m_lastTimeS && timeS <= *m_lastTimeS)) {
        return false;
    }
    // Only a filter that sees the field can start again with its heading; a six-axis one keeps
    // the heading it had, the best estimate there is.
    if (sample.afterGap && m_lastTimeS && m_filter->usesMagnetometer() &&
        timeS - *m_lastTimeS > kRestartAfterGapS) {
        m_filter->restartOrientation();
        m_calibrator->restartSignalFilters();
        m_restarted = true;
    }
    // Across a gap too long to fill the node's motion is unknown: integrating the first rate
    // after it over the whole gap would turn by an invented angle, so it counts as one period.
    const double dtS = m_lastTimeS && !sample.afterGap ? timeS - *m_lastTimeS : nominalPeriodS;
    m_filter->update(m_calibrator->process(sample.sample), dtS);
    m_lastTimeS = timeS;
    return true;
}

// PoseEstimator -------------------------------------------------------------------------------

PoseEstimator::PoseEstimator() {
    m_nodeOfSegment.fill(-1);
}

NodeCalibratorParams PoseEstimator::calibratorParams() const {
    NodeCalibratorParams params;
    params.sampleRateHz = m_sampleRateHz;
    return params;
}

Result<void> PoseEstimator::configure(std::span<const EstimatorNode> nodes, double sampleRateHz,
                                      double subjectHeightM, const EstimatorSettings& settings) {
    auto body = BodyModel::fromHeight(subjectHeightM);
    if (!body) {
        return tl::unexpected(body.error());
    }
    // The rate sizes the rest detector's and the calibrators' buffers: an implausible one (a
    // crafted file's 1e12 Hz) is refused here, on every path (live, replay, import), not only by
    // the readers.
    if (const auto problem = limits::checkSampleRate(sampleRateHz)) {
        return fail(*problem);
    }
    m_body = *body;
    m_sampleRateHz = sampleRateHz;
    m_settings = settings;
    m_nodes.clear();
    m_nodes.reserve(nodes.size());
    m_nodeOfSegment.fill(-1);
    for (const EstimatorNode& node : nodes) {
        if (m_nodeOfSegment[index(node.segment)] >= 0) {
            continue;
        }
        m_nodeOfSegment[index(node.segment)] = static_cast<int>(m_nodes.size());
        NodeState& state = m_nodes.emplace_back();
        state.nodeId = node.nodeId;
        state.segment = node.segment;
        state.qSensorFromSegment = node.qSegmentFromSensor.normalized().conjugate();
        state.fusion.emplace(node.calibration, calibratorParams(), settings);
    }

    std::array<bool, kSegmentCount> tracked{};
    for (std::size_t i = 0; i < kSegmentCount; ++i) {
        tracked[i] = m_nodeOfSegment[i] >= 0;
    }
    for (const AngleChannelInfo& info : angleChannelTable()) {
        m_angleMeasured[index(info.channel)] = angleMeasurable(info.channel, tracked);
    }

    // Stand the subject on the floor: the pelvis goes as high above the floor as its lowest point
    // lies below it in the neutral pose.
    const SkeletonPoints neutral = forwardKinematics(*m_body, Pose::neutral());
    double lowestZ = 0.0;
    for (std::size_t i = 0; i < kSegmentCount; ++i) {
        lowestZ = std::min({lowestZ, neutral.originM[i].z(), neutral.distalEndM[i].z()});
    }
    m_pelvisHeightM = -lowestZ;
    for (HingeState& hinge : m_hinge) {
        hinge.corrector = HingeHeadingCorrector(settings.hingeHeading);
        hinge.lastTimeS.reset();
    }
    m_frameSequence = 0;
    m_droppedSamples = 0;
    m_latestSampleS.reset();
    m_lastFrameS.reset();
    return {};
}

bool PoseEstimator::setMounting(NodeId nodeId, const Eigen::Quaterniond& qSegmentFromSensor) {
    NodeState* node = findNode(nodeId);
    if (node == nullptr) {
        return false;
    }
    node->qSensorFromSegment = qSegmentFromSensor.normalized().conjugate();
    updateHeadingAlignment(*node);
    return true;
}

void PoseEstimator::captureNeutralPose(double bodyHeadingRad) {
    if (m_settings.useMagnetometer) {
        return;
    }
    for (NodeState& node : m_nodes) {
        if (node.fusion && node.fusion->hasOrientation()) {
            // The node's current orientation in its filter's frame (before any alignment).
            node.qNeutralSensor = node.fusion->qWorldFromSensor();
            node.neutralHeadingRad = bodyHeadingRad;
            updateHeadingAlignment(node);
        }
    }
}

std::array<double, kSegmentCount> PoseEstimator::hingeOffsetsRad() const {
    std::array<double, kSegmentCount> out{};
    for (std::size_t i = 0; i < kSegmentCount; ++i) {
        out[i] = m_hinge[i].lastOffsetRad;
    }
    return out;
}

std::vector<HeadingAnchor> PoseEstimator::headingAnchors() const {
    std::vector<HeadingAnchor> anchors;
    if (m_settings.useMagnetometer || !m_lastFrameS) {
        return anchors;
    }
    for (const NodeState& node : m_nodes) {
        if (node.hasFrameOrientation) {
            anchors.push_back(HeadingAnchor{node.nodeId, *m_lastFrameS,
                                            (node.qHeadingAlignment * node.qFrame).normalized()});
        }
    }
    return anchors;
}

void PoseEstimator::updateHeadingAlignment(NodeState& node) const {
    if (m_settings.useMagnetometer || !node.qNeutralSensor) {
        node.qHeadingAlignment = Eigen::Quaterniond::Identity();
        return;
    }
    node.qHeadingAlignment = headingRotation(neutralHeadingOffsetRad(
        *node.qNeutralSensor, node.qSensorFromSegment, node.neutralHeadingRad));
}

PoseEstimator::NodeState* PoseEstimator::findNode(NodeId id) {
    // A handful of nodes: a linear scan beats a hash map and never allocates.
    for (NodeState& node : m_nodes) {
        if (node.nodeId == id) {
            return &node;
        }
    }
    return nullptr;
}

NodeFusion* PoseEstimator::fusionOf(NodeId nodeId) {
    NodeState* node = findNode(nodeId);
    return node != nullptr ? &*node->fusion : nullptr;
}

const NodeFusion* PoseEstimator::fusionOf(NodeId nodeId) const {
    for (const NodeState& node : m_nodes) {
        if (node.nodeId == nodeId) {
            return &*node.fusion;
        }
    }
    return nullptr;
}

void PoseEstimator::process(const NodeSample& sample, FrameSink& sink) {
    NodeState* node = m_body ? findNode(sample.nodeId) : nullptr;
    if (node == nullptr || !node->fusion->update(sample, 1.0 / m_sampleRateHz)) {
        ++m_droppedSamples;
        return;
    }
    std::optional<Eigen::Quaterniond> q;
    if (node->fusion->hasOrientation()) {
        q = node->fusion->qWorldFromSensor();
    }
    advance(*node, sample.sample.timeS, q, node->fusion->restarted(), sink);
}

void PoseEstimator::processFused(NodeId nodeId, double timeS,
                                 const std::optional<Eigen::Quaterniond>& qWorldFromSensor,
                                 bool restarted, FrameSink& sink) {
    NodeState* node = m_body ? findNode(nodeId) : nullptr;
    if (node == nullptr || !std::isfinite(timeS) ||
        (node->lastTimeS && timeS <= *node->lastTimeS)) {
        ++m_droppedSamples;
        return;
    }
    advance(*node, timeS, qWorldFromSensor, restarted, sink);
}

void PoseEstimator::advance(NodeState& node, double timeS,
                            const std::optional<Eigen::Quaterniond>& q, bool restarted,
                            FrameSink& sink) {
    if (restarted) {
        node.historyCount = 0;
        node.restartedAtS = timeS;
    }
    node.lastTimeS = timeS;
    if (q) {
        node.historyTimeS[node.historyNext] = timeS;
        node.historyQ[node.historyNext] = *q;
        node.historyNext = (node.historyNext + 1) % node.historyTimeS.size();
        node.historyCount = std::min(node.historyCount + 1, node.historyTimeS.size());
    }
    m_latestSampleS = m_latestSampleS ? std::max(*m_latestSampleS, timeS) : timeS;
    emitDueFrames(sink);
}

void PoseEstimator::emitDueFrames(FrameSink& sink) {
    // The frame instant is the newest time that every live node has reached: a node whose samples
    // arrive later than the others' (radio delay, reordering, a clock offset) holds the frame back
    // until it has caught up, so no frame mixes one node's present with another's past.
    double reachedS = std::numeric_limits<double>::infinity();
    bool anyLive = false;
    for (const NodeState& node : m_nodes) {
        if (!node.lastTimeS || node.historyCount == 0 ||
            *node.lastTimeS < *m_latestSampleS - kMaxNodeLagS) {
            continue;
        }
        reachedS = std::min(reachedS, *node.lastTimeS);
        anyLive = true;
    }
    if (!anyLive) {
        return;
    }
    const double periodS = 1.0 / m_sampleRateHz;
    if (!m_lastFrameS || reachedS - *m_lastFrameS > kMaxCatchUpS ||
        reachedS < *m_lastFrameS - kMaxCatchUpS) {
        emitFrameAt(reachedS, sink);
        return;
    }
    // One frame per sampling period, at the sample times where the nodes keep pace, on the
    // period grid where the frame instant jumped ahead (a late node caught up).
    while (reachedS - *m_lastFrameS >= 0.75 * periodS) {
        const double nextS =
            reachedS - *m_lastFrameS < 1.75 * periodS ? reachedS : *m_lastFrameS + periodS;
        emitFrameAt(nextS, sink);
    }
}

void PoseEstimator::emitFrameAt(double timeS, FrameSink& sink) {
    for (NodeState& node : m_nodes) {
        node.hasFrameOrientation = false;
        if (node.historyCount == 0) {
            continue;
        }
        // The ring's entries are in time order, oldest at (next - count).
        const std::size_t size = node.historyTimeS.size();
        const auto at = [&](std::size_t k) { // k-th oldest
            return (node.historyNext + size - node.historyCount + k) % size;
        };
        const std::size_t newest = at(node.historyCount - 1);
        if (node.historyTimeS[newest] < timeS - kMaxHoldPeriods / m_sampleRateHz ||
            (node.restartedAtS && timeS - *node.restartedAtS < kFilterSettleS)) {
            // Out (a dropout): its segment's orientation is unknown now, so the joints it takes
            // part in are not measured in this frame rather than shown with a stale value.
            continue;
        }
        if (timeS >= node.historyTimeS[newest]) {
            node.qFrame = node.historyQ[newest];
        } else if (timeS <= node.historyTimeS[at(0)]) {
            node.qFrame = node.historyQ[at(0)];
        } else {
            std::size_t k = node.historyCount - 1;
            while (k > 0 && node.historyTimeS[at(k - 1)] > timeS) {
                --k;
            }
            const std::size_t i0 = at(k - 1);
            const std::size_t i1 = at(k);
            const double span = node.historyTimeS[i1] - node.historyTimeS[i0];
            const double u = span > 0.0 ? (timeS - node.historyTimeS[i0]) / span : 1.0;
            node.qFrame = node.historyQ[i0].slerp(u, node.historyQ[i1]);
        }
        node.hasFrameOrientation = true;
    }
    for (std::size_t i = 0; i < kSegmentCount; ++i) {
        const int node = m_nodeOfSegment[i];
        m_segmentLive[i] = node >= 0 && m_nodes[static_cast<std::size_t>(node)].hasFrameOrientation;
    }
    m_frame.segmentLive = m_segmentLive;
    m_frame.sequence = ++m_frameSequence;
    m_frame.timeS = timeS;
    m_frame.pose = assemblePose(timeS);
    m_frame.points = forwardKinematics(*m_body, m_frame.pose);
    m_frame.anglesRad = clinicalAngles(m_frame.pose);
    for (const AngleChannelInfo& info : angleChannelTable()) {
        const std::size_t i = index(info.channel);
        if (!m_angleMeasured[i] || !angleMeasurable(info.channel, m_segmentLive)) {
            m_frame.anglesRad[i] = std::numeric_limits<double>::quiet_NaN();
        }
    }
    m_lastFrameS = timeS;
    sink.onFrame(m_frame);
}

Pose PoseEstimator::assemblePose(double timeS) {
    for (HingeState& hinge : m_hinge) {
        hinge.lastOffsetRad = 0.0;
    }
    Pose pose = Pose::neutral({0.0, 0.0, m_pelvisHeightM});
    pose.timeS = timeS;
    // A node counts once its filter has an estimate; until then its segment moves with its parent.
    const auto trackedNode = [this](Segment s) -> const NodeState* {
        const int node = m_nodeOfSegment[index(s)];
        const NodeState* state = node >= 0 ? &m_nodes[static_cast<std::size_t>(node)] : nullptr;
        return state != nullptr && state->hasFrameOrientation ? state : nullptr;
    };
    const bool headTracked = trackedNode(Segment::Head) != nullptr;
    // Segments in table order visit parents before children, so a segment without a tracked node
    // takes its parent's orientation (it moves rigidly with it). The neck has no node of its own:
    // it moves with a tracked head (Table 1 has no joint between them), filled in below.
    for (const SegmentInfo& info : segmentTable()) {
        Eigen::Quaterniond& q = pose.qWorldFromSegment[index(info.segment)];
        if (const NodeState* node = trackedNode(info.segment)) {
            // eq. 7: the segment's attitude from its node's and the node's mounting.
            q = (node->qHeadingAlignment * node->qFrame * node->qSensorFromSegment).normalized();
            const std::optional<Segment> parent =
                correctedHingeParent(info, m_settings.useMagnetometer);
            if (m_settings.hingeHeadingCorrection && parent && trackedNode(*parent) != nullptr) {
                // The causal heading correction against the parent as already corrected
                // (parents come first in table order).
                HingeState& hinge = m_hinge[index(info.segment)];
                const double dtS = hinge.lastTimeS ? timeS - *hinge.lastTimeS : 0.0;
                hinge.lastTimeS = timeS;
                const double offsetRad =
                    hinge.corrector.update(pose.qWorldFromSegment[index(*parent)], q, dtS);
                hinge.lastOffsetRad = offsetRad;
                q = (headingRotation(offsetRad) * q).normalized();
            }
        } else if (info.parent && !(info.segment == Segment::Neck && headTracked)) {
            q = pose.qWorldFromSegment[index(*info.parent)];
        }
    }
    if (headTracked) {
        pose.qWorldFromSegment[index(Segment::Neck)] = pose.qWorldFromSegment[index(Segment::Head)];
    }
    return pose;
}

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
    for (EstimatedFrame& frame : out.frames) {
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
    std::vector<EstimatedFrame>& frames = out.frames;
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
    for (EstimatedFrame& frame : out.frames) {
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
    explicit OffsetSink(const PoseEstimator& framer, std::vector<EstimatedFrame>* frames = nullptr)
        : m_framer(framer)
        , m_frames(frames) {}
    void onFrame(const EstimatedFrame& frame) override {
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
    std::vector<EstimatedFrame>* m_frames;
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
