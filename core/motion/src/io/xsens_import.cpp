// Xsens / Movella MT Manager text exports into the raw recording (see the header).
#include "rehab/motion/xsens_import.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>

namespace rehab::motion {
namespace {

std::string_view trimmed(std::string_view s) {
    const auto space = [](char c) {
        return c == ' ' || c == '\t' || c == '\r' || c == '\n';
    };
    while (!s.empty() && space(s.front())) {
        s.remove_prefix(1);
    }
    while (!s.empty() && space(s.back())) {
        s.remove_suffix(1);
    }
    return s;
}

std::vector<std::string_view> splitFields(std::string_view line, char separator) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
        const std::size_t at = line.find(separator, start);
        fields.push_back(trimmed(
            line.substr(start, at == std::string_view::npos ? line.size() - start : at - start)));
        if (at == std::string_view::npos) {
            return fields;
        }
        start = at + 1;
    }
}

std::optional<double> number(std::string_view s) {
    if (!s.empty() && s.front() == '+') {
        s.remove_prefix(1);
    }
    double value = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

/// `// Update Rate: 100.0Hz` -> 100.
std::optional<double> updateRateOf(std::string_view comment) {
    constexpr std::string_view kKey = "Update Rate:";
    const std::size_t at = comment.find(kKey);
    if (at == std::string_view::npos) {
        return std::nullopt;
    }
    std::string_view rest = trimmed(comment.substr(at + kKey.size()));
    std::size_t end = 0;
    while (end < rest.size() &&
           (std::isdigit(static_cast<unsigned char>(rest[end])) != 0 || rest[end] == '.')) {
        ++end;
    }
    const std::optional<double> rate = number(rest.substr(0, end));
    if (!rate || *rate <= 0.0) {
        return std::nullopt;
    }
    return rate;
}

class XsensParser {
public:
    explicit XsensParser(std::string name)
        : m_name(std::move(name)) {}

    Result<XsensExport> parse(std::istream& in) {
        std::string line;
        while (std::getline(in, line)) {
            ++m_line;
            const std::string_view text = trimmed(line);
            if (text.empty()) {
                continue;
            }
            if (text.starts_with("//")) {
                if (const std::optional<double> rate = updateRateOf(text)) {
                    m_out.updateRateHz = *rate;
                }
                continue;
            }
            Result<void> handled = m_columnsSeen ? row(text) : columns(text);
            if (!handled) {
                return tl::unexpected(handled.error());
            }
        }
        if (in.bad()) {
            return fail(ErrorCode::Io,
                        REHAB_TR_NOOP("rehab::motion", "%1: the file could not be read to its end "
                                                       "(after line %2)."),
                        m_name, m_line);
        }
        if (!m_columnsSeen) {
            return fail(ErrorCode::InvalidInput,
                        REHAB_TR_NOOP("rehab::motion", "%1: no column line (e.g. "
                                                       "'PacketCounter,Acc_X,...') was found; is "
                                                       "this an MT Manager text export?"),
                        m_name);
        }
        if (m_out.samples.empty()) {
            return fail(ErrorCode::InvalidInput,
                        REHAB_TR_NOOP("rehab::motion", "%1: the file holds no complete sample."),
                        m_name);
        }
        return std::move(m_out);
    }

private:
    static constexpr std::array<std::string_view, 9> kInertial = {
        "Acc_X", "Acc_Y", "Acc_Z", "Gyr_X", "Gyr_Y", "Gyr_Z", "Mag_X", "Mag_Y", "Mag_Z"};

    /// "<file> line <n>: <problem>", the problem nested (one sentence for the translators).
    template <typename... Args>
    tl::unexpected<Error> failAtLine(ErrorText text, Args&&... args) const {
        return fail(ErrorCode::InvalidInput, REHAB_TR_NOOP("rehab::motion", "%1 line %2: %3"),
                    m_name, m_line,
                    makeError(ErrorCode::InvalidInput, text, std::forward<Args>(args)...));
    }

    Result<void> columns(std::string_view text) {
        m_separator = text.find(',') != std::string_view::npos ? ',' : '\t';
        const std::vector<std::string_view> names = splitFields(text, m_separator);
        m_fieldCount = names.size();
        for (std::size_t i = 0; i < names.size(); ++i) {
            if (names[i] == "PacketCounter") {
                m_counter = i;
            }
            for (std::size_t k = 0; k < kInertial.size(); ++k) {
                if (names[i] == kInertial[k]) {
                    m_index[k] = i;
                }
            }
        }
        for (std::size_t k = 0; k < 6; ++k) {
            if (!m_index[k]) {
                return failAtLine(REHAB_TR_NOOP("rehab::motion",
                                                "the column line has no '%1' column; export the "
                                                "calibrated accelerations (Acc_X/Y/Z, m/s^2) and "
                                                "rates of turn (Gyr_X/Y/Z, rad/s)."),
                                  kInertial[k]);
            }
        }
        if (!m_counter) {
            return failAtLine(REHAB_TR_NOOP("rehab::motion",
                                            "the column line has no 'PacketCounter' column; "
                                            "export it, the import takes the samples' times and "
                                            "dropouts from it."));
        }
        m_out.hasMagnetometer = m_index[6] && m_index[7] && m_index[8];
        m_columnsSeen = true;
        return {};
    }

    Result<void> row(std::string_view text) {
        const std::vector<std::string_view> fields = splitFields(text, m_separator);
        if (fields.size() > m_fieldCount) {
            return failAtLine(
                REHAB_TR_NOOP("rehab::motion", "the row has %1 fields, the column line %2."),
                fields.size(), m_fieldCount);
        }
        const auto field = [&](std::size_t i) {
            return i < fields.size() ? fields[i] : std::string_view{};
        };
        const std::optional<double> counter = number(field(*m_counter));
        if (!counter || *counter < 0.0 || *counter > 65535.0 || std::floor(*counter) != *counter) {
            return failAtLine(REHAB_TR_NOOP("rehab::motion", "the PacketCounter '%1' is not a "
                                                             "whole number from 0 to 65535."),
                              field(*m_counter));
        }
        std::array<double, 9> v{};
        bool inertialMissing = false;
        for (std::size_t k = 0; k < kInertial.size(); ++k) {
            if (!m_index[k]) {
                continue;
            }
            const std::string_view f = field(*m_index[k]);
            if (f.empty()) {
                if (k < 6) {
                    inertialMissing = true;
                } else if (m_lastMag) {
                    v[k] = (*m_lastMag)[static_cast<Eigen::Index>(k - 6)];
                } else {
                    return failAtLine(REHAB_TR_NOOP("rehab::motion",
                                                    "the %1 field is empty and no earlier row "
                                                    "holds a magnetometer reading to keep."),
                                      kInertial[k]);
                }
                continue;
            }
            const std::optional<double> value = number(f);
            if (!value) {
                return failAtLine(
                    REHAB_TR_NOOP("rehab::motion", "the %1 field '%2' is not a number."),
                    kInertial[k], f.substr(0, 40));
            }
            v[k] = *value;
        }
        // Unwrap the 16-bit counter: a step back means it wrapped at 65536.
        const auto raw = static_cast<long long>(*counter);
        long long unwrapped = raw;
        if (m_lastCounter) {
            const long long previous = *m_lastCounter;
            long long step = (raw - previous % 65536 + 65536) % 65536;
            if (step == 0) {
                return failAtLine(REHAB_TR_NOOP("rehab::motion",
                                                "PacketCounter %1 repeats the previous row's; the "
                                                "file has a duplicated packet."),
                                  raw);
            }
            unwrapped = previous + step;
            m_out.droppedPackets += static_cast<std::size_t>(step - 1);
        }
        m_lastCounter = unwrapped;
        if (inertialMissing) {
            ++m_out.skippedRows;
            return {};
        }
        ImuSample s;
        s.accMPerS2 = {v[0], v[1], v[2]};
        s.gyrRadPerS = {v[3], v[4], v[5]};
        if (m_out.hasMagnetometer) {
            s.magMicroT = {v[6], v[7], v[8]};
            m_lastMag = s.magMicroT;
        }
        m_out.packetCounters.push_back(unwrapped);
        m_out.samples.push_back(s);
        return {};
    }

    std::string m_name;
    std::size_t m_line = 0;
    bool m_columnsSeen = false;
    char m_separator = ',';
    std::size_t m_fieldCount = 0;
    std::optional<std::size_t> m_counter;
    std::array<std::optional<std::size_t>, 9> m_index{};
    std::optional<long long> m_lastCounter;
    std::optional<Eigen::Vector3d> m_lastMag;
    XsensExport m_out;
};

} // namespace

Result<XsensExport> readXsensExport(std::istream& in, const std::string& name) {
    return XsensParser(name).parse(in);
}

Result<XsensExport> readXsensExportFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        std::error_code existsError;
        return fail(std::filesystem::exists(path, existsError) ? ErrorCode::Io
                                                               : ErrorCode::NotFound,
                    REHAB_TR_NOOP("rehab::motion", "Cannot open '%1' for reading."), path);
    }
    return readXsensExport(in, path);
}

Result<RawRecording> combineXsensExports(const std::vector<XsensSensor>& sensors,
                                         const XsensImportParams& params) {
    if (sensors.empty()) {
        return fail(ErrorCode::InvalidInput,
                    REHAB_TR_NOOP("rehab::motion",
                                  "No sensor file was given; map at least one file to a segment."));
    }
    if (!(params.localFieldMicroT > 0.0) || !std::isfinite(params.localFieldMicroT)) {
        return fail(ErrorCode::InvalidInput,
                    REHAB_TR_NOOP("rehab::motion", "The local field magnitude must be a positive "
                                                   "number of microtesla."));
    }
    double rateHz = params.sampleRateHz;
    for (const XsensSensor& s : sensors) {
        for (const XsensSensor& other : sensors) {
            if (&other != &s && other.segment == s.segment) {
                return fail(ErrorCode::InvalidInput,
                            REHAB_TR_NOOP("rehab::motion", "Two files are mapped to the %1; map "
                                                           "one sensor per segment."),
                            segmentName(s.segment));
            }
        }
        if (params.sampleRateHz > 0.0) {
            continue;
        }
        if (s.data.updateRateHz <= 0.0) {
            return fail(ErrorCode::InvalidInput,
                        REHAB_TR_NOOP("rehab::motion", "The file of the %1 states no '// Update "
                                                       "Rate'; give the rate (--rate HZ)."),
                        segmentName(s.segment));
        }
        if (rateHz > 0.0 && std::abs(rateHz - s.data.updateRateHz) > 1e-6 * rateHz) {
            return fail(ErrorCode::InvalidInput,
                        REHAB_TR_NOOP("rehab::motion", "The files were recorded at different "
                                                       "rates (%1 and %2 Hz); export them at one "
                                                       "rate."),
                        std::to_string(rateHz), std::to_string(s.data.updateRateHz));
        }
        rateHz = s.data.updateRateHz;
    }
    long long first = sensors.front().data.packetCounters.front();
    for (const XsensSensor& s : sensors) {
        first = std::min(first, s.data.packetCounters.front());
    }
    RawRecording recording;
    recording.sampleRateHz = rateHz;
    recording.phases = params.phases;
    for (std::size_t i = 0; i < sensors.size(); ++i) {
        const auto id = static_cast<NodeId>(i + 1);
        recording.nodes.push_back({id, sensors[i].segment});
        const XsensExport& data = sensors[i].data;
        for (std::size_t k = 0; k < data.samples.size(); ++k) {
            NodeSample row;
            row.nodeId = id;
            row.sample = data.samples[k];
            row.sample.timeS = static_cast<double>(data.packetCounters[k] - first) / rateHz;
            row.sample.magMicroT *= params.localFieldMicroT;
            recording.samples.push_back(row);
        }
    }
    std::stable_sort(
        recording.samples.begin(), recording.samples.end(),
        [](const NodeSample& a, const NodeSample& b) { return a.sample.timeS < b.sample.timeS; });
    recording.otherHeaderLines.push_back(
        "# note imported from Xsens MT Manager exports; magnetometer scaled by a local field of " +
        std::to_string(params.localFieldMicroT) + " uT");
    // The raw format's own reader checks what the user gave (phases inside the recording, ...).
    std::stringstream text;
    writeRawCsv(text, recording);
    Result<RawRecording> checked = readRawCsv(text);
    if (!checked) {
        return fail(checked.error().code,
                    REHAB_TR_NOOP("rehab::motion", "The combined recording is not valid: %1"),
                    checked.error());
    }
    return checked;
}

} // namespace rehab::motion
