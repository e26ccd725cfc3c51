// Reader and writer of the raw recording CSV format (docs/formats.md).
#include "rehab/motion/raw_recording.h"

#include "rehab/motion/input_limits.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <istream>
#include <limits>
#include <ostream>
#include <string_view>
#include <system_error>
#include <unordered_map>

namespace rehab::motion {
namespace {

constexpr std::array<std::string_view, 11> kColumnNames{"time_s", "node",  "gyr_x", "gyr_y",
                                                        "gyr_z",  "acc_x", "acc_y", "acc_z",
                                                        "mag_x",  "mag_y", "mag_z"};
constexpr std::size_t kColumnCount = kColumnNames.size();

std::string_view trim(std::string_view s) {
    const auto isSpace = [](char c) {
        return c == ' ' || c == '\t' || c == '\r' || c == '\n';
    };
    while (!s.empty() && isSpace(s.front())) {
        s.remove_prefix(1);
    }
    while (!s.empty() && isSpace(s.back())) {
        s.remove_suffix(1);
    }
    return s;
}

std::vector<std::string_view> splitWords(std::string_view s) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) {
            ++i;
        }
        const std::size_t start = i;
        while (i < s.size() && s[i] != ' ' && s[i] != '\t') {
            ++i;
        }
        if (i > start) {
            words.push_back(s.substr(start, i - start));
        }
    }
    return words;
}

/// A finite decimal number filling the whole field.
std::optional<double> parseDouble(std::string_view s) {
    s = trim(s);
    if (s.empty()) {
        return std::nullopt;
    }
    if (s.front() == '+') {
        s.remove_prefix(1);
    }
    double value = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

std::optional<long long> parseInteger(std::string_view s) {
    s = trim(s);
    long long value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size()) {
        return std::nullopt;
    }
    return value;
}

std::string atLine(std::size_t lineNumber) {
    return "Line " + std::to_string(lineNumber) + ": ";
}

std::string quoted(std::string_view s) {
    constexpr std::size_t kMaxShown = 40;
    std::string shown(s.substr(0, kMaxShown));
    if (s.size() > kMaxShown) {
        shown += "...";
    }
    return "'" + shown + "'";
}

/// The child segment of a hinge_axis phase's joint (knees and elbows only).
std::optional<Segment> hingeAxisChild(std::string_view jointName) {
    for (const JointInfo& info : jointTable()) {
        const bool estimable = info.joint == Joint::KneeL || info.joint == Joint::KneeR ||
                               info.joint == Joint::ElbowL || info.joint == Joint::ElbowR;
        if (estimable && info.name == jointName) {
            return info.child;
        }
    }
    return std::nullopt;
}

std::string segmentNameList() {
    std::string names;
    for (const SegmentInfo& info : segmentTable()) {
        if (!names.empty()) {
            names += ", ";
        }
        names += info.name;
    }
    return names;
}

class RawCsvParser {
public:
    Result<RawRecording> parse(std::istream& in) {
        // istream::getline into a bounded buffer: a line longer than the limit is refused
        // without reading it into memory first.
        std::vector<char> buffer(limits::kMaxLineBytes + 1);
        std::uint64_t bytesRead = 0;
        while (true) {
            in.getline(buffer.data(), static_cast<std::streamsize>(buffer.size()));
            const auto extracted = static_cast<std::size_t>(in.gcount());
            if (extracted == 0 && in.eof()) {
                break;
            }
            ++m_lineNumber;
            if (in.fail() && !in.eof()) {
                if (in.bad()) {
                    break;
                }
                return fail(atLine(m_lineNumber) + "the line is longer than " +
                            std::to_string(limits::kMaxLineBytes) +
                            " bytes; a raw recording's lines are about 100 bytes.");
            }
            bytesRead += extracted;
            if (bytesRead > limits::kMaxFileBytes) {
                return fail(atLine(m_lineNumber) + "the recording is larger than " +
                            std::to_string(limits::kMaxFileBytes >> 20) +
                            " MiB, the largest this program reads.");
            }
            // gcount() counts the newline when one ended the line (not at the end of the file);
            // a NUL byte stays part of the line, and the line is refused as before.
            const std::size_t length = extracted - (in.eof() ? 0 : 1);
            const std::string_view text = trim(std::string_view(buffer.data(), length));
            if (text.empty()) {
                continue;
            }
            Result<void> handled = text.front() == '#' ? headerLine(text)
                                   : m_columns         ? sampleRow(text)
                                                       : columnLine(text);
            if (!handled) {
                return tl::unexpected(handled.error());
            }
            if (in.eof()) {
                break;
            }
        }
        if (in.bad()) {
            return fail("The raw recording could not be read to its end (read error after line " +
                        std::to_string(m_lineNumber) + ").");
        }
        if (Result<void> done = finish(); !done) {
            return tl::unexpected(done.error());
        }
        return std::move(m_recording);
    }

private:
    Result<void> headerLine(std::string_view text) {
        const std::vector<std::string_view> words = splitWords(trim(text.substr(1)));
        if (words.empty()) {
            return {};
        }
        const std::string_view key = words[0];
        if (key == "rehabmotion-raw") {
            return versionLine(words);
        }
        const bool known = key == "rate_hz" || key == "node" || key == "phase" || key == "mounting";
        if (known && !m_versionSeen) {
            return fail(atLine(m_lineNumber) +
                        "this is not a RehabMotion raw recording: it must start with the line "
                        "'# rehabmotion-raw 1'.");
        }
        if (key == "rate_hz") {
            return rateLine(words);
        }
        if (key == "node") {
            return nodeLine(words);
        }
        if (key == "phase") {
            return phaseLine(words);
        }
        if (key == "mounting" && words.size() == 2 && words[1] == "identity") {
            m_recording.mountingIdentity = true;
            return {};
        }
        m_recording.otherHeaderLines.emplace_back(trim(text));
        return {};
    }

    Result<void> versionLine(const std::vector<std::string_view>& words) {
        if (m_versionSeen) {
            return fail(atLine(m_lineNumber) + "a second '# rehabmotion-raw' line.");
        }
        const std::optional<long long> version =
            words.size() == 2 ? parseInteger(words[1]) : std::nullopt;
        if (!version) {
            return fail(atLine(m_lineNumber) + "the version line must read '# rehabmotion-raw 1'.");
        }
        if (*version != kRawFormatVersion) {
            return fail(atLine(m_lineNumber) + "raw format version " + std::to_string(*version) +
                        " is not supported (this program reads version 1).");
        }
        m_versionSeen = true;
        return {};
    }

    Result<void> rateLine(const std::vector<std::string_view>& words) {
        if (m_rateSeen) {
            return fail(atLine(m_lineNumber) + "a second '# rate_hz' line.");
        }
        const std::optional<double> rate = words.size() == 2 ? parseDouble(words[1]) : std::nullopt;
        if (!rate || *rate <= 0.0) {
            return fail(atLine(m_lineNumber) +
                        "the sampling rate must be a positive number: '# rate_hz <R>' (e.g. "
                        "'# rate_hz 100').");
        }
        if (const auto implausible = limits::checkSampleRate(*rate)) {
            return fail(atLine(m_lineNumber) + *implausible);
        }
        m_recording.sampleRateHz = *rate;
        m_rateSeen = true;
        return {};
    }

    Result<void> nodeLine(const std::vector<std::string_view>& words) {
        if (words.size() != 4 || words[2] != "segment") {
            return fail(atLine(m_lineNumber) +
                        "a node line must read '# node <id> segment <segment_name>'.");
        }
        const std::optional<long long> id = parseInteger(words[1]);
        if (!id || *id < 0 || *id > std::numeric_limits<NodeId>::max()) {
            return fail(atLine(m_lineNumber) + "the node id " + quoted(words[1]) +
                        " is not a whole number between 0 and 65535.");
        }
        const std::optional<Segment> segment = segmentFromName(words[3]);
        if (!segment) {
            return fail(atLine(m_lineNumber) + "unknown segment " + quoted(words[3]) +
                        " (known segments: " + segmentNameList() + ").");
        }
        const auto nodeId = static_cast<NodeId>(*id);
        if (m_recording.nodes.size() == limits::kMaxNodes) {
            return fail(atLine(m_lineNumber) + "more than " + std::to_string(limits::kMaxNodes) +
                        " nodes; a suit has at most " + std::to_string(limits::kMaxNodes) + ".");
        }
        if (m_nodeIndex.contains(nodeId)) {
            return fail(atLine(m_lineNumber) + "node " + std::to_string(nodeId) +
                        " is declared twice.");
        }
        m_nodeIndex.emplace(nodeId, m_recording.nodes.size());
        m_recording.nodes.push_back(RawNode{nodeId, *segment});
        m_sampleCount.push_back(0);
        m_lastTimeS.push_back(-std::numeric_limits<double>::infinity());
        return {};
    }

    Result<void> phaseLine(const std::vector<std::string_view>& words) {
        const std::string usage =
            "a phase line must read '# phase <t0_s> <t1_s> npose', '# phase <t0_s> <t1_s> walk', "
            "'# phase <t0_s> <t1_s> functional <segment_name>' or '# phase <t0_s> <t1_s> "
            "hinge_axis <knee_l|knee_r|elbow_l|elbow_r>'.";
        if (words.size() < 4) {
            return fail(atLine(m_lineNumber) + usage);
        }
        const std::optional<double> t0 = parseDouble(words[1]);
        const std::optional<double> t1 = parseDouble(words[2]);
        if (!t0 || !t1) {
            return fail(atLine(m_lineNumber) + "the phase times " + quoted(words[1]) + " and " +
                        quoted(words[2]) + " must be numbers in seconds; " + usage);
        }
        for (const double t : {*t0, *t1}) {
            if (const auto implausible = limits::checkTime(t)) {
                return fail(atLine(m_lineNumber) + "in a phase line, " + *implausible);
            }
        }
        if (*t1 <= *t0) {
            return fail(atLine(m_lineNumber) + "the phase ends (" + std::string(words[2]) +
                        " s) before it starts (" + std::string(words[1]) +
                        " s): t1 must be greater than t0.");
        }
        RawPhase phase{*t0, *t1, RawPhaseKind::NPose, std::nullopt};
        if (words[3] == "npose" && words.size() == 4) {
            phase.kind = RawPhaseKind::NPose;
        } else if (words[3] == "functional" && words.size() == 5) {
            const std::optional<Segment> segment = segmentFromName(words[4]);
            if (!segment) {
                return fail(atLine(m_lineNumber) + "unknown segment " + quoted(words[4]) +
                            " in a functional phase (known segments: " + segmentNameList() + ").");
            }
            phase.kind = RawPhaseKind::Functional;
            phase.segment = segment;
        } else if (words[3] == "walk" && words.size() == 4) {
            phase.kind = RawPhaseKind::Walk;
        } else if (words[3] == "hinge_axis" && words.size() == 5) {
            phase.segment = hingeAxisChild(words[4]);
            if (!phase.segment) {
                return fail(atLine(m_lineNumber) + "unknown joint " + quoted(words[4]) +
                            " in a hinge_axis phase (known: knee_l, knee_r, elbow_l, elbow_r).");
            }
            phase.kind = RawPhaseKind::HingeAxis;
        } else {
            return fail(atLine(m_lineNumber) + "unknown phase " + quoted(words[3]) + "; " + usage);
        }
        m_recording.phases.push_back(phase);
        m_phaseLines.push_back(m_lineNumber);
        return {};
    }

    Result<void> columnLine(std::string_view text) {
        if (!m_versionSeen) {
            return fail(atLine(m_lineNumber) +
                        "this is not a RehabMotion raw recording: the first line must be "
                        "'# rehabmotion-raw 1'.");
        }
        std::vector<std::string_view> names;
        std::size_t start = 0;
        while (true) {
            const std::size_t comma = text.find(',', start);
            names.push_back(
                trim(text.substr(start, comma == std::string_view::npos ? comma : comma - start)));
            if (comma == std::string_view::npos) {
                break;
            }
            start = comma + 1;
        }
        std::array<std::size_t, kColumnCount> position{};
        for (std::size_t c = 0; c < kColumnCount; ++c) {
            const auto found = std::find(names.begin(), names.end(), kColumnNames[c]);
            if (found == names.end()) {
                return fail(atLine(m_lineNumber) + "the column line has no '" +
                            std::string(kColumnNames[c]) +
                            "' column; it must read "
                            "'time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z'.");
            }
            if (std::find(found + 1, names.end(), kColumnNames[c]) != names.end()) {
                return fail(atLine(m_lineNumber) + "the column '" + std::string(kColumnNames[c]) +
                            "' appears twice.");
            }
            position[c] = static_cast<std::size_t>(found - names.begin());
        }
        m_columns = position;
        m_fieldCount = names.size();
        m_fields.resize(m_fieldCount);
        return {};
    }

    Result<void> sampleRow(std::string_view text) {
        std::size_t count = 0;
        std::size_t start = 0;
        while (true) {
            const std::size_t comma = text.find(',', start);
            if (count == m_fieldCount) {
                return fail(atLine(m_lineNumber) + "more fields than the " +
                            std::to_string(m_fieldCount) + " columns of the column line.");
            }
            m_fields[count++] =
                text.substr(start, comma == std::string_view::npos ? comma : comma - start);
            if (comma == std::string_view::npos) {
                break;
            }
            start = comma + 1;
        }
        if (count != m_fieldCount) {
            return fail(atLine(m_lineNumber) + "only " + std::to_string(count) + " fields, " +
                        std::to_string(m_fieldCount) + " columns expected (time_s, node, three " +
                        "gyroscope, three accelerometer and three magnetometer values).");
        }
        const std::array<std::size_t, kColumnCount>& col = *m_columns;
        std::array<double, kColumnCount> value{};
        for (std::size_t c = 0; c < kColumnCount; ++c) {
            if (c == 1) {
                continue;
            }
            const std::optional<double> v = parseDouble(m_fields[col[c]]);
            if (!v) {
                return fail(atLine(m_lineNumber) + "column " + std::string(kColumnNames[c]) +
                            " holds " + quoted(trim(m_fields[col[c]])) +
                            ", which is not a finite number.");
            }
            value[c] = *v;
        }
        const std::optional<long long> id = parseInteger(m_fields[col[1]]);
        const auto known = id ? m_nodeIndex.find(static_cast<NodeId>(std::clamp<long long>(
                                    *id, 0, std::numeric_limits<NodeId>::max())))
                              : m_nodeIndex.end();
        if (!id || *id < 0 || *id > std::numeric_limits<NodeId>::max() ||
            known == m_nodeIndex.end()) {
            return fail(atLine(m_lineNumber) + "unknown node " + quoted(trim(m_fields[col[1]])) +
                        ": every node needs a '# node <id> segment <segment_name>' line in the "
                        "header.");
        }
        const std::size_t nodeIndex = known->second;
        const double timeS = value[0];
        if (timeS < m_lastRowTimeS) {
            return fail(atLine(m_lineNumber) + "time " + std::string(trim(m_fields[col[0]])) +
                        " s is earlier than the row before it; rows must be in time order.");
        }
        if (timeS <= m_lastTimeS[nodeIndex]) {
            return fail(atLine(m_lineNumber) + "node " + std::to_string(*id) +
                        " has two samples at time " + std::string(trim(m_fields[col[0]])) + " s.");
        }
        NodeSample row;
        row.nodeId = static_cast<NodeId>(*id);
        row.sample.timeS = timeS;
        row.sample.gyrRadPerS = {value[2], value[3], value[4]};
        row.sample.accMPerS2 = {value[5], value[6], value[7]};
        row.sample.magMicroT = {value[8], value[9], value[10]};
        if (const auto implausible = limits::checkSampleValues(row.sample)) {
            return fail(atLine(m_lineNumber) + *implausible);
        }
        if (!m_recording.samples.empty() &&
            timeS - m_recording.samples.front().sample.timeS > limits::kMaxDurationS) {
            return fail(atLine(m_lineNumber) + "time " + std::string(trim(m_fields[col[0]])) +
                        " s lies more than 24 hours after the first sample; a recording spans "
                        "at most a day.");
        }
        m_lastRowTimeS = timeS;
        m_lastTimeS[nodeIndex] = timeS;
        ++m_sampleCount[nodeIndex];
        m_recording.samples.push_back(row);
        return {};
    }

    Result<void> finish() {
        if (!m_versionSeen) {
            return fail("This is not a RehabMotion raw recording: the first line must be "
                        "'# rehabmotion-raw 1'.");
        }
        if (!m_rateSeen) {
            return fail("The header has no '# rate_hz <R>' line giving the sampling rate.");
        }
        if (m_recording.nodes.empty()) {
            return fail("The header declares no node ('# node <id> segment <segment_name>').");
        }
        if (!m_columns) {
            return fail("The recording has no column line "
                        "'time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z'.");
        }
        for (std::size_t n = 0; n < m_recording.nodes.size(); ++n) {
            if (m_sampleCount[n] == 0) {
                return fail("Node " + std::to_string(m_recording.nodes[n].id) + " (" +
                            std::string(segmentName(m_recording.nodes[n].segment)) +
                            ") is declared in the header but has no samples.");
            }
        }
        // A phase may reach one sample period past the first or last sample: its edges are
        // times (a phase may end where the recording's last sample period ends), the samples are
        // instants.
        const double slackS = 1.0 / m_recording.sampleRateHz + 1e-9;
        const double startS = m_recording.startTimeS();
        const double endS = m_recording.endTimeS();
        for (std::size_t p = 0; p < m_recording.phases.size(); ++p) {
            const RawPhase& phase = m_recording.phases[p];
            if (phase.t0S < startS - slackS || phase.t1S > endS + slackS) {
                return fail(atLine(m_phaseLines[p]) + "the phase " + formatTime(phase.t0S) + "-" +
                            formatTime(phase.t1S) + " s lies outside the recording, which runs " +
                            formatTime(startS) + "-" + formatTime(endS) + " s.");
            }
            if (phase.segment && !m_recording.nodeOnSegment(*phase.segment)) {
                return fail(atLine(m_phaseLines[p]) +
                            (phase.kind == RawPhaseKind::HingeAxis
                                 ? "a hinge_axis phase for the "
                                 : "a functional phase for the ") +
                            std::string(segmentName(*phase.segment)) +
                            ", but no node is declared on that segment.");
            }
        }
        return {};
    }

    static std::string formatTime(double timeS) {
        std::array<char, 32> buffer{};
        std::snprintf(buffer.data(), buffer.size(), "%.3f", timeS);
        return buffer.data();
    }

    RawRecording m_recording;
    std::size_t m_lineNumber = 0;
    bool m_versionSeen = false;
    bool m_rateSeen = false;
    std::optional<std::array<std::size_t, kColumnCount>> m_columns;
    std::size_t m_fieldCount = 0;
    std::vector<std::string_view> m_fields;
    std::unordered_map<NodeId, std::size_t> m_nodeIndex;
    std::vector<std::size_t> m_sampleCount;
    std::vector<double> m_lastTimeS;
    double m_lastRowTimeS = -std::numeric_limits<double>::infinity();
    std::vector<std::size_t> m_phaseLines;
};

} // namespace

Result<RawRecording> readRawCsv(std::istream& in) {
    RawCsvParser parser;
    return parser.parse(in);
}

Result<RawRecording> readRawCsvFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        return fail("Cannot open the raw recording '" + path + "' for reading.");
    }
    std::error_code sizeError;
    const std::uintmax_t bytes = std::filesystem::file_size(path, sizeError);
    if (!sizeError && bytes > limits::kMaxFileBytes) {
        return fail(path + ": the file is " + std::to_string(bytes >> 20) +
                    " MiB, larger than the " + std::to_string(limits::kMaxFileBytes >> 20) +
                    " MiB this program reads.");
    }
    Result<RawRecording> recording = readRawCsv(in);
    if (!recording) {
        return fail(path + ": " + recording.error().message);
    }
    return recording;
}

std::string rawPhaseLine(const RawPhase& phase) {
    std::array<char, 64> buffer{};
    std::snprintf(buffer.data(), buffer.size(), "# phase %.9g %.9g ", phase.t0S, phase.t1S);
    std::string line = buffer.data();
    switch (phase.kind) {
    case RawPhaseKind::NPose:
        return line + "npose";
    case RawPhaseKind::Walk:
        return line + "walk";
    case RawPhaseKind::HingeAxis: {
        const std::optional<Joint> joint = proximalJoint(phase.segment.value_or(Segment::ShankR));
        return line + "hinge_axis " + std::string(jointInfo(joint.value_or(Joint::KneeR)).name);
    }
    case RawPhaseKind::Functional:
        break;
    }
    return line + "functional " + std::string(segmentName(phase.segment.value_or(Segment::Pelvis)));
}

void writeRawCsv(std::ostream& out, const RawRecording& recording) {
    std::array<char, 256> buffer{};
    out << "# rehabmotion-raw " << kRawFormatVersion << '\n';
    std::snprintf(buffer.data(), buffer.size(), "# rate_hz %.10g\n", recording.sampleRateHz);
    out << buffer.data();
    for (const RawNode& node : recording.nodes) {
        out << "# node " << node.id << " segment " << segmentName(node.segment) << '\n';
    }
    if (recording.mountingIdentity) {
        out << "# mounting identity\n";
    }
    for (const RawPhase& phase : recording.phases) {
        out << rawPhaseLine(phase) << '\n';
    }
    for (const std::string& line : recording.otherHeaderLines) {
        out << (line.starts_with('#') ? "" : "# ") << line << '\n';
    }
    out << "time_s,node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,mag_x,mag_y,mag_z\n";
    for (const NodeSample& row : recording.samples) {
        const ImuSample& s = row.sample;
        std::snprintf(buffer.data(), buffer.size(),
                      "%.6f,%u,%.7f,%.7f,%.7f,%.6f,%.6f,%.6f,%.5f,%.5f,%.5f\n", s.timeS,
                      static_cast<unsigned>(row.nodeId), s.gyrRadPerS.x(), s.gyrRadPerS.y(),
                      s.gyrRadPerS.z(), s.accMPerS2.x(), s.accMPerS2.y(), s.accMPerS2.z(),
                      s.magMicroT.x(), s.magMicroT.y(), s.magMicroT.z());
        out << buffer.data();
    }
}

Result<void> writeRawCsvFile(const std::string& path, const RawRecording& recording) {
    std::ofstream out(path);
    if (!out) {
        return fail("Cannot open '" + path + "' for writing.");
    }
    writeRawCsv(out, recording);
    out.flush();
    if (!out) {
        return fail("Writing the raw recording '" + path + "' failed (disk full?).");
    }
    return {};
}

} // namespace rehab::motion
