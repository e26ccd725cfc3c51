// The BROAD CSV(.gz) reader.
#include "rehab/motion/broad_trial.h"

#include "rehab/motion/units.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>
#include <system_error>
#include <zlib.h>

namespace rehab::motion {
namespace {

enum Column : std::size_t {
    kT,
    kGyrX,
    kGyrY,
    kGyrZ,
    kAccX,
    kAccY,
    kAccZ,
    kMagX,
    kMagY,
    kMagZ,
    kGtW,
    kGtX,
    kGtY,
    kGtZ,
    kMovement,
    kBroadColumnCount
};

constexpr std::array<std::string_view, kBroadColumnCount> kBroadColumnNames = {
    "t",     "gyr_x", "gyr_y", "gyr_z", "acc_x", "acc_y", "acc_z",   "mag_x",
    "mag_y", "mag_z", "gt_qw", "gt_qx", "gt_qy", "gt_qz", "movement"};
constexpr std::size_t kFirstOptionalColumn = kGtW;
constexpr std::size_t kNoColumn = std::numeric_limits<std::size_t>::max();

// A reference quaternion further than this from unit length is not a rotation but a broken row;
// the files store 7 decimals, so a valid one is within ~1e-6 of 1.
constexpr double kMaxReferenceNormError = 1e-2;

Result<std::string> readWholeFile(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        return fail("Cannot open '" + path.string() + "': no such file.");
    }
    gzFile file = gzopen(path.string().c_str(), "rb");
    if (file == nullptr) {
        return fail("Cannot open '" + path.string() + "' for reading.");
    }
    std::string text;
    std::array<char, 1 << 16> buffer{};
    for (;;) {
        const int n = gzread(file, buffer.data(), static_cast<unsigned>(buffer.size()));
        if (n < 0) {
            int code = 0;
            const char* message = gzerror(file, &code);
            std::string reason = message != nullptr ? message : "unknown error";
            gzclose(file);
            return fail("Cannot read '" + path.string() + "': " + reason +
                        " (a damaged or truncated .gz file?).");
        }
        if (n == 0) {
            break;
        }
        text.append(buffer.data(), static_cast<std::size_t>(n));
    }
    gzclose(file);
    return text;
}

std::string_view trimBroadField(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
        s.remove_prefix(1);
    }
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
        s.remove_suffix(1);
    }
    return s;
}

/// Parses a whole field as a double ("nan" and "inf" included); false for anything else.
bool parseDouble(std::string_view field, double& value) {
    field = trimBroadField(field);
    if (field.empty()) {
        return false;
    }
    if (field.front() == '+') {
        field.remove_prefix(1);
    }
    const char* end = field.data() + field.size();
    const auto [ptr, ec] = std::from_chars(field.data(), end, value);
    return ec == std::errc() && ptr == end;
}

std::string trialName(const std::filesystem::path& path) {
    std::string name = path.filename().string();
    for (std::string_view suffix : {std::string_view(".csv.gz"), std::string_view(".csv")}) {
        if (name.size() > suffix.size() && name.ends_with(suffix)) {
            name.resize(name.size() - suffix.size());
            break;
        }
    }
    return name;
}

bool isTrialFile(const std::filesystem::path& path) {
    const std::string name = path.filename().string();
    return name.ends_with(".csv") || name.ends_with(".csv.gz");
}

} // namespace

Result<BroadTrial> readBroadTrial(const std::filesystem::path& path) {
    auto text = readWholeFile(path);
    if (!text) {
        return tl::unexpected(text.error());
    }
    const std::string where = "'" + path.string() + "'";
    std::string_view rest(*text);
    std::size_t lineNumber = 0;
    auto nextLine = [&rest, &lineNumber]() {
        const std::size_t eol = rest.find('\n');
        std::string_view line = rest.substr(0, eol);
        rest = eol == std::string_view::npos ? std::string_view() : rest.substr(eol + 1);
        ++lineNumber;
        return trimBroadField(line);
    };

    // Header: map each known column to its position.
    const std::string_view header = rest.empty() ? std::string_view() : nextLine();
    if (header.empty()) {
        return fail(where + " is empty: expected a header line starting with 't,gyr_x,...'.");
    }
    std::array<std::size_t, kBroadColumnCount> position{};
    position.fill(kNoColumn);
    std::size_t fieldCount = 0;
    for (std::string_view h = header;; ++fieldCount) {
        const std::size_t comma = h.find(',');
        const std::string_view name = trimBroadField(h.substr(0, comma));
        for (std::size_t c = 0; c < kBroadColumnCount; ++c) {
            if (name == kBroadColumnNames[c]) {
                if (position[c] != kNoColumn) {
                    return fail(where + " line 1: column '" + std::string(name) +
                                "' appears twice.");
                }
                position[c] = fieldCount;
            }
        }
        if (comma == std::string_view::npos) {
            ++fieldCount;
            break;
        }
        h.remove_prefix(comma + 1);
    }
    std::string missing;
    for (std::size_t c = 0; c < kFirstOptionalColumn; ++c) {
        if (position[c] == kNoColumn) {
            missing += (missing.empty() ? "" : ", ") + std::string(kBroadColumnNames[c]);
        }
    }
    if (!missing.empty()) {
        return fail(where + " line 1: missing column(s) " + missing +
                    " (a BROAD trial needs t, gyr_x..z, acc_x..z and mag_x..z).");
    }
    std::size_t optionalFound = 0;
    for (std::size_t c = kFirstOptionalColumn; c < kBroadColumnCount; ++c) {
        optionalFound += position[c] != kNoColumn ? 1 : 0;
    }
    if (optionalFound != 0 && optionalFound != kBroadColumnCount - kFirstOptionalColumn) {
        return fail(where + " line 1: the reference columns gt_qw, gt_qx, gt_qy, gt_qz and "
                            "movement must all be present or all be absent.");
    }

    BroadTrial trial;
    trial.name = trialName(path);
    trial.hasReference = optionalFound != 0;
    // About 120 bytes a row: reserving avoids regrowing the vectors of a 60k-row trial.
    const std::size_t rowEstimate = rest.size() / 100 + 1;
    trial.samples.reserve(rowEstimate);
    trial.qRefEnuFromImu.reserve(rowEstimate);
    trial.movement.reserve(rowEstimate);

    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<std::string_view> fields(fieldCount);
    std::array<double, kBroadColumnCount> v{};
    while (!rest.empty()) {
        const std::string_view line = nextLine();
        if (line.empty()) {
            continue;
        }
        const std::string at = where + " line " + std::to_string(lineNumber);
        std::size_t n = 0;
        for (std::string_view l = line;;) {
            const std::size_t comma = l.find(',');
            if (n == fieldCount) {
                return fail(at + ": more than the header's " + std::to_string(fieldCount) +
                            " fields.");
            }
            fields[n++] = l.substr(0, comma);
            if (comma == std::string_view::npos) {
                break;
            }
            l.remove_prefix(comma + 1);
        }
        if (n != fieldCount) {
            return fail(at + ": " + std::to_string(n) + " fields, the header has " +
                        std::to_string(fieldCount) + ".");
        }
        for (std::size_t c = 0; c < kBroadColumnCount; ++c) {
            if (position[c] == kNoColumn) {
                v[c] = nan;
                continue;
            }
            if (!parseDouble(fields[position[c]], v[c])) {
                return fail(at + ": column '" + std::string(kBroadColumnNames[c]) + "' is '" +
                            std::string(trimBroadField(fields[position[c]])) + "', not a number.");
            }
        }
        if (!std::isfinite(v[kT])) {
            return fail(at + ": the time t is not a finite number.");
        }
        if (!trial.samples.empty() && !(v[kT] > trial.samples.back().timeS)) {
            return fail(at + ": the time t does not increase (" +
                        std::string(trimBroadField(fields[position[kT]])) + " s after " +
                        std::to_string(trial.samples.back().timeS) + " s).");
        }
        ImuSample s;
        s.timeS = v[kT];
        s.gyrRadPerS = Eigen::Vector3d(v[kGyrX], v[kGyrY], v[kGyrZ]);
        s.accMPerS2 = Eigen::Vector3d(v[kAccX], v[kAccY], v[kAccZ]);
        s.magMicroT = Eigen::Vector3d(v[kMagX], v[kMagY], v[kMagZ]);
        trial.samples.push_back(s);

        Eigen::Quaterniond qRef(v[kGtW], v[kGtX], v[kGtY], v[kGtZ]);
        if (qRef.coeffs().allFinite()) {
            const double norm = qRef.norm();
            if (std::abs(norm - 1.0) > kMaxReferenceNormError) {
                return fail(at + ": the reference quaternion has norm " + std::to_string(norm) +
                            ", not 1.");
            }
            qRef.coeffs() /= norm;
        } else {
            qRef.coeffs().setConstant(nan);
        }
        trial.qRefEnuFromImu.push_back(qRef);
        bool moving = false;
        if (trial.hasReference) {
            if (v[kMovement] != 0.0 && v[kMovement] != 1.0) {
                return fail(at + ": movement must be 0 or 1.");
            }
            moving = v[kMovement] == 1.0;
        }
        trial.movement.push_back(moving);
    }
    if (trial.samples.size() < 2) {
        return fail(where + ": fewer than two samples, no sample rate can be derived.");
    }
    const double spanS = trial.samples.back().timeS - trial.samples.front().timeS;
    trial.sampleRateHz = static_cast<double>(trial.samples.size() - 1) / spanS;
    return trial;
}

Result<std::vector<std::filesystem::path>> listBroadTrials(const std::filesystem::path& directory) {
    std::error_code ec;
    if (!std::filesystem::is_directory(directory, ec)) {
        return fail("'" + directory.string() + "' is not a directory.");
    }
    std::vector<std::filesystem::path> paths;
    for (const auto& entry : std::filesystem::directory_iterator(directory, ec)) {
        if (entry.is_regular_file() && isTrialFile(entry.path())) {
            paths.push_back(entry.path());
        }
    }
    if (ec) {
        return fail("Cannot list '" + directory.string() + "': " + ec.message() + ".");
    }
    if (paths.empty()) {
        return fail("'" + directory.string() + "' holds no trial (*.csv or *.csv.gz).");
    }
    std::sort(paths.begin(), paths.end());
    return paths;
}

} // namespace rehab::motion
