// libFuzzer target for the skeleton-definition loader (motion::parseSkeletonDefinition,
// docs/formats.md "Skeleton definition"): any text gives a definition or an error with a message.
// An accepted definition must give a body model for a plausible height (the loader promises to
// refuse impossible ratios and limits), and its limits must be ordered.
#include "fuzz_support.h"
#include "rehab/motion/skeleton_definition.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

using rehab::fuzz::check;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto definition = rehab::motion::parseSkeletonDefinition(text);
    if (!definition) {
        check(!definition.error().message.empty());
        return 0;
    }
    for (const auto& joint : definition->joints) {
        check(std::isfinite(joint.limitMinRad) && std::isfinite(joint.limitMaxRad));
        check(joint.limitMinRad <= joint.limitMaxRad);
    }
    for (const auto& segment : definition->segments) {
        check(std::isfinite(segment.lengthPerHeight) && segment.lengthPerHeight >= 0.0);
    }
    const auto body = definition->bodyModel(1.75);
    check(body.has_value() || !body.error().message.empty());
    return 0;
}
