#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "amtcal/calib/formats/atomic_file.hpp"
#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/parse_number.hpp"
#include "amtcal/calib/formats/trace_csv.hpp"
#include "scratch_dir.hpp"
#include "shift_trace_builder.hpp"

using namespace amtcal::calib;

namespace {
const char* kHeader = "time_s,gear_position_mm,sync_speed_difference_rad_s,seat_accel_m_s2\n";

std::string error_of(const std::string& text) {
  try {
    (void)parse_trace_csv(text, "t.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(ParseNumber, AcceptsDecimalsRejectsJunk) {
  EXPECT_EQ(std::get<double>(parse_finite_double("12.5")), 12.5);
  EXPECT_EQ(std::get<double>(parse_finite_double("+3")), 3.0);
  EXPECT_EQ(std::get<double>(parse_finite_double("-1e-3")), -1e-3);
  for (const char* bad : {"", "12ms", "0x10", "1,5", "nan", "inf", "-inf", "1e999", "abc", "1.2.3"}) {
    EXPECT_TRUE(std::holds_alternative<std::string>(parse_finite_double(bad))) << bad;
  }
  EXPECT_NE(std::get<std::string>(parse_finite_double("12ms")).find("trailing characters 'ms'"), std::string::npos);
}

TEST(ParseNumber, ExactFormattingRoundTrips) {
  for (double v : {0.1, 1.0 / 3.0, -2.718281828459045, 1e-300, 6.02214076e23}) {
    EXPECT_EQ(std::get<double>(parse_finite_double(format_double_exact(v))), v);
  }
}

TEST(TraceCsv, RoundTripIsExact) {
  amtcal::test::SyntheticShift s;
  s.dt_s = 1e-3;
  s.burst2_m_s2 = 1.7;
  const ShiftTrace tr = s.build();
  EvaluationSettings st = amtcal::test::SyntheticShift::settings();
  st.k_sign = -1;
  const TraceFile back = parse_trace_csv(format_trace_csv(tr, st), "mem.csv");
  EXPECT_EQ(back.trace.time_s, tr.time_s);
  EXPECT_EQ(back.trace.gear_position_mm, tr.gear_position_mm);
  EXPECT_EQ(back.trace.seat_accel_m_s2, tr.seat_accel_m_s2);
  EXPECT_EQ(back.trace.sync_friction_torque_Nm, tr.sync_friction_torque_Nm);
  EXPECT_EQ(back.trace.sync_request, tr.sync_request);
  EXPECT_EQ(back.settings.sync_position_mm, 23.0);
  EXPECT_EQ(back.settings.k_sign, -1);
  EXPECT_FALSE(back.settings.evaluate_from_s.has_value());
}

TEST(TraceCsv, EvaluateFromCutsOffWhatComesBeforeTheShift) {
  // A trace that begins with 200 ms of something else (here: the same shift once more, as a
  // vehicle run's launch): evaluate_from_s in the header makes the evaluator start after it, and
  // gives exactly the criteria of the shift alone, moved in time.
  amtcal::test::SyntheticShift s;
  s.dt_s = 1e-3;
  const ShiftTrace one = s.build();
  const double shift_s = one.time_s.back() - one.time_s.front() + 0.2;
  ShiftTrace two = one;
  for (const ShiftTraceColumn& c : kShiftTraceColumns) {
    const std::vector<double>& v = one.*c.member;
    std::vector<double>& w = two.*c.member;
    for (std::size_t i = 0; i < v.size(); ++i) w.push_back(c.member == &ShiftTrace::time_s ? v[i] + shift_s : v[i]);
  }
  EvaluationSettings st = amtcal::test::SyntheticShift::settings();
  st.evaluate_from_s = one.time_s.front() + shift_s;
  const TraceFile back = parse_trace_csv(format_trace_csv(two, st), "mem.csv");
  ASSERT_TRUE(back.settings.evaluate_from_s.has_value());
  EXPECT_EQ(*back.settings.evaluate_from_s, *st.evaluate_from_s);
  const ShiftCriteria alone = evaluate_shift(one, amtcal::test::SyntheticShift::settings());
  const ShiftCriteria second = evaluate_shift(back.trace, back.settings);
  ASSERT_TRUE(alone.shift_ok && second.shift_ok) << alone.failure << second.failure;
  EXPECT_NEAR(second.t_begin_s - alone.t_begin_s, shift_s, 1e-12);
  EXPECT_NEAR(second.tsyn_ms, alone.tsyn_ms, 1e-9);
  EXPECT_EQ(second.D_m_s3, alone.D_m_s3);
  EXPECT_EQ(second.jpos_m_s3, alone.jpos_m_s3);
  // Without it the evaluator takes the first shift of the trace.
  EvaluationSettings all = back.settings;
  all.evaluate_from_s.reset();
  EXPECT_EQ(evaluate_shift(back.trace, all).t_begin_s, alone.t_begin_s);
  // Past the last sample: a clear failure, not a crash.
  all.evaluate_from_s = two.time_s.back() + 1.0;
  const ShiftCriteria none = evaluate_shift(back.trace, all);
  EXPECT_FALSE(none.shift_ok);
  EXPECT_NE(none.failure.find("evaluate_from_s"), std::string::npos);
}

TEST(TraceCsv, BomCrlfExtraColumnsAndCommentsAreAccepted) {
  const std::string text =
      "\xEF\xBB\xBF# measured in the car, 2026-12-01\r\n# sync_position_mm=22.5\r\n"
      "time_s,gear_position_mm,brake_bar,sync_speed_difference_rad_s,seat_accel_m_s2\r\n"
      "0,20,3.5,-40,0.1\r\n\r\n0.001,20.1,3.5,-40,0.1\r\n0.002,20.2,3.4,-39,0.2\r\n";
  const TraceFile f = parse_trace_csv(text, "car.csv");
  EXPECT_EQ(f.trace.size(), 3U);
  EXPECT_EQ(f.trace.gear_position_mm[2], 20.2);
  EXPECT_EQ(f.settings.sync_position_mm, 22.5);
  EXPECT_TRUE(f.trace.gear_position_ref_mm.empty());
}

TEST(TraceCsv, ErrorsNameFileLineColumnAndField) {
  EXPECT_EQ(error_of(""), "t.csv: empty file, expected a CSV trace with a header row");
  EXPECT_EQ(error_of("time_s,gear_position_mm,seat_accel_m_s2\n0,1,2\n"),
            "t.csv:1: sync_speed_difference_rad_s: required column missing from the header");
  EXPECT_EQ(error_of(std::string(kHeader) + "0,20,-40,0\n0.001,20ms,-40,0\n"),
            "t.csv:3:7: gear_position_mm: trailing characters 'ms' after 20");
  EXPECT_EQ(error_of(std::string(kHeader) + "0,20,-40,0\n0.001,20,-40\n"),
            "t.csv:3: row has 3 fields, the header has 4");
  EXPECT_EQ(error_of(std::string(kHeader) + "0,20,-40,nan\n"),
            "t.csv:2:10: seat_accel_m_s2: 'nan' is not a finite number");
  EXPECT_EQ(error_of(std::string(kHeader) + "0,20,-40,0\n0,20,-40,0\n"),
            "t.csv:3:1: time_s: time must increase strictly from row to row");
  EXPECT_EQ(error_of(std::string(kHeader) + "0,20,-40,\n"),
            "t.csv:2:10: seat_accel_m_s2: empty field, a number is required");
  EXPECT_EQ(error_of("time_s,time_s\n"), "t.csv:1:8: time_s: duplicate column");
  EXPECT_NE(
      error_of("# sync_positon_mm=3\n" + std::string(kHeader)).find("t.csv:1: sync_positon_mm: unknown metadata key"),
      std::string::npos);
  EXPECT_EQ(error_of(std::string(kHeader) + "0,20,-40,0\n"), "t.csv: a trace needs at least 3 rows of samples");
}

TEST(TraceCsv, OutputSpeedColumnAndFactorRoundTrip) {
  amtcal::test::SyntheticShift s;
  s.dt_s = 1e-3;
  ShiftTrace tr = s.build();
  for (double t : tr.time_s) tr.output_shaft_speed_rpm.push_back(1200.0 + 300.0 * t * t);
  EvaluationSettings st = amtcal::test::SyntheticShift::settings();
  st.output_speed_to_road_m_rad = 0.271 / (60.0 / 18.0);
  const std::string text = format_trace_csv(tr, st);
  EXPECT_NE(text.find("\n# output_speed_to_road_m_rad=0.0813"), std::string::npos) << text.substr(0, 400);
  TraceFile back = parse_trace_csv(text, "mem.csv");
  EXPECT_EQ(back.trace.output_shaft_speed_rpm, tr.output_shaft_speed_rpm);
  EXPECT_EQ(back.settings.output_speed_to_road_m_rad, st.output_speed_to_road_m_rad);
  // The file evaluates like the trace in memory with either source.
  for (AccelerationSource src : {AccelerationSource::Seat, AccelerationSource::OutputSpeed}) {
    st.acceleration_source = src;
    back.settings.acceleration_source = src;
    EXPECT_NO_THROW(check_acceleration_source(back));
    const ShiftCriteria a = evaluate_shift(tr, st), b = evaluate_shift(back.trace, back.settings);
    EXPECT_EQ(a.D_m_s3, b.D_m_s3);
    EXPECT_EQ(a.jpos_m_s3, b.jpos_m_s3);
    EXPECT_EQ(a.apos_m_s2, b.apos_m_s2);
    EXPECT_EQ(a.jneg_m_s3, b.jneg_m_s3);
  }
  // Without the factor the writer leaves the line out.
  EXPECT_EQ(format_trace_csv(tr, amtcal::test::SyntheticShift::settings()).find("output_speed_to_road_m_rad"),
            std::string::npos);
}

TEST(TraceCsv, AccelerationSourceNeedsItsColumnAndField) {
  const auto check_error = [](const std::string& text, AccelerationSource src) -> std::string {
    try {
      TraceFile f = parse_trace_csv(text, "bench.csv");
      f.settings.acceleration_source = src;
      check_acceleration_source(f);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string rows = "0,20,-40,0\n0.001,20.1,-40,0\n0.002,20.2,-39,0\n";
  // A seat-only trace (header on line 2) asked for the output speed: the column is missing.
  const std::string seat_only = "# sync_position_mm=23\n" + std::string(kHeader) + rows;
  EXPECT_EQ(check_error(seat_only, AccelerationSource::OutputSpeed),
            "bench.csv:2: output_shaft_speed_rpm: column missing from the header, needed by the output-speed "
            "acceleration source");
  EXPECT_EQ(check_error(seat_only, AccelerationSource::Seat), "no error");
  // A bench log: output speed but no seat accelerometer, and no factor in the header.
  const std::string bench = "time_s,gear_position_mm,sync_speed_difference_rad_s,output_shaft_speed_rpm\n" + rows;
  EXPECT_EQ(check_error(bench, AccelerationSource::OutputSpeed),
            "bench.csv: output_speed_to_road_m_rad: metadata line '# output_speed_to_road_m_rad=VALUE' (r_wheel / "
            "i_final, m/rad) missing, needed by the output-speed acceleration source");
  EXPECT_EQ(check_error("# output_speed_to_road_m_rad=0.0813\n" + bench, AccelerationSource::OutputSpeed), "no error");
  EXPECT_EQ(check_error(bench, AccelerationSource::Seat),
            "bench.csv:1: seat_accel_m_s2: column missing from the header, needed by the seat acceleration source "
            "(--acceleration output-speed uses output_shaft_speed_rpm instead)");
  // The factor must be a positive number; a header with neither acceleration column is rejected.
  EXPECT_EQ(error_of("# output_speed_to_road_m_rad=-0.08\n" + bench),
            "t.csv:1: output_speed_to_road_m_rad: must be positive (r_wheel / i_final in m/rad)");
  EXPECT_EQ(error_of("# output_speed_to_road_m_rad=0.08 m/rad\n" + bench),
            "t.csv:1: output_speed_to_road_m_rad: trailing characters ' m/rad' after 0.08");
  EXPECT_EQ(error_of("time_s,gear_position_mm,sync_speed_difference_rad_s\n" + rows),
            "t.csv:1: seat_accel_m_s2: required column missing from the header (or output_shaft_speed_rpm for the "
            "output-speed acceleration source)");
}

TEST(TraceCsv, MissingFileIsAnInputError) { EXPECT_THROW(read_trace_csv("/nonexistent/dir/trace.csv"), InputError); }

TEST(AtomicFile, ReplacesWholeAndLeavesNoTemporaryBehind) {
  const amtcal::test::ScratchDir scratch("atomic_test");
  const std::filesystem::path& dir = scratch.path();
  const std::filesystem::path p = dir / "out.csv";
  write_file_atomically(p, "old\n");
  write_file_atomically(p, "new content\n");
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "new content");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
  // A failing write (directory missing) throws and does not touch anything else.
  EXPECT_THROW(write_file_atomically(dir / "missing" / "x.csv", "x"), std::runtime_error);
}
