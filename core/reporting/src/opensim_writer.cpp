// OpenSim .sto and .mot exports (see the header).
#include "rehab/reporting/opensim_writer.h"

#include "rehab/motion/units.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace rehab::reporting {
namespace {

using motion::AngleChannel;
using motion::Segment;

std::string fixed(double value, int decimals) {
    std::array<char, 48> buffer{};
    std::snprintf(buffer.data(), buffer.size(), "%.*f", decimals, value);
    std::string text(buffer.data());
    if (text.find_first_not_of("-0.") == std::string::npos && !text.empty() && text[0] == '-') {
        text.erase(0, 1); // "-0.000" reads as zero
    }
    return text;
}

QString channelName(AngleChannel c) {
    const std::string_view name = motion::angleChannelInfo(c).name;
    return QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size()));
}

void appendComments(std::string& out, const MotionExport& motion) {
    for (const QString& line : metadataLines(motion.metadata)) {
        out += "rehabmotion: " + line.toStdString() + '\n';
    }
}

} // namespace

QString openSenseImuName(Segment segment) {
    switch (segment) {
    case Segment::Pelvis:
        return QStringLiteral("pelvis_imu");
    case Segment::Thorax:
        return QStringLiteral("torso_imu");
    case Segment::Neck:
        return {};
    case Segment::Head:
        return QStringLiteral("head_imu");
    case Segment::UpperArmL:
        return QStringLiteral("humerus_l_imu");
    case Segment::UpperArmR:
        return QStringLiteral("humerus_r_imu");
    case Segment::ForearmL:
        return QStringLiteral("radius_l_imu");
    case Segment::ForearmR:
        return QStringLiteral("radius_r_imu");
    case Segment::HandL:
        return QStringLiteral("hand_l_imu");
    case Segment::HandR:
        return QStringLiteral("hand_r_imu");
    case Segment::ThighL:
        return QStringLiteral("femur_l_imu");
    case Segment::ThighR:
        return QStringLiteral("femur_r_imu");
    case Segment::ShankL:
        return QStringLiteral("tibia_l_imu");
    case Segment::ShankR:
        return QStringLiteral("tibia_r_imu");
    case Segment::FootL:
        return QStringLiteral("calcn_l_imu");
    case Segment::FootR:
        return QStringLiteral("calcn_r_imu");
    }
    return {};
}

OpenSimCoordinate opensimCoordinateOf(AngleChannel channel) {
    // Only coordinates whose meaning and sign match a clinical angle's are used; the others keep
    // this program's names so that nobody reads a sign they cannot be sure of.
    switch (channel) {
    case AngleChannel::SpineFlexion:
        return {QStringLiteral("lumbar_extension"), -1.0};
    case AngleChannel::HipLFlexion:
        return {QStringLiteral("hip_flexion_l"), 1.0};
    case AngleChannel::HipRFlexion:
        return {QStringLiteral("hip_flexion_r"), 1.0};
    case AngleChannel::HipLAbduction:
        return {QStringLiteral("hip_adduction_l"), -1.0};
    case AngleChannel::HipRAbduction:
        return {QStringLiteral("hip_adduction_r"), -1.0};
    case AngleChannel::HipLInternalRotation:
        return {QStringLiteral("hip_rotation_l"), 1.0};
    case AngleChannel::HipRInternalRotation:
        return {QStringLiteral("hip_rotation_r"), 1.0};
    case AngleChannel::KneeLFlexion:
        return {QStringLiteral("knee_angle_l"), 1.0};
    case AngleChannel::KneeRFlexion:
        return {QStringLiteral("knee_angle_r"), 1.0};
    case AngleChannel::AnkleLDorsiflexion:
        return {QStringLiteral("ankle_angle_l"), 1.0};
    case AngleChannel::AnkleRDorsiflexion:
        return {QStringLiteral("ankle_angle_r"), 1.0};
    case AngleChannel::ShoulderLFlexion:
        return {QStringLiteral("arm_flex_l"), 1.0};
    case AngleChannel::ShoulderRFlexion:
        return {QStringLiteral("arm_flex_r"), 1.0};
    case AngleChannel::ShoulderLAbduction:
        return {QStringLiteral("arm_add_l"), -1.0};
    case AngleChannel::ShoulderRAbduction:
        return {QStringLiteral("arm_add_r"), -1.0};
    case AngleChannel::ElbowLFlexion:
        return {QStringLiteral("elbow_flex_l"), 1.0};
    case AngleChannel::ElbowRFlexion:
        return {QStringLiteral("elbow_flex_r"), 1.0};
    default:
        return {channelName(channel), 1.0};
    }
}

QByteArray writeOpenSenseOrientations(const MotionExport& motion) {
    std::string out;
    out += "DataRate=" + fixed(motion.frameRateHz, 6) + '\n';
    out += "DataType=Quaternion\n";
    out += "version=3\n";
    out += "OpenSimVersion=4.4\n";
    out +=
        "rehabmotion_world=East-North-Up (z up): use sensor_to_opensim_rotations -1.5707963 0 0\n";
    out +=
        std::string("rehabmotion_simulated=") + (motion.metadata.simulated ? "yes" : "no") + '\n';
    appendComments(out, motion);
    out += "endheader\n";
    std::vector<Segment> columns;
    out += "time";
    for (const motion::SegmentInfo& info : motion::segmentTable()) {
        const QString name = openSenseImuName(info.segment);
        if (motion.segmentMeasured[motion::index(info.segment)] && !name.isEmpty()) {
            columns.push_back(info.segment);
            out += '\t' + name.toStdString();
        }
    }
    out += '\n';
    out.reserve(out.size() + motion.frames.size() * (12 + columns.size() * 44));
    for (const BodyFrame& frame : motion.frames) {
        out += fixed(frame.timeS, 6);
        for (Segment s : columns) {
            Eigen::Quaterniond q = frame.pose.qWorldFromSegment[motion::index(s)].normalized();
            if (q.w() < 0.0) {
                q.coeffs() = -q.coeffs(); // one of the two equal quaternions, w >= 0
            }
            out += '\t' + fixed(q.w(), 7) + ',' + fixed(q.x(), 7) + ',' + fixed(q.y(), 7) + ',' +
                   fixed(q.z(), 7);
        }
        out += '\n';
    }
    return QByteArray::fromStdString(out);
}

QByteArray writeOpenSimMotion(const MotionExport& motion) {
    std::string out;
    out += "Coordinates\n";
    out += "version=1\n";
    out += "nRows=" + std::to_string(motion.frames.size()) + '\n';
    out += "nColumns=" + std::to_string(motion.channels.size() + 1) + '\n';
    out += "inDegrees=yes\n";
    out +=
        std::string("rehabmotion_simulated=") + (motion.metadata.simulated ? "yes" : "no") + '\n';
    appendComments(out, motion);
    out += "rehabmotion: NaN marks a frame in which the angle has no value\n";
    out += "endheader\n";
    out += "time";
    for (AngleChannel c : motion.channels) {
        out += '\t' + opensimCoordinateOf(c).name.toStdString();
    }
    out += '\n';
    for (const BodyFrame& frame : motion.frames) {
        out += fixed(frame.timeS, 6);
        for (AngleChannel c : motion.channels) {
            const double rad = frame.anglesRad[motion::index(c)];
            out += '\t';
            out += std::isfinite(rad)
                       ? fixed(opensimCoordinateOf(c).sign * motion::radToDeg(rad), 4)
                       : std::string("NaN");
        }
        out += '\n';
    }
    return QByteArray::fromStdString(out);
}

} // namespace rehab::reporting
