// The one estimator from raw node samples to segment poses and clinical angles. Every path of the
// program runs it: the live pipeline per sample (causal mode, PoseEstimator), and a finished
// recording at Stop, at import, in Replay, the exports and `rehabmotion-cli angles` (offline mode,
// estimateRecording()). Per node: calibration (NodeCalibrator: stored acc/mag corrections, tracked
// gyroscope bias, jitter filter) -> orientation fusion (any OrientationFilter) -> the node's recent
// orientations; per frame: every node at the same instant -> segment attitudes (eq. 7) -> forward
// kinematics -> clinical angles.
//
// The offline mode follows the idea of Xsens MVN's reprocessing (Schepers, Giuberti & Bellusci
// 2018, "Xsens MVN: Consistent Tracking of Human Motion Using Inertial Sensing", Xsens
// Technologies: a finished recording is processed again with the whole of it known, forwards and
// backwards). Ours differs in that it changes only what a causal filter cannot know: the first
// kFilterSettleS of each node's track, where the forward filter is still settling, take the
// orientation of a backward pass (the same calibration and filter run from later samples to the
// start, with the gyroscope reversed) that has settled by then. After the settle time the offline
// result is the causal one, so the curve seen live and the stored result agree there
// (docs/validation.md).
#pragma once

#include "rehab/motion/body_frame.h"
#include "rehab/motion/body_model.h"
#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/imu_sample.h"
#include "rehab/motion/joint_heading.h"
#include "rehab/motion/node_calibrator.h"
#include "rehab/motion/orientation_filter.h"
#include "rehab/motion/pose.h"
#include "rehab/motion/result.h"
#include "rehab/motion/sensor_calibration.h"

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace rehab::motion {

/// The version of the estimator's algorithm, stored with every reprocessed result. Raise it when a
/// change makes the same raw samples give other angles. 2: the six-axis neutral-pose alignment and
/// the hinge heading correction (joint_heading.h). 3: the offline hinge correction past only, as
/// live; the heading anchors of six-axis sessions recorded live. 4: the default filter is VQF
/// (default_orientation_filter.h); the earlier default is `legacy`.
inline constexpr int kEstimatorVersion = 4;

/// After a start or a restart (a dropout), a filter's orientation counts as settled after this
/// long. Measured with the soak's suit (four radio seeds of 10 min, 20 restarts each, some while
/// walking, and one run of 20 min): the worst single frame of any scored angle was off by up to
/// 177 deg in the first second after a restart, 6.2 deg in the second, and at most 3.3 deg from
/// 2 s on (docs/reliability.md).
inline constexpr double kFilterSettleS = 2.0;

/// Whether the angle can be measured with nodes on `segmentTracked`: its joint's parent and child
/// segments both carry a node (the neck counts as tracked with the head).
bool angleMeasurable(AngleChannel channel, const std::array<bool, kSegmentCount>& segmentTracked);

/// One node of the setup the estimator runs.
struct EstimatorNode {
    NodeId nodeId = 0;
    Segment segment = Segment::Pelvis;
    /// The node's sensor calibration (an empty one: nothing applied, the bias tracked from zero).
    SensorCalibration calibration;
    /// The posture calibration (eq. 7's mounting); identity: aligned with its segment.
    Eigen::Quaterniond qSegmentFromSensor = Eigen::Quaterniond::Identity();
};

struct EstimatorSettings {
    FilterKind filterKind = FilterKind::Default;
    /// False: six-axis fusion (the heading is not observable).
    bool useMagnetometer = true;
    /// The hinge heading correction of Laidig et al. 2017 (joint_heading.h, step 2) for the
    /// elbows, knees and ankles, six-axis and nine-axis: past only in the causal mode, the window
    /// on both sides of each frame in the offline mode.
    bool hingeHeadingCorrection = true;
    HingeHeadingParams hingeHeading;
};

/// Receives the frames as the estimator completes them (on the caller's thread, during process()).
class FrameSink {
public:
    virtual ~FrameSink() = default;
    virtual void onFrame(const BodyFrame& frame) = 0;
};

/// One node's calibration and fusion, sample by sample. Does not allocate after construction.
class NodeFusion {
public:
    NodeFusion(SensorCalibration calibration, const NodeCalibratorParams& calibratorParams,
               const EstimatorSettings& settings);

    /// Calibrates and fuses one sample. False (nothing changes) for a sample whose time is not
    /// finite or not after the node's last. After a gap of over 0.5 s flagged afterGap a
    /// nine-axis filter starts again (restarted() is then true until the next update); a sample
    /// flagged afterGap is integrated over one nominal period, not over the gap.
    bool update(const NodeSample& sample, double nominalPeriodS);
    bool restarted() const { return m_restarted; }
    bool hasOrientation() const { return m_filter->isInitialised(); }
    Eigen::Quaterniond qWorldFromSensor() const { return m_filter->qWorldFromSensor(); }
    std::optional<double> lastTimeS() const { return m_lastTimeS; }

    NodeCalibrator& calibrator() { return *m_calibrator; }
    const NodeCalibrator& calibrator() const { return *m_calibrator; }
    const OrientationFilter& filter() const { return *m_filter; }
    /// Replaces the calibration from the next sample (the tracked bias and the jitter filter
    /// restart; the orientation filter keeps its state).
    void setCalibration(const SensorCalibration& calibration);

private:
    NodeCalibratorParams m_params;
    std::optional<NodeCalibrator> m_calibrator;
    std::unique_ptr<OrientationFilter> m_filter;
    std::optional<double> m_lastTimeS;
    bool m_restarted = false;
};

/// Six-axis: one node's orientation in the live (causal) estimator at one instant, its
/// neutral-pose alignment included (the hinge heading correction, which acts on segments, is not).
/// A six-axis filter's heading is its own: a filter started again on a live session's stored
/// samples has another one. Taken live at each start and end of a recorded stretch and stored with
/// the session, anchors give each node's offline track the live heading back
/// (EstimatorInput::headingAnchors).
struct HeadingAnchor {
    NodeId nodeId = 0;
    double timeS = 0.0; ///< the frame's time, on the samples' clock
    Eigen::Quaterniond qWorldFromSensor = Eigen::Quaterniond::Identity();
};

/// The causal estimator: samples in, frames out as soon as every live node has reached them.
///
/// Frames: each node's filter runs on its own samples as they come; a frame is completed at the
/// newest time every live node has reached, about once per sample period, and takes each node's
/// orientation at that instant (interpolated between its two nearest samples), so nodes whose
/// samples arrive late, out of order or on drifting clocks never mix one node's present with
/// another's past. A node silent for 0.25 s while others go on stops holding frames back; frames
/// after its newest sample leave its joints unmeasured (NaN) rather than show its last
/// orientation. After a restart (NodeFusion::update) the node's joints count as measured again
/// kFilterSettleS later.
class PoseEstimator {
public:
    PoseEstimator();

    /// Sets the setup; resets every calibrator, filter and the frame count. Nodes on the same
    /// segment: the first one wins. Everything the per-sample path needs is allocated here.
    /// Fails (keeping the previous setup) for an invalid body height or sample rate.
    Result<void> configure(std::span<const EstimatorNode> nodes, double sampleRateHz,
                           double subjectHeightM, const EstimatorSettings& settings = {});

    /// Calibrates, fuses and frames one sample; completed frames go to `sink`. Samples of unknown
    /// nodes or going backwards in time for their node are dropped and counted. No allocation.
    void process(const NodeSample& sample, FrameSink& sink);
    /// Frames one sample whose orientation was fused elsewhere (the offline mode's blended
    /// tracks): `qWorldFromSensor` empty while the node's filter had no estimate; `restarted` as
    /// NodeFusion::restarted() after that sample.
    void processFused(NodeId nodeId, double timeS,
                      const std::optional<Eigen::Quaterniond>& qWorldFromSensor, bool restarted,
                      FrameSink& sink);

    bool isConfigured() const { return m_body.has_value(); }
    double sampleRateHz() const { return m_sampleRateHz; }
    const EstimatorSettings& settings() const { return m_settings; }
    /// Which angles this setup measures, by AngleChannel.
    const std::array<bool, kAngleChannelCount>& measuredAngles() const { return m_angleMeasured; }
    std::uint64_t droppedSampleCount() const { return m_droppedSamples; }
    std::size_t nodeCount() const { return m_nodes.size(); }
    /// The configured node with this id, or nullptr.
    NodeFusion* fusionOf(NodeId nodeId);
    const NodeFusion* fusionOf(NodeId nodeId) const;
    /// The node's calibration and fusion by position (0..nodeCount()), and its id.
    NodeFusion& fusionAt(std::size_t i) { return m_nodes[i].fusion.value(); }
    const NodeFusion& fusionAt(std::size_t i) const { return m_nodes[i].fusion.value(); }
    NodeId nodeIdAt(std::size_t i) const { return m_nodes[i].nodeId; }
    /// Sets one configured node's mounting from the next frame on. False for an unknown node.
    bool setMounting(NodeId nodeId, const Eigen::Quaterniond& qSegmentFromSensor);
    /// Six-axis mode (joint_heading.h, step 1): the subject stands in the neutral pose now. Keeps
    /// every node's current orientation; with the mountings (now or set later) each node's filter
    /// frame is turned about the vertical so that its segment faces bodyHeadingRad, as every other
    /// one in that pose (each six-axis filter has a heading of its own). Does nothing in nine-axis
    /// mode, where the field gives all nodes one heading. Allocates nothing.
    void captureNeutralPose(double bodyHeadingRad = 0.0);
    /// Six-axis: every node's aligned orientation at the last frame (HeadingAnchor), for the nodes
    /// that had one then. Empty in nine-axis mode, where the field gives every filter one heading,
    /// and before the first frame.
    std::vector<HeadingAnchor> headingAnchors() const;
    /// The causal hinge heading correction applied to the last frame, by segment: the turn about
    /// the vertical of each segment below a corrected hinge (0 where none was applied).
    std::array<double, kSegmentCount> hingeOffsetsRad() const;
    NodeCalibratorParams calibratorParams() const;

private:
    struct NodeState {
        NodeId nodeId = 0;
        Segment segment = Segment::Pelvis;
        std::optional<NodeFusion> fusion;
        std::optional<double> lastTimeS;
        /// The node's recent orientations with their sample times. A fixed ring: process()
        /// never allocates.
        std::array<double, 64> historyTimeS{};
        std::array<Eigen::Quaterniond, 64> historyQ{};
        std::size_t historyCount = 0;
        std::size_t historyNext = 0;
        Eigen::Quaterniond qFrame = Eigen::Quaterniond::Identity();
        bool hasFrameOrientation = false;
        std::optional<double> restartedAtS;
        Eigen::Quaterniond qSensorFromSegment = Eigen::Quaterniond::Identity();
        /// Six-axis: the node's orientation in the neutral pose (captureNeutralPose()), the body's
        /// heading then, and the turn about the vertical that aligns its filter frame with the
        /// others'.
        std::optional<Eigen::Quaterniond> qNeutralSensor;
        double neutralHeadingRad = 0.0;
        Eigen::Quaterniond qHeadingAlignment = Eigen::Quaterniond::Identity();
    };
    /// The causal hinge heading correction of one segment below a hinge joint.
    struct HingeState {
        HingeHeadingCorrector corrector;
        std::optional<double> lastTimeS;
        double lastOffsetRad = 0.0; ///< the offset applied to the last frame (0: none applied)
    };

    NodeState* findNode(NodeId id);
    void advance(NodeState& node, double timeS, const std::optional<Eigen::Quaterniond>& q,
                 bool restarted, FrameSink& sink);
    void emitDueFrames(FrameSink& sink);
    void emitFrameAt(double timeS, FrameSink& sink);
    Pose assemblePose(double timeS);
    void updateHeadingAlignment(NodeState& node) const;

    std::vector<NodeState> m_nodes;
    std::array<int, kSegmentCount> m_nodeOfSegment{};
    std::array<bool, kAngleChannelCount> m_angleMeasured{};
    std::array<bool, kSegmentCount> m_segmentLive{};
    std::optional<BodyModel> m_body;
    EstimatorSettings m_settings;
    double m_sampleRateHz = 100.0;
    double m_pelvisHeightM = 0.0;
    std::uint64_t m_frameSequence = 0;
    std::uint64_t m_droppedSamples = 0;
    std::optional<double> m_latestSampleS;
    std::optional<double> m_lastFrameS;
    BodyFrame m_frame; // reused for every frame so the hot path does not allocate
    std::array<HingeState, kSegmentCount> m_hinge;
};

/// What the offline mode processes: a finished recording.
struct EstimatorInput {
    std::vector<EstimatorNode> nodes;
    double sampleRateHz = 100.0;
    double subjectHeightM = 1.75;
    EstimatorSettings settings;
    /// Every node's samples, in the order a live source delivered them (time order).
    std::vector<NodeSample> samples;
    /// Six-axis: when the subject stood in the neutral pose (the end of the N-pose), and the
    /// body's heading then. Each node's filter frame is turned about the vertical so that its
    /// segment faces bodyHeadingRad at that instant (PoseEstimator::captureNeutralPose() of the
    /// offline mode). Empty, or nine-axis: no alignment.
    std::optional<double> neutralPoseS;
    double bodyHeadingRad = 0.0;
    /// Six-axis, a session recorded live: the live estimator's anchors (PoseEstimator::
    /// headingAnchors() at each start and end of a recorded stretch). Each node's track is turned
    /// about the vertical so that it agrees with the live orientation at every anchor, by a turn
    /// interpolated linearly in time between two anchors (the filters' heading drifts apart
    /// slowly, by the difference of their bias estimates) and held before the first and after the
    /// last. A node with anchors takes no neutral-pose alignment. Ignored in nine-axis mode.
    std::vector<HeadingAnchor> headingAnchors;
};

struct OfflineParams {
    /// Fill each node's first kFilterSettleS from a backward pass (nine-axis filters only: a
    /// six-axis heading is not observable, so two passes would not share one). Off: the offline
    /// result is exactly the causal one.
    bool smoothStart = true;
    /// How far beyond the settle time the backward pass starts, so that it has settled itself
    /// when it reaches the start: five times the settle time.
    double backwardLeadS = 5.0 * kFilterSettleS;
    /// With EstimatorSettings::hingeHeadingCorrection: the correction windowed on both sides of
    /// each frame (hingeHeadingOffsets()). Off (the default): the causal mode's past-only
    /// correction, so that the stored result is the curve the clinician saw live after the settle
    /// time (issue 16: within 0.5 deg; windowed on both sides it differed by up to 0.74 deg at the
    /// elbows), and with smoothStart off too the offline result is exactly the causal one.
    bool hingeBothSides = false;
    /// Called now and then with the share done (0-1); return false to cancel. May be empty.
    std::function<bool(double shareDone)> progress;
};

/// A whole recording through the estimator.
struct EstimatedRecording {
    std::vector<BodyFrame> frames;
    std::array<bool, kAngleChannelCount> measured{};
    std::uint64_t droppedSampleCount = 0;
    /// Every node's calibration at the end (the gyroscope bias tracked over the recording).
    std::vector<SensorCalibration> finalCalibrations;
    /// Six-axis: the heading each segment's filter frame was turned by at the neutral pose, or
    /// by its last heading anchor (0 in nine-axis mode and for segments without a node).
    std::array<double, kSegmentCount> neutralHeadingOffsetRad{};
    /// The hinge heading correction of each segment below a corrected hinge joint: its rms and
    /// largest absolute value over the recording (0 elsewhere).
    std::array<double, kSegmentCount> hingeOffsetRmsRad{};
    std::array<double, kSegmentCount> hingeOffsetMaxRad{};
};

/// The offline mode: the causal pass (without its past-only hinge correction), the backward pass
/// over the start (nine-axis), the heading anchors or the neutral-pose alignment (six-axis,
/// EstimatorInput::headingAnchors, EstimatorInput::neutralPoseS)
/// and the hinge heading correction windowed on both sides of each frame. Deterministic: the same
/// input gives bit-identical frames. Fails with a message for an invalid height or rate, no nodes
/// or samples, no frame, or when cancelled.
Result<EstimatedRecording> estimateRecording(const EstimatorInput& input,
                                             const OfflineParams& params = {});

/// "estimator 2, default filter, nine-axis, start smoothed backwards, hinge headings corrected
/// both sides": what produced a stored result.
std::string estimatorDescription(const EstimatorSettings& settings, const OfflineParams& params);

} // namespace rehab::motion
