// Vehicle scenarios (scenario kind "vehicle-shift", docs/SCENARIOS.md §3): the complete TCU
// against the plant with engine, driveline and vehicle, one run per listed shift, each from its
// own driving state (or the launch from standstill), with an optional injected fault and the
// expected outcome (completion, or the documented safe reaction of docs/DIAGNOSTICS.md).
#ifndef AMTCAL_CALIB_VEHICLE_SCENARIO_HPP
#define AMTCAL_CALIB_VEHICLE_SCENARIO_HPP

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "amtcal/calib/formats/config.hpp"
#include "amtcal/calib/sil/vehicle_shift.hpp"

namespace amtcal::calib {

/// The largest sensor-noise seed a scenario file or --seed accepts: TOML integers are int64.
inline constexpr std::uint64_t kMaxNoiseSeed = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());

struct VehicleExpectation {
  bool completes = true;  ///< every run's shift ends synchronized (target engaged, clutch closed, n_e = n1)
  std::vector<std::string>
      dtcs;  ///< DemEvent names that must be set (testFailed or confirmed) (docs/DIAGNOSTICS.md), e.g. "ShiftTimeout"
  bool no_other_dtcs = true;                ///< and no other DTC
  std::optional<int> fault_reaction_level;  ///< the highest TcuOutputs::fault_reaction_level reached
  std::optional<bool> warning_lamp;
  std::optional<int> final_gear;  ///< plant's engaged gear and the TCU's gear at the end (0 neutral)
  /// Locks of the sleeve on the ring in the engagement of a completed shift: one per attempt
  /// (a retry that engages locks twice); more is a lift-off and re-impact.
  int ring_locks = 1;
};

struct VehicleScenario {
  std::vector<std::string> shift_names;  ///< "1-2", ... (one run each)
  std::vector<VehicleShiftSetup> runs;
  VehicleExpectation expect;
};

/// Reads [vehicle], [fault] and [expect] of a "vehicle-shift" scenario (throws InputError).
VehicleScenario read_vehicle_scenario(ConfigTable& root);

/// DemEvent name (the enum's identifier) -> id; nullopt for an unknown name.
std::optional<std::uint8_t> dem_event_from_name(const std::string& name);
const char* dem_event_name(std::uint8_t id);

/// One line about a run: trigger, engine synchronization, final gear, DTCs, reaction.
std::string vehicle_run_summary(const VehicleShiftResult& r);

/// What a run did against the expectation: empty = as expected, else the reasons.
std::vector<std::string> check_vehicle_run(const VehicleExpectation& expect, const VehicleShiftResult& r);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_VEHICLE_SCENARIO_HPP
