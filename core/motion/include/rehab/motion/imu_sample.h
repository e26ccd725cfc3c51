// One reading of a nine-axis inertial node, in SI units and in the node's own (sensor) frame.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace rehab::motion {

/// A calibrated or raw nine-axis reading. The accelerometer reads specific force: about +9.81 m/s^2
/// along the axis that points up when the node rests. The magnetometer reads the local field in
/// microtesla. All vectors are in the sensor frame.
struct ImuSample {
    double timeS = 0.0;
    Eigen::Vector3d gyrRadPerS = Eigen::Vector3d::Zero();
    Eigen::Vector3d accMPerS2 = Eigen::Vector3d::Zero();
    Eigen::Vector3d magMicroT = Eigen::Vector3d::Zero();
};

using NodeId = std::uint16_t;

/// A sample tagged with the node that produced it, as it travels from a source to the pipeline.
struct NodeSample {
    NodeId nodeId = 0;
    ImuSample sample;
    /// Set by the acquisition timeline: this sample was never measured. It fills a short gap
    /// (<= 50 ms) by linear interpolation of the neighbouring readings (docs/protocol.md,
    /// "Timeline"). Stores and curves must keep it apart from measured samples.
    bool interpolated = false;
    /// Set by the acquisition timeline on the first measured sample after a gap too long to fill:
    /// the curve breaks before it, nothing was invented in between.
    bool afterGap = false;
};

} // namespace rehab::motion
