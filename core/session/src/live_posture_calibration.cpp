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
