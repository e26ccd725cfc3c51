// Posture initialisation calibration: static pose, functional movements, the frame they give, and
// the paper's transformation-matrix form of forward kinematics.
#include "rehab/motion/posture_calibration.h"

#include "rehab/motion/orientation_filter.h"
#include "rehab/motion/quaternion_math.h"
#include "rehab/motion/units.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

namespace rehab::motion {
namespace {

std::string degText(double rad, int decimals = 1) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, radToDeg(rad));
    return buffer;
}

std::string secondsText(double s) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2f", s);
    return buffer;
}

std::string segmentText(Segment s) {
    return std::string(segmentName(s));
}

/// The samples of one node inside [t0S, t1S].
std::vector<ImuSample> samplesIn(const RawRecording& recording, NodeId id, double t0S, double t1S) {
    std::vector<ImuSample> out;
    for (const NodeSample& row : recording.samples) {
        if (row.nodeId == id && row.sample.timeS >= t0S && row.sample.timeS <= t1S) {
            out.push_back(row.sample);
        }
    }
    return out;
}

Eigen::Vector3d meanAccOf(std::span<const ImuSample> samples) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const ImuSample& s : samples) {
        sum += s.accMPerS2;
    }
    return samples.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(samples.size()));
}

double angleBetweenVectorsRad(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

/// The samples of two nodes inside [t0S, t1S] paired by time (within half a sample period).
std::pair<std::vector<Eigen::Vector3d>, std::vector<Eigen::Vector3d>>
pairedRates(const RawRecording& recording, NodeId a, NodeId b, double t0S, double t1S,
            const Eigen::Vector3d& biasA, const Eigen::Vector3d& biasB) {
    const std::vector<ImuSample> sa = samplesIn(recording, a, t0S, t1S);
    const std::vector<ImuSample> sb = samplesIn(recording, b, t0S, t1S);
    const double toleranceS = 0.5 / recording.sampleRateHz;
    std::pair<std::vector<Eigen::Vector3d>, std::vector<Eigen::Vector3d>> out;
    std::size_t j = 0;
    for (const ImuSample& s : sa) {
        while (j < sb.size() && sb[j].timeS < s.timeS - toleranceS) {
            ++j;
        }
        if (j < sb.size() && std::abs(sb[j].timeS - s.timeS) <= toleranceS) {
            out.first.push_back(s.gyrRadPerS - biasA);
            out.second.push_back(sb[j].gyrRadPerS - biasB);
        }
    }
    return out;
}

std::optional<std::size_t> nodeIndexOn(const RawRecording& recording, Segment segment) {
    const std::optional<NodeId> id = recording.nodeOnSegment(segment);
    for (std::size_t i = 0; id && i < recording.nodes.size(); ++i) {
        if (recording.nodes[i].id == *id) {
            return i;
        }
    }
    return std::nullopt;
}

/// A failed movement step: refuses the calibration in strict mode, else a note.
Result<void> movementProblem(const std::string& problem, const PostureCalibrationParams& params,
                             PostureCalibration& calibration, const std::string& fallback) {
    if (params.refuseFailedFunctional) {
        return fail(problem);
    }
    calibration.notes.push_back(problem + " " + fallback);
    return {};
}

/// The walk phase's pelvis heading and knee axes, and the hinge_axis phases (segments with a
/// functional calibration keep it).
Result<void> calibrateFromMovements(const RawRecording& recording,
                                    const PostureCalibrationParams& params,
                                    const std::vector<StaticPoseStats>& stats,
                                    PostureCalibration& calibration) {
    const RawPhase* npose = nullptr;
    for (const RawPhase& phase : recording.phases) {
        if (phase.kind == RawPhaseKind::NPose && !npose) {
            npose = &phase;
        }
    }
    if (!npose || recording.mountingIdentity) {
        return {};
    }
    const auto where = [](const RawPhase& phase) {
        return std::string(phase.kind == RawPhaseKind::Walk ? "Walk" : "Hinge-axis") + " phase " +
               secondsText(phase.t0S) + "-" + secondsText(phase.t1S) + " s: ";
    };
    const auto hinge = [&](const RawPhase& phase, Joint joint, bool strictFailure) -> Result<void> {
        const JointInfo& info = jointInfo(joint);
        const std::optional<std::size_t> p = nodeIndexOn(recording, info.parent);
        const std::optional<std::size_t> c = nodeIndexOn(recording, info.child);
        if (!p || !c) {
            return {};
        }
        NodeMounting& parent = calibration.nodes[*p];
        NodeMounting& child = calibration.nodes[*c];
        const auto [g1, g2] = pairedRates(recording, parent.node, child.node, phase.t0S, phase.t1S,
                                          stats[*p].meanGyrRadPerS, stats[*c].meanGyrRadPerS);
        Result<HingeAxisEstimate> axes =
            estimateHingeAxes(g1, g2, 1.0 / recording.sampleRateHz, joint, params.hingeAxis);
        if (!axes) {
            if (!strictFailure) {
                calibration.notes.push_back(where(phase) + axes.error().message);
                return {};
            }
            return movementProblem(where(phase) + axes.error().message, params, calibration,
                                   "The joint's segments keep their other calibration.");
        }
        for (auto [m, axis, index] : {std::tuple{&parent, axes->axisInParentSensor, *p},
                                      std::tuple{&child, axes->axisInChildSensor, *c}}) {
            if (m->method == MountingMethod::Functional || m->method == MountingMethod::Walk) {
                continue;
            }
            m->method = MountingMethod::HingeAxis;
            m->qSegmentFromSensor = mountingFromAxes(stats[index].meanAccMPerS2.normalized(), axis);
            m->functionalRangeRad = axes->flexionRangeRad;
            m->functionalAxisShare = axes->excitation;
            m->hingeRelativeResidual = axes->relativeResidual;
        }
        return {};
    };
    for (const RawPhase& phase : recording.phases) {
        if (phase.kind == RawPhaseKind::Walk) {
            const std::optional<std::size_t> pelvis = nodeIndexOn(recording, Segment::Pelvis);
            if (pelvis && calibration.nodes[*pelvis].method != MountingMethod::Functional &&
                calibration.nodes[*pelvis].method != MountingMethod::Walk) {
                const NodeId id = recording.nodes[*pelvis].id;
                const std::vector<ImuSample> samples =
                    samplesIn(recording, id, npose->t1S, phase.t1S);
                const auto start = static_cast<std::size_t>(
                    std::find_if(samples.begin(), samples.end(),
                                 [&](const ImuSample& s) { return s.timeS >= phase.t0S; }) -
                    samples.begin());
                Result<WalkHeading> walk =
                    estimateWalkHeading(samples, start, stats[*pelvis].meanAccMPerS2,
                                        stats[*pelvis].meanGyrRadPerS, params.walk);
                if (walk) {
                    NodeMounting& m = calibration.nodes[*pelvis];
                    const Eigen::Vector3d y = stats[*pelvis].meanAccMPerS2.normalized();
                    m.method = MountingMethod::Walk;
                    m.qSegmentFromSensor = mountingFromAxes(y, walk->forwardInSensor.cross(y));
                    m.functionalRangeRad = walk->distanceM;
                    m.functionalAxisShare = walk->straightness;
                } else if (Result<void> r = movementProblem(
                               where(phase) + walk.error().message, params, calibration,
                               "The pelvis node was calibrated by the N-pose alone.");
                           !r) {
                    return r;
                }
            }
            // Walking also calibrates the knees, where it excites them well enough; a knee it
            // does not is only noted (walking is not a knee calibration step of its own).
            for (const Joint knee : {Joint::KneeL, Joint::KneeR}) {
                if (Result<void> r = hinge(phase, knee, false); !r) {
                    return r;
                }
            }
        } else if (phase.kind == RawPhaseKind::HingeAxis && phase.segment) {
            const std::optional<Joint> joint = proximalJoint(*phase.segment);
            if (joint) {
                if (Result<void> r = hinge(phase, *joint, true); !r) {
                    return r;
                }
            }
        }
    }
    return {};
}
} // namespace

Result<StaticPoseStats> analyseStaticPose(std::span<const ImuSample> samples, Segment segment,
                                          const PostureCalibrationParams& params) {
    StaticPoseStats stats;
    stats.sampleCount = samples.size();
    if (samples.size() < 2) {
        return fail("The static N-pose holds no samples of the " + segmentText(segment) +
                    " node; mark a longer N-pose phase.");
    }
    stats.durationS = samples.back().timeS - samples.front().timeS;
    if (stats.durationS < params.minStaticDurationS) {
        return fail("The static N-pose lasts only " + secondsText(stats.durationS) + " s for the " +
                    segmentText(segment) + " node; hold the neutral pose for at least " +
                    secondsText(params.minStaticDurationS) + " s.");
    }
    const double n = static_cast<double>(samples.size());
    for (const ImuSample& s : samples) {
        stats.meanAccMPerS2 += s.accMPerS2 / n;
        stats.meanMagMicroT += s.magMicroT / n;
        stats.meanGyrRadPerS += s.gyrRadPerS / n;
    }
    double sumSquares = 0.0;
    for (const ImuSample& s : samples) {
        sumSquares += (s.gyrRadPerS - stats.meanGyrRadPerS).squaredNorm();
    }
    stats.gyroRmsRadPerS = std::sqrt(sumSquares / n);
    const std::size_t quarter = std::max<std::size_t>(1, samples.size() / 4);
    stats.tiltChangeRad =
        angleBetweenVectorsRad(meanAccOf(samples.first(quarter)), meanAccOf(samples.last(quarter)));
    const double accNormErrorMPerS2 = std::abs(stats.meanAccMPerS2.norm() - kStandardGravityMPerS2);

    const std::string repeat =
        " Ask the subject to stand still in the neutral pose (arms at the sides, palms facing the "
        "thighs, looking forward) and repeat the N-pose.";
    if (stats.gyroRmsRadPerS > params.maxStaticGyroRmsRadPerS) {
        return fail("The subject moved during the static N-pose: the " + segmentText(segment) +
                    " node turned at " + degText(stats.gyroRmsRadPerS) + " deg/s rms (at most " +
                    degText(params.maxStaticGyroRmsRadPerS) + " deg/s when standing still)." +
                    repeat);
    }
    if (stats.tiltChangeRad > params.maxStaticTiltChangeRad) {
        return fail("The subject moved during the static N-pose: the " + segmentText(segment) +
                    " tilted by " + degText(stats.tiltChangeRad) + " deg (at most " +
                    degText(params.maxStaticTiltChangeRad) + " deg when standing still)." + repeat);
    }
    if (accNormErrorMPerS2 > params.maxStaticAccNormErrorMPerS2) {
        return fail("The " + segmentText(segment) +
                    " node did not rest during the static N-pose: its accelerometer reads " +
                    secondsText(stats.meanAccMPerS2.norm()) +
                    " m/s^2 on average instead of about 9.81." + repeat);
    }
    return stats;
}

double functionalStartSign(Segment segment) {
    switch (segment) {
    case Segment::ShankL:
    case Segment::ShankR:
    case Segment::Pelvis:
    case Segment::Thorax:
    case Segment::Neck:
    case Segment::Head:
        return -1.0;
    default:
        return 1.0;
    }
}

Result<FunctionalAxis> analyseFunctionalMovement(std::span<const ImuSample> samples,
                                                 const Eigen::Vector3d& gyrBiasRadPerS,
                                                 Segment segment,
                                                 const PostureCalibrationParams& params) {
    const std::string what = "The functional movement of the " + segmentText(segment);
    const std::string repeat = " Turn the " + segmentText(segment) +
                               " back and forth about its flexion axis (see the user guide) and "
                               "repeat that step.";
    if (samples.size() < 3) {
        return fail(what + " holds too few samples; mark a longer functional phase.");
    }
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const ImuSample& s : samples) {
        const Eigen::Vector3d w = s.gyrRadPerS - gyrBiasRadPerS;
        scatter += w * w.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
    const double trace = scatter.trace();
    FunctionalAxis result;
    Eigen::Vector3d axis = solver.eigenvectors().col(2).normalized();
    result.axisShare = trace > 0.0 ? solver.eigenvalues()[2] / trace : 0.0;

    // The angle swept about the axis, integrated from the start of the phase.
    std::vector<double> angleRad(samples.size(), 0.0);
    for (std::size_t i = 1; i < samples.size(); ++i) {
        const double dtS = samples[i].timeS - samples[i - 1].timeS;
        const double rate = 0.5 * ((samples[i].gyrRadPerS - gyrBiasRadPerS).dot(axis) +
                                   (samples[i - 1].gyrRadPerS - gyrBiasRadPerS).dot(axis));
        angleRad[i] = angleRad[i - 1] + rate * dtS;
    }
    const auto [lo, hi] = std::minmax_element(angleRad.begin(), angleRad.end());
    result.rangeRad = *hi - *lo;
    if (result.rangeRad < params.minFunctionalRangeRad) {
        return fail(what + " was too small: it swept " + degText(result.rangeRad) +
                    " deg, at least " + degText(params.minFunctionalRangeRad) + " deg are needed." +
                    repeat);
    }
    if (result.axisShare < params.minFunctionalAxisShare) {
        return fail(
            what + " was not about one axis: only " +
            std::to_string(static_cast<int>(std::lround(100.0 * result.axisShare))) +
            "% of it turned about its main axis (at least " +
            std::to_string(static_cast<int>(std::lround(100.0 * params.minFunctionalAxisShare))) +
            "% needed)." + repeat);
    }
    // The direction the movement starts in: the sign of the angle when it first gets a quarter of
    // the way to its extremes.
    double startSign = 1.0;
    for (const double a : angleRad) {
        if (std::abs(a) >= 0.25 * result.rangeRad) {
            startSign = a > 0.0 ? 1.0 : -1.0;
            break;
        }
    }
    result.axisInSensor = axis * startSign * functionalStartSign(segment);
    return result;
}

Eigen::Quaterniond mountingFromAxes(const Eigen::Vector3d& yInSensor,
                                    const Eigen::Vector3d& zInSensor) {
    const Eigen::Vector3d y = yInSensor.normalized();
    const Eigen::Vector3d z = (zInSensor - zInSensor.dot(y) * y).normalized();
    const Eigen::Vector3d x = y.cross(z);
    // The columns of R_SensorFromSegment are the segment's axes seen in the sensor frame.
    Eigen::Matrix3d rSensorFromSegment;
    rSensorFromSegment.col(0) = x;
    rSensorFromSegment.col(1) = y;
    rSensorFromSegment.col(2) = z;
    return Eigen::Quaterniond(rSensorFromSegment).normalized().conjugate();
}

Eigen::Quaterniond mountingFromNeutralPose(const Eigen::Quaterniond& qWorldFromSensor,
                                           const Eigen::Quaterniond& qWorldFromSegmentNeutral) {
    return (qWorldFromSegmentNeutral.conjugate() * qWorldFromSensor).normalized();
}

Eigen::Quaterniond neutralSegmentOrientation(double headingRad) {
    return (Eigen::Quaterniond(Eigen::AngleAxisd(headingRad, Eigen::Vector3d::UnitZ())) *
            qWorldFromBodyFacingNorth())
        .normalized();
}

double headingOfRad(const Eigen::Quaterniond& qWorldFromSegment) {
    const Eigen::Vector3d forward = qWorldFromSegment * Eigen::Vector3d::UnitX();
    return std::atan2(-forward.x(), forward.y());
}

std::optional<Eigen::Quaterniond> orientationFromStaticPose(const StaticPoseStats& stats) {
    Eigen::Quaterniond q;
    if (!ComplementaryFilter::orientationFromAccMag(stats.meanAccMPerS2, stats.meanMagMicroT, q)) {
        return std::nullopt;
    }
    return q;
}

const NodeMounting* PostureCalibration::find(NodeId id) const {
    for (const NodeMounting& m : nodes) {
        if (m.node == id) {
            return &m;
        }
    }
    return nullptr;
}

Result<PostureCalibration> calibratePosture(const RawRecording& recording,
                                            const PostureCalibrationParams& params) {
    PostureCalibration calibration;
    const RawPhase* npose = nullptr;
    for (const RawPhase& phase : recording.phases) {
        if (phase.kind == RawPhaseKind::NPose) {
            npose = &phase;
            break;
        }
    }
    if (!npose && !recording.mountingIdentity) {
        return fail("The recording marks no static N-pose ('# phase <t0_s> <t1_s> npose') and does "
                    "not declare '# mounting identity', so the sensors cannot be aligned with the "
                    "body: record an N-pose and mark it in the header.");
    }

    // The static pose of every node: its bias, its gravity direction and its orientation.
    std::vector<StaticPoseStats> stats(recording.nodes.size());
    std::vector<std::optional<Eigen::Quaterniond>> qWorldFromSensorNeutral(recording.nodes.size());
    for (std::size_t i = 0; i < recording.nodes.size(); ++i) {
        const RawNode& node = recording.nodes[i];
        NodeMounting mounting;
        mounting.node = node.id;
        mounting.segment = node.segment;
        if (npose) {
            const std::vector<ImuSample> samples =
                samplesIn(recording, node.id, npose->t0S, npose->t1S);
            Result<StaticPoseStats> s = analyseStaticPose(samples, node.segment, params);
            if (!s) {
                return fail("N-pose " + secondsText(npose->t0S) + "-" + secondsText(npose->t1S) +
                            " s: " + s.error().message);
            }
            stats[i] = *s;
            mounting.hasStaticPose = true;
            mounting.gyrBiasRadPerS = s->meanGyrRadPerS;
            qWorldFromSensorNeutral[i] = orientationFromStaticPose(*s);
            if (!qWorldFromSensorNeutral[i]) {
                return fail("The " + segmentText(node.segment) +
                            " node's accelerometer or magnetometer reads almost nothing during the "
                            "N-pose, so its orientation is unknown; check the node.");
            }
        }
        calibration.nodes.push_back(mounting);
    }

    // Functional movements (eq. 2-6) where the header marks one for the node's segment.
    for (std::size_t i = 0; i < recording.nodes.size() && !recording.mountingIdentity; ++i) {
        const RawNode& node = recording.nodes[i];
        const RawPhase* functional = nullptr;
        for (const RawPhase& phase : recording.phases) {
            if (phase.kind == RawPhaseKind::Functional && phase.segment == node.segment &&
                recording.nodeOnSegment(node.segment) == node.id) {
                functional = &phase;
                break;
            }
        }
        if (!functional) {
            continue;
        }
        if (node.segment == Segment::HandL || node.segment == Segment::HandR) {
            calibration.notes.push_back(
                "The functional phase of the " + segmentText(node.segment) +
                " is not used: the wrist turns about the hand's x axis, not its z axis; the hand "
                "is calibrated by the N-pose.");
            continue;
        }
        const std::vector<ImuSample> samples =
            samplesIn(recording, node.id, functional->t0S, functional->t1S);
        Result<FunctionalAxis> axis =
            analyseFunctionalMovement(samples, stats[i].meanGyrRadPerS, node.segment, params);
        const std::string where = "Functional phase " + secondsText(functional->t0S) + "-" +
                                  secondsText(functional->t1S) + " s: ";
        std::optional<std::string> problem;
        const Eigen::Vector3d yInSensor = stats[i].meanAccMPerS2.normalized();
        if (!axis) {
            problem = where + axis.error().message;
        } else {
            const double tiltRad =
                std::asin(std::min(1.0, std::abs(axis->axisInSensor.dot(yInSensor))));
            if (tiltRad > params.maxAxisTiltFromHorizontalRad) {
                problem = where + "the " + segmentText(node.segment) + " turned about an axis " +
                          degText(tiltRad) + " deg away from the horizontal (at most " +
                          degText(params.maxAxisTiltFromHorizontalRad) +
                          " deg): it was not turned about its flexion axis. Turn it forwards and "
                          "back in the sagittal plane and repeat that step.";
            }
        }
        if (problem) {
            if (params.refuseFailedFunctional) {
                return fail(*problem);
            }
            calibration.notes.push_back(*problem + " The " + segmentText(node.segment) +
                                        " node was calibrated by the N-pose alone.");
            continue;
        }
        NodeMounting& m = calibration.nodes[i];
        m.method = MountingMethod::Functional;
        m.qSegmentFromSensor = mountingFromAxes(yInSensor, axis->axisInSensor);
        m.functionalRangeRad = axis->rangeRad;
        m.functionalAxisShare = axis->axisShare;
    }

    if (Result<void> moved = calibrateFromMovements(recording, params, stats, calibration);
        !moved) {
        return tl::unexpected(moved.error());
    }

    // The body's heading: from a functionally calibrated pelvis or thorax, else from the pelvis
    // or thorax node's own forward axis, else from any node.
    std::optional<double> heading;
    auto headingFrom = [&](Segment s, bool functionalOnly) -> std::optional<double> {
        for (std::size_t i = 0; i < recording.nodes.size(); ++i) {
            const NodeMounting& m = calibration.nodes[i];
            if (m.segment != s || !qWorldFromSensorNeutral[i]) {
                continue;
            }
            if (functionalOnly && !mountingFromMovement(m.method)) {
                continue;
            }
            const Eigen::Quaterniond qSegment =
                recording.mountingIdentity || mountingFromMovement(m.method)
                    ? segmentAttitude(*qWorldFromSensorNeutral[i], m.qSegmentFromSensor)
                    : *qWorldFromSensorNeutral[i];
            return headingOfRad(qSegment);
        }
        return std::nullopt;
    };
    for (const auto& [segment, functionalOnly] :
         {std::pair{Segment::Pelvis, true}, std::pair{Segment::Thorax, true},
          std::pair{Segment::Pelvis, false}, std::pair{Segment::Thorax, false}}) {
        if (!heading) {
            heading = headingFrom(segment, functionalOnly);
        }
    }
    if (!heading && !recording.nodes.empty()) {
        heading = headingFrom(recording.nodes.front().segment, false);
    }
    calibration.bodyHeadingRad = heading.value_or(0.0);
    const Eigen::Quaterniond qNeutral = neutralSegmentOrientation(calibration.bodyHeadingRad);

    constexpr double kNoteDeviationRad = degToRad(15.0);
    for (std::size_t i = 0; i < recording.nodes.size(); ++i) {
        NodeMounting& m = calibration.nodes[i];
        if (!qWorldFromSensorNeutral[i]) {
            continue;
        }
        if (!recording.mountingIdentity && !mountingFromMovement(m.method)) {
            m.method = MountingMethod::NPose;
            m.qSegmentFromSensor = mountingFromNeutralPose(*qWorldFromSensorNeutral[i], qNeutral);
        }
        m.neutralPoseDeviationRad = angleBetweenRad(
            segmentAttitude(*qWorldFromSensorNeutral[i], m.qSegmentFromSensor), qNeutral);
        if (m.neutralPoseDeviationRad > kNoteDeviationRad) {
            calibration.notes.push_back("In the N-pose the " + segmentText(m.segment) + " is " +
                                        degText(m.neutralPoseDeviationRad) +
                                        " deg away from the neutral orientation of the body" +
                                        (recording.mountingIdentity
                                             ? " although the header declares identity mounting"
                                             : "") +
                                        "; check the node's placement and the pose.");
        }
    }
    return calibration;
}

SkeletonPoints forwardKinematicsByTransforms(const BodyModel& body, const Pose& pose) {
    // eq. 10: Q_parent^child = [q_parent^child, T; 0, 1]; eq. 11: the transform of bone m from the
    // root is the product down the chain; eq. 12-13: the positions are the translations.
    std::array<Eigen::Matrix4d, kSegmentCount> worldFromSegment;
    SkeletonPoints points;
    for (const SegmentInfo& info : segmentTable()) {
        const std::size_t i = index(info.segment);
        Eigen::Matrix4d q = Eigen::Matrix4d::Identity();
        if (info.parent) {
            const std::size_t p = index(*info.parent);
            const Eigen::Quaterniond qParentFromChild =
                pose.qWorldFromSegment[p].conjugate() * pose.qWorldFromSegment[i];
            q.topLeftCorner<3, 3>() = qParentFromChild.normalized().toRotationMatrix();
            q.topRightCorner<3, 1>() = body.originInParentM(info.segment);
            worldFromSegment[i] = worldFromSegment[p] * q;
        } else {
            q.topLeftCorner<3, 3>() = pose.qWorldFromSegment[i].normalized().toRotationMatrix();
            q.topRightCorner<3, 1>() = pose.pelvisPositionM;
            worldFromSegment[i] = q;
        }
        points.originM[i] = worldFromSegment[i].topRightCorner<3, 1>();
        const Eigen::Vector4d distal =
            worldFromSegment[i] * body.distalEndInSegmentM(info.segment).homogeneous();
        points.distalEndM[i] = distal.head<3>();
    }
    return points;
}

} // namespace rehab::motion
