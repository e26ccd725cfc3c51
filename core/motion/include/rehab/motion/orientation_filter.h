// Orientation filters: the interface through which the rest of the program uses any of them, the
// factory that makes one by name, and the simple complementary filter of the walking skeleton
// (exact gyroscope integration corrected towards the inclination seen by the accelerometer and the
// heading seen by the magnetometer; the heading correction turns about the vertical only, so the
// magnetometer never tilts the inclination).
//
// The filters: "default" (VQF with the parameters cross-validation chose and a start built for a
// start in motion, default_orientation_filter.h), "vqf" (Laidig & Seel 2023, written from its
// paper with its published parameters, vqf_orientation_filter.h), "paper" (the paper's §3.2
// adaptive complementary filter, paper_orientation_filter.h), "complementary" (the filter below),
// "gyro" (gyroscope integration from an FQA start, a baseline) and "legacy" (the default of
// estimator versions 1-3, legacy_orientation_filter.h).
//
// Every estimate is q_WorldFromSensor with the world frame East-North-Up.
#pragma once

#include "rehab/motion/imu_sample.h"

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace rehab::motion {

enum class FilterKind : std::uint8_t { Default, Paper, Complementary, Gyro, Vqf, Legacy };

/// "default", "paper", "complementary", "gyro", "vqf", "legacy".
std::string_view filterKindName(FilterKind kind);
/// The kind named `name` (as filterKindName writes it), or nullopt.
std::optional<FilterKind> filterKindFromName(std::string_view name);
/// Every kind: default, vqf, paper, complementary, gyro, legacy.
std::span<const FilterKind> allFilterKinds();

/// What a filter did with the last sample, for display and tests. Filters fill what they have.
struct FusionDiagnostics {
    /// The accelerometer was not used (its norm or the angular rate said linear acceleration).
    bool accRejected = false;
    /// The magnetometer was not used because its field disagreed with the reference (norm or dip).
    bool magDisturbed = false;
    /// The node was detected at rest (the default filter then estimates the gyro bias).
    bool atRest = false;
    /// Share of the accelerometer/magnetometer attitude blended in at the last update, in [0, 1].
    double accWeight = 0.0;
    double magWeight = 0.0;
    /// The filter's current estimate of the gyroscope bias (zero for filters without one).
    Eigen::Vector3d gyrBiasRadPerS = Eigen::Vector3d::Zero();
};

/// The interface of every orientation filter. update() never allocates, locks or logs; a sample
/// with a non-finite value or a dtS that is not a positive finite number is ignored and leaves the
/// state exactly as it was.
class OrientationFilter {
public:
    virtual ~OrientationFilter() = default;

    virtual FilterKind kind() const = 0;
    /// Forgets the state; the next usable sample initialises the filter again.
    virtual void reset() = 0;
    /// After a gap in the samples: forgets the orientation (the next usable sample starts it
    /// again), and keeps what the filter knows of the sensor and the place, which a radio dropout
    /// does not change (e.g. the gyroscope bias, the field's reference). By default as reset().
    virtual void restartOrientation() { reset(); }
    /// Advances the estimate by one sample taken dtS after the previous one (the first sample's
    /// dtS only needs to be positive).
    virtual void update(const ImuSample& sample, double dtS) = 0;
    /// The current estimate; identity until isInitialised().
    virtual Eigen::Quaterniond qWorldFromSensor() const = 0;
    virtual bool isInitialised() const = 0;
    /// False for six-axis mode: the heading is then relative to an arbitrary start and drifts
    /// slowly, so only inclinations (and rotations of one node relative to its own start) mean
    /// anything; joint angles between two such nodes have an unobserved heading part.
    virtual bool usesMagnetometer() const = 0;
    virtual FusionDiagnostics diagnostics() const = 0;

    /// Whether the heading is absolute (referenced to magnetic north): the same as
    /// usesMagnetometer(), named for callers that ask what they can trust.
    bool headingIsObservable() const { return usesMagnetometer(); }
};

/// A filter of the given kind with its default parameters, nine-axis or six-axis.
std::unique_ptr<OrientationFilter> makeOrientationFilter(FilterKind kind, bool useMagnetometer);

/// Runs `filter` over `samples` from its current state and returns one estimate per sample
/// (NaN while the filter is not yet initialised). dt is the difference of successive timeS; the
/// first sample's dt is `firstDtS`.
std::vector<Eigen::Quaterniond> runOrientationFilter(OrientationFilter& filter,
                                                     std::span<const ImuSample> samples,
                                                     double firstDtS);

struct ComplementaryFilterParams {
    /// Time constant of the inclination correction: errors decay as exp(-t / tau).
    double accTimeConstantS = 1.5;
    /// Time constant of the heading correction.
    double magTimeConstantS = 3.0;
    /// The accelerometer is ignored while its norm is further than this from gravity.
    double accRejectionMPerS2 = 1.5;
    /// The magnetometer is ignored while its horizontal part is weaker than this.
    double minHorizontalFieldMicroT = 5.0;
    /// False: six-axis mode, no heading correction, heading starts at zero.
    bool useMagnetometer = true;
};

struct ComplementaryFilterDiagnostics {
    bool accRejected = false;
    bool magRejected = false;
};

class ComplementaryFilter {
public:
    explicit ComplementaryFilter(ComplementaryFilterParams params = {});

    /// Forgets the state; the next update initialises from its accelerometer and magnetometer.
    void reset();
    /// Advances the estimate by one sample taken dtS after the previous one. Samples with a
    /// non-finite value or a non-positive dtS are skipped and leave the state untouched.
    /// Does not allocate.
    void update(const ImuSample& sample, double dtS);

    bool isInitialised() const { return m_initialised; }
    const Eigen::Quaterniond& qWorldFromSensor() const { return m_qWorldFromSensor; }
    const ComplementaryFilterDiagnostics& diagnostics() const { return m_diagnostics; }

    /// The orientation that the accelerometer and magnetometer alone give (TRIAD, gravity exact,
    /// heading from the field's horizontal part); false if either vector is too short.
    static bool orientationFromAccMag(const Eigen::Vector3d& accMPerS2,
                                      const Eigen::Vector3d& magMicroT,
                                      Eigen::Quaterniond& qWorldFromSensor);

private:
    ComplementaryFilterParams m_params;
    Eigen::Quaterniond m_qWorldFromSensor = Eigen::Quaterniond::Identity();
    bool m_initialised = false;
    ComplementaryFilterDiagnostics m_diagnostics;
};

} // namespace rehab::motion
