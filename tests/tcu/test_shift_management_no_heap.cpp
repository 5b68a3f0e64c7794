// docs/CODING_RULES.md rule 1 for the shift-management units: 10,000 steps of the composed
// step (CAN rx/tx with E2E, monitors, DEM, fault reaction, strategy) closed over the
// gear-shift state machine and its actuator test double allocate nothing.
// Same harness as tests/rules/test_no_heap_in_step.cpp: operator new/delete and (outside
// AddressSanitizer) the C allocator are replaced for the whole binary and counted.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "amtcal/tcu/gear_shift_state_machine.hpp"
#include "amtcal/tcu/shift_management.hpp"
#include "shift_management_driver.hpp"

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

TEST(ShiftManagementNoHeap, CounterSeesAnAllocation) {
  g_allocations = 0;
  g_counting = true;
  int* volatile p = new int(7);
  g_counting = false;
  delete p;
  EXPECT_EQ(g_allocations.load(), 1);
}

TEST(ShiftManagementNoHeap, TenThousandStepsAllocateNothing) {
  using namespace amtcal::tcu;
  const ShiftManagementParams params = default_shift_management_params();
  ShiftManagementState state{};
  shift_management_init(state);
  testing_support::SimulatedVehicle car;
  car.gear = Gear::First;
  car.vehicle_speed_kmh = 10.0F;
  car.accel_kmh_per_s = 5.0F;  // 10 -> 60 km/h: upshifts 1 -> 2 -> 3
  ShiftManagementInputs in{};
  ShiftManagementOutputs out{};
  const GearShiftParams shift_params = default_gear_shift_params();
  GearShiftState machine{};
  gear_shift_init(machine, Gear::First);
  testing_support::ActuatorDouble actuators;
  GearShiftOutput shift{};
  uint32_t frames_sent = 0U;
  uint32_t shifts_finished = 0U;

  g_allocations = 0;
  g_counting = true;
  for (uint32_t ms = 0U; ms < 10000U; ++ms) {
    car.engine_ecu_alive = (ms < 4000U) || (ms > 6000U);  // timeout, DTC and reaction paths too
    car.inputs(ms, in);
    if (ms % 97U == 0U && in.rx_frame_count > 0U) {
      car.frames[0].data[0] = static_cast<uint8_t>(car.frames[0].data[0] ^ 0x01U);  // CRC error path
    }
    in.engaged_gear = shift.engaged_gear;
    in.shift_active = shift.shift_active;
    in.shift_elapsed_ms = shift.shift_elapsed_ms;
    in.shift_finished = shift.shift_finished;
    in.shift_timed_out = shift.shift_timed_out;
    shift_management_step(state, params, in, out);
    shift = gear_shift_step(machine, shift_params,
                            GearShiftInputs{out.strategy.target_gear, out.reaction.shift_permitted || out.reaction.force_gear,
                                            actuators.feedback()});
    actuators.update(shift.command);
    car.gear = shift.engaged_gear;
    frames_sent += out.tx_frame_count;
    shifts_finished += shift.shift_finished ? 1U : 0U;
  }
  g_counting = false;

  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_EQ(state.time_ms, 10000U);
  EXPECT_EQ(frames_sent, 1000U + 100U);  // TCU_Status every 10 ms, TCU_Diag every 100 ms
  EXPECT_TRUE(dem_status_bit(state.dem, DemEvent::CanTimeoutEms, kDtcConfirmed)) << "the fault paths ran";
  EXPECT_GE(shifts_finished, 2U) << "the state machine shifted";
}
