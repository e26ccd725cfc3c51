// The file exports' writers on a hand-made motion (a skeleton moving every joint, its points by
// forward kinematics, its angles by the clinical decomposition), each file read back by a reader
// written here, independently of the writers: BVH (hierarchy, channels, frames, and the joint
// positions the file's own rotations and offsets give), C3D (written against the C3D User Guide of
// c3d.org: header, parameter section, POINT and ANGLES, units, data), OpenSense .sto (the header
// fields OpenSense reads, columns, quaternions) and OpenSim .mot; and the metadata rules
// (simulated labelled, pseudonymised files without name or date of birth).
#include "rehab/motion/units.h"
#include "rehab/reporting/bvh_writer.h"
#include "rehab/reporting/c3d_writer.h"
#include "rehab/reporting/csv_export.h"
#include "rehab/reporting/opensim_writer.h"

#include <QFile>
#include <QTemporaryDir>
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <map>
#include <sstream>
#include <string>

using namespace rehab;
using motion::AngleChannel;
using motion::Segment;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

reporting::MotionExport makeMotion(bool simulated, bool pseudonymised) {
    reporting::MotionExport m;
    m.metadata.patientClinicId = QStringLiteral("P-0042");
    if (!pseudonymised) {
        m.metadata.patientName = QStringLiteral("Erika Mustermann");
        m.metadata.birthDate = QDate(1961, 3, 14);
    }
    m.metadata.pseudonymised = pseudonymised;
    m.metadata.sessionId = 7;
    m.metadata.sessionStartUtc = QDateTime(QDate(2026, 12, 1), QTime(9, 30), Qt::UTC);
    m.metadata.sessionKind = QStringLiteral("pre-treatment");
    m.metadata.exercise = QStringLiteral("Elbow flexion");
    m.metadata.simulated = simulated;
    m.metadata.softwareVersion = QStringLiteral("9.9.9");
    m.body = *motion::BodyModel::fromHeight(1.70);
    m.frameRateHz = 50.0;
    m.segmentMeasured.fill(true);
    for (const auto& info : motion::angleChannelTable()) {
        m.channels.push_back(info.channel);
    }
    const double headingRad = motion::degToRad(30.0);
    for (int f = 0; f < 25; ++f) {
        reporting::BodyFrame frame;
        frame.timeS = 2.0 + f / m.frameRateHz;
        // Every segment turns relative to its parent about its own axis, by its own amount.
        for (const motion::SegmentInfo& info : motion::segmentTable()) {
            const auto s = static_cast<double>(motion::index(info.segment));
            const Eigen::Vector3d axis =
                Eigen::Vector3d(std::sin(s + 1.0), std::cos(2.0 * s), 0.5 + 0.1 * s).normalized();
            const Eigen::Quaterniond local(
                Eigen::AngleAxisd(0.6 * std::sin(0.2 * f + 0.3 * s), axis));
            frame.pose.qWorldFromSegment[motion::index(info.segment)] =
                info.parent
                    ? (frame.pose.qWorldFromSegment[motion::index(*info.parent)] * local)
                          .normalized()
                    : (Eigen::Quaterniond(Eigen::AngleAxisd(headingRad, Eigen::Vector3d::UnitZ())) *
                       motion::qWorldFromBodyFacingNorth() * local)
                          .normalized();
        }
        motion::Pose pose;
        pose.qWorldFromSegment = frame.pose.qWorldFromSegment;
        pose.pelvisPositionM = {0.1 * f / 25.0, -0.2, 0.95};
        frame.points = motion::forwardKinematics(m.body, pose);
        frame.anglesRad = motion::clinicalAngles(pose);
        if (f == 3) {
            frame.anglesRad[motion::index(AngleChannel::ElbowRFlexion)] = kNaN;
        }
        m.frames.push_back(frame);
    }
    return m;
}

/// The documented BVH world: X west, Y up, Z north, centimetres.
Eigen::Vector3d enuToBvhCm(const Eigen::Vector3d& enuM) {
    return Eigen::Vector3d(-enuM.x(), enuM.z(), enuM.y()) * 100.0;
}

// ---------------------------------------------------------------------------- BVH reader
struct BvhJoint {
    std::string name;
    int parent = -1;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    std::vector<std::string> channels;
    bool hasEndSite = false;
    Eigen::Vector3d endOffset = Eigen::Vector3d::Zero();
};

struct Bvh {
    std::vector<BvhJoint> joints;
    int frameCount = 0;
    double frameTimeS = 0.0;
    std::vector<std::vector<double>> frames;
};

bool readBvh(const QByteArray& bytes, Bvh& bvh, std::string& error) {
    std::istringstream in(bytes.toStdString());
    std::string token;
    in >> token;
    if (token != "HIERARCHY") {
        error = "no HIERARCHY";
        return false;
    }
    std::vector<int> stack;
    int last = -1;
    bool inEndSite = false;
    while (in >> token) {
        if (token == "ROOT" || token == "JOINT") {
            BvhJoint j;
            in >> j.name;
            j.parent = stack.empty() ? -1 : stack.back();
            bvh.joints.push_back(j);
            last = static_cast<int>(bvh.joints.size()) - 1;
        } else if (token == "End") {
            in >> token; // Site
            inEndSite = true;
            bvh.joints[static_cast<std::size_t>(stack.back())].hasEndSite = true;
        } else if (token == "{") {
            if (!inEndSite) {
                stack.push_back(last);
            }
        } else if (token == "}") {
            if (inEndSite) {
                inEndSite = false;
            } else {
                stack.pop_back();
            }
        } else if (token == "OFFSET") {
            Eigen::Vector3d v;
            in >> v.x() >> v.y() >> v.z();
            if (inEndSite) {
                bvh.joints[static_cast<std::size_t>(stack.back())].endOffset = v;
            } else {
                bvh.joints[static_cast<std::size_t>(last)].offset = v;
            }
        } else if (token == "CHANNELS") {
            int n = 0;
            in >> n;
            for (int i = 0; i < n; ++i) {
                in >> token;
                bvh.joints[static_cast<std::size_t>(last)].channels.push_back(token);
            }
        } else if (token == "MOTION") {
            break;
        } else {
            error = "unexpected token " + token;
            return false;
        }
    }
    in >> token >> bvh.frameCount;          // Frames:
    in >> token >> token >> bvh.frameTimeS; // Frame Time:
    std::size_t channelCount = 0;
    for (const BvhJoint& j : bvh.joints) {
        channelCount += j.channels.size();
    }
    for (int f = 0; f < bvh.frameCount; ++f) {
        std::vector<double> values(channelCount);
        for (double& v : values) {
            if (!(in >> v)) {
                error = "frame " + std::to_string(f) + " is short";
                return false;
            }
        }
        bvh.frames.push_back(values);
    }
    if (in >> token) {
        error = "data after the last frame";
        return false;
    }
    return stack.empty();
}

/// Global position of every joint (and end site) of one frame, by the BVH rules: a joint's
/// transform is its parent's, then its offset, then its channels in the order listed.
void bvhForwardKinematics(const Bvh& bvh, const std::vector<double>& values,
                          std::vector<Eigen::Vector3d>& positions,
                          std::vector<Eigen::Vector3d>& endPositions) {
    std::vector<Eigen::Affine3d> global(bvh.joints.size());
    positions.assign(bvh.joints.size(), Eigen::Vector3d::Zero());
    endPositions.assign(bvh.joints.size(), Eigen::Vector3d::Zero());
    std::size_t k = 0;
    for (std::size_t j = 0; j < bvh.joints.size(); ++j) {
        const BvhJoint& joint = bvh.joints[j];
        Eigen::Affine3d local = Eigen::Affine3d::Identity();
        local.translate(joint.offset);
        for (const std::string& c : joint.channels) {
            const double v = values[k++];
            if (c == "Xposition") {
                local.translate(Eigen::Vector3d(v, 0, 0));
            } else if (c == "Yposition") {
                local.translate(Eigen::Vector3d(0, v, 0));
            } else if (c == "Zposition") {
                local.translate(Eigen::Vector3d(0, 0, v));
            } else {
                const Eigen::Vector3d axis = c == "Xrotation"   ? Eigen::Vector3d::UnitX()
                                             : c == "Yrotation" ? Eigen::Vector3d::UnitY()
                                                                : Eigen::Vector3d::UnitZ();
                local.rotate(Eigen::AngleAxisd(motion::degToRad(v), axis));
            }
        }
        global[j] =
            joint.parent < 0 ? local : global[static_cast<std::size_t>(joint.parent)] * local;
        positions[j] = global[j].translation();
        endPositions[j] = global[j] * joint.endOffset;
    }
}

TEST(BvhExport, HierarchyChannelsFramesAndJointPositionsMatchTheMotion) {
    const reporting::MotionExport m = makeMotion(false, false);
    Bvh bvh;
    std::string error;
    ASSERT_TRUE(readBvh(reporting::writeBvh(m), bvh, error)) << error;
    ASSERT_EQ(bvh.joints.size(), motion::kSegmentCount);
    EXPECT_EQ(bvh.joints[0].name, "pelvis");
    EXPECT_EQ(bvh.joints[0].channels.size(), 6U);
    std::size_t channels = 0;
    int endSites = 0;
    std::map<std::string, std::size_t> byName;
    for (std::size_t j = 0; j < bvh.joints.size(); ++j) {
        channels += bvh.joints[j].channels.size();
        endSites += bvh.joints[j].hasEndSite ? 1 : 0;
        byName[bvh.joints[j].name] = j;
    }
    EXPECT_EQ(channels, 6U + 15U * 3U);
    EXPECT_EQ(endSites, 5); // head, hands, feet
    // The tree is the body model's.
    for (const motion::SegmentInfo& info : motion::segmentTable()) {
        const std::string name(info.name);
        ASSERT_TRUE(byName.count(name)) << name;
        const int parent = bvh.joints[byName[name]].parent;
        if (info.parent) {
            ASSERT_GE(parent, 0);
            EXPECT_EQ(bvh.joints[static_cast<std::size_t>(parent)].name,
                      std::string(motion::segmentName(*info.parent)));
        } else {
            EXPECT_EQ(parent, -1);
        }
    }
    // Offsets are the patient's segment lengths: the forearm's offset in the upper arm is the
    // upper arm's length (0.186 H for H = 1.70 m).
    EXPECT_NEAR(bvh.joints[byName["forearm_r"]].offset.norm(),
                100.0 * m.body.segmentLengthM(Segment::UpperArmR), 1e-3);
    EXPECT_EQ(bvh.frameCount, static_cast<int>(m.frames.size()));
    EXPECT_NEAR(bvh.frameTimeS, 1.0 / m.frameRateHz, 1e-6);

    // Every joint where the motion put it. Tolerance 0.01 cm: the file rounds to 1e-4 cm and
    // 1e-4 deg, which along a chain of five segments moves a point by well under 1e-3 cm.
    for (std::size_t f = 0; f < m.frames.size(); ++f) {
        std::vector<Eigen::Vector3d> positions;
        std::vector<Eigen::Vector3d> ends;
        bvhForwardKinematics(bvh, bvh.frames[f], positions, ends);
        for (const motion::SegmentInfo& info : motion::segmentTable()) {
            const std::size_t j = byName[std::string(info.name)];
            const Eigen::Vector3d expected =
                enuToBvhCm(m.frames[f].points.originM[motion::index(info.segment)]);
            EXPECT_LT((positions[j] - expected).norm(), 0.01) << "frame " << f << " " << info.name;
            if (bvh.joints[j].hasEndSite) {
                const Eigen::Vector3d end =
                    enuToBvhCm(m.frames[f].points.distalEndM[motion::index(info.segment)]);
                EXPECT_LT((ends[j] - end).norm(), 0.01) << "end of " << info.name;
            }
        }
    }
}

TEST(BvhExport, SimulatedDataIsLabelledInTheRootName) {
    Bvh bvh;
    std::string error;
    ASSERT_TRUE(readBvh(reporting::writeBvh(makeMotion(true, true)), bvh, error)) << error;
    EXPECT_EQ(bvh.joints[0].name, "SIMULATED_pelvis");
}

// ---------------------------------------------------------------------------- C3D reader
// Written against "The C3D File Format - A Technical User Guide" (Motion Lab Systems, c3d.org):
// 512-byte blocks; header words; the parameter section of groups (negative id) and parameters
// (positive id) chained by 16-bit offsets; Intel (processor type 84) little-endian values.
struct C3dParameter {
    int type = 0; // -1 char, 1 byte, 2 int16, 4 float
    std::vector<int> dims;
    QByteArray data;

    std::int16_t int16(std::size_t i = 0) const {
        std::int16_t v = 0;
        std::memcpy(&v, data.constData() + 2 * i, 2);
        return v;
    }
    float real(std::size_t i = 0) const {
        float v = 0;
        std::memcpy(&v, data.constData() + 4 * i, 4);
        return v;
    }
    std::vector<std::string> strings() const {
        std::vector<std::string> out;
        if (dims.empty()) {
            return out;
        }
        const int width = dims[0];
        const int count = dims.size() > 1 ? dims[1] : 1;
        for (int i = 0; i < count; ++i) {
            std::string s(data.constData() + i * width, static_cast<std::size_t>(width));
            s.erase(s.find_last_not_of(' ') + 1);
            out.push_back(s);
        }
        return out;
    }
};

struct C3d {
    std::array<std::int16_t, 256> headerWords{};
    float headerScale = 0;
    float headerRate = 0;
    int processorType = 0;
    int parameterBlocks = 0;
    std::map<std::string, C3dParameter> parameters; // "GROUP:NAME"
    std::vector<std::vector<std::array<float, 4>>> frames;
};

bool readC3d(const QByteArray& file, C3d& c3d, std::string& error) {
    if (file.size() < 1024 || file.size() % 512 != 0) {
        error = "not whole 512-byte blocks";
        return false;
    }
    std::memcpy(c3d.headerWords.data(), file.constData(), 512);
    const auto byte = [&](qsizetype at) {
        return static_cast<unsigned char>(file[at]);
    };
    if (byte(1) != 0x50) {
        error = "header key byte is not 0x50";
        return false;
    }
    std::memcpy(&c3d.headerScale, file.constData() + 12, 4); // words 7-8
    std::memcpy(&c3d.headerRate, file.constData() + 20, 4);  // words 11-12
    const qsizetype paramStart = (byte(0) - 1) * 512;
    if (byte(paramStart + 1) != 0x50) {
        error = "parameter key byte is not 0x50";
        return false;
    }
    c3d.parameterBlocks = byte(paramStart + 2);
    c3d.processorType = byte(paramStart + 3);
    std::map<int, std::string> groupNames;
    struct Pending {
        int group;
        std::string name;
        C3dParameter p;
    };
    std::vector<Pending> pending;
    qsizetype at = paramStart + 4;
    const qsizetype end = paramStart + 512 * c3d.parameterBlocks;
    while (at < end) {
        const int nameLength = std::abs(static_cast<signed char>(file[at]));
        const int id = static_cast<signed char>(file[at + 1]);
        if (nameLength == 0 || id == 0) {
            break;
        }
        const std::string name(file.constData() + at + 2, static_cast<std::size_t>(nameLength));
        const qsizetype pointerAt = at + 2 + nameLength;
        std::int16_t next = 0;
        std::memcpy(&next, file.constData() + pointerAt, 2);
        if (id < 0) {
            groupNames[-id] = name;
        } else {
            C3dParameter p;
            p.type = static_cast<signed char>(file[pointerAt + 2]);
            const int dimCount = byte(pointerAt + 3);
            qsizetype size = std::abs(p.type);
            for (int d = 0; d < dimCount; ++d) {
                p.dims.push_back(byte(pointerAt + 4 + d));
                size *= p.dims.back();
            }
            p.data = file.mid(pointerAt + 4 + dimCount, size);
            pending.push_back({id, name, p});
        }
        if (next == 0) {
            break; // the last item
        }
        at = pointerAt + next;
    }
    for (Pending& p : pending) {
        if (!groupNames.count(p.group)) {
            error = "parameter " + p.name + " of an unknown group";
            return false;
        }
        c3d.parameters[groupNames[p.group] + ":" + p.name] = p.p;
    }
    if (!c3d.parameters.count("POINT:USED") || !c3d.parameters.count("POINT:DATA_START")) {
        error = "POINT:USED or POINT:DATA_START missing";
        return false;
    }
    const int points = c3d.parameters["POINT:USED"].int16();
    const qsizetype dataStart = (c3d.parameters["POINT:DATA_START"].int16() - 1) * 512;
    const int frames = static_cast<std::uint16_t>(c3d.headerWords[4]) -
                       static_cast<std::uint16_t>(c3d.headerWords[3]) + 1; // words 4-5
    const qsizetype frameBytes = 16 * points;
    if (dataStart + frames * frameBytes > file.size()) {
        error = "data section shorter than the frames";
        return false;
    }
    for (int f = 0; f < frames; ++f) {
        std::vector<std::array<float, 4>> frame(static_cast<std::size_t>(points));
        std::memcpy(frame.data(), file.constData() + dataStart + f * frameBytes,
                    static_cast<std::size_t>(frameBytes));
        c3d.frames.push_back(frame);
    }
    return true;
}

TEST(C3dExport, HeaderParametersPointsAnglesAndUnitsFollowTheSpecification) {
    const reporting::MotionExport m = makeMotion(true, false);
    auto bytes = reporting::writeC3d(m);
    ASSERT_TRUE(bytes.has_value()) << bytes.error().message;
    C3d c3d;
    std::string error;
    ASSERT_TRUE(readC3d(*bytes, c3d, error)) << error;
    EXPECT_EQ(c3d.processorType, 84); // Intel
    EXPECT_LT(c3d.headerScale, 0.0F); // float data
    EXPECT_FLOAT_EQ(c3d.headerRate, 50.0F);
    const int points = c3d.parameters["POINT:USED"].int16();
    EXPECT_EQ(c3d.headerWords[1], points); // word 2
    EXPECT_EQ(c3d.headerWords[3], 1);      // word 4: first frame
    EXPECT_EQ(c3d.headerWords[4], static_cast<int>(m.frames.size()));
    EXPECT_EQ(c3d.headerWords[8], c3d.parameters["POINT:DATA_START"].int16()); // word 9
    EXPECT_EQ(c3d.parameters["POINT:FRAMES"].int16(), static_cast<int>(m.frames.size()));
    EXPECT_LT(c3d.parameters["POINT:SCALE"].real(), 0.0F);
    EXPECT_FLOAT_EQ(c3d.parameters["POINT:RATE"].real(), 50.0F);
    EXPECT_EQ(c3d.parameters["POINT:UNITS"].strings().at(0), "mm");
    EXPECT_EQ(c3d.parameters["POINT:ANGLE_UNITS"].strings().at(0), "deg");
    EXPECT_EQ(c3d.parameters["ANALOG:USED"].int16(), 0);
    EXPECT_EQ(c3d.parameters["SESSION:SIMULATED"].int16(), 1);
    EXPECT_EQ(c3d.parameters["SESSION:DATA"].strings().at(0), "SIMULATED");
    EXPECT_EQ(c3d.parameters["SUBJECTS:NAMES"].strings().at(0), "P-0042");

    const std::vector<std::string> labels = c3d.parameters["POINT:LABELS"].strings();
    ASSERT_EQ(static_cast<int>(labels.size()), points);
    const std::vector<std::string> angles = c3d.parameters["POINT:ANGLES"].strings();
    EXPECT_EQ(angles.size(), 14U); // every joint measured
    std::map<std::string, std::size_t> column;
    for (std::size_t i = 0; i < labels.size(); ++i) {
        column[labels[i]] = i;
    }
    for (const std::string& a : angles) {
        EXPECT_TRUE(column.count(a)) << a << " is in POINT:ANGLES but not a point";
    }
    ASSERT_TRUE(column.count("LElbowAngles"));
    ASSERT_TRUE(column.count("RKneeAngles"));
    ASSERT_TRUE(column.count("RShoulderAngles"));
    ASSERT_TRUE(column.count("RElbowJC"));
    ASSERT_TRUE(column.count("LToe"));

    // Data. Tolerances: float32 keeps 24 bits, 1e-4 mm on a coordinate of 2 m and 1e-5 deg on
    // an angle of 180 deg; 1e-3 of either is rounding, anything more a wrong value.
    ASSERT_EQ(c3d.frames.size(), m.frames.size());
    for (std::size_t f = 0; f < m.frames.size(); ++f) {
        const auto& frame = c3d.frames[f];
        const auto& truth = m.frames[f];
        const auto& elbow = frame[column["RElbowJC"]];
        const Eigen::Vector3d elbowMm =
            truth.points.originM[motion::index(Segment::ForearmR)] * 1000.0;
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(elbow[static_cast<std::size_t>(k)], elbowMm[k], 1e-3);
        }
        const auto& toe = frame[column["LToe"]];
        EXPECT_NEAR(toe[2], truth.points.distalEndM[motion::index(Segment::FootL)].z() * 1000.0,
                    1e-3);
        // A shoulder readout can be "not measured" (NaN: abduction while the arm moves in the
        // sagittal plane, clinical_angles.h); the point is then written as invalid (C3D User
        // Guide: residual -1), never as a number.
        const auto& shoulder = frame[column["RShoulderAngles"]];
        const double flexionDeg =
            motion::radToDeg(truth.anglesRad[motion::index(AngleChannel::ShoulderRFlexion)]);
        const double abductionDeg =
            motion::radToDeg(truth.anglesRad[motion::index(AngleChannel::ShoulderRAbduction)]);
        const double rotationDeg = motion::radToDeg(
            truth.anglesRad[motion::index(AngleChannel::ShoulderRInternalRotation)]);
        if (std::isfinite(flexionDeg) && std::isfinite(abductionDeg) &&
            std::isfinite(rotationDeg)) {
            EXPECT_NEAR(shoulder[0], flexionDeg, 1e-3);
            EXPECT_NEAR(shoulder[1], abductionDeg, 1e-3);
            EXPECT_NEAR(shoulder[2], rotationDeg, 1e-3);
            EXPECT_EQ(shoulder[3], 0.0F);
        } else {
            EXPECT_EQ(shoulder[3], -1.0F) << "a shoulder readout without a value: invalid point";
        }
        const auto& knee = frame[column["RKneeAngles"]];
        EXPECT_NEAR(knee[0],
                    motion::radToDeg(truth.anglesRad[motion::index(AngleChannel::KneeRFlexion)]),
                    1e-3);
        const auto& relbow = frame[column["RElbowAngles"]];
        if (f == 3) {
            EXPECT_EQ(relbow[3], -1.0F) << "an angle without a value is an invalid point";
        } else {
            EXPECT_EQ(relbow[3], 0.0F);
            EXPECT_NEAR(
                relbow[0],
                motion::radToDeg(truth.anglesRad[motion::index(AngleChannel::ElbowRFlexion)]),
                1e-3);
        }
    }
}

// ---------------------------------------------------------------------------- OpenSim
struct Table {
    std::map<std::string, std::string> header;
    std::vector<std::string> freeHeaderLines;
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;
};

Table readOpenSimTable(const QByteArray& bytes) {
    Table t;
    std::istringstream in(bytes.toStdString());
    std::string line;
    while (std::getline(in, line) && line != "endheader") {
        const auto eq = line.find('=');
        if (eq == std::string::npos) {
            t.freeHeaderLines.push_back(line);
        } else {
            t.header[line.substr(0, eq)] = line.substr(eq + 1);
        }
    }
    const auto split = [](const std::string& s) {
        std::vector<std::string> out;
        std::string cell;
        std::istringstream cells(s);
        while (std::getline(cells, cell, '\t')) {
            out.push_back(cell);
        }
        return out;
    };
    std::getline(in, line);
    t.columns = split(line);
    while (std::getline(in, line)) {
        t.rows.push_back(split(line));
    }
    return t;
}

TEST(OpenSimExport, OrientationsCarryTheHeaderOpenSenseReadsAndTheSegmentQuaternions) {
    reporting::MotionExport m = makeMotion(false, false);
    m.segmentMeasured[motion::index(Segment::Neck)] = false;
    m.segmentMeasured[motion::index(Segment::HandL)] = false;
    const Table t = readOpenSimTable(reporting::writeOpenSenseOrientations(m));
    EXPECT_EQ(t.header.at("DataType"), "Quaternion");
    EXPECT_EQ(t.header.at("version"), "3");
    EXPECT_FALSE(t.header.at("OpenSimVersion").empty());
    EXPECT_NEAR(std::stod(t.header.at("DataRate")), 50.0, 1e-9);
    EXPECT_EQ(t.header.at("rehabmotion_simulated"), "no");
    ASSERT_FALSE(t.columns.empty());
    EXPECT_EQ(t.columns[0], "time");
    const std::vector<std::string> expected = {
        "time",          "pelvis_imu",   "torso_imu",    "head_imu",    "humerus_l_imu",
        "humerus_r_imu", "radius_l_imu", "radius_r_imu", "hand_r_imu",  "femur_l_imu",
        "femur_r_imu",   "tibia_l_imu",  "tibia_r_imu",  "calcn_l_imu", "calcn_r_imu"};
    EXPECT_EQ(t.columns, expected);
    ASSERT_EQ(t.rows.size(), m.frames.size());
    // Tolerance 1e-6: the file writes 7 decimals.
    for (std::size_t f = 0; f < m.frames.size(); ++f) {
        EXPECT_NEAR(std::stod(t.rows[f][0]), m.frames[f].timeS, 1e-6);
        const std::string& cell = t.rows[f][7]; // radius_r_imu
        double w = 0;
        double x = 0;
        double y = 0;
        double z = 0;
        ASSERT_EQ(std::sscanf(cell.c_str(), "%lf,%lf,%lf,%lf", &w, &x, &y, &z), 4) << cell;
        const Eigen::Quaterniond q(w, x, y, z);
        const Eigen::Quaterniond truth =
            m.frames[f].pose.qWorldFromSegment[motion::index(Segment::ForearmR)];
        EXPECT_NEAR(std::abs(q.dot(truth)), 1.0, 1e-6);
        EXPECT_GE(w, 0.0);
    }
}

TEST(OpenSimExport, MotionUsesOpenSimCoordinatesInDegreesWithTheirSigns) {
    const reporting::MotionExport m = makeMotion(true, false);
    const Table t = readOpenSimTable(reporting::writeOpenSimMotion(m));
    EXPECT_EQ(t.header.at("inDegrees"), "yes");
    EXPECT_EQ(t.header.at("nRows"), std::to_string(m.frames.size()));
    EXPECT_EQ(t.header.at("nColumns"), std::to_string(m.channels.size() + 1));
    EXPECT_EQ(t.header.at("rehabmotion_simulated"), "yes");
    std::map<std::string, std::size_t> column;
    for (std::size_t i = 0; i < t.columns.size(); ++i) {
        column[t.columns[i]] = i;
    }
    for (const char* name : {"hip_flexion_r", "hip_adduction_r", "knee_angle_r", "ankle_angle_l",
                             "lumbar_extension", "elbow_flex_r", "arm_flex_l"}) {
        EXPECT_TRUE(column.count(name)) << name;
    }
    ASSERT_EQ(t.rows.size(), m.frames.size());
    // Tolerance 1e-4 deg: 4 decimals.
    for (std::size_t f = 0; f < m.frames.size(); ++f) {
        const auto deg = [&](AngleChannel c) {
            return motion::radToDeg(m.frames[f].anglesRad[motion::index(c)]);
        };
        EXPECT_NEAR(std::stod(t.rows[f][column["hip_adduction_r"]]),
                    -deg(AngleChannel::HipRAbduction), 1e-4);
        EXPECT_NEAR(std::stod(t.rows[f][column["lumbar_extension"]]),
                    -deg(AngleChannel::SpineFlexion), 1e-4);
        EXPECT_NEAR(std::stod(t.rows[f][column["knee_angle_r"]]), deg(AngleChannel::KneeRFlexion),
                    1e-4);
        if (f == 3) {
            EXPECT_EQ(t.rows[f][column["elbow_flex_r"]], "NaN");
        }
    }
}

// ---------------------------------------------------------------------------- privacy
TEST(ExportMetadata, PseudonymisedFilesHoldNeitherNameNorBirthDateAndIdentifiedOnesDo) {
    for (bool pseudonymised : {true, false}) {
        const reporting::MotionExport m = makeMotion(false, pseudonymised);
        motion::RecordingAngles angles;
        angles.timesS = {0.0, 0.01};
        angles.channels = {AngleChannel::ElbowRFlexion};
        angles.anglesRad[motion::index(AngleChannel::ElbowRFlexion)] = {0.1, 0.2};
        std::vector<QByteArray> files = {reporting::writeBvh(m), *reporting::writeC3d(m),
                                         reporting::writeOpenSenseOrientations(m),
                                         reporting::writeOpenSimMotion(m),
                                         reporting::writeAnglesCsvExport(m.metadata, angles)};
        if (pseudonymised) {
            for (const QByteArray& bytes : files) {
                EXPECT_FALSE(bytes.contains("Mustermann"));
                EXPECT_FALSE(bytes.contains("Erika"));
                // The date in every spelling a writer could use (a bare "1961" can be digits of a
                // number in the data).
                EXPECT_FALSE(bytes.contains("1961-03-14"));
                EXPECT_FALSE(bytes.contains("14.03.1961"));
                EXPECT_FALSE(bytes.contains("03/14/1961"));
                EXPECT_FALSE(bytes.contains("19610314"));
            }
        } else {
            // The identified variants name the patient in their metadata (C3D, CSV, OpenSim).
            EXPECT_TRUE(files[1].contains("Mustermann"));
            EXPECT_TRUE(files[1].contains("1961-03-14"));
            EXPECT_TRUE(files[3].contains("Mustermann"));
            EXPECT_TRUE(files[4].contains("1961-03-14"));
        }
    }
}

TEST(ExportFile, AFailedWriteLeavesTheOldFileAndSaysWhy) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("out.bvh"));
    ASSERT_TRUE(reporting::saveExportFile(path, "first").has_value());
    const auto bad =
        reporting::saveExportFile(dir.filePath(QStringLiteral("no/such/dir/x.bvh")), "second");
    ASSERT_FALSE(bad.has_value());
    EXPECT_NE(bad.error().message.find("x.bvh"), std::string::npos);
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    EXPECT_EQ(file.readAll(), QByteArray("first"));
}

} // namespace
