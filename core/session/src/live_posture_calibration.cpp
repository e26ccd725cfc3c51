// The live posture calibration, step by step.
#include "rehab/session/live_posture_calibration.h"

#include <algorithm>

namespace rehab::session {

namespace {

std::pair<double, double> timeSpan(std::span<const motion::NodeSample> samples) {
    double t0 = samples.front().sample.timeS;
    double t1 = t0;
    for (const auto& s : samples) {
        t0 = std::min(t0, s.sample.timeS);
        t1 = std::max(t1, s.sample.timeS);
    }
    return {t0, t1};
}

} // namespace

LivePostureCalibration::LivePostureCalibration(std::vector<NodeAssignment> setup,
                                               double sampleRateHz,
                                               motion::PostureCalibrationParams params)
    : m_setup(std::move(setup))
    , m_functional(functionalCalibrationSegments(m_setup))
    , m_sampleRateHz(sampleRateHz)
    , m_params(params) {
    // A step that fails is repeated on its own in the wizard, never taken as it is.
    m_params.refuseFailedFunctional = true;
}

std::vector<motion::ImuSample>
LivePostureCalibration::samplesOf(std::span<const motion::NodeSample> samples,
                                  motion::NodeId node) const {
    std::vector<motion::ImuSample> out;
    for (const auto& s : samples) {
        if (s.nodeId == node) {
            out.push_back(s.sample);
        }
    }
    std::sort(out.begin(), out.end(), [](const motion::ImuSample& a, const motion::ImuSample& b) {
        return a.timeS < b.timeS;
    });
    return out;
}

std::optional<motion::NodeId> LivePostureCalibration::nodeOn(motion::Segment segment) const {
    for (const auto& a : m_setup) {
        if (a.segment == segment) {
            return a.nodeId;
        }
    }
    return std::nullopt;
}

PostureStepQuality
LivePostureCalibration::addStaticPose(std::span<const motion::NodeSample> samples) {
    PostureStepQuality quality;
    if (m_setup.empty()) {
        quality.message = "No node is assigned to a body segment; set up the sensors first.";
        return quality;
    }
    if (samples.empty()) {
        quality.message = "No samples arrived during the static pose; check that the sensors "
                          "stream and repeat this step.";
        return quality;
    }
    std::vector<motion::StaticPoseStats> stats;
    for (const auto& a : m_setup) {
        const auto nodeSamples = samplesOf(samples, a.nodeId);
        auto s = motion::analyseStaticPose(nodeSamples, a.segment, m_params);
        if (!s) {
            quality.message = s.error().message;
            return quality;
        }
        quality.figureRad = std::max(quality.figureRad, s->gyroRmsRadPerS);
        stats.push_back(*s);
    }
    const auto [t0, t1] = timeSpan(samples);
    Window window;
    window.phase = {t0, t1, motion::RawPhaseKind::NPose, std::nullopt};
    window.samples.assign(samples.begin(), samples.end());
    m_static = std::move(window);
    m_staticStats = std::move(stats);
    m_functionalWindows.clear();
    m_walk.reset();
    quality.passed = true;
    return quality;
}

PostureStepQuality
LivePostureCalibration::addFunctionalMovement(motion::Segment segment,
                                              std::span<const motion::NodeSample> samples) {
    PostureStepQuality quality;
    const auto node = nodeOn(segment);
    if (!m_static) {
        quality.message = "Do the static pose first: the functional movements are measured "
                          "against it.";
        return quality;
    }
    if (!node) {
        quality.message =
            "No node is assigned to the " + std::string(motion::segmentName(segment)) + ".";
        return quality;
    }
    std::size_t index = 0;
    while (m_setup[index].nodeId != *node) {
        ++index;
    }
    const auto nodeSamples = samplesOf(samples, *node);
    auto axis = motion::analyseFunctionalMovement(nodeSamples, m_staticStats[index].meanGyrRadPerS,
                                                  segment, m_params);
    if (!axis) {
        quality.message = axis.error().message;
        return quality;
    }
    quality.figureRad = axis->rangeRad;
    quality.axisShare = axis->axisShare;
    // The same check calibratePosture() makes: the flexion axis lies in the horizontal plane.
    const Eigen::Vector3d up = m_staticStats[index].meanAccMPerS2.normalized();
    const double tiltRad = std::asin(std::min(1.0, std::abs(axis->axisInSensor.dot(up))));
    if (tiltRad > m_params.maxAxisTiltFromHorizontalRad) {
        quality.message = "The " + std::string(motion::segmentName(segment)) +
                          " turned about an axis far from the horizontal: it was not turned about "
                          "its flexion axis. Turn it forwards and back and repeat this step.";
        return quality;
    }
    const auto [t0, t1] = timeSpan(samples);
    Window window;
    window.phase = {t0, t1, motion::RawPhaseKind::Functional, segment};
    window.samples.assign(samples.begin(), samples.end());
    std::erase_if(m_functionalWindows,
                  [segment](const Window& w) { return w.phase.segment == segment; });
    m_functionalWindows.push_back(std::move(window));
    quality.passed = true;
    return quality;
}

PostureStepQuality
LivePostureCalibration::addWalk(std::span<const motion::NodeSample> sinceStaticPose,
                                double walkStartS) {
    PostureStepQuality quality;
    const auto pelvis = nodeOn(motion::Segment::Pelvis);
    if (!m_static) {
        quality.message = "Do the static pose first: the walk is measured from it.";
        return quality;
    }
    if (!pelvis) {
        quality.message = "The walk calibrates the pelvis node, and none is assigned to the "
                          "pelvis.";
        return quality;
    }
    std::size_t index = 0;
    while (m_setup[index].nodeId != *pelvis) {
        ++index;
    }
    // From the static pose's end (its last sample, the orientation's start) to the walk's end.
    const double fromS = m_static->phase.t1S;
    std::vector<motion::NodeSample> window;
    for (const auto& s : sinceStaticPose) {
        if (s.sample.timeS > fromS) {
            window.push_back(s);
        }
    }
    if (window.empty()) {
        quality.message = "No samples arrived during the walk; check that the sensors stream and "
                          "repeat the neutral pose and the walk.";
        return quality;
    }
    // The static pose's last sample too, as the recorded file's walk phase reads from there.
    std::vector<motion::ImuSample> pelvisSamples = samplesOf(m_static->samples, *pelvis);
    if (pelvisSamples.size() > 1) {
        pelvisSamples.erase(pelvisSamples.begin(), pelvisSamples.end() - 1);
    }
    const auto walkSamples = samplesOf(window, *pelvis);
    pelvisSamples.insert(pelvisSamples.end(), walkSamples.begin(), walkSamples.end());
    const auto start = static_cast<std::size_t>(
        std::find_if(pelvisSamples.begin(), pelvisSamples.end(),
                     [&](const motion::ImuSample& s) { return s.timeS >= walkStartS; }) -
        pelvisSamples.begin());
    const auto heading =
        motion::measureWalkHeading(pelvisSamples, start, m_staticStats[index].meanAccMPerS2,
                                   m_staticStats[index].meanGyrRadPerS, m_params.walk);
    if (!heading) {
        quality.message = heading.error().message;
        quality.walkRefusal = heading.error().reason;
        quality.distanceM = heading.error().distanceM;
        quality.straightness = heading.error().straightness;
        return quality;
    }
    quality.distanceM = heading->distanceM;
    quality.straightness = heading->straightness;
    const auto [t0, t1] = timeSpan(window);
    Window walk;
    walk.phase = {std::max(walkStartS, t0), t1, motion::RawPhaseKind::Walk, std::nullopt};
    walk.samples = std::move(window);
    m_walk = std::move(walk);
    quality.passed = true;
    return quality;
}

std::vector<motion::Segment> LivePostureCalibration::walkSegments() const {
    std::vector<motion::Segment> out;
    if (!nodeOn(motion::Segment::Pelvis)) {
        return out;
    }
    out.push_back(motion::Segment::Pelvis);
    for (const auto& [thigh, shank] :
         {std::pair{motion::Segment::ThighL, motion::Segment::ShankL},
          std::pair{motion::Segment::ThighR, motion::Segment::ShankR}}) {
        if (nodeOn(thigh) && nodeOn(shank)) {
            out.push_back(thigh);
            out.push_back(shank);
        }
    }
    return out;
}

bool LivePostureCalibration::hasFunctional(motion::Segment segment) const {
    return std::any_of(m_functionalWindows.begin(), m_functionalWindows.end(),
                       [segment](const Window& w) { return w.phase.segment == segment; });
}

bool LivePostureCalibration::isComplete() const {
    return m_static && std::all_of(m_functional.begin(), m_functional.end(),
                                   [this](motion::Segment s) { return hasFunctional(s); });
}

Result<motion::PostureCalibration> LivePostureCalibration::compute() const {
    if (!m_static) {
        return fail("The static pose has not been done yet; the calibration needs it.");
    }
    // The accepted steps as one raw recording with its phases marked, so that the calibration is
    // exactly the one a recorded file gets (rehabmotion-cli angles).
    motion::RawRecording recording;
    recording.sampleRateHz = m_sampleRateHz;
    for (const auto& a : m_setup) {
        recording.nodes.push_back({a.nodeId, a.segment});
    }
    const auto add = [&](const Window& w) {
        recording.phases.push_back(w.phase);
        recording.samples.insert(recording.samples.end(), w.samples.begin(), w.samples.end());
    };
    add(*m_static);
    if (m_walk) {
        add(*m_walk);
    }
    for (const auto& w : m_functionalWindows) {
        add(w);
    }
    std::stable_sort(recording.samples.begin(), recording.samples.end(),
                     [](const motion::NodeSample& a, const motion::NodeSample& b) {
                         return a.sample.timeS < b.sample.timeS;
                     });
    return motion::calibratePosture(recording, m_params);
}

std::vector<NodeMountingEntry>
LivePostureCalibration::mountingsOf(const motion::PostureCalibration& calibration) {
    std::vector<NodeMountingEntry> out;
    for (const auto& m : calibration.nodes) {
        out.push_back({m.node, m.qSegmentFromSensor});
    }
    return out;
}

} // namespace rehab::session
