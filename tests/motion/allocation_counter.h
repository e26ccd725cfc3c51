// Counts heap allocations made through the global operator new while a counter is alive, so that
// tests can prove a real-time path does not allocate. The replacement operators live in
// allocation_counter.cpp and apply to the whole test executable.
#pragma once

#include <cstdint>

namespace rehab::motion::test {

/// Counts the allocations on the constructing thread between construction and destruction.
class AllocationCounter {
public:
    AllocationCounter();
    ~AllocationCounter();
    AllocationCounter(const AllocationCounter&) = delete;
    AllocationCounter& operator=(const AllocationCounter&) = delete;

    std::int64_t count() const;

private:
    std::int64_t m_startCount = 0;
};

} // namespace rehab::motion::test
