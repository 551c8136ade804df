#pragma once
// Counts heap allocations while a test asks it to. Link allocation_counter.cpp into a test
// executable of its own: it replaces the global operator new and delete.

#include <cstdint>

namespace naokick::test {

/// Counts every operator new between construction and destruction (one scope at a time).
class CountAllocations {
 public:
  CountAllocations();
  ~CountAllocations();
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;
  /// Allocations seen so far in this scope.
  std::uint64_t count() const;
};

}  // namespace naokick::test
