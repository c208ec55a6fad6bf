// Counts heap allocations made by this thread while a Counting scope is
// alive. Link tests/support/allocation_counter.cpp into a test binary of its
// own: it interposes malloc, calloc and realloc (operator new uses malloc).
#pragma once

namespace limbmpc::testing {

long allocations_counted();

class CountAllocations {
 public:
  CountAllocations();
  ~CountAllocations();
  long count() const;

 private:
  long start_;
};

}  // namespace limbmpc::testing
