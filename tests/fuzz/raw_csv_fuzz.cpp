// libFuzzer target for the raw CSV importer (motion::readRawCsv, docs/formats.md): any bytes give
// either a recording or an error with a message, never a crash, a hang or a sanitizer report.
// What it accepts must keep the promises of the header: samples in time order, every sample of a
// declared node, finite values, and it must read back the same after writing it out.
#include "fuzz_support.h"
#include "rehab/motion/raw_recording.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

using rehab::fuzz::check;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    const auto recording = rehab::motion::readRawCsv(in);
    if (!recording) {
        check(!recording.error().message.empty());
        return 0;
    }
    check(recording->sampleRateHz > 0.0 && std::isfinite(recording->sampleRateHz));
    double lastTimeS = -INFINITY;
    for (const auto& s : recording->samples) {
        check(recording->findNode(s.nodeId) != nullptr);
        check(std::isfinite(s.sample.timeS) && s.sample.timeS >= lastTimeS);
        check(s.sample.gyrRadPerS.allFinite() && s.sample.accMPerS2.allFinite() &&
              s.sample.magMicroT.allFinite());
        lastTimeS = s.sample.timeS;
    }
    for (const auto& phase : recording->phases) {
        check(phase.t1S > phase.t0S);
    }
    // Written and read again, it is accepted again with the same shape.
    std::ostringstream out;
    rehab::motion::writeRawCsv(out, *recording);
    std::istringstream again(out.str());
    const auto reread = rehab::motion::readRawCsv(again);
    check(reread.has_value());
    check(reread->samples.size() == recording->samples.size());
    check(reread->nodes.size() == recording->nodes.size());
    return 0;
}
