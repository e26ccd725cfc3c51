// Parser of the skeleton definition format and the compiled-in default definition.
#include "rehab/motion/skeleton_definition.h"

#include "rehab/motion/normative_ranges.h"
#include "rehab/motion/units.h"
#include "text_fields.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

namespace rehab::motion {
namespace {

// The default definition: resources/skeleton/skeleton.txt, byte for byte (a test compares them).
constexpr std::string_view kDefaultSkeletonText =
    R"skeleton(# RehabMotion skeleton: the paper's hierarchical body model (Chen et al. 2015, §4.1 and Table 1):
# 16 bones rooted at the pelvis, 14 joints with their type, degrees of freedom and activity limits,
# segment lengths as fractions of the subject's height, and optional target ranges of the angles.
# The format is described in docs/formats.md ("Skeleton definition"). Copy this file and edit it to
# fit one patient (e.g. measured segment lengths); the program loads the copy it is given and falls
# back to this default, which it also carries compiled in.
#
# Segment frames (neutral standing pose): x anterior, y superior (along the limb towards its
# proximal end), z to the subject's right. A segment's origin is its proximal joint.
skeleton 1

# Segment lengths: Drillis & Contini (1966) as given in Winter, "Biomechanics and Motor Control of
# Human Movement", 4th ed. 2009, Fig. 4.1, as fractions of the height H. Winter's figure has no
# landmark between the hip line (0.530 H) and the shoulder line (0.818 H): the pelvis segment (hip
# centres to the lumbosacral joint) takes 0.060 H, the thorax the rest; the neck runs from the
# shoulder line to the chin (0.870 H), the head from the chin to the top. With the ankle height
# (0.039 H) the vertical chain sums to 1.0 H.
#       name          parent        length/H
segment pelvis        -             0.060
segment thorax        pelvis        0.228
segment neck          thorax        0.052
segment head          neck          0.130
segment upper_arm_l   thorax        0.186
segment upper_arm_r   thorax        0.186
segment forearm_l     upper_arm_l   0.146
segment forearm_r     upper_arm_r   0.146
segment hand_l        forearm_l     0.108
segment hand_r        forearm_r     0.108
segment thigh_l       pelvis        0.245
segment thigh_r       pelvis        0.245
segment shank_l       thigh_l       0.246
segment shank_r       thigh_r       0.246
segment foot_l        shank_l       0.152
segment foot_r        shank_r       0.152

# Widths (Winter 2009, Fig. 4.1): across the hips (used for the hip-joint centres) and across the
# shoulders; and the ankle height above the floor.
width hip 0.191
width shoulder 0.259
height ankle 0.039

# Joints: Table 1. The spinal joint has no type in Table 1 ('/'); it is modelled as a universal
# joint like the cervical one. Limits in degrees.
#     name        parent        child         type       dof  min  max
joint spine       pelvis        thorax        universal  2    0    50
joint cervical    thorax        neck          universal  2    0    70
joint shoulder_l  thorax        upper_arm_l   universal  2    0    180
joint shoulder_r  thorax        upper_arm_r   universal  2    0    180
joint elbow_l     upper_arm_l   forearm_l     hinge      1    0    145
joint elbow_r     upper_arm_r   forearm_r     hinge      1    0    145
joint wrist_l     forearm_l     hand_l        hinge      1    0    80
joint wrist_r     forearm_r     hand_r        hinge      1    0    80
joint hip_l       pelvis        thigh_l       universal  2    0    180
joint hip_r       pelvis        thigh_r       universal  2    0    180
joint knee_l      thigh_l       shank_l       hinge      1    0    140
joint knee_r      thigh_r       shank_r       hinge      1    0    140
joint ankle_l     shank_l       foot_l        hinge      1    0    45
joint ankle_r     shank_r       foot_r        hinge      1    0    45

# Clinical angles: the limits that flag an angle as out of range default to the published normal
# ranges (resources/normative/rom_normative.txt, both directions). A patient's own target range may
# be set here, one line per angle, degrees, signed as the channel (docs/angles.md):
#     angle <name> <joint> <min> <max>     e.g.  angle knee_r_flexion knee_r -5 90
# A target outside what the joint can do is refused. An angle further than 3 deg past its limits is
# flagged as out of range.
)skeleton";

using text::number;
using text::wordsOf;

std::optional<Joint> jointFromName(std::string_view name) {
    for (const JointInfo& info : jointTable()) {
        if (info.name == name) {
            return info.joint;
        }
    }
    return std::nullopt;
}

class SkeletonParser {
public:
    SkeletonParser() { m_def.angleLimits = defaultAngleLimits(); }

    Result<SkeletonDefinition> parse(std::string_view text) {
        std::size_t start = 0;
        while (start <= text.size()) {
            const std::size_t end = std::min(text.find('\n', start), text.size());
            ++m_line;
            const std::string_view line = text.substr(start, end - start);
            start = end + 1;
            const std::vector<std::string_view> words = wordsOf(line);
            if (words.empty() || words[0].front() == '#') {
                continue;
            }
            if (Result<void> ok = statement(words); !ok) {
                return tl::unexpected(ok.error());
            }
            if (end == text.size()) {
                break;
            }
        }
        return finish();
    }

private:
    Result<void> error(const std::string& what) const {
        return fail("Skeleton definition, line " + std::to_string(m_line) + ": " + what);
    }

    Result<void> statement(const std::vector<std::string_view>& w) {
        const std::string_view key = w[0];
        if (key == "skeleton") {
            if (w.size() != 2 || w[1] != "1") {
                return error("only 'skeleton 1' is supported.");
            }
            m_versionSeen = true;
            return {};
        }
        if (!m_versionSeen) {
            return error("the definition must start with 'skeleton 1'.");
        }
        if (key == "segment") {
            return segment(w);
        }
        if (key == "joint") {
            return joint(w);
        }
        if (key == "angle") {
            return angle(w);
        }
        if (key == "width" || key == "height") {
            return dimension(w);
        }
        return error("unknown statement '" + std::string(key) +
                     "' (known: skeleton, segment, joint, angle, width, height).");
    }

    Result<void> segment(const std::vector<std::string_view>& w) {
        if (w.size() != 4) {
            return error("a segment line reads 'segment <name> <parent or -> <length/height>'.");
        }
        const std::optional<Segment> s = segmentFromName(w[1]);
        if (!s) {
            return error("unknown segment '" + std::string(w[1]) + "'.");
        }
        if (m_segmentSeen[index(*s)]) {
            return error("segment '" + std::string(w[1]) + "' appears twice.");
        }
        const std::optional<Segment> expectedParent = segmentInfo(*s).parent;
        const std::string expectedName =
            expectedParent ? std::string(segmentName(*expectedParent)) : std::string("-");
        if (w[2] != expectedName) {
            return error("the parent of '" + std::string(w[1]) + "' must be '" + expectedName +
                         "' (the body model's tree, §4.1, is fixed).");
        }
        const std::optional<double> ratio = number(w[3]);
        if (!ratio || *ratio <= 0.0 || *ratio > 1.0) {
            return error("the length of '" + std::string(w[1]) +
                         "' must be a fraction of the height between 0 and 1.");
        }
        m_def.segments[index(*s)] = {*s, expectedParent, *ratio};
        m_segmentSeen[index(*s)] = true;
        return {};
    }

    Result<void> joint(const std::vector<std::string_view>& w) {
        if (w.size() != 8) {
            return error(
                "a joint line reads 'joint <name> <parent> <child> <universal|hinge> <dof> "
                "<min_deg> <max_deg>'.");
        }
        const std::optional<Joint> j = jointFromName(w[1]);
        if (!j) {
            return error("unknown joint '" + std::string(w[1]) + "'.");
        }
        if (m_jointSeen[index(*j)]) {
            return error("joint '" + std::string(w[1]) + "' appears twice.");
        }
        const JointInfo& info = jointInfo(*j);
        if (w[2] != segmentName(info.parent) || w[3] != segmentName(info.child)) {
            return error("joint '" + std::string(w[1]) + "' connects '" +
                         std::string(segmentName(info.parent)) + "' to '" +
                         std::string(segmentName(info.child)) + "' in the body model.");
        }
        const std::string_view expectedType = info.type == JointType::Hinge ? "hinge" : "universal";
        const std::optional<double> dof = number(w[5]);
        if (w[4] != expectedType || !dof || *dof != info.degreesOfFreedom) {
            return error("joint '" + std::string(w[1]) + "' is a " + std::string(expectedType) +
                         " joint with " + std::to_string(info.degreesOfFreedom) +
                         " degrees of freedom (Table 1).");
        }
        const std::optional<double> lo = number(w[6]);
        const std::optional<double> hi = number(w[7]);
        if (!lo || !hi || *lo >= *hi || *lo < -360.0 || *hi > 360.0) {
            return error("the limits of '" + std::string(w[1]) +
                         "' must be two numbers of degrees, min < max.");
        }
        m_def.joints[index(*j)] = {*j,           info.parent,           info.child,
                                   info.type,    info.degreesOfFreedom, degToRad(*lo),
                                   degToRad(*hi)};
        m_jointSeen[index(*j)] = true;
        return {};
    }

    Result<void> angle(const std::vector<std::string_view>& w) {
        if (w.size() != 5) {
            return error("an angle line reads 'angle <name> <joint> <min_deg> <max_deg>'.");
        }
        const std::optional<AngleChannel> c = angleChannelFromName(w[1]);
        if (!c) {
            return error("unknown angle '" + std::string(w[1]) + "'.");
        }
        if (m_angleSeen[index(*c)]) {
            return error("angle '" + std::string(w[1]) + "' appears twice.");
        }
        if (w[2] != jointInfo(angleChannelInfo(*c).joint).name) {
            return error("angle '" + std::string(w[1]) + "' belongs to joint '" +
                         std::string(jointInfo(angleChannelInfo(*c).joint).name) + "'.");
        }
        const std::optional<double> lo = number(w[3]);
        const std::optional<double> hi = number(w[4]);
        if (!lo || !hi || *lo >= *hi) {
            return error("the limits of '" + std::string(w[1]) +
                         "' must be two numbers of degrees, min < max.");
        }
        const Result<AngleLimit> target = checkTargetRange(*c, degToRad(*lo), degToRad(*hi));
        if (!target) {
            return error(target.error().message);
        }
        m_def.angleLimits[index(*c)] = *target;
        m_angleSeen[index(*c)] = true;
        return {};
    }

    Result<void> dimension(const std::vector<std::string_view>& w) {
        const std::optional<double> ratio = w.size() == 3 ? number(w[2]) : std::nullopt;
        if (!ratio || *ratio <= 0.0 || *ratio > 1.0) {
            return error("a dimension line reads 'width hip|shoulder <fraction of height>' or "
                         "'height ankle <fraction of height>'.");
        }
        if (w[0] == "width" && w[1] == "hip") {
            m_def.hipWidthPerHeight = *ratio;
        } else if (w[0] == "width" && w[1] == "shoulder") {
            m_def.shoulderWidthPerHeight = *ratio;
        } else if (w[0] == "height" && w[1] == "ankle") {
            m_def.ankleHeightPerHeight = *ratio;
        } else {
            return error("unknown dimension '" + std::string(w[0]) + " " + std::string(w[1]) +
                         "' (known: width hip, width shoulder, height ankle).");
        }
        return {};
    }

    Result<SkeletonDefinition> finish() const {
        if (!m_versionSeen) {
            return fail("Skeleton definition: the text does not start with 'skeleton 1'.");
        }
        for (const SegmentInfo& info : segmentTable()) {
            if (!m_segmentSeen[index(info.segment)]) {
                return fail("Skeleton definition: segment '" + std::string(info.name) +
                            "' is missing.");
            }
        }
        for (const JointInfo& info : jointTable()) {
            if (!m_jointSeen[index(info.joint)]) {
                return fail("Skeleton definition: joint '" + std::string(info.name) +
                            "' is missing.");
            }
        }
        if (m_def.hipWidthPerHeight <= 0.0 || m_def.shoulderWidthPerHeight <= 0.0 ||
            m_def.ankleHeightPerHeight <= 0.0) {
            return fail("Skeleton definition: 'width hip', 'width shoulder' and 'height ankle' "
                        "are required.");
        }
        return m_def;
    }

    SkeletonDefinition m_def;
    std::size_t m_line = 0;
    bool m_versionSeen = false;
    std::array<bool, kSegmentCount> m_segmentSeen{};
    std::array<bool, kJointCount> m_jointSeen{};
    std::array<bool, kAngleChannelCount> m_angleSeen{};
};

} // namespace

std::string_view defaultSkeletonText() {
    return kDefaultSkeletonText;
}

const SkeletonDefinition& defaultSkeletonDefinition() {
    // The compiled-in text is checked by a test, so parsing it cannot fail.
    static const SkeletonDefinition kDefault = *parseSkeletonDefinition(kDefaultSkeletonText);
    return kDefault;
}

Result<SkeletonDefinition> parseSkeletonDefinition(std::string_view text) {
    return SkeletonParser().parse(text);
}

Result<SkeletonDefinition> loadSkeletonDefinitionFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return fail("Cannot open the skeleton definition '" + path + "'.");
    }
    std::ostringstream text;
    text << in.rdbuf();
    Result<SkeletonDefinition> def = parseSkeletonDefinition(text.str());
    if (!def) {
        return fail(path + ": " + def.error().message);
    }
    return def;
}

Result<BodyModel> SkeletonDefinition::bodyModel(double heightM) const {
    Result<BodyModel> body = BodyModel::fromHeight(heightM);
    if (!body) {
        return body;
    }
    for (const SkeletonSegment& s : segments) {
        if (Result<void> ok = body->setSegmentLengthM(s.segment, s.lengthPerHeight * heightM);
            !ok) {
            return tl::unexpected(ok.error());
        }
    }
    for (Result<void> ok : {body->setHipWidthM(hipWidthPerHeight * heightM),
                            body->setShoulderWidthM(shoulderWidthPerHeight * heightM),
                            body->setAnkleHeightM(ankleHeightPerHeight * heightM)}) {
        if (!ok) {
            return tl::unexpected(ok.error());
        }
    }
    return body;
}

} // namespace rehab::motion
