// Replacement global allocation functions that count calls while an AllocationCounter is alive.
#include "allocation_counter.h"

#include <cstdlib>
#include <new>

namespace {

// Thread-local so that allocations of other threads (none today) cannot make a test flaky.
thread_local int t_activeCounters = 0;
thread_local std::int64_t t_allocationCount = 0;

void* allocate(std::size_t size) {
    if (t_activeCounters > 0) {
        ++t_allocationCount;
    }
    return std::malloc(size == 0 ? 1 : size);
}

void* allocateAligned(std::size_t size, std::align_val_t alignment) {
    if (t_activeCounters > 0) {
        ++t_allocationCount;
    }
    const auto align = static_cast<std::size_t>(alignment);
    // aligned_alloc wants the size to be a multiple of the alignment.
    const std::size_t rounded = ((size == 0 ? 1 : size) + align - 1) / align * align;
    return std::aligned_alloc(align, rounded);
}

} // namespace

void* operator new(std::size_t size) {
    if (void* p = allocate(size)) {
        return p;
    }
    throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    return allocate(size);
}
void* operator new(std::size_t size, std::align_val_t alignment) {
    if (void* p = allocateAligned(size, alignment)) {
        return p;
    }
    throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
    return allocateAligned(size, alignment);
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
    std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
    std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
    std::free(p);
}

namespace rehab::motion::test {

AllocationCounter::AllocationCounter()
    : m_startCount(t_allocationCount) {
    ++t_activeCounters;
}
AllocationCounter::~AllocationCounter() {
    --t_activeCounters;
}
std::int64_t AllocationCounter::count() const {
    return t_allocationCount - m_startCount;
}

} // namespace rehab::motion::test
