// The one estimator, its causal mode (see the header); the offline mode is in
// pose_estimator_offline.cpp.
#include "rehab/motion/pose_estimator.h"

#include "pose_estimator_internal.h"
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

using estimator_detail::correctedHingeParent;
using estimator_detail::neutralHeadingOffsetRad;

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
        return tl::unexpected(*problem);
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

} // namespace rehab::motion
