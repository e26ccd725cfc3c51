// The posture calibration of a live session (the paper's §3.3.1), step by step as the calibration
// wizard walks through it: the static neutral pose, optionally a few steps of walking (the pelvis's
// heading and the knees' axes, movement_calibration.h), then one functional movement per segment.
// Each step is checked as soon as its samples are in (the checks of motion/posture_calibration.h),
// so a failed step can be repeated on its own; at the end the whole calibration is computed from
// the accepted steps with the same code as for a recorded file (calibratePosture), and gives each
// node's q_SegmentFromSensor. Plain computation: no threads, no Qt.
#pragma once

#include "rehab/motion/posture_calibration.h"
#include "rehab/session/node_setup.h"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace rehab::session {

/// How a step went: its figures for the user, or why it failed (with what to do).
struct PostureStepQuality {
    bool passed = false;
    std::string message; ///< the reason when failed (English; the UI shows it)
    /// Static pose: the largest gyroscope rms of any node. Functional: the segment's sweep.
    double figureRad = 0.0;
    /// Functional: the share of the movement about one axis (0-1).
    double axisShare = 0.0;
    /// Walk: the distance walked and its straightness (displacement / path, 0-1).
    double distanceM = 0.0;
    double straightness = 0.0;
    /// Walk: why it was refused (message is then worded for a recorded file's walk phase; the
    /// wizard says it in its own words); empty when passed or refused for another reason.
    std::optional<motion::WalkRefusal> walkRefusal;
};

class LivePostureCalibration {
public:
    LivePostureCalibration(std::vector<NodeAssignment> setup, double sampleRateHz,
                           motion::PostureCalibrationParams params = {});

    const std::vector<NodeAssignment>& setup() const { return m_setup; }
    const motion::PostureCalibrationParams& params() const { return m_params; }
    /// The functional movements to do, in order (functionalCalibrationSegments()).
    const std::vector<motion::Segment>& functionalSegments() const { return m_functional; }

    /// The static pose: samples of every node while the subject stood still. Replaces any earlier
    /// static pose (and then the functional steps, which depend on its bias and gravity).
    PostureStepQuality addStaticPose(std::span<const motion::NodeSample> samples);
    /// The functional movement of one segment (needs an accepted static pose first). Replaces an
    /// earlier attempt for that segment.
    PostureStepQuality addFunctionalMovement(motion::Segment segment,
                                             std::span<const motion::NodeSample> samples);

    /// The walk: every sample from the end of the accepted static pose on, with no gap (the
    /// pelvis's orientation is integrated from there), the walk itself starting at walkStartS
    /// with the subject standing, and ending with them standing again. Checked at once with the
    /// core's walk heading (estimateWalkHeading) on the pelvis node; at compute() it is the raw
    /// format's `walk` phase, so the pelvis's heading and, where walking moved them enough, the
    /// knees' flexion axes come from it exactly as for a recorded file. Needs an accepted static
    /// pose and a pelvis node; replaces an earlier walk.
    PostureStepQuality addWalk(std::span<const motion::NodeSample> sinceStaticPose,
                               double walkStartS);
    /// The segments a walk calibrates (the pelvis, and the thighs and shanks of the knees whose two
    /// segments both carry a node), so that their functional movements are not needed.
    std::vector<motion::Segment> walkSegments() const;

    bool hasStaticPose() const { return m_static.has_value(); }
    bool hasWalk() const { return m_walk.has_value(); }
    bool hasFunctional(motion::Segment segment) const;
    /// Every step done and accepted.
    bool isComplete() const;

    /// The calibration from the accepted steps (segments without an accepted functional movement
    /// are calibrated by the static pose). Refuses without a static pose.
    Result<motion::PostureCalibration> compute() const;
    /// compute()'s mountings as the pipeline takes them.
    static std::vector<NodeMountingEntry>
    mountingsOf(const motion::PostureCalibration& calibration);

private:
    struct Window {
        motion::RawPhase phase;
        std::vector<motion::NodeSample> samples;
    };
    std::vector<motion::ImuSample> samplesOf(std::span<const motion::NodeSample> samples,
                                             motion::NodeId node) const;
    std::optional<motion::NodeId> nodeOn(motion::Segment segment) const;

    std::vector<NodeAssignment> m_setup;
    std::vector<motion::Segment> m_functional;
    double m_sampleRateHz = 100.0;
    motion::PostureCalibrationParams m_params;
    std::optional<Window> m_static;
    std::vector<motion::StaticPoseStats> m_staticStats; ///< by m_setup index
    std::vector<Window> m_functionalWindows;            ///< one per accepted segment
    std::optional<Window> m_walk;
};

} // namespace rehab::session
