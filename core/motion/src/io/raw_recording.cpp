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

/// "Line <n>: <problem>", the problem nested so that each text is one sentence for the
/// translators.
tl::unexpected<Error> rawLineError(std::size_t lineNumber, const Error& problem) {
    return fail(problem.code, REHAB_TR_NOOP("rehab::motion", "Line %1: %2"), lineNumber, problem);
}
template <typename... Args>
tl::unexpected<Error> rawLineError(std::size_t lineNumber, ErrorText text, Args&&... args) {
    return rawLineError(lineNumber,
                        makeError(ErrorCode::InvalidInput, text, std::forward<Args>(args)...));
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
                return rawLineError(m_lineNumber,
                                    REHAB_TR_NOOP("rehab::motion",
                                                  "the line is longer than %1 bytes; a raw "
                                                  "recording's lines are about 100 bytes."),
                                    limits::kMaxLineBytes);
            }
            bytesRead += extracted;
            if (bytesRead > limits::kMaxFileBytes) {
                return rawLineError(m_lineNumber,
                                    REHAB_TR_NOOP("rehab::motion",
                                                  "the recording is larger than %1 MiB, the "
                                                  "largest this program reads."),
                                    limits::kMaxFileBytes >> 20);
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
            return fail(ErrorCode::Io,
                        REHAB_TR_NOOP("rehab::motion", "The raw recording could not be read to its "
                                                       "end (read error after line %1)."),
                        m_lineNumber);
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
            return rawLineError(m_lineNumber,
                                REHAB_TR_NOOP("rehab::motion",
                                              "this is not a RehabMotion raw recording: it must "
                                              "start with the line '# rehabmotion-raw 1'."));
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
            return rawLineError(
                m_lineNumber, REHAB_TR_NOOP("rehab::motion", "a second '# rehabmotion-raw' line."));
        }
        const std::optional<long long> version =
            words.size() == 2 ? parseInteger(words[1]) : std::nullopt;
        if (!version) {
            return rawLineError(m_lineNumber,
                                REHAB_TR_NOOP("rehab::motion",
                                              "the version line must read '# rehabmotion-raw 1'."));
        }
        if (*version != kRawFormatVersion) {
            return rawLineError(
                m_lineNumber,
                makeError(ErrorCode::Unsupported,
                          REHAB_TR_NOOP("rehab::motion", "raw format version %1 is not supported "
                                                         "(this program reads version 1)."),
                          *version));
        }
        m_versionSeen = true;
        return {};
    }

    Result<void> rateLine(const std::vector<std::string_view>& words) {
        if (m_rateSeen) {
            return rawLineError(m_lineNumber,
                                REHAB_TR_NOOP("rehab::motion", "a second '# rate_hz' line."));
        }
        const std::optional<double> rate = words.size() == 2 ? parseDouble(words[1]) : std::nullopt;
        if (!rate || *rate <= 0.0) {
            return rawLineError(m_lineNumber,
                                REHAB_TR_NOOP("rehab::motion",
                                              "the sampling rate must be a positive number: '# "
                                              "rate_hz <R>' (e.g. '# rate_hz 100')."));
        }
        if (const auto implausible = limits::checkSampleRate(*rate)) {
            return rawLineError(m_lineNumber, *implausible);
        }
        m_recording.sampleRateHz = *rate;
        m_rateSeen = true;
        return {};
    }

    Result<void> nodeLine(const std::vector<std::string_view>& words) {
        if (words.size() != 4 || words[2] != "segment") {
            return rawLineError(m_lineNumber,
                                REHAB_TR_NOOP("rehab::motion", "a node line must read '# node <id> "
                                                               "segment <segment_name>'."));
        }
        const std::optional<long long> id = parseInteger(words[1]);
        if (!id || *id < 0 || *id > std::numeric_limits<NodeId>::max()) {
            return rawLineError(m_lineNumber,
                                REHAB_TR_NOOP("rehab::motion", "the node id %1 is not a whole "
                                                               "number between 0 and 65535."),
                                quoted(words[1]));
        }
        const std::optional<Segment> segment = segmentFromName(words[3]);
        if (!segment) {
            return rawLineError(
                m_lineNumber,
                REHAB_TR_NOOP("rehab::motion", "unknown segment %1 (known segments: %2)."),
                quoted(words[3]), segmentNameList());
        }
        const auto nodeId = static_cast<NodeId>(*id);
        if (m_recording.nodes.size() == limits::kMaxNodes) {
            return rawLineError(
                m_lineNumber,
                REHAB_TR_NOOP("rehab::motion", "more than %1 nodes; a suit has at most %1."),
                limits::kMaxNodes);
        }
        if (m_nodeIndex.contains(nodeId)) {
            return rawLineError(
                m_lineNumber, REHAB_TR_NOOP("rehab::motion", "node %1 is declared twice."), nodeId);
        }
        m_nodeIndex.emplace(nodeId, m_recording.nodes.size());
        m_recording.nodes.push_back(RawNode{nodeId, *segment});
        m_sampleCount.push_back(0);
        m_lastTimeS.push_back(-std::numeric_limits<double>::infinity());
        return {};
    }

    Result<void> phaseLine(const std::vector<std::string_view>& words) {
        const Error usage = makeError(
            ErrorCode::InvalidInput,
            REHAB_TR_NOOP("rehab::motion",
                          "a phase line must read '# phase <t0_s> <t1_s> npose', '# phase <t0_s> "
                          "<t1_s> walk', '# phase <t0_s> <t1_s> functional <segment_name>' or '# "
                          "phase <t0_s> <t1_s> hinge_axis <knee_l|knee_r|elbow_l|elbow_r>'."));
        if (words.size() < 4) {
            return rawLineError(m_lineNumber, usage);
        }
        const std::optional<double> t0 = parseDouble(words[1]);
        const std::optional<double> t1 = parseDouble(words[2]);
        if (!t0 || !t1) {
            return rawLineError(m_lineNumber,
                                REHAB_TR_NOOP("rehab::motion",
                                              "the phase times %1 and %2 must be numbers in "
                                              "seconds; %3"),
                                quoted(words[1]), quoted(words[2]), usage);
        }
        for (const double t : {*t0, *t1}) {
            if (const auto implausible = limits::checkTime(t)) {
                return rawLineError(m_lineNumber,
                                    REHAB_TR_NOOP("rehab::motion", "in a phase line, %1"),
                                    *implausible);
            }
        }
        if (*t1 <= *t0) {
            return rawLineError(m_lineNumber,
                                REHAB_TR_NOOP("rehab::motion",
                                              "the phase ends (%1 s) before it starts (%2 s): t1 "
                                              "must be greater than t0."),
                                words[2], words[1]);
        }
        RawPhase phase{*t0, *t1, RawPhaseKind::NPose, std::nullopt};
        if (words[3] == "npose" && words.size() == 4) {
            phase.kind = RawPhaseKind::NPose;
        } else if (words[3] == "functional" && words.size() == 5) {
            const std::optional<Segment> segment = segmentFromName(words[4]);
            if (!segment) {
                return rawLineError(m_lineNumber,
                                    REHAB_TR_NOOP("rehab::motion",
                                                  "unknown segment %1 in a functional phase "
                                                  "(known segments: %2)."),
                                    quoted(words[4]), segmentNameList());
            }
            phase.kind = RawPhaseKind::Functional;
            phase.segment = segment;
        } else if (words[3] == "walk" && words.size() == 4) {
            phase.kind = RawPhaseKind::Walk;
        } else if (words[3] == "hinge_axis" && words.size() == 5) {
            phase.segment = hingeAxisChild(words[4]);
            if (!phase.segment) {
                return rawLineError(m_lineNumber,
                                    REHAB_TR_NOOP("rehab::motion",
                                                  "unknown joint %1 in a hinge_axis phase (known: "
                                                  "knee_l, knee_r, elbow_l, elbow_r)."),
                                    quoted(words[4]));
            }
            phase.kind = RawPhaseKind::HingeAxis;
        } else {
            return rawLineError(m_lineNumber,
                                REHAB_TR_NOOP("rehab::motion", "unknown phase %1; %2"),
                                quoted(words[3]), usage);
        }
        m_recording.phases.push_back(phase);
        m_phaseLines.push_back(m_lineNumber);
        return {};
    }

    Result<void> columnLine(std::string_view text) {
        if (!m_versionSeen) {
            return rawLineError(m_lineNumber,
                                REHAB_TR_NOOP("rehab::motion",
                                              "this is not a RehabMotion raw recording: the first "
                                              "line must be '# rehabmotion-raw 1'."));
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
                return rawLineError(m_lineNumber,
                                    REHAB_TR_NOOP("rehab::motion",
                                                  "the column line has no '%1' column; it must "
                                                  "read 'time_s,node,gyr_x,gyr_y,gyr_z,acc_x,"
                                                  "acc_y,acc_z,mag_x,mag_y,mag_z'."),
                                    kColumnNames[c]);
            }
            if (std::find(found + 1, names.end(), kColumnNames[c]) != names.end()) {
                return rawLineError(
                    m_lineNumber, REHAB_TR_NOOP("rehab::motion", "the column '%1' appears twice."),
                    kColumnNames[c]);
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
                return rawLineError(m_lineNumber,
                                    REHAB_TR_NOOP("rehab::motion",
                                                  "more fields than the %1 columns of the column "
                                                  "line."),
                                    m_fieldCount);
            }
            m_fields[count++] =
                text.substr(start, comma == std::string_view::npos ? comma : comma - start);
            if (comma == std::string_view::npos) {
                break;
            }
            start = comma + 1;
        }
        if (count != m_fieldCount) {
            return rawLineError(m_lineNumber,
                                REHAB_TR_NOOP("rehab::motion",
                                              "only %1 fields, %2 columns expected (time_s, node, "
                                              "three gyroscope, three accelerometer and three "
                                              "magnetometer values)."),
                                count, m_fieldCount);
        }
        const std::array<std::size_t, kColumnCount>& col = *m_columns;
        std::array<double, kColumnCount> value{};
        for (std::size_t c = 0; c < kColumnCount; ++c) {
            if (c == 1) {
                continue;
            }
            const std::optional<double> v = parseDouble(m_fields[col[c]]);
            if (!v) {
                return rawLineError(m_lineNumber,
                                    REHAB_TR_NOOP("rehab::motion",
                                                  "column %1 holds %2, which is not a finite "
                                                  "number."),
                                    kColumnNames[c], quoted(trim(m_fields[col[c]])));
            }
            value[c] = *v;
        }
        const std::optional<long long> id = parseInteger(m_fields[col[1]]);
        const auto known = id ? m_nodeIndex.find(static_cast<NodeId>(std::clamp<long long>(
                                    *id, 0, std::numeric_limits<NodeId>::max())))
                              : m_nodeIndex.end();
        if (!id || *id < 0 || *id > std::numeric_limits<NodeId>::max() ||
            known == m_nodeIndex.end()) {
            return rawLineError(m_lineNumber,
                                REHAB_TR_NOOP("rehab::motion",
                                              "unknown node %1: every node needs a '# node <id> "
                                              "segment <segment_name>' line in the header."),
                                quoted(trim(m_fields[col[1]])));
        }
        const std::size_t nodeIndex = known->second;
        const double timeS = value[0];
        if (timeS < m_lastRowTimeS) {
            return rawLineError(m_lineNumber,
                                REHAB_TR_NOOP("rehab::motion",
                                              "time %1 s is earlier than the row before it; rows "
                                              "must be in time order."),
                                trim(m_fields[col[0]]));
        }
        if (timeS <= m_lastTimeS[nodeIndex]) {
            return rawLineError(m_lineNumber,
                                REHAB_TR_NOOP("rehab::motion", "node %1 has two samples at time "
                                                               "%2 s."),
                                *id, trim(m_fields[col[0]]));
        }
        NodeSample row;
        row.nodeId = static_cast<NodeId>(*id);
        row.sample.timeS = timeS;
        row.sample.gyrRadPerS = {value[2], value[3], value[4]};
        row.sample.accMPerS2 = {value[5], value[6], value[7]};
        row.sample.magMicroT = {value[8], value[9], value[10]};
        if (const auto implausible = limits::checkSampleValues(row.sample)) {
            return rawLineError(m_lineNumber, *implausible);
        }
        if (!m_recording.samples.empty() &&
            timeS - m_recording.samples.front().sample.timeS > limits::kMaxDurationS) {
            return rawLineError(m_lineNumber,
                                REHAB_TR_NOOP("rehab::motion",
                                              "time %1 s lies more than 24 hours after the first "
                                              "sample; a recording spans at most a day."),
                                trim(m_fields[col[0]]));
        }
        m_lastRowTimeS = timeS;
        m_lastTimeS[nodeIndex] = timeS;
        ++m_sampleCount[nodeIndex];
        m_recording.samples.push_back(row);
        return {};
    }

    Result<void> finish() {
        if (!m_versionSeen) {
            return fail(ErrorCode::InvalidInput,
                        REHAB_TR_NOOP("rehab::motion", "This is not a RehabMotion raw recording: "
                                                       "the first line must be '# rehabmotion-raw "
                                                       "1'."));
        }
        if (!m_rateSeen) {
            return fail(ErrorCode::InvalidInput,
                        REHAB_TR_NOOP("rehab::motion", "The header has no '# rate_hz <R>' line "
                                                       "giving the sampling rate."));
        }
        if (m_recording.nodes.empty()) {
            return fail(ErrorCode::InvalidInput,
                        REHAB_TR_NOOP("rehab::motion", "The header declares no node ('# node <id> "
                                                       "segment <segment_name>')."));
        }
        if (!m_columns) {
            return fail(ErrorCode::InvalidInput,
                        REHAB_TR_NOOP("rehab::motion", "The recording has no column line 'time_s,"
                                                       "node,gyr_x,gyr_y,gyr_z,acc_x,acc_y,acc_z,"
                                                       "mag_x,mag_y,mag_z'."));
        }
        for (std::size_t n = 0; n < m_recording.nodes.size(); ++n) {
            if (m_sampleCount[n] == 0) {
                return fail(ErrorCode::InvalidInput,
                            REHAB_TR_NOOP("rehab::motion", "Node %1 (%2) is declared in the "
                                                           "header but has no samples."),
                            m_recording.nodes[n].id, segmentName(m_recording.nodes[n].segment));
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
                return rawLineError(m_phaseLines[p],
                                    REHAB_TR_NOOP("rehab::motion",
                                                  "the phase %1-%2 s lies outside the recording, "
                                                  "which runs %3-%4 s."),
                                    formatTime(phase.t0S), formatTime(phase.t1S),
                                    formatTime(startS), formatTime(endS));
            }
            if (phase.segment && !m_recording.nodeOnSegment(*phase.segment)) {
                return rawLineError(
                    m_phaseLines[p],
                    phase.kind == RawPhaseKind::HingeAxis
                        ? REHAB_TR_NOOP("rehab::motion", "a hinge_axis phase for the %1, but no "
                                                         "node is declared on that segment.")
                        : REHAB_TR_NOOP("rehab::motion", "a functional phase for the %1, but no "
                                                         "node is declared on that segment."),
                    segmentName(*phase.segment));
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
        // Whether the file is there decides the code: a caller offers "choose another file" for
        // NotFound and "check the permissions" for Io.
        std::error_code existsError;
        return fail(
            std::filesystem::exists(path, existsError) ? ErrorCode::Io : ErrorCode::NotFound,
            REHAB_TR_NOOP("rehab::motion", "Cannot open the raw recording '%1' for reading."),
            path);
    }
    std::error_code sizeError;
    const std::uintmax_t bytes = std::filesystem::file_size(path, sizeError);
    if (!sizeError && bytes > limits::kMaxFileBytes) {
        return fail(ErrorCode::InvalidInput,
                    REHAB_TR_NOOP("rehab::motion",
                                  "%1: the file is %2 MiB, larger than the %3 MiB this program "
                                  "reads."),
                    path, bytes >> 20, limits::kMaxFileBytes >> 20);
    }
    Result<RawRecording> recording = readRawCsv(in);
    if (!recording) {
        return fail(recording.error().code, REHAB_TR_NOOP("rehab::motion", "%1: %2"), path,
                    recording.error());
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
        return fail(ErrorCode::Io, REHAB_TR_NOOP("rehab::motion", "Cannot open '%1' for writing."),
                    path);
    }
    writeRawCsv(out, recording);
    out.flush();
    if (!out) {
        return fail(
            ErrorCode::Io,
            REHAB_TR_NOOP("rehab::motion", "Writing the raw recording '%1' failed (disk full?)."),
            path);
    }
    return {};
}

} // namespace rehab::motion
