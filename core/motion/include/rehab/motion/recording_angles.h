// Batch processing of a raw recording into clinical joint angles: posture calibration from the
// phases in the header (with each node's gyroscope bias in the static pose), then the one
// estimator's offline mode (pose_estimator.h: the same calibration, fusion and framing as the live
// pipeline) over the whole recording, the clinical angles of every frame and their summary. What
// `rehabmotion-cli angles` and the import run; a stored session is processed again the same way.
#pragma once

#include "rehab/motion/clinical_angles.h"
#include "rehab/motion/joint_heading.h"
#include "rehab/motion/orientation_filter.h"
#include "rehab/motion/pose_estimator.h"
#include "rehab/motion/posture_calibration.h"
#include "rehab/motion/range_of_motion.h"
#include "rehab/motion/raw_recording_data.h"
#include "rehab/motion/result.h"

#include <array>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

namespace rehab::motion {

struct RecordingAnglesParams {
    FilterKind filter = FilterKind::Default;
    bool useMagnetometer = true;
    /// Subtract each node's mean gyroscope reading of the static N-pose before fusion.
    bool removeStaticGyroBias = true;
    /// By default a functional movement that fails its checks falls back to the N-pose for that
    /// node (with a note), so that one bad movement does not lose a whole recording.
    PostureCalibrationParams calibration = lenientCalibration();

    static PostureCalibrationParams lenientCalibration() {
        PostureCalibrationParams p;
        p.refuseFailedFunctional = false;
        return p;
    }
    /// Six-axis fusion only: turn every node's filter frame about the vertical so that its
    /// segment faces the body's heading at the end of the N-pose (joint_heading.h, step 1).
    bool alignHeadingsAtNeutralPose = true;
    /// The hinge heading correction of Laidig et al. 2017 (joint_heading.h, step 2) for the
    /// elbows, knees and ankles, six-axis and nine-axis.
    bool hingeHeadingCorrection = true;
    HingeHeadingParams hingeHeading;
    AngleLimits limits = defaultAngleLimits();
    RepetitionParams repetitions;
    /// Also keep every frame's segment orientations (RecordingAngles::poses), e.g. for exports
    /// of the skeleton's motion; off by default because a long recording makes them large.
    bool keepSegmentOrientations = false;
    /// The offline mode's backward pass over the start (OfflineParams::smoothStart).
    bool smoothStart = true;
};

struct RecordingAngles {
    /// The frame times: the estimator's frames (about one per sample period, where every node
    /// has reached; docs/architecture.md); every node's orientation is interpolated to them.
    std::vector<double> timesS;
    /// The angles measured: those whose joint's parent and child segments both carry a node (the
    /// neck segment may be represented by a head node), in channel order.
    std::vector<AngleChannel> channels;
    /// anglesRad[index(c)] holds one value per frame for every measured channel c; empty otherwise.
    std::array<std::vector<double>, kAngleChannelCount> anglesRad;
    PostureCalibration calibration;
    /// The end of the last calibration phase in the header (0 without phases): the summary covers
    /// the frames from here on.
    double exerciseStartS = 0.0;
    std::array<AngleSummary, kAngleChannelCount> summary;
    /// With RecordingAnglesParams::keepSegmentOrientations: per frame, qWorldFromSegment of every
    /// segment (eq. 7; a segment without a node moves with its parent, a neck without a node with
    /// a head node), one entry per element of timesS; empty otherwise.
    std::vector<std::array<Eigen::Quaterniond, kSegmentCount>> qWorldFromSegment;
    /// Which segments carry a node (the neck also when a head node stands for it).
    std::array<bool, kSegmentCount> segmentMeasured{};
    /// Six-axis: the heading each segment's filter frame was turned by at the N-pose (0 in
    /// nine-axis mode and for segments without a node).
    std::array<double, kSegmentCount> neutralHeadingOffsetRad{};
    /// The hinge heading correction of each segment below a corrected hinge joint: its rms and
    /// largest absolute value over the recording (0 elsewhere).
    std::array<double, kSegmentCount> hingeOffsetRmsRad{};
    std::array<double, kSegmentCount> hingeOffsetMaxRad{};
};

/// The estimator's input for a raw recording and its posture calibration: every node with its
/// mounting and, with removeStaticGyroBias, its static pose's gyroscope bias as the stored bias
/// the calibrator starts from (node key "imported-<id>"); the samples in time order (as a stored
/// session is read back), their values rounded to float32 and their times to the microsecond, as
/// the store keeps them.
EstimatorInput estimatorInputOf(const RawRecording& recording,
                                const PostureCalibration& calibration,
                                const RecordingAnglesParams& params);

/// The angles and their summary over the frames from exerciseStartS on, from the offline mode's
/// result; `calibration` is left empty. `segmentTracked` says which segments carry a node.
RecordingAngles anglesOfEstimate(const EstimatedRecording& estimate,
                                 const std::array<bool, kSegmentCount>& segmentTracked,
                                 double exerciseStartS, const AngleLimits& limits,
                                 const RepetitionParams& repetitions, bool keepSegmentOrientations);

/// The summary of every channel over the frames from exerciseStartS on (compared at the store's
/// microsecond, so that a file and its stored copy, whose phase times are written as text, start
/// the summary at the same frame).
std::array<AngleSummary, kAngleChannelCount>
summarizeExercise(std::span<const double> timesS,
                  const std::array<std::vector<double>, kAngleChannelCount>& anglesRad,
                  double exerciseStartS, const AngleLimits& limits,
                  const RepetitionParams& repetitions);

/// Runs the whole batch path over a recording. Fails with the posture calibration's message when
/// that fails, and when no joint has nodes on both of its segments.
Result<RecordingAngles> computeRecordingAngles(const RawRecording& recording,
                                               const RecordingAnglesParams& params = {});

/// Writes the angles CSV of docs/formats.md: `time_s` and one column per measured channel, in
/// degrees with 4 decimals; a frame where a channel has no value leaves its field empty.
void writeAnglesCsv(std::ostream& out, const RecordingAngles& angles);
Result<void> writeAnglesCsvFile(const std::string& path, const RecordingAngles& angles);

} // namespace rehab::motion
