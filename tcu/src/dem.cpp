#include "amtcal/tcu/dem.hpp"

namespace amtcal {
namespace tcu {
namespace {

constexpr uint8_t kCountMax = 0xFFU;

// Debounce profiles (counter steps per 1 ms report; see docs/DIAGNOSTICS.md).
//                                  inc dec  fail  pass  jump up  jump down
constexpr DemDebounceParams kElectrical{10, 2, 100, -100, true, 0, true, 0};     // fail 10 ms, heal 50 ms
constexpr DemDebounceParams kPlausibility{2, 1, 100, -100, true, 0, true, 0};    // fail 50 ms, heal 100 ms
constexpr DemDebounceParams kPressure{1, 1, 200, -200, true, 0, true, 0};        // fail 200 ms, heal 200 ms
constexpr DemDebounceParams kPerFrame{25, 5, 100, -100, false, 0, false, 0};     // 4 bad frames fail, 40 good heal
constexpr DemDebounceParams kOverrun{50, 1, 100, -100, false, 0, false, 0};      // 2 overruns close together
constexpr DemDebounceParams kDirect{1, 1, 1, -1, false, 0, false, 0};            // monitor reports Failed/Passed

constexpr uint8_t kAging = 40U;  // warm-up cycles, the usual OBD figure

constexpr uint32_t dtc_p(uint32_t code_hex) { return code_hex << 8U; }          // P-code: bits 15..14 = 00
constexpr uint32_t dtc_u(uint32_t code_hex) { return (0xC000U | code_hex) << 8U; }  // U-code: bits 15..14 = 11

uint8_t saturating_inc(uint8_t v) { return (v < kCountMax) ? static_cast<uint8_t>(v + 1U) : v; }

int16_t bounded(int32_t v, int16_t lo, int16_t hi) {
  return static_cast<int16_t>((v < lo) ? lo : ((v > hi) ? hi : v));
}

void set_bits(uint8_t& status, uint8_t bits) { status = static_cast<uint8_t>(status | bits); }
void clear_bits(uint8_t& status, uint8_t bits) { status = static_cast<uint8_t>(status & static_cast<uint8_t>(~bits)); }

void qualify_failed(DemEventState& ev, const DemEventParams& p, const DemFreezeFrame& environment) {
  if ((ev.status & kDtcTestFailed) == 0U) {
    ev.occurrences = saturating_inc(ev.occurrences);
  }
  if ((ev.status & kDtcTestFailedThisOperationCycle) == 0U) {
    ev.failed_cycles = saturating_inc(ev.failed_cycles);
  }
  set_bits(ev.status, static_cast<uint8_t>(kDtcTestFailed | kDtcTestFailedThisOperationCycle | kDtcPending |
                                           kDtcTestFailedSinceLastClear));
  clear_bits(ev.status,
             static_cast<uint8_t>(kDtcTestNotCompletedThisOperationCycle | kDtcTestNotCompletedSinceLastClear));
  ev.aging_cycles = 0U;
  if (((ev.status & kDtcConfirmed) == 0U) && (ev.failed_cycles >= p.confirmation_threshold)) {
    set_bits(ev.status, kDtcConfirmed);
    ev.freeze_frame = environment;
    ev.freeze_frame.valid = true;
  }
  if (p.warning_indicator && ((ev.status & kDtcConfirmed) != 0U)) {
    set_bits(ev.status, kDtcWarningIndicatorRequested);
  }
}

void qualify_passed(DemEventState& ev) {
  clear_bits(ev.status, static_cast<uint8_t>(kDtcTestFailed | kDtcTestNotCompletedThisOperationCycle |
                                             kDtcTestNotCompletedSinceLastClear));
}

void clear_event(DemEventState& ev) {
  ev.counter = 0;
  ev.status = kDtcStatusAfterClear;
  ev.failed_cycles = 0U;
  ev.aging_cycles = 0U;
  ev.occurrences = 0U;
  ev.freeze_frame = DemFreezeFrame{0U, 0.0F, 0.0F, 0.0F, 0.0F, 0.0F, 0.0F, Gear::Neutral, Gear::Neutral, false};
}

}  // namespace

DemParams default_dem_params() {
  // dtc, debounce, confirmation cycles, aging cycles, warning lamp
  return DemParams{{
      {dtc_p(0x1710U), kElectrical, 1U, kAging, true},    // GearPositionRange
      {dtc_p(0x1711U), kPlausibility, 1U, kAging, true},  // GearPositionRate
      {dtc_p(0x1712U), kElectrical, 1U, kAging, true},    // GatePositionRange
      {dtc_p(0x1713U), kPlausibility, 1U, kAging, true},  // GatePositionRate
      {dtc_p(0x1714U), kElectrical, 1U, kAging, true},    // ClutchPositionRange
      {dtc_p(0x1715U), kPlausibility, 1U, kAging, true},  // ClutchPositionRate
      {dtc_p(0x1720U), kPlausibility, 2U, kAging, true},  // SpeedPlausibility
      {dtc_p(0x1730U), kPressure, 1U, kAging, true},      // AccumulatorPressureLow
      {dtc_p(0x1740U), kElectrical, 1U, kAging, true},    // Pcv1OpenCircuit
      {dtc_p(0x1741U), kElectrical, 1U, kAging, true},    // Pcv1ShortCircuit
      {dtc_p(0x1742U), kElectrical, 1U, kAging, true},    // Pcv2OpenCircuit
      {dtc_p(0x1743U), kElectrical, 1U, kAging, true},    // Pcv2ShortCircuit
      {dtc_p(0x1744U), kElectrical, 1U, kAging, true},    // ClutchValveOpenCircuit
      {dtc_p(0x1745U), kElectrical, 1U, kAging, true},    // ClutchValveShortCircuit
      {dtc_p(0x1750U), kDirect, 1U, kAging, true},        // ShiftTimeout
      {dtc_u(0x0100U), kDirect, 1U, kAging, true},        // CanTimeoutEms
      {dtc_u(0x0121U), kDirect, 1U, kAging, false},       // CanTimeoutEsc
      {dtc_u(0x0103U), kDirect, 1U, kAging, false},       // CanTimeoutScu
      {dtc_p(0x1760U), kPerFrame, 2U, kAging, false},     // CanE2eError
      {dtc_p(0x0606U), kOverrun, 1U, kAging, true},       // StepOverrun
      {dtc_p(0x1771U), kElectrical, 1U, kAging, true},    // SensorSignalInvalid
  }};
}

void dem_init(DemState& state) { dem_clear(state); }

void dem_clear(DemState& state) {
  for (uint32_t i = 0U; i < kDemEventCount; ++i) {
    clear_event(state.event[i]);
  }
}

void dem_report(DemState& state, const DemParams& params, DemEvent event, DemReport report,
                const DemFreezeFrame& environment) {
  const uint32_t i = dem_index(event);
  if (i >= kDemEventCount) {
    return;
  }
  DemEventState& ev = state.event[i];
  const DemEventParams& p = params.event[i];
  const DemDebounceParams& d = p.debounce;
  switch (report) {
    case DemReport::Prefailed: {
      int32_t c = ev.counter;
      if (d.jump_up && (c < d.jump_up_value)) {
        c = d.jump_up_value;
      }
      ev.counter = bounded(c + d.increment, d.passed_threshold, d.failed_threshold);
      break;
    }
    case DemReport::Prepassed: {
      int32_t c = ev.counter;
      if (d.jump_down && (c > d.jump_down_value)) {
        c = d.jump_down_value;
      }
      ev.counter = bounded(c - d.decrement, d.passed_threshold, d.failed_threshold);
      break;
    }
    case DemReport::Failed:
      ev.counter = d.failed_threshold;
      break;
    case DemReport::Passed:
      ev.counter = d.passed_threshold;
      break;
    case DemReport::None:
    default:
      return;
  }
  if (ev.counter >= d.failed_threshold) {
    qualify_failed(ev, p, environment);
  } else if (ev.counter <= d.passed_threshold) {
    qualify_passed(ev);
  } else {
    // still debouncing: status unchanged
  }
}

void dem_restart_operation_cycle(DemState& state, const DemParams& params) {
  for (uint32_t i = 0U; i < kDemEventCount; ++i) {
    DemEventState& ev = state.event[i];
    const bool tested = (ev.status & kDtcTestNotCompletedThisOperationCycle) == 0U;
    const bool failed = (ev.status & kDtcTestFailedThisOperationCycle) != 0U;
    if (tested && !failed) {
      // A completed failure-free cycle: the pending bit goes, a confirmed DTC ages.
      clear_bits(ev.status, kDtcPending);
      if ((ev.status & kDtcConfirmed) != 0U) {
        ev.aging_cycles = saturating_inc(ev.aging_cycles);
        if (ev.aging_cycles >= params.event[i].aging_threshold) {
          clear_bits(ev.status, static_cast<uint8_t>(kDtcConfirmed | kDtcWarningIndicatorRequested));
          ev.aging_cycles = 0U;
          ev.failed_cycles = 0U;
          ev.freeze_frame.valid = false;
        }
      } else {
        ev.failed_cycles = 0U;  // confirmation needs failures in consecutive cycles
      }
    }
    clear_bits(ev.status, kDtcTestFailedThisOperationCycle);
    set_bits(ev.status, kDtcTestNotCompletedThisOperationCycle);
    ev.counter = 0;
  }
}

int8_t dem_fault_detection_counter(const DemState& state, const DemParams& params, DemEvent event) {
  const uint32_t i = dem_index(event);
  if (i >= kDemEventCount) {
    return 0;
  }
  const int32_t c = state.event[i].counter;
  const DemDebounceParams& d = params.event[i].debounce;
  if ((c > 0) && (d.failed_threshold > 0)) {
    return static_cast<int8_t>((c * 127) / d.failed_threshold);
  }
  if ((c < 0) && (d.passed_threshold < 0)) {
    return static_cast<int8_t>((c * 128) / -static_cast<int32_t>(d.passed_threshold));
  }
  return 0;
}

uint8_t dem_confirmed_dtc_count(const DemState& state) {
  uint8_t n = 0U;
  for (uint32_t i = 0U; i < kDemEventCount; ++i) {
    if ((state.event[i].status & kDtcConfirmed) != 0U) {
      ++n;
    }
  }
  return n;
}

bool dem_warning_indicator(const DemState& state) {
  bool on = false;
  for (uint32_t i = 0U; i < kDemEventCount; ++i) {
    on = on || ((state.event[i].status & kDtcWarningIndicatorRequested) != 0U);
  }
  return on;
}

}  // namespace tcu
}  // namespace amtcal
