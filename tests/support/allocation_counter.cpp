#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void note_allocation() {
  if (g_counting.load(std::memory_order_relaxed)) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
}
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
#define AMTCAL_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AMTCAL_COUNT_MALLOC 0
#endif
#endif
#ifndef AMTCAL_COUNT_MALLOC
#define AMTCAL_COUNT_MALLOC 1
#endif

#if AMTCAL_COUNT_MALLOC
// glibc's own entry points: the replacements below interpose malloc & co. for the whole
// process (libstdc++'s operator new included) and forward to them.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) {
  note_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  note_allocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  note_allocation();
  return __libc_realloc(p, size);
}
void free(void* p) { __libc_free(p); }
}
namespace {
void* uncounted_malloc(std::size_t size) { return __libc_malloc(size); }
void uncounted_free(void* p) { __libc_free(p); }
}  // namespace
#else
namespace {
void* uncounted_malloc(std::size_t size) { return std::malloc(size); }
void uncounted_free(void* p) { std::free(p); }
}  // namespace
#endif

void* operator new(std::size_t size) {
  note_allocation();
  void* p = uncounted_malloc(size == 0U ? 1U : size);
  if (p == nullptr) {
    throw std::bad_alloc();
  }
  return p;
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { uncounted_free(p); }
void operator delete[](void* p) noexcept { uncounted_free(p); }
void operator delete(void* p, std::size_t) noexcept { uncounted_free(p); }
void operator delete[](void* p, std::size_t) noexcept { uncounted_free(p); }

namespace amtcal::test {

bool counts_c_allocator() { return AMTCAL_COUNT_MALLOC != 0; }

void start_counting_allocations() {
  g_allocations = 0;
  g_counting = true;
}

long stop_counting_allocations() {
  g_counting = false;
  return g_allocations.load();
}

}  // namespace amtcal::test
