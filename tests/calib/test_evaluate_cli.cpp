// `amtcal-calib evaluate` end to end: the CLI on a trace file prints the same criteria as
// the library in memory, and bad input exits 2 with file:line:column.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "amtcal/calib/formats/atomic_file.hpp"
#include "amtcal/calib/formats/mdf4_writer.hpp"
#include "amtcal/calib/formats/trace_csv.hpp"
#include "amtcal/calib/formats/trace_mdf4.hpp"
#include "calib_cli_runner.hpp"
#include "scratch_dir.hpp"
#include "shift_trace_builder.hpp"

namespace {

using amtcal::test::CliResult;
CliResult run_cli(const std::string& args) { return amtcal::test::run_calib_cli(args); }

std::filesystem::path temp_file(const std::string& name, const std::string& content) {
  static const amtcal::test::ScratchDir scratch("cli");  // removed at exit
  const auto p = scratch / name;
  amtcal::calib::write_file_atomically(p, content);
  return p;
}

}  // namespace

TEST(EvaluateCli, JsonMatchesTheLibrary) {
  amtcal::test::SyntheticShift s;
  s.dt_s = 5e-4;
  s.burst2_m_s2 = 2.0;
  s.burst3_m_s2 = 1.0;
  const amtcal::calib::ShiftTrace tr = s.build();
  const auto st = amtcal::test::SyntheticShift::settings();
  const auto path = temp_file("ok.csv", amtcal::calib::format_trace_csv(tr, st));
  const CliResult r = run_cli("evaluate --json " + path.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const auto c = amtcal::calib::evaluate_shift(tr, st);
  EXPECT_TRUE(j["shift_ok"].get<bool>());
  EXPECT_DOUBLE_EQ(j["tsyn_ms"].get<double>(), c.tsyn_ms);
  EXPECT_DOUBLE_EQ(j["D_m_s3"].get<double>(), c.D_m_s3);
  EXPECT_DOUBLE_EQ(j["jneg_m_s3"].get<double>(), c.jneg_m_s3);
  EXPECT_DOUBLE_EQ(j["wear_J"].get<double>(), *c.wear_J);
  for (const char* key : {"t1_ms", "t2_ms", "t3_ms", "jpos_m_s3", "apos_m_s2", "e_nrms_pct"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
}

TEST(EvaluateCli, FailedShiftExitsOneAndBadFileExitsTwo) {
  amtcal::test::SyntheticShift s;
  s.dt_s = 1e-3;
  amtcal::calib::ShiftTrace tr = s.build();
  for (double& x : tr.gear_position_mm) x = std::min(x, 22.0);
  const auto blocked =
      temp_file("blocked.csv", amtcal::calib::format_trace_csv(tr, amtcal::test::SyntheticShift::settings()));
  CliResult r = run_cli("evaluate " + blocked.string());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("shift failed"), std::string::npos) << r.out;

  const auto bad =
      temp_file("bad.csv", "time_s,gear_position_mm,sync_speed_difference_rad_s,seat_accel_m_s2\n0,x,1,2\n");
  r = run_cli("evaluate " + bad.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find(bad.string() + ":2:3: gear_position_mm: 'x' is not a number"), std::string::npos) << r.out;
}

TEST(EvaluateCli, OutputSpeedAccelerationNeedsTheColumnAndTheHeaderField) {
  amtcal::test::SyntheticShift s;
  s.dt_s = 1e-3;
  amtcal::calib::ShiftTrace tr = s.build();
  for (double t : tr.time_s) tr.output_shaft_speed_rpm.push_back(1500.0 + 400.0 * t);  // 41.9 rad/s^2
  auto st = amtcal::test::SyntheticShift::settings();
  const auto no_factor = temp_file("no_factor.csv", amtcal::calib::format_trace_csv(tr, st));
  st.output_speed_to_road_m_rad = 0.0813;
  const auto path = temp_file("bench.csv", amtcal::calib::format_trace_csv(tr, st));

  CliResult r = run_cli("evaluate --json --acceleration output-speed " + path.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["acceleration_source"], "output_speed");
  // Constant alpha: a = factor * alpha throughout, D = a / tsyn (eq. 4.5).
  const double a = 0.0813 * 400.0 * 3.14159265358979323846 / 30.0;
  EXPECT_NEAR(j["apos_m_s2"].get<double>(), a, 1e-9 * a);
  EXPECT_NEAR(j["D_m_s3"].get<double>(), a / (j["tsyn_ms"].get<double>() * 1e-3), 1e-6);
  // The default is the seat, and the text report says which source it read.
  r = run_cli("evaluate --json " + path.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["acceleration_source"], "seat");
  EXPECT_EQ(j["apos_m_s2"].get<double>(), 0.0);
  r = run_cli("evaluate --acceleration output-speed " + path.string());
  EXPECT_NE(r.out.find("acceleration from the output shaft speed"), std::string::npos) << r.out;
  r = run_cli("evaluate " + path.string());
  EXPECT_NE(r.out.find("acceleration from the seat"), std::string::npos) << r.out;

  r = run_cli("evaluate --acceleration output-speed " + no_factor.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find(no_factor.string() + ": output_speed_to_road_m_rad: metadata line"), std::string::npos) << r.out;
  r = run_cli("evaluate --acceleration wheel " + path.string());
  EXPECT_NE(r.exit_code, 0) << r.out;
}

TEST(EvaluateCli, Mdf4TakesPositionsFromTheHeaderOrTheOptionsNeverADefault) {
  amtcal::test::SyntheticShift s;
  s.dt_s = 1e-3;
  s.burst2_m_s2 = 2.0;
  const amtcal::calib::ShiftTrace tr = s.build();
  const auto st = amtcal::test::SyntheticShift::settings();
  const auto csv = temp_file("m.csv", amtcal::calib::format_trace_csv(tr, st));
  const auto mf4 = temp_file("m.mf4", amtcal::calib::format_trace_mdf4(tr, st));
  const CliResult from_csv = run_cli("evaluate --json " + csv.string());
  const CliResult from_mf4 = run_cli("evaluate --json " + mf4.string());
  ASSERT_EQ(from_csv.exit_code, 0) << from_csv.out;
  EXPECT_EQ(from_mf4.exit_code, 0) << from_mf4.out;
  EXPECT_EQ(from_mf4.out, from_csv.out);

  // The same channels under other names, without metadata: the positions must be given.
  namespace mdf4 = amtcal::calib::mdf4;
  mdf4::OutputMeasurement m;
  m.time_s = &tr.time_s;
  m.channels = {{"Pos", "mm", "", &tr.gear_position_mm},
                {"dW", "rad/s", "", &tr.sync_speed_difference_rad_s},
                {"AccX", "m/s^2", "", &tr.seat_accel_m_s2}};
  const auto car = temp_file("car.mf4", mdf4::format_mdf4(m));
  const auto map = temp_file("map.toml",
                             "[columns]\n"
                             "gear_position_mm = { channel = \"Pos\", unit = \"mm\" }\n"
                             "sync_speed_difference_rad_s = { channel = \"dW\", unit = \"rad/s\" }\n"
                             "seat_accel_m_s2 = { channel = \"AccX\", unit = \"m/s^2\" }\n");
  CliResult r = run_cli("evaluate --json " + car.string() + " --mapping " + map.string() + " --neutral-mm 20");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find(car.string() +
                       ": sync_position_mm: missing: neither in the MDF header's common_properties nor given with "
                       "--sync-mm"),
            std::string::npos)
      << r.out;
  r = run_cli("evaluate --json " + car.string() + " --mapping " + map.string() +
              " --neutral-mm 20 --sync-mm 23 --end-mm 27");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  amtcal::calib::ShiftTrace three;  // what the mapping selects, on the file's own 1 ms grid
  three.time_s = tr.time_s;
  three.gear_position_mm = tr.gear_position_mm;
  three.sync_speed_difference_rad_s = tr.sync_speed_difference_rad_s;
  three.seat_accel_m_s2 = tr.seat_accel_m_s2;
  const auto c = amtcal::calib::evaluate_shift(three, st);
  EXPECT_DOUBLE_EQ(j["t1_ms"].get<double>(), c.t1_ms);
  EXPECT_DOUBLE_EQ(j["tsyn_ms"].get<double>(), c.tsyn_ms);
  EXPECT_DOUBLE_EQ(j["D_m_s3"].get<double>(), c.D_m_s3);
  EXPECT_DOUBLE_EQ(j["apos_m_s2"].get<double>(), c.apos_m_s2);
  r = run_cli("evaluate " + car.string());  // no mapping: the trace columns' names are not in the file
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find(car.string() + ": gear_position_mm: channel not in the file"), std::string::npos) << r.out;
}
