// The DBC file is the single source of truth: this test parses tcu/can/amtcal_tcu.dbc and
// checks the C++ tables of can_messages.hpp against it, both ways (no message or signal
// may exist on one side only).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "amtcal/tcu/can_messages.hpp"
#include "amtcal/tcu/can_rx.hpp"
#include "amtcal/tcu/dem.hpp"
#include "amtcal/tcu/e2e_profile1.hpp"
#include "amtcal/tcu/fault_reaction.hpp"
#include "amtcal/tcu/gear_shift_state_machine.hpp"
#include "amtcal/tcu/tcu_io.hpp"
#include "dbc_file.hpp"

using namespace amtcal::tcu;
using amtcal::test::attribute;
using amtcal::test::Dbc;
using amtcal::test::DbcMessage;
using amtcal::test::DbcSignal;
using amtcal::test::parse_dbc;

namespace {

const Dbc& dbc() {
  static const Dbc d = parse_dbc(AMTCAL_DBC_FILE);
  return d;
}

}  // namespace

TEST(CanDbcTables, BusIs500kbitClassicCan) {
  ASSERT_EQ(dbc().network_attributes.count("Baudrate"), 1U);
  EXPECT_EQ(dbc().network_attributes.at("Baudrate"), "500000");
}

TEST(CanDbcTables, SameMessagesOnBothSides) {
  ASSERT_EQ(dbc().messages.size(), kCanMessageCount);
  uint32_t total_signals = 0;
  for (const DbcMessage& d : dbc().messages) {
    total_signals += static_cast<uint32_t>(d.signals.size());
  }
  EXPECT_EQ(total_signals, kCanSignalCount);
  for (uint32_t k = 0; k < kCanMessageCount; ++k) {
    const CanMessageDef& t = kCanMessages[k];
    SCOPED_TRACE(t.name);
    const DbcMessage* d = nullptr;
    for (const DbcMessage& x : dbc().messages) {
      if (x.id == t.can_id) {
        d = &x;
      }
    }
    ASSERT_NE(d, nullptr) << "message 0x" << std::hex << t.can_id << " not in the DBC";
    EXPECT_EQ(d->name, t.name);
    EXPECT_EQ(d->dlc, t.dlc);
    EXPECT_EQ(d->sender == "TCU", t.sent_by_tcu);
    EXPECT_EQ(attribute(*d, "GenMsgCycleTime", 0), t.cycle_time_ms);
    EXPECT_EQ(attribute(*d, "RxTimeoutMs", 0), t.rx_timeout_ms);
    EXPECT_EQ(attribute(*d, "E2E_DataID", 0), t.e2e.data_id);
    EXPECT_EQ(attribute(*d, "E2E_MaxDeltaCounterInit", 1), t.e2e.max_delta_counter_init);
    EXPECT_EQ(t.e2e.data_length_bytes, t.dlc);
    // Received messages come first in the tables and have a timeout; sent ones have none.
    EXPECT_EQ(k < kCanRxMessageCount, !t.sent_by_tcu);
    EXPECT_EQ(t.rx_timeout_ms > 0U, !t.sent_by_tcu);
    ASSERT_EQ(d->signals.size(), t.signal_count);
    for (uint32_t i = 0; i < t.signal_count; ++i) {
      const DbcSignal& ds = d->signals[i];
      const CanSignalDef& ts = kCanSignals[t.first_signal + i];
      SCOPED_TRACE(ds.name);
      EXPECT_EQ(ds.name, ts.name);
      EXPECT_EQ(ds.start, ts.start_bit);
      EXPECT_EQ(ds.length, ts.length_bits);
      EXPECT_EQ(ds.motorola, ts.byte_order == CanByteOrder::Motorola);
      EXPECT_EQ(ds.is_signed, ts.is_signed);
      EXPECT_FLOAT_EQ(static_cast<float>(ds.factor), ts.factor);
      EXPECT_FLOAT_EQ(static_cast<float>(ds.offset), ts.offset);
      EXPECT_FLOAT_EQ(static_cast<float>(ds.minimum), ts.minimum);
      EXPECT_FLOAT_EQ(static_cast<float>(ds.maximum), ts.maximum);
    }
  }
}

TEST(CanDbcTables, EveryMessageCarriesTheE2eProfile1Header) {
  // CRC in byte 0, alive counter 0..14 in the low nibble of byte 1 (e2e_profile1.hpp).
  for (const DbcMessage& d : dbc().messages) {
    SCOPED_TRACE(d.name);
    ASSERT_GE(d.signals.size(), 2U);
    const DbcSignal& crc = d.signals[0];
    const DbcSignal& counter = d.signals[1];
    EXPECT_EQ(crc.name, d.name + "_CRC");
    EXPECT_EQ(crc.start, static_cast<int>(kE2eP01CrcByte * 8U));
    EXPECT_EQ(crc.length, 8);
    EXPECT_FALSE(crc.motorola);
    EXPECT_EQ(counter.name, d.name + "_AliveCounter");
    EXPECT_EQ(counter.start, static_cast<int>(kE2eP01CounterByte * 8U));
    EXPECT_EQ(counter.length, 4);
    EXPECT_FALSE(counter.motorola);
    EXPECT_DOUBLE_EQ(counter.maximum, kE2eP01CounterModulo - 1U);
    EXPECT_NE(attribute(d, "E2E_DataID", 0), 0) << "every message needs its own data ID";
  }
  // Data IDs are unique.
  for (size_t a = 0; a < dbc().messages.size(); ++a) {
    for (size_t b = a + 1; b < dbc().messages.size(); ++b) {
      EXPECT_NE(attribute(dbc().messages[a], "E2E_DataID", 0), attribute(dbc().messages[b], "E2E_DataID", 0));
    }
  }
}

TEST(CanDbcTables, PhysicalRangesAreRepresentable) {
  // [min, max] must be reachable by the raw value range, else encoding would wrap.
  for (const CanSignalDef& s : kCanSignals) {
    SCOPED_TRACE(s.name);
    const double raw_max =
        s.is_signed ? (std::ldexp(1.0, s.length_bits - 1) - 1.0) : (std::ldexp(1.0, s.length_bits) - 1.0);
    const double raw_min = s.is_signed ? -std::ldexp(1.0, s.length_bits - 1) : 0.0;
    EXPECT_GE(s.minimum, raw_min * s.factor + s.offset - 1e-6);
    EXPECT_LE(s.maximum, raw_max * s.factor + s.offset + 1e-6);
  }
}

TEST(CanDbcTables, ValueTablesMatchTheEnumerations) {
  const auto& v = dbc().value_tables;
  ASSERT_EQ(v.count("SelectorLever"), 1U);
  EXPECT_EQ(v.at("SelectorLever").at(static_cast<long>(SelectorLever::Park)), "Park");
  EXPECT_EQ(v.at("SelectorLever").at(static_cast<long>(SelectorLever::Reverse)), "Reverse");
  EXPECT_EQ(v.at("SelectorLever").at(static_cast<long>(SelectorLever::Neutral)), "Neutral");
  EXPECT_EQ(v.at("SelectorLever").at(static_cast<long>(SelectorLever::Drive)), "Drive");
  EXPECT_EQ(v.at("SelectorLever").at(static_cast<long>(SelectorLever::Manual)), "Manual");
  ASSERT_EQ(v.count("DrivingMode"), 1U);
  EXPECT_EQ(v.at("DrivingMode").at(static_cast<long>(DrivingMode::Comfort)), "Comfort");
  EXPECT_EQ(v.at("DrivingMode").at(static_cast<long>(DrivingMode::Middle)), "Middle");
  EXPECT_EQ(v.at("DrivingMode").at(static_cast<long>(DrivingMode::Sport)), "Sport");
  for (const char* sig : {"CurrentGear", "TargetGear"}) {
    ASSERT_EQ(v.count(sig), 1U);
    EXPECT_EQ(v.at(sig).at(static_cast<long>(Gear::Neutral)), "N");
    EXPECT_EQ(v.at(sig).at(static_cast<long>(Gear::First)), "1");
    EXPECT_EQ(v.at(sig).at(static_cast<long>(Gear::Fifth)), "5");
    EXPECT_EQ(v.at(sig).at(static_cast<long>(Gear::Reverse)), "R");
  }
  ASSERT_EQ(v.count("ShiftState"), 1U);
  const char* states[kShiftStateCount] = {"Idle",        "TorqueDown",  "ClutchOpen", "SleeveToNeutral", "GateSelect",
                                          "Synchronize", "ClutchClose", "TorqueUp",   "Failsafe"};
  EXPECT_EQ(v.at("ShiftState").size(), kShiftStateCount);
  for (uint32_t i = 0; i < kShiftStateCount; ++i) {
    EXPECT_EQ(v.at("ShiftState").at(static_cast<long>(static_cast<ShiftState>(i))), states[i]);
  }
  ASSERT_EQ(v.count("FaultReaction"), 1U);
  const auto& r = v.at("FaultReaction");
  EXPECT_EQ(r.at(static_cast<long>(FaultReaction::None)), "None");
  EXPECT_EQ(r.at(static_cast<long>(FaultReaction::RetryShift)), "RetryShift");
  EXPECT_EQ(r.at(static_cast<long>(FaultReaction::PreviousGear)), "PreviousGear");
  EXPECT_EQ(r.at(static_cast<long>(FaultReaction::HoldGear)), "HoldGear");
  EXPECT_EQ(r.at(static_cast<long>(FaultReaction::LimpHome)), "LimpHome");
  EXPECT_EQ(r.at(static_cast<long>(FaultReaction::ClutchOpenNeutral)), "ClutchOpenNeutral");
  // The DTC table: "no DTC" and exactly the default DTCs (names: tests/bus/test_tcu_diag.cpp).
  ASSERT_EQ(v.count("LatestConfirmedDtc"), 1U);
  const auto& dtcs = v.at("LatestConfirmedDtc");
  EXPECT_EQ(dtcs.size(), kDemEventCount + 1U);
  EXPECT_EQ(dtcs.at(0), "NoDtc");
  const DemParams dem = default_dem_params();
  for (uint32_t i = 0; i < kDemEventCount; ++i) EXPECT_EQ(dtcs.count(static_cast<long>(dem.event[i].dtc)), 1U) << i;
  // Ranges are those of the enumerations: exactly the last value of each table.
  for (const auto& [signal, table] : v) {
    if (signal == "LatestConfirmedDtc") continue;  // calibratable DTCs: the full 3 bytes
    for (const CanSignalDef& s : kCanSignals) {
      if (std::string(s.name) == signal) {
        EXPECT_FLOAT_EQ(s.maximum, static_cast<float>(table.rbegin()->first)) << signal;
      }
    }
  }
  EXPECT_EQ(kDemEventCount, static_cast<uint32_t>(can_signal(CanSignal::ActiveDtcCount).maximum));
}

TEST(CanDbcTables, StartValuesAreWhatTheTcuAssumesBeforeTheFirstFrame) {
  CanRxState rx{};
  can_rx_init(rx);
  TcuOutputs out = safe_outputs();
  for (const DbcMessage& m : dbc().messages) {
    for (const DbcSignal& s : m.signals) {
      SCOPED_TRACE(s.name);
      const long start = attribute(s, "GenSigStartValue", 0);
      if (s.name == "SelectorLever") {
        EXPECT_EQ(start, static_cast<long>(rx.driver.lever));
      } else if (s.name == "DrivingMode") {
        EXPECT_EQ(start, static_cast<long>(rx.driver.mode));
      } else {
        // Everything else starts at raw 0: zeroed inputs, and the TCU's safe outputs.
        EXPECT_EQ(start, 0);
      }
    }
  }
  EXPECT_EQ(out.shift_state, 0U);
  EXPECT_EQ(out.engine_torque_request_Nm, 0.0F);
}
