// Least-squares fits of a sphere and of an ellipsoid to points in 3D: the arithmetic behind the
// magnetometer's hard/soft-iron calibration and the accelerometer's many-orientation calibration.
// Both are algebraic fits on centred, scaled points (the quadric's coefficients are the
// least-squares null vector of the design matrix), which is exact for noise-free points and
// accurate to a fraction of the noise for the noise levels of inertial sensors.
#pragma once

#include "rehab/motion/result.h"

#include <Eigen/Core>
#include <span>

namespace rehab::motion {

enum class EllipsoidModel {
    General,     ///< any orientation of the axes: 9 parameters, needs >= 9 well-spread points
    AxisAligned, ///< axes along the sensor axes: 6 parameters, needs >= 6 points (six-position)
};

/// The ellipsoid (x - centre)^T shape (x - centre) = 1.
struct EllipsoidFit {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Matrix3d shape = Eigen::Matrix3d::Identity();
    /// False when the fitted quadric is not an ellipsoid (shape not positive definite): the points
    /// do not pin one down, typically because they cover too few directions.
    bool positiveDefinite = false;
    /// Semi-axis lengths, ascending (valid only when positiveDefinite).
    Eigen::Vector3d semiAxes = Eigen::Vector3d::Zero();
    /// sqrt(largest / second-smallest eigenvalue) of the normalised scatter matrix: the
    /// sensitivity of the fit to noise. Large (> 1e4) when the points leave the quadric
    /// underdetermined (all points near a plane or a line).
    double conditionNumber = 0.0;
};

struct SphereFit {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double radius = 0.0;
};

/// Fits an ellipsoid to the points (all finite). Fails only if there are fewer points than the
/// model has parameters or the points are all (numerically) the same; a fit that is not an
/// ellipsoid is returned with positiveDefinite == false so that the caller can explain why.
rehab::Result<EllipsoidFit> fitEllipsoid(std::span<const Eigen::Vector3d> points,
                                         EllipsoidModel model);

/// The sphere of least algebraic residual |x - c|^2 - r^2 (the paper's "minimum residual" centre
/// of the hard-iron shell). Fails with fewer than 4 points or when they lie on a plane.
rehab::Result<SphereFit> fitSphere(std::span<const Eigen::Vector3d> points);

/// The symmetric matrix that maps the ellipsoid onto the sphere of radius `radius` about the
/// origin: |T (x - centre)| = radius for every x on it. T = radius * shape^(1/2).
Eigen::Matrix3d sphereCorrection(const EllipsoidFit& fit, double radius);

/// The radius of the sphere with the ellipsoid's volume: the geometric mean of its semi-axes.
double equalVolumeRadius(const EllipsoidFit& fit);

} // namespace rehab::motion
