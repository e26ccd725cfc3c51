// Algebraic least-squares fits of spheres and ellipsoids.
#include "rehab/motion/ellipsoid_fit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

namespace rehab::motion {
namespace {

struct Normalisation {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    double scale = 1.0;
};

// Centring and scaling the points to unit RMS radius keeps the scatter matrix well balanced
// whatever the units and the size of the offset.
Result<Normalisation> normalisation(std::span<const Eigen::Vector3d> points) {
    Normalisation n;
    for (const Eigen::Vector3d& p : points) {
        if (!p.allFinite()) {
            return fail("a point to fit is not a finite number");
        }
        n.mean += p;
    }
    n.mean /= static_cast<double>(points.size());
    double sumSq = 0.0;
    for (const Eigen::Vector3d& p : points) {
        sumSq += (p - n.mean).squaredNorm();
    }
    n.scale = std::sqrt(sumSq / static_cast<double>(points.size()));
    if (!(n.scale > 1e-12 * std::max(1.0, n.mean.norm()))) {
        return fail("all points to fit are the same");
    }
    return n;
}

template <int kParams>
Eigen::Matrix<double, kParams, 1> designRow(const Eigen::Vector3d& q) {
    Eigen::Matrix<double, kParams, 1> d;
    const double x = q.x(), y = q.y(), z = q.z();
    if constexpr (kParams == 10) {
        d << x * x, y * y, z * z, 2 * x * y, 2 * x * z, 2 * y * z, 2 * x, 2 * y, 2 * z, 1.0;
    } else {
        d << x * x, y * y, z * z, 2 * x, 2 * y, 2 * z, 1.0;
    }
    return d;
}

template <int kParams>
Result<EllipsoidFit> fitQuadric(std::span<const Eigen::Vector3d> points) {
    if (points.size() < static_cast<std::size_t>(kParams - 1)) {
        return fail("too few points to fit an ellipsoid");
    }
    const auto norm = normalisation(points);
    if (!norm) {
        return tl::unexpected(norm.error());
    }
    using Mat = Eigen::Matrix<double, kParams, kParams>;
    Mat scatter = Mat::Zero();
    for (const Eigen::Vector3d& p : points) {
        const auto d = designRow<kParams>((p - norm->mean) / norm->scale);
        scatter.template selfadjointView<Eigen::Lower>().rankUpdate(d);
    }
    scatter = scatter.template selfadjointView<Eigen::Lower>();
    const Eigen::SelfAdjointEigenSolver<Mat> eig(scatter);
    if (eig.info() != Eigen::Success) {
        return fail("the ellipsoid fit did not converge");
    }
    const auto& lambda = eig.eigenvalues(); // ascending
    const Eigen::Matrix<double, kParams, 1> v = eig.eigenvectors().col(0);

    EllipsoidFit fit;
    fit.conditionNumber = lambda(1) > 0.0 ? std::sqrt(lambda(kParams - 1) / lambda(1))
                                          : std::numeric_limits<double>::infinity();
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b;
    double k = 0.0;
    if constexpr (kParams == 10) {
        m << v(0), v(3), v(4), v(3), v(1), v(5), v(4), v(5), v(2);
        b << v(6), v(7), v(8);
        k = v(9);
    } else {
        m.diagonal() << v(0), v(1), v(2);
        b << v(3), v(4), v(5);
        k = v(6);
    }
    // x^T m x + 2 b^T x + k = 0  <=>  (x - c)^T m (x - c) = c^T m c - k with c = -m^-1 b.
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(m);
    if (!lu.isInvertible()) {
        return fit; // a cylinder, plane pair or similar: not an ellipsoid
    }
    const Eigen::Vector3d c = -lu.solve(b);
    const double r = c.dot(m * c) - k;
    if (!(std::abs(r) > 0.0)) {
        return fit;
    }
    const Eigen::Matrix3d shapeNormalised = m / r;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> shapeEig(shapeNormalised);
    if (shapeEig.info() != Eigen::Success || !(shapeEig.eigenvalues().minCoeff() > 0.0)) {
        return fit;
    }
    fit.positiveDefinite = true;
    fit.centre = norm->mean + norm->scale * c;
    fit.shape = shapeNormalised / (norm->scale * norm->scale);
    const Eigen::Vector3d axes =
        shapeEig.eigenvalues().cwiseSqrt().cwiseInverse() * norm->scale; // descending
    fit.semiAxes = Eigen::Vector3d(axes(2), axes(1), axes(0));
    return fit;
}

} // namespace

Result<EllipsoidFit> fitEllipsoid(std::span<const Eigen::Vector3d> points, EllipsoidModel model) {
    return model == EllipsoidModel::General ? fitQuadric<10>(points) : fitQuadric<7>(points);
}

Result<SphereFit> fitSphere(std::span<const Eigen::Vector3d> points) {
    if (points.size() < 4) {
        return fail("too few points to fit a sphere");
    }
    const auto norm = normalisation(points);
    if (!norm) {
        return tl::unexpected(norm.error());
    }
    // |q|^2 = 2 c.q + (r^2 - |c|^2), linear in (c, r^2 - |c|^2).
    Eigen::Matrix4d ata = Eigen::Matrix4d::Zero();
    Eigen::Vector4d atb = Eigen::Vector4d::Zero();
    for (const Eigen::Vector3d& p : points) {
        const Eigen::Vector3d q = (p - norm->mean) / norm->scale;
        const Eigen::Vector4d row(2 * q.x(), 2 * q.y(), 2 * q.z(), 1.0);
        ata += row * row.transpose();
        atb += row * q.squaredNorm();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(ata);
    if (eig.info() != Eigen::Success || !(eig.eigenvalues()(0) > 1e-10 * eig.eigenvalues()(3))) {
        return fail("the points lie on a plane: no single sphere fits them");
    }
    const Eigen::Vector4d x = ata.ldlt().solve(atb);
    const Eigen::Vector3d c = x.head<3>();
    const double r2 = x(3) + c.squaredNorm();
    if (!(r2 > 0.0)) {
        return fail("no sphere fits the points");
    }
    SphereFit fit;
    fit.centre = norm->mean + norm->scale * c;
    fit.radius = norm->scale * std::sqrt(r2);
    return fit;
}

Eigen::Matrix3d sphereCorrection(const EllipsoidFit& fit, double radius) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(fit.shape);
    return radius * eig.operatorSqrt();
}

double equalVolumeRadius(const EllipsoidFit& fit) {
    return std::pow(fit.shape.determinant(), -1.0 / 6.0);
}

} // namespace rehab::motion
