#include "amtcal/tcu/dem.hpp"

namespace amtcal {
namespace tcu {
namespace {

constexpr uint8_t kCountMax = 0xFFU;

uint8_t saturating_inc(uint8_t v) { return (v < kCountMax) ? static_cast<uint8_t>(v + 1U) : v; }

int16_t bounded(int32_t v, int16_t lo, int16_t hi) { return static_cast<int16_t>((v < lo) ? lo : ((v > hi) ? hi : v)); }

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

void dem_init(DemState& state) { dem_clear(state); }

void dem_clear(DemState& state) {
  for (uint32_t i = 0U; i < kDemEventCount; ++i) {
    clear_event(state.event[i]);
  }
  state.latest_confirmed = 0U;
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
    const bool was_confirmed = (ev.status & kDtcConfirmed) != 0U;
    qualify_failed(ev, p, environment);
    if (!was_confirmed && ((ev.status & kDtcConfirmed) != 0U)) {
      state.latest_confirmed = static_cast<uint8_t>(i + 1U);
    }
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

DemDtcRecord dem_latest_confirmed_dtc(const DemState& state, const DemParams& params) {
  const uint32_t n = state.latest_confirmed;
  if ((n == 0U) || (n > kDemEventCount)) {
    return DemDtcRecord{0U, 0U};
  }
  return DemDtcRecord{params.event[n - 1U].dtc, state.event[n - 1U].status};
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
