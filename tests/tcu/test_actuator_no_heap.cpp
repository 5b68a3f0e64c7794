// docs/CODING_RULES.md rule 1 at run time for the actuator control: 10,000 complete steps
// (trajectory, ASMC with fuzzy tuner, SMPC and SMSC, clutch slip control, three current loops)
// allocate nothing. The allocator replacement is the one of tests/rules/test_no_heap_in_step.cpp
// (operator new/delete, and outside AddressSanitizer the C allocator).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <new>

#include "amtcal/tcu/actuator_control.hpp"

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

TEST(ActuatorNoHeap, CounterSeesAnAllocation) {
  g_allocations = 0;
  g_counting = true;
  int* volatile p = new int(7);
  g_counting = false;
  delete p;
  EXPECT_EQ(g_allocations.load(), 1);
}

TEST(ActuatorNoHeap, TenThousandActuatorStepsAllocateNothing) {
  using namespace amtcal::tcu;
  ActuatorControlState state{};
  actuator_control_init(state);
  const ActuatorCalibration cal = default_actuator_calibration();
  ActuatorCommand cmd{SyncMode::Shift, Gear::Second, 20.0F, ClutchMode::Slip, 4.0F, 300.0F};
  ActuatorMeasurements m{};
  m.battery_voltage_V = 13.5F;
  float checksum = 0.0F;

  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 10000; ++k) {
    // A new shift every 500 ms (Off for one step restarts the trajectory), inputs always moving.
    cmd.sync_mode = ((k % 500) == 499) ? SyncMode::Off : SyncMode::Shift;
    cmd.target_gear = ((k / 500) % 2 == 0) ? Gear::Second : Gear::First;
    m.gear_position_mm = 20.0F + 0.001F * static_cast<float>(k % 1000);
    m.clutch_position_mm = 4.0F + 0.0005F * static_cast<float>(k % 700);
    m.speed_diff_rad_s = -30.0F + 0.003F * static_cast<float>(k % 1000);
    m.clutch_slip_rpm = 250.0F + 0.01F * static_cast<float>(k % 300);
    m.pcv1_current_A = 0.7F;
    m.pcv2_current_A = 0.6F;
    m.clutch_valve_current_A = 1.0F;
    const ActuatorControlOutput out = actuator_control_step(state, cal, cmd, m);
    checksum += out.pcv1_duty + out.pcv2_duty + out.clutch_valve_duty;
  }
  g_counting = false;

  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(std::isfinite(checksum));
}

TEST(ActuatorNoHeap, NonFiniteMeasurementsNeverReachTheDuties) {
  using namespace amtcal::tcu;
  ActuatorControlState state{};
  actuator_control_init(state);
  const ActuatorCalibration cal = default_actuator_calibration();
  const ActuatorCommand cmd{SyncMode::Shift, Gear::Second, 20.0F, ClutchMode::Slip, 4.0F, 300.0F};
  const float nan = std::nanf("");
  const float inf = std::numeric_limits<float>::infinity();
  for (int k = 0; k < 300; ++k) {
    const ActuatorMeasurements m{(k % 2) ? nan : 21.0F, inf, nan, -inf, nan, inf, nan, (k % 3) ? nan : 13.5F};
    const ActuatorControlOutput out = actuator_control_step(state, cal, cmd, m);
    for (float d : {out.pcv1_duty, out.pcv2_duty, out.clutch_valve_duty}) {
      ASSERT_TRUE(std::isfinite(d));
      ASSERT_LE(std::fabs(d), 1.0F);
    }
    ASSERT_TRUE(std::isfinite(out.pcv1_current_target_A) && std::isfinite(out.pcv2_current_target_A) &&
                std::isfinite(out.clutch_valve_current_target_A));
  }
}
