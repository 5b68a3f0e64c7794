// SiL scenario files (TOML, docs/SCENARIOS.md): what to simulate, with which TCU settings,
// and what outcome is expected. Read with the strict config reader, so a bad file fails with
// file:line:column: field: reason and unknown keys are rejected.
#ifndef AMTCAL_CALIB_SCENARIO_HPP
#define AMTCAL_CALIB_SCENARIO_HPP

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "amtcal/calib/sil/sync_shift.hpp"
#include "amtcal/calib/sil/vehicle_scenario.hpp"

namespace amtcal::calib {

/// One swept trajectory duration: the scenario runs once per value.
struct Sweep {
  std::string parameter;  ///< "t1_ms", "t2_ms" or "t3_ms"
  std::vector<double> values_ms;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string expected;  ///< expected outcome / safe reaction, in words (documentation)
  SyncBenchSetup bench;
  SyncShiftRun run;
  std::vector<std::string> signals;  ///< extra trace signals (TraceRecorder names, "all")
  std::optional<Sweep> sweep;
  /// kind = "vehicle-shift": the complete TCU against the vehicle (bench, run and sweep unused).
  std::optional<VehicleScenario> vehicle;

  /// The runs of this scenario: one, or one per sweep value.
  std::vector<SyncShiftRun> runs() const;
};

/// The thesis default when no file is given: 1->2 synchronizer shift, middle pick (92, 182, 84) ms.
Scenario default_scenario();

/// Throws InputError (file:line:column: field: reason).
Scenario load_scenario(const std::filesystem::path& path);
Scenario parse_scenario(std::string_view text, const std::string& name);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_SCENARIO_HPP
