// BVH export (see the header for the file's axes and channels).
#include "rehab/reporting/bvh_writer.h"

#include "rehab/motion/units.h"

#include <cstdio>
#include <string>
#include <vector>

namespace rehab::reporting {
namespace {

using motion::Segment;

constexpr double kCentimetresPerMetre = 100.0;

std::string number(double value) {
    std::array<char, 40> buffer{};
    std::snprintf(buffer.data(), buffer.size(), "%.4f", value);
    std::string text(buffer.data());
    return text == "-0.0000" ? "0.0000" : text;
}

std::string vector3(const Eigen::Vector3d& v) {
    return number(v.x()) + ' ' + number(v.y()) + ' ' + number(v.z());
}

/// Segments in the order the hierarchy declares them: depth first from the pelvis, children in
/// segment-table order. The frame lines follow the same order.
void collectDepthFirst(Segment segment, std::vector<Segment>& order) {
    order.push_back(segment);
    for (const motion::SegmentInfo& info : motion::segmentTable()) {
        if (info.parent && *info.parent == segment) {
            collectDepthFirst(info.segment, order);
        }
    }
}

bool hasChildren(Segment segment) {
    for (const motion::SegmentInfo& info : motion::segmentTable()) {
        if (info.parent && *info.parent == segment) {
            return true;
        }
    }
    return false;
}

void writeJoint(std::string& out, const MotionExport& motion, Segment segment, int depth) {
    const std::string indent(static_cast<std::size_t>(depth) * 2, ' ');
    const Eigen::Quaterniond toBvh = qBvhRestFromSegment();
    const std::string_view name = motion::segmentName(segment);
    if (segment == Segment::Pelvis) {
        out += "ROOT " + bvhRootName(motion).toStdString() + "\n{\n";
        out += "  OFFSET 0.0000 0.0000 0.0000\n";
        out += "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
    } else {
        out += indent + "JOINT " + std::string(name) + '\n' + indent + "{\n";
        const Eigen::Vector3d offset =
            toBvh * motion.body.originInParentM(segment) * kCentimetresPerMetre;
        out += indent + "  OFFSET " + vector3(offset) + '\n';
        out += indent + "  CHANNELS 3 Zrotation Xrotation Yrotation\n";
    }
    if (hasChildren(segment)) {
        for (const motion::SegmentInfo& info : motion::segmentTable()) {
            if (info.parent && *info.parent == segment) {
                writeJoint(out, motion, info.segment, depth + 1);
            }
        }
    } else {
        const Eigen::Vector3d end =
            toBvh * motion.body.distalEndInSegmentM(segment) * kCentimetresPerMetre;
        out += indent + "  End Site\n" + indent + "  {\n" + indent + "    OFFSET " + vector3(end) +
               '\n' + indent + "  }\n";
    }
    out += indent + "}\n";
}

} // namespace

QString bvhRootName(const MotionExport& motion) {
    return motion.metadata.simulated ? QStringLiteral("SIMULATED_pelvis")
                                     : QStringLiteral("pelvis");
}

Eigen::Quaterniond qBvhFromEnu() {
    Eigen::Matrix3d m;
    m << -1.0, 0.0, 0.0, //
        0.0, 0.0, 1.0,   //
        0.0, 1.0, 0.0;
    return Eigen::Quaterniond(m);
}

Eigen::Quaterniond qBvhRestFromSegment() {
    return (qBvhFromEnu() * motion::qWorldFromBodyFacingNorth()).normalized();
}

QByteArray writeBvh(const MotionExport& motion) {
    std::string out = "HIERARCHY\n";
    writeJoint(out, motion, Segment::Pelvis, 0);
    std::vector<Segment> order;
    collectDepthFirst(Segment::Pelvis, order);

    out += "MOTION\n";
    out += "Frames: " + std::to_string(motion.frames.size()) + '\n';
    const double frameTimeS = motion.frameRateHz > 0.0 ? 1.0 / motion.frameRateHz : 0.01;
    std::array<char, 40> buffer{};
    std::snprintf(buffer.data(), buffer.size(), "%.6f", frameTimeS);
    out += "Frame Time: " + std::string(buffer.data()) + '\n';

    const Eigen::Quaterniond bvhFromEnu = qBvhFromEnu();
    const Eigen::Quaterniond restFromSegment = qBvhRestFromSegment();
    const Eigen::Quaterniond segmentFromRest = restFromSegment.conjugate();
    out.reserve(out.size() + motion.frames.size() * order.size() * 3 * 10);
    for (const BodyFrame& frame : motion.frames) {
        const Eigen::Vector3d rootM = frame.points.originM[motion::index(Segment::Pelvis)];
        out += vector3(bvhFromEnu * rootM * kCentimetresPerMetre);
        for (Segment segment : order) {
            const Eigen::Quaterniond& qWorld = frame.pose.qWorldFromSegment[motion::index(segment)];
            Eigen::Quaterniond local;
            if (const auto parent = motion::segmentInfo(segment).parent) {
                const Eigen::Quaterniond& qParent =
                    frame.pose.qWorldFromSegment[motion::index(*parent)];
                local = restFromSegment * (qParent.conjugate() * qWorld) * segmentFromRest;
            } else {
                local = bvhFromEnu * qWorld * segmentFromRest;
            }
            const Eigen::Vector3d zxy = motion::cardanZxyRad(local.normalized());
            out += ' ' + number(motion::radToDeg(zxy.x())) + ' ' +
                   number(motion::radToDeg(zxy.y())) + ' ' + number(motion::radToDeg(zxy.z()));
        }
        out += '\n';
    }
    return QByteArray::fromStdString(out);
}

} // namespace rehab::reporting
