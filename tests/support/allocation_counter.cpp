#include "support/allocation_counter.hpp"

#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}

namespace {
thread_local long g_allocations = 0;
thread_local int g_depth = 0;
}  // namespace

extern "C" void* malloc(std::size_t size) {
  if (g_depth > 0) ++g_allocations;
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t count, std::size_t size) {
  if (g_depth > 0) ++g_allocations;
  return __libc_calloc(count, size);
}
extern "C" void* realloc(void* p, std::size_t size) {
  if (g_depth > 0) ++g_allocations;
  return __libc_realloc(p, size);
}

namespace limbmpc::testing {

long allocations_counted() { return g_allocations; }
CountAllocations::CountAllocations() : start_(g_allocations) { ++g_depth; }
CountAllocations::~CountAllocations() { --g_depth; }
long CountAllocations::count() const { return g_allocations - start_; }

}  // namespace limbmpc::testing
