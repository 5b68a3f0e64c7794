// TCU_Diag as text for the node reports: the most recently confirmed DTC (SAE J2012 code and
// the TCU's event name), its ISO 14229-1 status byte, the confirmed count, the fault reaction.
#ifndef AMTCAL_BUS_TCU_DIAG_TEXT_HPP
#define AMTCAL_BUS_TCU_DIAG_TEXT_HPP

#include <fmt/core.h>

#include <cstdint>
#include <string>

#include "amtcal/calib/sil/vehicle_scenario.hpp"
#include "amtcal/tcu/dem.hpp"

namespace amtcal::bus {

/// What TCU_Diag carries (decoded by the plant node, or the TCU node's own outputs).
struct TcuDiagSignals {
  uint8_t active_dtc_count = 0;
  uint8_t fault_reaction = 0;
  bool warning_lamp = false;
  uint32_t latest_confirmed_dtc = 0;  ///< 3-byte DTC, 0 = none since the last clear
  uint8_t latest_confirmed_dtc_status = 0;

  bool operator==(const TcuDiagSignals& o) const {
    return active_dtc_count == o.active_dtc_count && fault_reaction == o.fault_reaction &&
           warning_lamp == o.warning_lamp && latest_confirmed_dtc == o.latest_confirmed_dtc &&
           latest_confirmed_dtc_status == o.latest_confirmed_dtc_status;
  }
  bool operator!=(const TcuDiagSignals& o) const { return !(*this == o); }
};

/// SAE J2012 display form of a 3-byte DTC: "P1710", "U0100"; a failure-type byte other than
/// 00 is appended ("P1710-1F").
inline std::string dtc_code(uint32_t dtc) {
  const uint32_t code = (dtc >> 8U) & 0xFFFFU;
  const uint32_t failure_type = dtc & 0xFFU;
  std::string s = fmt::format("{}{}{:03X}", "PCBU"[code >> 14U], (code >> 12U) & 3U, code & 0xFFFU);
  if (failure_type != 0U) s += fmt::format("-{:02X}", failure_type);
  return s;
}

/// "U0100 CanTimeoutEms" for a DTC of the default table, "NoDtc" for 0, else the code alone.
inline std::string dtc_text(uint32_t dtc) {
  if (dtc == 0U) return "NoDtc";
  const tcu::DemParams params = tcu::default_dem_params();
  for (uint32_t i = 0; i < tcu::kDemEventCount; ++i) {
    if (params.event[i].dtc == dtc) return dtc_code(dtc) + " " + calib::dem_event_name(static_cast<uint8_t>(i));
  }
  return dtc_code(dtc);
}

inline std::string describe(const TcuDiagSignals& d) {
  return fmt::format("latest confirmed DTC {} (0x{:06X}) status 0x{:02X}; {} confirmed, fault reaction {}, lamp {}",
                     dtc_text(d.latest_confirmed_dtc), d.latest_confirmed_dtc, d.latest_confirmed_dtc_status,
                     d.active_dtc_count, d.fault_reaction, d.warning_lamp ? "on" : "off");
}

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_TCU_DIAG_TEXT_HPP
