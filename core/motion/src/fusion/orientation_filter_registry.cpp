// The filter kinds by name, the factory, the adapters that put the complementary filter and plain
// gyroscope integration behind the OrientationFilter interface, and the batch runner.
#include "rehab/motion/default_orientation_filter.h"
#include "rehab/motion/fqa.h"
#include "rehab/motion/legacy_orientation_filter.h"
#include "rehab/motion/orientation_filter.h"
#include "rehab/motion/paper_orientation_filter.h"
#include "rehab/motion/quaternion_math.h"
#include "rehab/motion/vqf_orientation_filter.h"
#include "sample_checks.h"

#include <array>
#include <cmath>
#include <limits>

namespace rehab::motion {
namespace {

constexpr std::array<FilterKind, 6> kKinds = {FilterKind::Default, FilterKind::Vqf,
                                              FilterKind::Paper,   FilterKind::Complementary,
                                              FilterKind::Gyro,    FilterKind::Legacy};

class ComplementaryAdapter final : public OrientationFilter {
public:
    explicit ComplementaryAdapter(bool useMagnetometer)
        : m_filter(paramsFor(useMagnetometer))
        , m_useMagnetometer(useMagnetometer) {}

    FilterKind kind() const override { return FilterKind::Complementary; }
    void reset() override { m_filter.reset(); }
    void update(const ImuSample& sample, double dtS) override {
        if (!m_useMagnetometer) {
            // Six-axis: a magnetometer that is not used must not make a sample unusable.
            ImuSample s = sample;
            s.magMicroT.setZero();
            m_filter.update(s, dtS);
        } else {
            m_filter.update(sample, dtS);
        }
    }
    Eigen::Quaterniond qWorldFromSensor() const override { return m_filter.qWorldFromSensor(); }
    bool isInitialised() const override { return m_filter.isInitialised(); }
    bool usesMagnetometer() const override { return m_useMagnetometer; }
    FusionDiagnostics diagnostics() const override {
        FusionDiagnostics d;
        d.accRejected = m_filter.diagnostics().accRejected;
        d.magDisturbed = m_useMagnetometer && m_filter.diagnostics().magRejected;
        return d;
    }

private:
    static ComplementaryFilterParams paramsFor(bool useMagnetometer) {
        ComplementaryFilterParams p;
        p.useMagnetometer = useMagnetometer;
        return p;
    }
    ComplementaryFilter m_filter;
    bool m_useMagnetometer;
};

/// Exact gyroscope integration from an FQA start: what the sensors give without any correction.
class GyroIntegrationFilter final : public OrientationFilter {
public:
    explicit GyroIntegrationFilter(bool useMagnetometer)
        : m_useMagnetometer(useMagnetometer) {}

    FilterKind kind() const override { return FilterKind::Gyro; }
    void reset() override {
        m_initialised = false;
        m_q = Eigen::Quaterniond::Identity();
    }
    void update(const ImuSample& sample, double dtS) override {
        if (!isFiniteFor(sample, m_useMagnetometer) || !std::isfinite(dtS) || !(dtS > 0.0)) {
            return;
        }
        if (!m_initialised) {
            const auto q = m_useMagnetometer ? fqaOrientation(sample.accMPerS2, sample.magMicroT)
                                             : fqaInclination(sample.accMPerS2);
            if (q) {
                m_q = *q;
                m_initialised = true;
            }
            return;
        }
        m_q = integrateGyro(m_q, sample.gyrRadPerS, dtS);
    }
    Eigen::Quaterniond qWorldFromSensor() const override { return m_q; }
    bool isInitialised() const override { return m_initialised; }
    bool usesMagnetometer() const override { return m_useMagnetometer; }
    FusionDiagnostics diagnostics() const override {
        FusionDiagnostics d;
        d.accRejected = true; // never used after the start
        d.magDisturbed = false;
        return d;
    }

private:
    bool m_useMagnetometer;
    bool m_initialised = false;
    Eigen::Quaterniond m_q = Eigen::Quaterniond::Identity();
};

} // namespace

std::string_view filterKindName(FilterKind kind) {
    switch (kind) {
    case FilterKind::Default:
        return "default";
    case FilterKind::Paper:
        return "paper";
    case FilterKind::Complementary:
        return "complementary";
    case FilterKind::Gyro:
        return "gyro";
    case FilterKind::Vqf:
        return "vqf";
    case FilterKind::Legacy:
        return "legacy";
    }
    return "default";
}

std::optional<FilterKind> filterKindFromName(std::string_view name) {
    for (FilterKind kind : kKinds) {
        if (filterKindName(kind) == name) {
            return kind;
        }
    }
    return std::nullopt;
}

std::span<const FilterKind> allFilterKinds() {
    return kKinds;
}

std::unique_ptr<OrientationFilter> makeOrientationFilter(FilterKind kind, bool useMagnetometer) {
    switch (kind) {
    case FilterKind::Default:
        return std::make_unique<VqfOrientationFilter>(defaultFilterParams(useMagnetometer),
                                                      FilterKind::Default);
    case FilterKind::Legacy: {
        LegacyFilterParams p;
        p.useMagnetometer = useMagnetometer;
        return std::make_unique<LegacyOrientationFilter>(p);
    }
    case FilterKind::Paper: {
        PaperFilterParams p;
        p.useMagnetometer = useMagnetometer;
        return std::make_unique<PaperOrientationFilter>(p);
    }
    case FilterKind::Complementary:
        return std::make_unique<ComplementaryAdapter>(useMagnetometer);
    case FilterKind::Gyro:
        return std::make_unique<GyroIntegrationFilter>(useMagnetometer);
    case FilterKind::Vqf: {
        VqfParams p;
        p.useMagnetometer = useMagnetometer;
        return std::make_unique<VqfOrientationFilter>(p);
    }
    }
    return nullptr;
}

std::vector<Eigen::Quaterniond> runOrientationFilter(OrientationFilter& filter,
                                                     std::span<const ImuSample> samples,
                                                     double firstDtS) {
    std::vector<Eigen::Quaterniond> out;
    out.reserve(samples.size());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const double dtS = i == 0 ? firstDtS : samples[i].timeS - samples[i - 1].timeS;
        filter.update(samples[i], dtS);
        out.push_back(filter.isInitialised() ? filter.qWorldFromSensor()
                                             : Eigen::Quaterniond(nan, nan, nan, nan));
    }
    return out;
}

} // namespace rehab::motion
