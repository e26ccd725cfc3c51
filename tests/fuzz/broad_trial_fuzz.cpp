// libFuzzer target for the BROAD CSV(.gz) reader (motion::readBroadTrial): any file content,
// plain or gzip-framed, gives a trial or an error with a message. The reader takes a path, so each
// input is written to one scratch file of this process (in /dev/shm when it exists, so that the
// fuzzer is not slowed down by a disk). An accepted trial keeps its columns the same length.
#include "fuzz_support.h"
#include "rehab/motion/broad_trial.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>

using rehab::fuzz::check;

namespace {

std::filesystem::path scratchPath() {
    const std::filesystem::path folder =
        std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    return folder / ("rehab_broad_fuzz_" + std::to_string(::getpid()) + ".csv");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path path = scratchPath();
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (file == nullptr) {
        return 0;
    }
    const bool written = std::fwrite(data, 1, size, file) == size;
    std::fclose(file);
    if (!written) {
        return 0;
    }
    const auto trial = rehab::motion::readBroadTrial(path);
    if (!trial) {
        check(!trial.error().message.empty());
        return 0;
    }
    check(trial->sampleRateHz > 0.0);
    check(trial->qRefEnuFromImu.size() == trial->samples.size());
    check(trial->movement.size() == trial->samples.size());
    return 0;
}
