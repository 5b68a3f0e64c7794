// Diagnostic event manager in the manner of AUTOSAR Dem: counter-based debouncing per event
// (fault detection counter with prefailed/prepassed steps and jump-up/jump-down), the
// ISO 14229-1 DTC status byte, operation cycles with confirmation and aging, and one freeze
// frame per event captured when its DTC is confirmed. Fixed storage, no heap.
#ifndef AMTCAL_TCU_DEM_HPP
#define AMTCAL_TCU_DEM_HPP

#include <cstdint>

#include "amtcal/tcu/diagnostic_events.hpp"
#include "amtcal/tcu/tcu_io.hpp"

namespace amtcal {
namespace tcu {

// DTC status bits (ISO 14229-1 DTCStatusMask).
constexpr uint8_t kDtcTestFailed = 0x01U;
constexpr uint8_t kDtcTestFailedThisOperationCycle = 0x02U;
constexpr uint8_t kDtcPending = 0x04U;
constexpr uint8_t kDtcConfirmed = 0x08U;
constexpr uint8_t kDtcTestNotCompletedSinceLastClear = 0x10U;
constexpr uint8_t kDtcTestFailedSinceLastClear = 0x20U;
constexpr uint8_t kDtcTestNotCompletedThisOperationCycle = 0x40U;
constexpr uint8_t kDtcWarningIndicatorRequested = 0x80U;
constexpr uint8_t kDtcStatusAfterClear =
    static_cast<uint8_t>(kDtcTestNotCompletedSinceLastClear | kDtcTestNotCompletedThisOperationCycle);

}  // namespace tcu
}  // namespace amtcal

// struct DemDebounceParams: counter-based debouncing (AUTOSAR DemDebounceCounterBased). Prefailed
// adds increment, prepassed subtracts decrement; failed_threshold (> 0) qualifies the event failed,
// passed_threshold (< 0) passed. With jump_up a prefailed while the counter is below jump_up_value
// first sets it to jump_up_value (then steps); jump_down likewise.
// struct DemEventParams (per event: DTC, debounce, confirmation, aging, lamp), struct DemParams (one
// per DemEvent) and constexpr default_dem_params() (the DTC table of docs/DIAGNOSTICS.md), generated
// from tcu/calibration/schema.toml.
#include "amtcal/tcu/schema/dem_debounce_params_struct.hpp"
#include "amtcal/tcu/schema/dem_defaults.hpp"
#include "amtcal/tcu/schema/dem_event_params_struct.hpp"
#include "amtcal/tcu/schema/dem_params_struct.hpp"

namespace amtcal {
namespace tcu {

/// Environment data stored with a DTC (also what the caller supplies at each report).
struct DemFreezeFrame {
  uint32_t time_ms;  ///< TCU time (steps since init)
  float engine_speed_rpm;
  float input_shaft_speed_rpm;
  float output_shaft_speed_rpm;
  float vehicle_speed_kmh;
  float accumulator_pressure_bar;
  float gear_position_mm;
  Gear current_gear;
  Gear target_gear;
  bool valid;  ///< false until captured
};

struct DemEventState {
  int16_t counter;        ///< internal fault detection counter
  uint8_t status;         ///< DTC status byte
  uint8_t failed_cycles;  ///< operation cycles with a failure (towards confirmation)
  uint8_t aging_cycles;   ///< failure-free cycles while confirmed (towards aging)
  uint8_t occurrences;    ///< testFailed 0 -> 1 transitions since clear, saturating
  DemFreezeFrame freeze_frame;
};

struct DemState {
  DemEventState event[kDemEventCount];
  /// 1 + index of the event whose DTC became confirmed last since the last clear (ISO 14229-1
  /// reportMostRecentConfirmedDTC); 0 when none has, so a zeroed state means none.
  uint8_t latest_confirmed;
};

/// A DTC and its status byte as the TCU reports them.
struct DemDtcRecord {
  uint32_t dtc;    ///< 3-byte DTC; 0 = none
  uint8_t status;  ///< ISO 14229-1 status byte now; 0 with dtc 0
};

/// As after a clear: every status 0x50, counters 0, no freeze frames.
void dem_init(DemState& state);

/// Processes one monitor result; environment is stored as the freeze frame if this
/// result confirms the DTC.
void dem_report(DemState& state, const DemParams& params, DemEvent event, DemReport report,
                const DemFreezeFrame& environment);

/// Ends the running operation cycle and starts the next (driving cycle / ignition).
void dem_restart_operation_cycle(DemState& state, const DemParams& params);

/// ClearDiagnosticInformation for every DTC.
void dem_clear(DemState& state);

/// AUTOSAR FDC: the counter scaled to -128..127 (127 = failed threshold reached).
int8_t dem_fault_detection_counter(const DemState& state, const DemParams& params, DemEvent event);

constexpr bool dem_status_bit(const DemState& state, DemEvent event, uint8_t bit) {
  return (state.event[dem_index(event)].status & bit) != 0U;
}

uint8_t dem_confirmed_dtc_count(const DemState& state);
/// The most recently confirmed DTC since the last clear with its current status (kept after
/// it ages out, as ISO 14229-1 keeps it); {0, 0} when none has been confirmed.
DemDtcRecord dem_latest_confirmed_dtc(const DemState& state, const DemParams& params);
bool dem_warning_indicator(const DemState& state);

}  // namespace tcu
}  // namespace amtcal

#endif  // AMTCAL_TCU_DEM_HPP
