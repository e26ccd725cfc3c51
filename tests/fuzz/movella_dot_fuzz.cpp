// libFuzzer entry point for the Movella DOT decoder: any bytes, as a payload of each supported
// mode, a battery value, a device info and as a stream of 40-byte medium-payload notifications,
// give either a measurement or a drop reason, without a crash or a sanitizer report. What decodes
// must convert to finite SI values (the field may be NaN only in the modes without one), and the
// stream, unwrapped and put on the timeline as BleSource does, must keep the node's time going
// forward.
#include "rehab/acquisition/movella_dot_protocol.h"
#include "rehab/acquisition/timeline.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

using namespace rehab::acquisition;
namespace dot = rehab::acquisition::movella_dot;

namespace {

void check(bool condition) {
    if (!condition) {
        __builtin_trap();
    }
}

void decodeAs(dot::PayloadMode mode, protocol::Bytes bytes) {
    const auto m = dot::decodePayload(mode, bytes);
    if (!m) {
        check(!protocol::describe(m.error()).empty());
        return;
    }
    check(bytes.size() >= dot::payloadBytes(mode));
    const auto s = dot::toImuSample(*m);
    check(s.accMPerS2.allFinite() && s.gyrRadPerS.allFinite());
    check(dot::hasMagnetometer(mode) ? s.magMicroT.allFinite() : !m->hasMag);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const protocol::Bytes bytes(data, size);
    for (const auto mode : {dot::PayloadMode::RateQuantitiesWithMag,
                            dot::PayloadMode::RateQuantities, dot::PayloadMode::CustomMode5}) {
        decodeAs(mode, bytes);
    }
    if (const auto battery = dot::decodeBattery(bytes)) {
        check(battery->percent >= 0 && battery->percent <= 100);
    }
    if (const auto info = dot::decodeDeviceInfo(bytes)) {
        check(size == dot::kDeviceInfoBytes && info->productCode.size() <= 6);
    }

    // As notifications of the streaming mode, 40 bytes each, 1/60 s apart on the arrival clock.
    TimelineConfig config;
    Timeline timeline(config);
    const rehab::motion::NodeId id = 101;
    check(timeline.addNode(id, dot::kStreamingRateHz));
    dot::TimestampUnwrapper clock;
    std::vector<rehab::motion::NodeSample> out;
    std::int64_t arrivalUs = 10000;
    double lastTimeS = -1e300;
    const std::size_t chunk = dot::kMediumPayloadBytes;
    for (std::size_t at = 0; at + chunk <= size; at += chunk) {
        arrivalUs += 16667;
        const auto m = dot::decodePayload(dot::kStreamingMode, bytes.subspan(at, chunk));
        if (!m) {
            continue;
        }
        const std::int64_t us = clock.unwrap(m->timestampUs);
        timeline.push(id, dot::sequenceOf(us, dot::kStreamingRateHz), m->timestampUs,
                      dot::toImuSample(*m), arrivalUs, out);
    }
    timeline.advance(arrivalUs + 1000000, out);
    for (const auto& s : out) {
        check(s.nodeId == id && s.sample.timeS > lastTimeS);
        lastTimeS = s.sample.timeS;
    }
    return 0;
}
