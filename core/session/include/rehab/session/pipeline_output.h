// What the live pipeline publishes for its readers (the UI, the recorder): the latest frame in a
// one-slot mailbox and every angle sample in a ring buffer. Written by the pipeline thread, read
// from any thread; all storage is allocated when the output is created.
#pragma once

#include "rehab/motion/body_frame.h"
#include "rehab/motion/joint_angles.h"
#include "rehab/motion/pose.h"

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <vector>

namespace rehab::session {

using motion::AngleFrame;
using motion::BodyFrame;

class PipelineOutput {
public:
    /// Keeps the last `angleCapacity` angle samples (e.g. 120 s at 100 Hz).
    explicit PipelineOutput(std::size_t angleCapacity = 12000);

    /// Writer side (pipeline thread).
    void publishFrame(const BodyFrame& frame);
    void pushAngles(const AngleFrame& sample);
    /// Forgets everything (a new source or setup); readers' cursors restart from the oldest sample.
    void clear();

    /// Reader side: the newest frame, if any.
    std::optional<BodyFrame> latestFrame() const;
    /// Appends to `out` the angle samples with index >= cursor and moves the cursor past them. A
    /// cursor older than the ring jumps to the oldest sample kept; returns how many were appended.
    std::size_t anglesSince(std::uint64_t& cursor, std::vector<AngleFrame>& out) const;
    /// Index the next pushed sample will get.
    std::uint64_t angleEndIndex() const;

private:
    mutable std::mutex m_frameMutex;
    BodyFrame m_frame;
    bool m_hasFrame = false;

    mutable std::mutex m_angleMutex;
    std::vector<AngleFrame> m_ring;
    std::uint64_t m_angleEnd = 0; // total samples ever pushed since the last clear
};

} // namespace rehab::session
