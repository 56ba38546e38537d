// Every allocation the program makes is counted, so a test or a benchmark can say that a stretch
// of code made none. Include this in exactly one file of a program: it replaces the global
// operator new and delete.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace avatara::test {
inline std::atomic<long> allocations{0};
inline long allocationCount() { return allocations.load(std::memory_order_relaxed); }
}  // namespace avatara::test

// operator new is malloc here, so free is its match; GCC cannot see that.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  avatara::test::allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
// The nothrow forms too (std::stable_sort's temporary buffer uses them), so every delete below
// frees what this malloc gave.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  avatara::test::allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop
