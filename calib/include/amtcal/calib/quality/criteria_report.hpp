// How shift criteria are shown: one JSON object for scripts (keys carry units, unknown
// values are null) and a readable table for people. amtcal-sil and amtcal-calib share it.
#ifndef AMTCAL_CALIB_CRITERIA_REPORT_HPP
#define AMTCAL_CALIB_CRITERIA_REPORT_HPP

#include <string>

#include "amtcal/calib/quality/shift_quality.hpp"

namespace amtcal::calib {

std::string criteria_to_json(const ShiftCriteria& c);
std::string criteria_to_text(const ShiftCriteria& c);

}  // namespace amtcal::calib

#endif  // AMTCAL_CALIB_CRITERIA_REPORT_HPP
