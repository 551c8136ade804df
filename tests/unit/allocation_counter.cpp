// (GCC warns that free() meets operator new here; this file replaces both, so it is right.)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> gCounting{false};
std::atomic<std::uint64_t> gAllocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (gCounting.load(std::memory_order_relaxed)) gAllocations.fetch_add(1);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace naokick::test {

CountAllocations::CountAllocations() {
  gAllocations = 0;
  gCounting = true;
}
CountAllocations::~CountAllocations() { gCounting = false; }
std::uint64_t CountAllocations::count() const { return gAllocations.load(); }

}  // namespace naokick::test
