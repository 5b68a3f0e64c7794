// Diagnostic event manager: counter-based debouncing worked through by hand, the ISO 14229-1
// status byte over operation cycles, confirmation, aging and freeze frames.
#include <gtest/gtest.h>

#include "amtcal/tcu/dem.hpp"

using namespace amtcal::tcu;

namespace {

constexpr DemEvent kE = DemEvent::SpeedPlausibility;

DemFreezeFrame env(uint32_t t_ms, float n_e) {
  return DemFreezeFrame{t_ms, n_e, 1900.0F, 1000.0F, 35.5F, 40.0F, 31.0F, Gear::Second, Gear::Third, false};
}

struct Dem {
  DemParams params = default_dem_params();
  DemState state{};
  Dem() { dem_init(state); }
  void report(DemReport r, uint32_t t = 0) { dem_report(state, params, kE, r, env(t, 2000.0F)); }
  int16_t counter() const { return state.event[dem_index(kE)].counter; }
  uint8_t status() const { return state.event[dem_index(kE)].status; }
  void cycle() { dem_restart_operation_cycle(state, params); }
};

}  // namespace

TEST(Dem, DefaultTableHasADistinctDtcPerEvent) {
  const DemParams p = default_dem_params();
  for (uint32_t a = 0; a < kDemEventCount; ++a) {
    EXPECT_NE(p.event[a].dtc, 0U);
    EXPECT_GT(p.event[a].debounce.failed_threshold, 0);
    EXPECT_LT(p.event[a].debounce.passed_threshold, 0);
    EXPECT_GE(p.event[a].confirmation_threshold, 1U);
    for (uint32_t b = a + 1; b < kDemEventCount; ++b) {
      EXPECT_NE(p.event[a].dtc, p.event[b].dtc);
    }
  }
  // SAE J2012 encoding: P0606 -> 0x0606, U0100 -> 0xC100 (then the failure type byte).
  EXPECT_EQ(p.event[dem_index(DemEvent::StepOverrun)].dtc, 0x060600U);
  EXPECT_EQ(p.event[dem_index(DemEvent::CanTimeoutEms)].dtc, 0xC10000U);
  EXPECT_EQ(p.event[dem_index(DemEvent::CanTimeoutEsc)].dtc, 0xC12100U);
}

TEST(Dem, CounterBasedDebounceSequenceWithJumps) {
  Dem d;
  // increment 3, decrement 2, failed at 10, passed at -6, jump up/down to 0.
  d.params.event[dem_index(kE)].debounce = DemDebounceParams{3, 2, 10, -6, true, 0, true, 0};
  struct Row {
    DemReport report;
    int16_t counter;
    bool test_failed;
  };
  const Row rows[] = {
      {DemReport::Prefailed, 3, false},  {DemReport::Prefailed, 6, false},
      {DemReport::Prefailed, 9, false},  {DemReport::Prepassed, -2, false},  // jump down to 0, then -2
      {DemReport::Prepassed, -4, false}, {DemReport::Prefailed, 3, false},   // jump up to 0, then +3
      {DemReport::Prefailed, 6, false},  {DemReport::Prefailed, 9, false},
      {DemReport::Prefailed, 10, true},  // clamped at the threshold: qualified failed
      {DemReport::Prefailed, 10, true},  {DemReport::Prepassed, -2, true},   // debouncing: status kept
      {DemReport::Prepassed, -4, true},  {DemReport::Prepassed, -6, false},  // qualified passed
      {DemReport::Prepassed, -6, false}, {DemReport::Failed, 10, true},      // direct report
      {DemReport::Passed, -6, false},    {DemReport::None, -6, false},
  };
  int k = 0;
  for (const Row& r : rows) {
    d.report(r.report);
    EXPECT_EQ(d.counter(), r.counter) << "row " << k;
    EXPECT_EQ((d.status() & kDtcTestFailed) != 0U, r.test_failed) << "row " << k;
    ++k;
  }
}

TEST(Dem, WithoutJumpsTheCounterWalksBack) {
  Dem d;
  d.params.event[dem_index(kE)].debounce = DemDebounceParams{3, 2, 10, -6, false, 0, false, 0};
  d.report(DemReport::Prefailed);
  d.report(DemReport::Prefailed);
  d.report(DemReport::Prefailed);
  d.report(DemReport::Prepassed);
  EXPECT_EQ(d.counter(), 7);
}

TEST(Dem, FaultDetectionCounterScaling) {
  Dem d;
  d.params.event[dem_index(kE)].debounce = DemDebounceParams{25, 16, 100, -64, false, 0, false, 0};
  d.report(DemReport::Prefailed);  // 25 of 100 -> 25 * 127 / 100 = 31
  EXPECT_EQ(dem_fault_detection_counter(d.state, d.params, kE), 31);
  d.report(DemReport::Failed);
  EXPECT_EQ(dem_fault_detection_counter(d.state, d.params, kE), 127);
  d.report(DemReport::Passed);
  EXPECT_EQ(dem_fault_detection_counter(d.state, d.params, kE), -128);
  d.report(DemReport::Prefailed);
  d.report(DemReport::Prepassed);  // -64 + 25 - 16 = -55 -> -55 * 128 / 64 = -110
  EXPECT_EQ(dem_fault_detection_counter(d.state, d.params, kE), -110);
}

TEST(Dem, StatusByteOverOperationCycles) {
  Dem d;
  d.params.event[dem_index(kE)].confirmation_threshold = 1U;
  d.params.event[dem_index(kE)].aging_threshold = 2U;
  EXPECT_EQ(d.status(), 0x50U);  // testNotCompleted since clear and this cycle
  d.report(DemReport::Failed);
  // TF | TFTOC | pending | confirmed | TFSLC | warning indicator
  EXPECT_EQ(d.status(), 0x01U | 0x02U | 0x04U | 0x08U | 0x20U | 0x80U);
  d.report(DemReport::Passed);
  EXPECT_EQ(d.status(), 0x02U | 0x04U | 0x08U | 0x20U | 0x80U);
  d.cycle();  // failed in this cycle: pending stays; TFTOC cleared, TNCTOC set
  EXPECT_EQ(d.status(), 0x04U | 0x08U | 0x20U | 0x40U | 0x80U);
  d.cycle();  // not tested in that cycle: nothing changes but TNCTOC
  EXPECT_EQ(d.status(), 0x04U | 0x08U | 0x20U | 0x40U | 0x80U);
  d.report(DemReport::Passed);
  EXPECT_EQ(d.status(), 0x04U | 0x08U | 0x20U | 0x80U);
  d.cycle();  // tested and passed: pending cleared, aging 1 of 2
  EXPECT_EQ(d.status(), 0x08U | 0x20U | 0x40U | 0x80U);
  d.report(DemReport::Passed);
  d.cycle();  // aging 2 of 2: confirmed and warning go; TFSLC stays until a clear
  EXPECT_EQ(d.status(), 0x20U | 0x40U);
  EXPECT_FALSE(d.state.event[dem_index(kE)].freeze_frame.valid);
  dem_clear(d.state);
  EXPECT_EQ(d.status(), 0x50U);
}

TEST(Dem, ConfirmationNeedsFailuresInConsecutiveCyclesAndCapturesTheFreezeFrame) {
  Dem d;  // SpeedPlausibility: confirmation threshold 2 in the default table
  ASSERT_EQ(d.params.event[dem_index(kE)].confirmation_threshold, 2U);
  d.report(DemReport::Failed, 1000);
  EXPECT_EQ(d.status() & (kDtcPending | kDtcConfirmed), kDtcPending);
  EXPECT_FALSE(d.state.event[dem_index(kE)].freeze_frame.valid);
  d.report(DemReport::Passed);
  d.cycle();
  d.report(DemReport::Passed);  // a clean cycle in between
  d.cycle();
  d.report(DemReport::Failed, 2000);
  EXPECT_EQ(d.status() & kDtcConfirmed, 0U) << "failures were not in consecutive cycles";
  d.cycle();
  dem_report(d.state, d.params, kE, DemReport::Failed, env(3000, 4321.0F));
  EXPECT_NE(d.status() & kDtcConfirmed, 0U);
  const DemFreezeFrame& ff = d.state.event[dem_index(kE)].freeze_frame;
  EXPECT_TRUE(ff.valid);
  EXPECT_EQ(ff.time_ms, 3000U);
  EXPECT_FLOAT_EQ(ff.engine_speed_rpm, 4321.0F);
  EXPECT_FLOAT_EQ(ff.accumulator_pressure_bar, 40.0F);
  EXPECT_EQ(ff.current_gear, Gear::Second);
  EXPECT_EQ(ff.target_gear, Gear::Third);
  // Later failures keep the first confirmed freeze frame.
  d.report(DemReport::Passed);
  dem_report(d.state, d.params, kE, DemReport::Failed, env(9000, 1111.0F));
  EXPECT_EQ(d.state.event[dem_index(kE)].freeze_frame.time_ms, 3000U);
  // testFailed 0->1 transitions: t=1000, t=2000 (testFailed then stays set across the cycle
  // restart, so t=3000 is no new occurrence), t=9000.
  EXPECT_EQ(d.state.event[dem_index(kE)].occurrences, 3U);
  EXPECT_EQ(dem_confirmed_dtc_count(d.state), 1U);
  EXPECT_TRUE(dem_warning_indicator(d.state));
}

TEST(Dem, RestartResetsTheDebounceCounter) {
  Dem d;
  d.report(DemReport::Prefailed);
  ASSERT_NE(d.counter(), 0);
  d.cycle();
  EXPECT_EQ(d.counter(), 0);
}

TEST(Dem, LatestConfirmedDtcIsTheOneConfirmedLastAndStaysAfterAging) {
  DemParams p = default_dem_params();
  DemState s{};
  dem_init(s);
  EXPECT_EQ(dem_latest_confirmed_dtc(s, p).dtc, 0U);
  EXPECT_EQ(dem_latest_confirmed_dtc(s, p).status, 0U);
  // Direct-debounced events (Failed qualifies at once, confirmation after one cycle).
  dem_report(s, p, DemEvent::CanTimeoutEms, DemReport::Failed, env(10, 800.0F));
  EXPECT_EQ(dem_latest_confirmed_dtc(s, p).dtc, 0xC10000U);  // U0100
  // testFailed, testFailedThisOperationCycle, pending, confirmed, testFailedSinceLastClear,
  // warningIndicatorRequested (the EMS timeout lights the lamp).
  EXPECT_EQ(dem_latest_confirmed_dtc(s, p).status, 0xAFU);
  dem_report(s, p, DemEvent::ShiftTimeout, DemReport::Failed, env(20, 800.0F));
  EXPECT_EQ(dem_latest_confirmed_dtc(s, p).dtc, 0x175000U);  // P1750
  // Failing again while confirmed does not make U0100 the latest confirmation.
  dem_report(s, p, DemEvent::CanTimeoutEms, DemReport::Passed, env(30, 800.0F));
  dem_report(s, p, DemEvent::CanTimeoutEms, DemReport::Failed, env(40, 800.0F));
  EXPECT_EQ(dem_latest_confirmed_dtc(s, p).dtc, 0x175000U);
  // P1750 heals and ages out over failure-free cycles: it stays the latest, its status without
  // the confirmed bit (testNotCompletedThisOperationCycle after each restart).
  dem_report(s, p, DemEvent::ShiftTimeout, DemReport::Passed, env(50, 800.0F));
  p.event[dem_index(DemEvent::ShiftTimeout)].aging_threshold = 1U;
  dem_restart_operation_cycle(s, p);  // clears testFailedThisOperationCycle, still pending
  dem_report(s, p, DemEvent::ShiftTimeout, DemReport::Passed, env(60, 800.0F));
  dem_restart_operation_cycle(s, p);  // a tested failure-free cycle: pending goes, ages out
  const DemDtcRecord aged = dem_latest_confirmed_dtc(s, p);
  EXPECT_EQ(aged.dtc, 0x175000U);
  EXPECT_EQ(aged.status & kDtcConfirmed, 0U);
  EXPECT_EQ(aged.status, kDtcTestFailedSinceLastClear | kDtcTestNotCompletedThisOperationCycle);
  dem_clear(s);
  EXPECT_EQ(dem_latest_confirmed_dtc(s, p).dtc, 0U);
  EXPECT_EQ(dem_latest_confirmed_dtc(s, p).status, 0U);
}
