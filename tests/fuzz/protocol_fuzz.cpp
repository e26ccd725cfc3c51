// libFuzzer entry point: every decoder of the acquisition layer must turn any bytes into either a
// value or a drop reason, without a crash or a sanitizer report; what decodes must encode back to
// the same bytes; the timeline must keep each node's time going forward whatever it is fed.
#include "rehab/acquisition/node_protocol.h"
#include "rehab/acquisition/timeline.h"
#include "rehab/acquisition/witmotion_protocol.h"

#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

using namespace rehab::acquisition;

namespace {

void check(bool condition) {
    if (!condition) {
        __builtin_trap();
    }
}

/// One timeline per input, so that memory stays bounded whatever node ids the fuzzer invents.
struct Run {
    Timeline timeline{TimelineConfig{}};
    std::map<rehab::motion::NodeId, double> lastTimeS;
};

void feedTimeline(Run& run, const protocol::Frame& frame, std::int64_t arrivalUs) {
    auto& timeline = run.timeline;
    std::vector<rehab::motion::NodeSample> out;
    const protocol::DeviceInfo info = protocol::DeviceInfo::mpu9150(1, 100);
    for (const auto& raw : frame.view()) {
        timeline.push(raw.nodeId, raw.sequence, raw.timestampUs, protocol::toImuSample(raw, info),
                      arrivalUs, out);
    }
    timeline.advance(arrivalUs + 100000, out);
    for (const auto& s : out) {
        const auto last = run.lastTimeS.find(s.nodeId);
        check(last == run.lastTimeS.end() || s.sample.timeS > last->second);
        run.lastTimeS[s.nodeId] = s.sample.timeS;
    }
}

void decodeStreamFrame(Run& run, protocol::Bytes bytes, std::int64_t arrivalUs) {
    const auto frame = protocol::decodeFrame(bytes);
    if (!frame) {
        check(!protocol::describe(frame.error()).empty());
        return;
    }
    const auto again = protocol::encodeFrame(frame->type, frame->view());
    check(again.size() == bytes.size() && std::equal(again.begin(), again.end(), bytes.begin()));
    feedTimeline(run, *frame, arrivalUs);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const protocol::Bytes bytes(data, size);
    Run run;
    std::int64_t arrivalUs = 10000;

    // As it comes (almost always stopped by the CRC)...
    decodeStreamFrame(run, bytes, arrivalUs);
    // ...and sealed with a correct CRC, so the fuzzer reaches every check behind it.
    std::vector<std::uint8_t> sealed(bytes.begin(), bytes.end());
    const std::uint16_t crc = protocol::crc16CcittFalse(sealed);
    sealed.push_back(static_cast<std::uint8_t>(crc & 0xFF));
    sealed.push_back(static_cast<std::uint8_t>(crc >> 8));
    decodeStreamFrame(run, sealed, arrivalUs);

    // As a sequence of notifications: the first byte of each chunk says its length.
    protocol::FrameAssembler assembler;
    for (std::size_t at = 0; at < size;) {
        const std::size_t n = std::min<std::size_t>(1 + data[at] % 64, size - at);
        arrivalUs += 5000;
        const auto r = assembler.push(bytes.subspan(at, n));
        if (r.kind == protocol::FrameAssembler::Result::Kind::Frame) {
            check(r.frame.size() <= protocol::kMaxFrameBytes);
            decodeStreamFrame(run, r.frame, arrivalUs);
        }
        at += n;
    }

    (void)protocol::decodeControl(bytes);
    if (const auto info = protocol::decodeDeviceInfo(bytes)) {
        check(protocol::encodeDeviceInfo(*info).size() == protocol::kDeviceInfoBytes);
    }

    std::vector<witmotion::Frame> frames;
    protocol::DropCounters drops;
    witmotion::decodeNotification(bytes, frames, drops);
    check(frames.size() <= size / witmotion::kFrameBytes);
    return 0;
}
