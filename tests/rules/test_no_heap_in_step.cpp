// docs/CODING_RULES.md rule 1 at run time: 10,000 TCU steps allocate nothing.
// operator new/delete are replaced for the whole test binary, and (outside AddressSanitizer,
// which owns malloc itself) the C allocator too, so an allocation from any path is counted.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "amtcal/tcu/tcu.hpp"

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

TEST(NoHeap, CounterSeesAnAllocation) {
  // The harness must be able to fail: deliberate allocations are counted, once each.
  g_allocations = 0;
  g_counting = true;
  int* volatile p = new int(7);
  g_counting = false;
  delete p;
  EXPECT_EQ(g_allocations.load(), 1);
#if AMTCAL_COUNT_MALLOC
  g_allocations = 0;
  g_counting = true;
  void* volatile q = std::malloc(24U);
  g_counting = false;
  std::free(q);
  EXPECT_EQ(g_allocations.load(), 1);
#endif
}

TEST(NoHeap, TenThousandTcuStepsAllocateNothing) {
  amtcal::tcu::TcuState state{};
  amtcal::tcu::tcu_init(state);
  const amtcal::tcu::TcuCalibration cal = amtcal::tcu::default_calibration();
  amtcal::tcu::TcuInputs in{};
  in.sensors.battery_voltage_V = 13.5F;
  float checksum = 0.0F;

  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 10000; ++k) {
    in.sensors.gear_position_mm = 10.0F + 0.002F * static_cast<float>(k);
    in.sensors.engine_speed_rpm = 1660.0F - 0.07F * static_cast<float>(k);
    const amtcal::tcu::TcuOutputs out = amtcal::tcu::tcu_step(state, cal, in);
    checksum += out.pcv1_duty + out.pcv2_duty;
  }
  g_counting = false;

  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_EQ(state.step_count, 10000U);
  EXPECT_TRUE(checksum == checksum);  // outputs were finite and used
}
