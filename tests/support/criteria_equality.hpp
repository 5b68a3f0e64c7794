// Bit-for-bit equality of two evaluated shifts, field by field (gtest EXPECTs, so a mismatch
// names the criterion): for tests that claim two paths give the same criteria.
#ifndef AMTCAL_TESTS_SUPPORT_CRITERIA_EQUALITY_HPP
#define AMTCAL_TESTS_SUPPORT_CRITERIA_EQUALITY_HPP

#include <gtest/gtest.h>

#include "amtcal/calib/quality/shift_quality.hpp"

namespace amtcal::test {

inline void expect_identical_criteria(const calib::ShiftCriteria& a, const calib::ShiftCriteria& b) {
  EXPECT_EQ(a.shift_ok, b.shift_ok);
  EXPECT_EQ(a.failure, b.failure);
  EXPECT_EQ(a.k_sign, b.k_sign);
  EXPECT_EQ(a.acceleration_source, b.acceleration_source);
  EXPECT_EQ(a.t_begin_s, b.t_begin_s);
  EXPECT_EQ(a.t2_begin_s, b.t2_begin_s);
  EXPECT_EQ(a.t3_begin_s, b.t3_begin_s);
  EXPECT_EQ(a.t_end_s, b.t_end_s);
  EXPECT_EQ(a.t1_ms, b.t1_ms);
  EXPECT_EQ(a.t2_ms, b.t2_ms);
  EXPECT_EQ(a.t3_ms, b.t3_ms);
  EXPECT_EQ(a.tsyn_ms, b.tsyn_ms);
  EXPECT_EQ(a.D_m_s3, b.D_m_s3);
  EXPECT_EQ(a.apos_m_s2, b.apos_m_s2);
  EXPECT_EQ(a.jpos_m_s3, b.jpos_m_s3);
  EXPECT_EQ(a.jneg_m_s3, b.jneg_m_s3);
  EXPECT_EQ(a.wear_J, b.wear_J);
  EXPECT_EQ(a.e_nrms_pct, b.e_nrms_pct);
  EXPECT_EQ(a.e_max_mm, b.e_max_mm);
  EXPECT_EQ(a.e_rms_mm, b.e_rms_mm);
  EXPECT_EQ(a.engine_speed_drop_rpm, b.engine_speed_drop_rpm);
  EXPECT_EQ(a.input_speed_drop_rpm, b.input_speed_drop_rpm);
}

}  // namespace amtcal::test

#endif  // AMTCAL_TESTS_SUPPORT_CRITERIA_EQUALITY_HPP
