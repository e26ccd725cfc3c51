// The acquisition -> pipeline ring (sample_queue.h): order, counted overflow, the wake-up on the
// empty -> non-empty transition only, and one producer and one consumer thread at full speed.
// Truth: the producer's own sequence numbers, carried in the samples' times.
#include "allocation_counter.h"
#include "rehab/acquisition/sensor_source.h"
#include "rehab/session/pipeline.h"
#include "rehab/session/pipeline_output.h"
#include "rehab/session/sample_queue.h"

#include <gtest/gtest.h>
#include <poll.h>
#include <thread>
#include <vector>

using rehab::session::SampleQueue;

namespace {

std::vector<rehab::motion::NodeSample> numberedSamples(std::size_t from, std::size_t count) {
    std::vector<rehab::motion::NodeSample> out(count);
    for (std::size_t i = 0; i < count; ++i) {
        out[i].nodeId = static_cast<rehab::motion::NodeId>((from + i) % 15 + 1);
        out[i].sample.timeS = static_cast<double>(from + i);
    }
    return out;
}

bool readable(int fd) {
    pollfd p{fd, POLLIN, 0};
    return ::poll(&p, 1, 0) == 1 && (p.revents & POLLIN) != 0;
}

} // namespace

TEST(SampleQueue, IsSizedForTheSessionAndAPowerOfTwo) {
    EXPECT_EQ(SampleQueue(4096).capacity(), 4096U);
    EXPECT_EQ(SampleQueue(5000).capacity(), 8192U);
    // 15 nodes count as 16, at 100 Hz for 4 s: 6400 samples.
    EXPECT_EQ(SampleQueue::capacityFor(15, 100.0), 6400U);
    EXPECT_EQ(SampleQueue::capacityFor(1, 50.0), 4096U); // never below 4096
    EXPECT_EQ(SampleQueue::capacityFor(15, 0.0), 6400U); // an unknown rate counts as 100 Hz
}

TEST(SampleQueue, KeepsOrderAndCountsWhatDoesNotFit) {
    SampleQueue queue(4096);
    queue.push(numberedSamples(0, 3000));
    queue.push(numberedSamples(3000, 2000)); // 1096 fit, 904 dropped and counted
    EXPECT_EQ(queue.overflowCount(), 904U);
    std::vector<double> got;
    EXPECT_EQ(
        queue.drain([&](const rehab::motion::NodeSample& s) { got.push_back(s.sample.timeS); }),
        4096U);
    ASSERT_EQ(got.size(), 4096U);
    for (std::size_t i = 0; i < got.size(); ++i) {
        ASSERT_EQ(got[i], static_cast<double>(i));
    }
    EXPECT_TRUE(queue.empty());
    // Room again, positions wrapping past the end of the slots.
    queue.push(numberedSamples(9000, 4000));
    got.clear();
    queue.drain([&](const rehab::motion::NodeSample& s) { got.push_back(s.sample.timeS); });
    ASSERT_EQ(got.size(), 4000U);
    EXPECT_EQ(got.front(), 9000.0);
    EXPECT_EQ(got.back(), 12999.0);
    EXPECT_EQ(queue.overflowCount(), 904U);
}

TEST(SampleQueue, WakesTheConsumerOncePerEmptyToNonEmptyTransition) {
    SampleQueue queue(4096);
    ASSERT_GE(queue.wakeDescriptor(), 0);
    EXPECT_FALSE(readable(queue.wakeDescriptor()));
    queue.push(numberedSamples(0, 10));
    EXPECT_TRUE(readable(queue.wakeDescriptor()));
    queue.acknowledgeWake();
    EXPECT_FALSE(readable(queue.wakeDescriptor()));
    // Woken and acknowledged but not drained yet: a push wakes again (the consumer re-arms
    // before it drains, so nothing pushed meanwhile is left waiting).
    queue.push(numberedSamples(10, 10));
    EXPECT_TRUE(readable(queue.wakeDescriptor()));
    // Until acknowledged, further pushes do not write again.
    queue.push(numberedSamples(20, 10));
    queue.acknowledgeWake();
    EXPECT_FALSE(readable(queue.wakeDescriptor()));
    EXPECT_EQ(queue.drain([](const rehab::motion::NodeSample&) {}), 30U);
    // An empty batch is no transition.
    queue.push({});
    EXPECT_FALSE(readable(queue.wakeDescriptor()));
}

TEST(SampleQueue, HandsEverySampleFromOneThreadToAnotherInOrder) {
    // The consumer drains as fast as it can and the ring is large enough for the producer's
    // whole burst, so nothing may overflow; every sample must arrive once, in order.
    constexpr std::size_t kTotal = 250'000;
    constexpr std::size_t kBatch = 15;
    SampleQueue queue(1U << 18); // 262 144 slots: the whole burst fits
    std::thread producer([&] {
        for (std::size_t at = 0; at < kTotal; at += kBatch) {
            queue.push(numberedSamples(at, std::min(kBatch, kTotal - at)));
        }
    });
    std::size_t next = 0;
    bool inOrder = true;
    while (next < kTotal && inOrder) {
        if (readable(queue.wakeDescriptor())) {
            queue.acknowledgeWake();
        }
        queue.drain([&](const rehab::motion::NodeSample& s) {
            inOrder = inOrder && s.sample.timeS == static_cast<double>(next);
            ++next;
        });
    }
    producer.join();
    EXPECT_TRUE(inOrder) << "at sample " << next;
    EXPECT_EQ(next, kTotal);
    EXPECT_EQ(queue.overflowCount(), 0U);
}

// The hot path from the acquisition thread to the pose: the producer's copy into the ring and the
// pipeline's drain (fusion, framing, kinematics, angles, publication) allocate nothing once the
// session has started (STYLE.md, "Real-time path"). Counted on this thread, which plays both.
TEST(SampleQueue, PushAndDrainIntoThePipelineAllocateNothing) {
    const auto nodes = rehab::acquisition::fullBodyNodeSetup();
    auto output = std::make_shared<rehab::session::PipelineOutput>();
    rehab::session::Pipeline pipeline(output);
    ASSERT_TRUE(pipeline.configure(nodes, 100.0, 1.75));
    auto queue = std::make_shared<SampleQueue>(SampleQueue::capacityFor(nodes.size(), 100.0));
    pipeline.attachQueue(queue);
    // One instant of every node, standing still: gravity, the field, no rotation.
    std::vector<rehab::motion::NodeSample> batch(nodes.size());
    const auto instant = [&](int k) {
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            batch[i].nodeId = nodes[i].nodeId;
            batch[i].sample.timeS = 0.01 * k;
            batch[i].sample.accMPerS2 = {0.0, 0.0, 9.81};
            batch[i].sample.magMicroT = {20.0, 0.0, -40.0};
        }
    };
    for (int k = 0; k < 300; ++k) { // the filters and the framing settle
        instant(k);
        queue->push(batch);
        pipeline.drainQueue();
    }
    const std::uint64_t framesBefore = output->angleEndIndex();
    std::int64_t allocations = 0;
    {
        rehab::motion::test::AllocationCounter counter;
        for (int k = 300; k < 600; ++k) {
            instant(k);
            queue->push(batch);
            pipeline.drainQueue();
        }
        allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0);
    EXPECT_GE(output->angleEndIndex() - framesBefore, 299U) << "the samples were posed";
}
