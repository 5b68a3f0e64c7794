// amtcal-sil --scenario FILE runs vehicle scenarios too: trace written, summary printed, exit 0
// when the run meets the file's [expect], 1 when not.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "scratch_dir.hpp"
#include "text_file.hpp"

namespace {

using amtcal::test::read_text;

/// A file in this process's scratch directory (removed at exit).
std::filesystem::path temp(const std::string& name) {
  static const amtcal::test::ScratchDir scratch("vehicle_cli");
  return scratch / name;
}

int exit_code_of(const std::string& args, const std::filesystem::path& stdout_file) {
  const std::string cmd = std::string(AMTCAL_SIL_EXE) + " " + args + " > " + stdout_file.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(VehicleCli, RunsAVehicleScenarioFileAndWritesItsTrace) {
  const std::filesystem::path out = temp("trace.csv"), log = temp("log.txt");
  const std::string file = std::string(AMTCAL_SCENARIO_DIR) + "/fault_valve_open_circuit_clutch.toml";
  EXPECT_EQ(exit_code_of("--scenario " + file + " --signals clutch_position_mm --out " + out.string(), log), 0)
      << read_text(log);
  EXPECT_NE(read_text(log).find("ClutchValveOpenCircuit"), std::string::npos) << read_text(log);
  const std::string trace = read_text(out);
  EXPECT_NE(trace.find("clutch_position_mm"), std::string::npos);
  EXPECT_GT(std::count(trace.begin(), trace.end(), '\n'), 2000);  // 2000 ms of 1 ms rows
}

TEST(VehicleCli, EachShiftsTraceEvaluatesToTheSameCriteriaInAmtcalCalib) {
  // A vehicle trace holds the launch or the earlier gears too; its header names the shift's
  // phase positions, K and where it starts (evaluate_from_s), so the standalone evaluator finds
  // the same shift as amtcal-sil did in memory.
  const std::filesystem::path out = temp("up.csv"), log = temp("up.json");
  const std::string file = std::string(AMTCAL_SCENARIO_DIR) + "/vehicle_upshifts_power_flat.toml";
  ASSERT_EQ(exit_code_of("--scenario " + file + " --json --out " + out.string(), log), 0) << read_text(log);
  std::istringstream sil(read_text(log));
  std::string line;
  int shifts = 0;
  for (const char* shift : {"1-2", "2-3", "3-4", "4-5"}) {
    ASSERT_TRUE(std::getline(sil, line)) << shift;
    const std::filesystem::path trace = temp(std::string("up_") + shift + ".csv");
    const std::filesystem::path evaluated = temp(std::string("up_") + shift + ".json");
    const std::string cmd =
        std::string(AMTCAL_CALIB_EXE) + " evaluate --json " + trace.string() + " > " + evaluated.string() + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << read_text(evaluated);
    std::string again = read_text(evaluated);
    while (!again.empty() && again.back() == '\n') again.pop_back();
    EXPECT_EQ(again, line) << shift;
    EXPECT_NE(line.find("\"shift_ok\":true"), std::string::npos) << shift;
    ++shifts;
  }
  EXPECT_EQ(shifts, 4);
}

TEST(VehicleCli, ExitsOneWhenTheRunMissesItsExpectation) {
  // A blocked synchronizer cannot complete the shift the file claims.
  const std::filesystem::path toml = temp("bad.toml"), out = temp("trace.csv"), log = temp("log.txt");
  std::ofstream(toml) << "[scenario]\nname = \"claims-too-much\"\nkind = \"vehicle-shift\"\n"
                         "[vehicle]\nshifts = [\"1-2\"]\nmax_ms = 1500\n[fault]\nkind = \"blocked-synchronizer\"\n"
                         "[expect]\ncompletes = true\n";
  EXPECT_EQ(exit_code_of("--scenario " + toml.string() + " --out " + out.string(), log), 1);
  EXPECT_NE(read_text(log).find("did not complete"), std::string::npos) << read_text(log);
}
