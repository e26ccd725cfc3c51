// C3D export (see the header; section and word numbers below are the C3D User Guide's).
#include "rehab/reporting/c3d_writer.h"

#include "rehab/motion/units.h"
#include "rehab/reporting/export_privacy.h"

#include <QtEndian>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace rehab::reporting {
namespace {

using motion::AngleChannel;
using motion::Joint;
using motion::Segment;

constexpr int kBlockBytes = 512;
constexpr char kKey = 0x50;          // the C3D key byte of the header and the parameter section
constexpr char kIntelProcessor = 84; // processor type 84: Intel (little-endian, IEEE floats)
constexpr float kScale = -1.0F;      // negative: the 3D data are floats
constexpr double kMillimetresPerMetre = 1000.0;

enum class ParamType : std::int8_t { Char = -1, Byte = 1, Int16 = 2, Float = 4 };

void appendInt16(QByteArray& out, std::int16_t value) {
    std::array<char, 2> bytes{};
    qToLittleEndian(value, bytes.data());
    out.append(bytes.data(), 2);
}

void appendFloat(QByteArray& out, float value) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    std::array<char, 4> bytes{};
    qToLittleEndian(bits, bytes.data());
    out.append(bytes.data(), 4);
}

/// The parameter section's groups and parameters (User Guide, "The parameter section").
class ParameterSection {
public:
    void addGroup(std::int8_t id, const char* name, const QString& description) {
        QByteArray item = header(-id, name);
        const QByteArray text = clippedLatin1(description);
        appendInt16(item, static_cast<std::int16_t>(2 + 1 + text.size()));
        item.append(static_cast<char>(text.size()));
        item.append(text);
        m_items.push_back(item);
    }

    void addInt16(std::int8_t group, const char* name, const std::vector<std::int16_t>& values,
                  const QString& description, bool scalar = true) {
        QByteArray data;
        for (std::int16_t v : values) {
            appendInt16(data, v);
        }
        add(group, name, ParamType::Int16,
            scalar ? std::vector<int>{} : std::vector<int>{static_cast<int>(values.size())}, data,
            description);
    }

    void addFloat(std::int8_t group, const char* name, float value, const QString& description) {
        QByteArray data;
        appendFloat(data, value);
        add(group, name, ParamType::Float, {}, data, description);
    }

    /// One string (dimension: its length).
    void addText(std::int8_t group, const char* name, const QString& value,
                 const QString& description) {
        const QByteArray text = clippedLatin1(value.isEmpty() ? QStringLiteral("-") : value);
        add(group, name, ParamType::Char, {static_cast<int>(text.size())}, text, description);
    }

    /// A list of strings padded with spaces to one width (dimensions: width, count).
    void addTexts(std::int8_t group, const char* name, const QStringList& values,
                  const QString& description) {
        qsizetype width = 1;
        for (const QString& v : values) {
            width = std::max(width, clippedLatin1(v).size());
        }
        QByteArray data;
        for (const QString& v : values) {
            data.append(clippedLatin1(v).leftJustified(width, ' '));
        }
        add(group, name, ParamType::Char,
            {static_cast<int>(width), static_cast<int>(values.size())}, data, description);
    }

    /// The section: its 4-byte header and every item, padded to whole blocks.
    QByteArray bytes() const {
        QByteArray body;
        for (std::size_t i = 0; i < m_items.size(); ++i) {
            QByteArray item = m_items[i];
            if (i + 1 == m_items.size()) {
                // The last item's pointer is 0: the end of the parameters.
                const qsizetype at = 2 + std::abs(static_cast<int>(item[0]));
                item[at] = 0;
                item[at + 1] = 0;
            }
            body.append(item);
        }
        const qsizetype total = 4 + body.size();
        const qsizetype blocks = (total + kBlockBytes - 1) / kBlockBytes;
        QByteArray section;
        section.append(char{1}); // reserved, 1 by convention
        section.append(kKey);
        section.append(static_cast<char>(blocks));
        section.append(kIntelProcessor);
        section.append(body);
        section.append(QByteArray(blocks * kBlockBytes - section.size(), '\0'));
        return section;
    }

    /// The number of 512-byte blocks bytes() takes.
    int blockCount() const {
        qsizetype total = 4;
        for (const QByteArray& item : m_items) {
            total += item.size();
        }
        return static_cast<int>((total + kBlockBytes - 1) / kBlockBytes);
    }

private:
    static QByteArray clippedLatin1(const QString& text) {
        // C3D text is ASCII; anything else becomes '?' rather than bytes a reader misreads.
        QByteArray out = text.toLatin1();
        for (char& c : out) {
            if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) {
                c = '?';
            }
        }
        return out.left(127);
    }

    static QByteArray header(std::int8_t id, const char* name) {
        QByteArray item;
        const QByteArray upper = QByteArray(name).toUpper();
        item.append(static_cast<char>(upper.size()));
        item.append(static_cast<char>(id));
        item.append(upper);
        return item;
    }

    void add(std::int8_t group, const char* name, ParamType type, const std::vector<int>& dims,
             const QByteArray& data, const QString& description) {
        QByteArray item = header(group, name);
        const QByteArray text = clippedLatin1(description);
        const qsizetype afterPointer =
            1 + 1 + static_cast<qsizetype>(dims.size()) + data.size() + 1 + text.size();
        appendInt16(item, static_cast<std::int16_t>(2 + afterPointer));
        item.append(static_cast<char>(type));
        item.append(static_cast<char>(dims.size()));
        for (int d : dims) {
            item.append(static_cast<char>(static_cast<unsigned char>(d)));
        }
        item.append(data);
        item.append(static_cast<char>(text.size()));
        item.append(text);
        m_items.push_back(item);
    }

    std::vector<QByteArray> m_items;
};

constexpr std::int8_t kPointGroup = 1;
constexpr std::int8_t kAnalogGroup = 2;
constexpr std::int8_t kTrialGroup = 3;
constexpr std::int8_t kSubjectsGroup = 4;
constexpr std::int8_t kManufacturerGroup = 5;
constexpr std::int8_t kSessionGroup = 6;

bool jointMeasured(const MotionExport& motion, Joint joint) {
    const motion::JointInfo& info = motion::jointInfo(joint);
    return motion.segmentMeasured[motion::index(info.parent)] &&
           motion.segmentMeasured[motion::index(info.child)];
}

} // namespace

const std::vector<C3dAnglePoint>& c3dAnglePoints() {
    static const std::vector<C3dAnglePoint> points = {
        {"SpineAngles", Joint::Spine, AngleChannel::SpineFlexion, AngleChannel::SpineLateralBending,
         AngleChannel::SpineAxialRotation},
        {"NeckAngles", Joint::Cervical, AngleChannel::NeckFlexion, AngleChannel::NeckLateralBending,
         AngleChannel::NeckAxialRotation},
        {"LShoulderAngles", Joint::ShoulderL, AngleChannel::ShoulderLFlexion,
         AngleChannel::ShoulderLAbduction, AngleChannel::ShoulderLInternalRotation},
        {"RShoulderAngles", Joint::ShoulderR, AngleChannel::ShoulderRFlexion,
         AngleChannel::ShoulderRAbduction, AngleChannel::ShoulderRInternalRotation},
        {"LElbowAngles", Joint::ElbowL, AngleChannel::ElbowLFlexion, std::nullopt, std::nullopt},
        {"RElbowAngles", Joint::ElbowR, AngleChannel::ElbowRFlexion, std::nullopt, std::nullopt},
        {"LWristAngles", Joint::WristL, AngleChannel::WristLFlexion, std::nullopt, std::nullopt},
        {"RWristAngles", Joint::WristR, AngleChannel::WristRFlexion, std::nullopt, std::nullopt},
        {"LHipAngles", Joint::HipL, AngleChannel::HipLFlexion, AngleChannel::HipLAbduction,
         AngleChannel::HipLInternalRotation},
        {"RHipAngles", Joint::HipR, AngleChannel::HipRFlexion, AngleChannel::HipRAbduction,
         AngleChannel::HipRInternalRotation},
        {"LKneeAngles", Joint::KneeL, AngleChannel::KneeLFlexion, std::nullopt, std::nullopt},
        {"RKneeAngles", Joint::KneeR, AngleChannel::KneeRFlexion, std::nullopt, std::nullopt},
        {"LAnkleAngles", Joint::AnkleL, AngleChannel::AnkleLDorsiflexion, std::nullopt,
         std::nullopt},
        {"RAnkleAngles", Joint::AnkleR, AngleChannel::AnkleRDorsiflexion, std::nullopt,
         std::nullopt},
    };
    return points;
}

const char* c3dOriginLabel(Segment segment) {
    switch (segment) {
    case Segment::Pelvis:
        return "MidHip";
    case Segment::Thorax:
        return "SpineJC";
    case Segment::Neck:
        return "NeckJC";
    case Segment::Head:
        return "HeadBase";
    case Segment::UpperArmL:
        return "LShoulderJC";
    case Segment::UpperArmR:
        return "RShoulderJC";
    case Segment::ForearmL:
        return "LElbowJC";
    case Segment::ForearmR:
        return "RElbowJC";
    case Segment::HandL:
        return "LWristJC";
    case Segment::HandR:
        return "RWristJC";
    case Segment::ThighL:
        return "LHipJC";
    case Segment::ThighR:
        return "RHipJC";
    case Segment::ShankL:
        return "LKneeJC";
    case Segment::ShankR:
        return "RKneeJC";
    case Segment::FootL:
        return "LAnkleJC";
    case Segment::FootR:
        return "RAnkleJC";
    }
    return "";
}

const char* c3dEndLabel(Segment segment) {
    switch (segment) {
    case Segment::Head:
        return "HeadTop";
    case Segment::HandL:
        return "LHandEnd";
    case Segment::HandR:
        return "RHandEnd";
    case Segment::FootL:
        return "LToe";
    case Segment::FootR:
        return "RToe";
    default:
        return "";
    }
}

Result<QByteArray> writeC3d(const MotionExport& motion) {
    if (motion.frames.empty()) {
        return fail(ErrorCode::InvalidInput,
                    REHAB_TR_NOOP("rehab::reporting", "The session has no frames to write."));
    }
    const auto frameCount = static_cast<std::int64_t>(motion.frames.size());
    if (frameCount > std::numeric_limits<std::int32_t>::max()) {
        return fail(
            ErrorCode::Unsupported,
            REHAB_TR_NOOP("rehab::reporting", "The session has too many frames for a C3D file."));
    }

    // The points: joint centres and ends first, then the measured joints' angles.
    struct PointSource {
        QString label;
        QString description;
        std::optional<Segment> origin; // a segment's origin
        std::optional<Segment> end;    // a segment's distal end
        const C3dAnglePoint* angle = nullptr;
    };
    std::vector<PointSource> sources;
    for (const motion::SegmentInfo& info : motion::segmentTable()) {
        const bool measured = motion.segmentMeasured[motion::index(info.segment)];
        const QString how = measured ? QStringLiteral("measured")
                                     : QStringLiteral("no node: moves "
                                                      "with its parent");
        sources.push_back({QString::fromLatin1(c3dOriginLabel(info.segment)),
                           QStringLiteral("origin of %1 (%2)")
                               .arg(QString::fromLatin1(info.name.data(),
                                                        static_cast<qsizetype>(info.name.size())),
                                    how),
                           info.segment, std::nullopt, nullptr});
    }
    for (const motion::SegmentInfo& info : motion::segmentTable()) {
        if (*c3dEndLabel(info.segment) != '\0') {
            sources.push_back({QString::fromLatin1(c3dEndLabel(info.segment)),
                               QStringLiteral("distal end of %1")
                                   .arg(QString::fromLatin1(
                                       info.name.data(), static_cast<qsizetype>(info.name.size()))),
                               std::nullopt, info.segment, nullptr});
        }
    }
    QStringList angleLabels;
    for (const C3dAnglePoint& point : c3dAnglePoints()) {
        if (!jointMeasured(motion, point.joint)) {
            continue;
        }
        const auto channelName = [](const std::optional<AngleChannel>& c) {
            if (!c) {
                return QStringLiteral("0");
            }
            const std::string_view name = motion::angleChannelInfo(*c).name;
            return QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size()));
        };
        sources.push_back(
            {QString::fromLatin1(point.label),
             QStringLiteral("deg: X %1, Y %2, Z %3")
                 .arg(channelName(point.x), channelName(point.y), channelName(point.z)),
             std::nullopt, std::nullopt, &point});
        angleLabels << QString::fromLatin1(point.label);
    }
    const auto pointCount = static_cast<std::int16_t>(sources.size());

    const ExportMetadata& meta = motion.metadata;
    ParameterSection params;
    // The data start depends on the parameter section's size, which does not depend on the value:
    // build once with a placeholder to count blocks, then for real.
    const auto build = [&](std::int16_t dataStartBlock) {
        ParameterSection p;
        p.addGroup(kPointGroup, "POINT", QStringLiteral("3D point data"));
        p.addInt16(kPointGroup, "USED", {pointCount}, QStringLiteral("number of points"));
        p.addFloat(kPointGroup, "SCALE", kScale, QStringLiteral("negative: float data"));
        p.addFloat(kPointGroup, "RATE", static_cast<float>(motion.frameRateHz),
                   QStringLiteral("frames per second"));
        p.addInt16(kPointGroup, "DATA_START", {dataStartBlock},
                   QStringLiteral("first block of the data"));
        if (frameCount <= 65535) {
            p.addInt16(kPointGroup, "FRAMES",
                       {static_cast<std::int16_t>(static_cast<std::uint16_t>(frameCount))},
                       QStringLiteral("number of frames (unsigned)"));
        } else {
            p.addFloat(kPointGroup, "FRAMES", static_cast<float>(frameCount),
                       QStringLiteral("number of frames (float: more than 65535)"));
        }
        p.addText(kPointGroup, "UNITS", QStringLiteral("mm"), QStringLiteral("point units"));
        QStringList labels;
        QStringList descriptions;
        for (const PointSource& s : sources) {
            labels << s.label;
            descriptions << s.description;
        }
        p.addTexts(kPointGroup, "LABELS", labels, QStringLiteral("point labels"));
        p.addTexts(kPointGroup, "DESCRIPTIONS", descriptions, QStringLiteral("point descriptions"));
        if (!angleLabels.isEmpty()) {
            p.addTexts(kPointGroup, "ANGLES", angleLabels,
                       QStringLiteral("points that are joint angles"));
        }
        p.addText(kPointGroup, "ANGLE_UNITS", QStringLiteral("deg"),
                  QStringLiteral("units of the angle points"));
        p.addText(kPointGroup, "X_SCREEN", QStringLiteral("+X"), QStringLiteral("X east"));
        p.addText(kPointGroup, "Y_SCREEN", QStringLiteral("+Z"), QStringLiteral("Z up"));

        p.addGroup(kAnalogGroup, "ANALOG", QStringLiteral("analog data (none)"));
        p.addInt16(kAnalogGroup, "USED", {0}, QStringLiteral("number of analog channels"));
        p.addFloat(kAnalogGroup, "RATE", static_cast<float>(motion.frameRateHz),
                   QStringLiteral("analog rate"));

        p.addGroup(kTrialGroup, "TRIAL", QStringLiteral("trial"));
        p.addInt16(kTrialGroup, "ACTUAL_START_FIELD", {1, 0},
                   QStringLiteral("first frame, 32 bits as two words"), false);
        p.addInt16(kTrialGroup, "ACTUAL_END_FIELD",
                   {static_cast<std::int16_t>(static_cast<std::uint16_t>(frameCount & 0xFFFF)),
                    static_cast<std::int16_t>(static_cast<std::uint16_t>(frameCount >> 16))},
                   QStringLiteral("last frame, 32 bits as two words"), false);
        p.addFloat(kTrialGroup, "CAMERA_RATE", static_cast<float>(motion.frameRateHz),
                   QStringLiteral("frames per second"));

        p.addGroup(kSubjectsGroup, "SUBJECTS", QStringLiteral("subjects"));
        p.addInt16(kSubjectsGroup, "USED", {1}, QStringLiteral("number of subjects"));
        p.addTexts(kSubjectsGroup, "NAMES", {meta.patientClinicId},
                   meta.pseudonymised ? QStringLiteral("a random pseudonym of this export")
                                      : QStringLiteral("the clinic identifier of the patient"));

        p.addGroup(kManufacturerGroup, "MANUFACTURER", QStringLiteral("software"));
        p.addText(kManufacturerGroup, "COMPANY", QStringLiteral("RehabMotion"),
                  QStringLiteral("company"));
        p.addText(kManufacturerGroup, "SOFTWARE", QStringLiteral("RehabMotion"),
                  QStringLiteral("software"));
        p.addText(kManufacturerGroup, "VERSION_LABEL", meta.softwareVersion,
                  QStringLiteral("software version"));

        p.addGroup(kSessionGroup, "SESSION", QStringLiteral("RehabMotion session"));
        // Pseudonymised: no session id (it links back to the clinic's database), the year only,
        // no free text.
        if (!meta.pseudonymised) {
            p.addText(kSessionGroup, "ID", QString::number(meta.sessionId),
                      QStringLiteral("session id"));
        }
        p.addText(kSessionGroup, "DATE", sessionStartText(meta),
                  meta.pseudonymised ? QStringLiteral("year of the session (pseudonymised)")
                                     : QStringLiteral("start of the session, UTC"));
        p.addText(kSessionGroup, "KIND", meta.sessionKind, QStringLiteral("session kind"));
        if (!meta.pseudonymised) {
            p.addText(kSessionGroup, "EXERCISE", meta.exercise, QStringLiteral("exercise"));
        }
        p.addInt16(kSessionGroup, "SIMULATED", {static_cast<std::int16_t>(meta.simulated ? 1 : 0)},
                   QStringLiteral("1: simulated data, not a measurement"));
        p.addText(kSessionGroup, "DATA",
                  meta.simulated ? QStringLiteral("SIMULATED") : QStringLiteral("measured"),
                  QStringLiteral("where the data came from"));
        p.addText(kSessionGroup, "PATIENT", meta.patientClinicId,
                  meta.pseudonymised ? QStringLiteral("pseudonym of this export")
                                     : QStringLiteral("clinic identifier"));
        p.addText(kSessionGroup, "PRIVACY",
                  meta.pseudonymised ? QStringLiteral("pseudonymised")
                                     : QStringLiteral("identified"),
                  QStringLiteral("pseudonymised: a random pseudonym, no name, no date of birth, "
                                 "the year only"));
        if (!meta.pseudonymised) {
            p.addText(kSessionGroup, "NAME", meta.patientName, QStringLiteral("patient name"));
            if (meta.birthDate.isValid()) {
                p.addText(kSessionGroup, "BIRTH_DATE", meta.birthDate.toString(Qt::ISODate),
                          QStringLiteral("date of birth"));
            }
        }
        return p;
    };
    const int parameterBlocks = build(0).blockCount();
    const auto dataStartBlock = static_cast<std::int16_t>(2 + parameterBlocks);
    params = build(dataStartBlock);

    // Header block (User Guide, "The header section"), 256 16-bit words.
    QByteArray header;
    header.append(char{2});          // word 1: the parameter section starts in block 2 ...
    header.append(kKey);             // ... and the key
    appendInt16(header, pointCount); // word 2
    appendInt16(header, 0);          // word 3: analog/frame
    appendInt16(header, 1);          // word 4: first frame
    appendInt16(header, static_cast<std::int16_t>(static_cast<std::uint16_t>(
                            std::min<std::int64_t>(frameCount, 65535)))); // word 5: last frame
    appendInt16(header, 0);              // word 6: maximum interpolation gap
    appendFloat(header, kScale);         // words 7-8
    appendInt16(header, dataStartBlock); // word 9
    appendInt16(header, 0);              // word 10: analog samples per frame
    appendFloat(header, static_cast<float>(motion.frameRateHz)); // words 11-12
    header.append(QByteArray(2 * (149 - 12), '\0'));             // words 13-149: reserved
    appendInt16(header, 12345); // word 150: 4-character event labels are supported
    header.append(QByteArray(kBlockBytes - header.size(), '\0')); // no events

    QByteArray file = header;
    file.append(params.bytes());
    Q_ASSERT(file.size() == static_cast<qsizetype>(dataStartBlock - 1) * kBlockBytes);

    QByteArray data;
    data.reserve(static_cast<qsizetype>(frameCount) * pointCount * 16);
    for (const BodyFrame& frame : motion.frames) {
        for (const PointSource& s : sources) {
            Eigen::Vector3d value = Eigen::Vector3d::Zero();
            bool valid = true;
            if (s.origin) {
                value = frame.points.originM[motion::index(*s.origin)] * kMillimetresPerMetre;
            } else if (s.end) {
                value = frame.points.distalEndM[motion::index(*s.end)] * kMillimetresPerMetre;
            } else if (s.angle != nullptr) {
                const auto component = [&](const std::optional<AngleChannel>& c) {
                    if (!c) {
                        return 0.0;
                    }
                    const double rad = frame.anglesRad[motion::index(*c)];
                    if (!std::isfinite(rad)) {
                        valid = false;
                        return 0.0;
                    }
                    return motion::radToDeg(rad);
                };
                value = {component(s.angle->x), component(s.angle->y), component(s.angle->z)};
            }
            if (!value.allFinite()) {
                valid = false;
                value.setZero();
            }
            appendFloat(data, static_cast<float>(value.x()));
            appendFloat(data, static_cast<float>(value.y()));
            appendFloat(data, static_cast<float>(value.z()));
            // Fourth word: camera mask and residual; -1 marks the point invalid in this frame,
            // 0 a computed (model) point.
            appendFloat(data, valid ? 0.0F : -1.0F);
        }
    }
    file.append(data);
    const qsizetype padding = (kBlockBytes - file.size() % kBlockBytes) % kBlockBytes;
    file.append(QByteArray(padding, '\0'));
    return file;
}

} // namespace rehab::reporting
