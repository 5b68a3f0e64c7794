// TCU_Diag on the bus: the DBC's DTC value table names each default DTC as the nodes print it;
// the TCU node sends the DTC it confirmed last with its status byte; the plant node decodes it
// and rejects a frame that fails E2E.
#include <gtest/gtest.h>

#include <chrono>
#include <set>
#include <string>

#include "amtcal/bus/memory_can_channel.hpp"
#include "amtcal/bus/plant_node.hpp"
#include "amtcal/bus/tcu_diag_text.hpp"
#include "amtcal/bus/tcu_node.hpp"
#include "amtcal/plant/plant_params.hpp"
#include "amtcal/tcu/can_messages.hpp"
#include "amtcal/tcu/can_tx.hpp"
#include "dbc_file.hpp"

namespace amtcal::bus {
namespace {

TEST(TcuDiag, DtcCodesInSaeJ2012Form) {
  EXPECT_EQ(dtc_code(0x171000U), "P1710");
  EXPECT_EQ(dtc_code(0x060600U), "P0606");
  EXPECT_EQ(dtc_code(0xC12100U), "U0121");
  EXPECT_EQ(dtc_code(0x4ABC00U), "C0ABC");
  EXPECT_EQ(dtc_code(0x9234FFU), "B1234-FF");
  EXPECT_EQ(dtc_text(0U), "NoDtc");
  EXPECT_EQ(dtc_text(0xC10000U), "U0100 CanTimeoutEms");
}

TEST(TcuDiag, TheDbcValueTableNamesEveryDefaultDtcAsTheNodesPrintIt) {
  const test::Dbc dbc = test::parse_dbc(AMTCAL_DBC_FILE);
  ASSERT_EQ(dbc.value_tables.count("LatestConfirmedDtc"), 1U);
  const auto& table = dbc.value_tables.at("LatestConfirmedDtc");
  const tcu::DemParams dem = tcu::default_dem_params();
  EXPECT_EQ(table.size(), tcu::kDemEventCount + 1U);
  EXPECT_EQ(table.at(0), dtc_text(0U));
  for (uint32_t i = 0; i < tcu::kDemEventCount; ++i) {
    ASSERT_EQ(table.count(static_cast<long>(dem.event[i].dtc)), 1U) << i;
    EXPECT_EQ(table.at(static_cast<long>(dem.event[i].dtc)), dtc_text(dem.event[i].dtc));
  }
}

TEST(TcuDiag, TheTcuNodeSendsItsLatestConfirmedDtcAndThePlantNodeDecodesIt) {
  // A TCU node without ECUs or plant: its CAN timeouts and zero sensors raise DTCs.
  MemoryCanChannel::Pair bus = MemoryCanChannel::make_pair(1024, false);
  TcuNode node;
  PlantNode plant(plant::lupo_amt_parameters(), calib::default_vehicle_shift_setup());
  std::set<uint32_t> dtcs_seen;
  uint32_t diag_frames = 0;
  for (int ms = 0; ms < 1000; ++ms) {
    node.step(*bus.a);
    // The plant node reads what the TCU sent (it waits for actuator frames that never come, but
    // decodes TCU_Status and TCU_Diag meanwhile).
    const uint64_t before = plant.counters().tcu_diag_frames;
    ASSERT_TRUE(plant.receive_and_advance(*bus.b));
    if (plant.counters().tcu_diag_frames == before) continue;
    ++diag_frames;
    const tcu::TcuOutputs& out = node.outputs();
    ASSERT_NE(plant.tcu_diag(), nullptr);
    const TcuDiagSignals& d = *plant.tcu_diag();
    EXPECT_EQ(d.latest_confirmed_dtc, out.latest_confirmed_dtc);
    EXPECT_EQ(d.latest_confirmed_dtc_status, out.latest_confirmed_dtc_status);
    EXPECT_EQ(d.active_dtc_count, out.active_dtc_count);
    EXPECT_EQ(d.fault_reaction, out.fault_reaction_level);
    EXPECT_EQ(d.warning_lamp, out.warning_lamp);
    if (d.latest_confirmed_dtc != 0U) {
      dtcs_seen.insert(d.latest_confirmed_dtc);
      EXPECT_GE(d.active_dtc_count, 1U);
      // The DTC is confirmed in the TCU's event memory with exactly this status byte.
      const tcu::DemParams dem = tcu::default_dem_params();
      bool found = false;
      for (uint32_t i = 0; i < tcu::kDemEventCount; ++i) {
        if (dem.event[i].dtc == d.latest_confirmed_dtc) {
          found = true;
          EXPECT_EQ(node.state().shift_management.dem.event[i].status, d.latest_confirmed_dtc_status);
        }
      }
      EXPECT_TRUE(found) << describe(d);
      EXPECT_NE(d.latest_confirmed_dtc_status & tcu::kDtcConfirmed, 0U) << describe(d);
    } else {
      EXPECT_EQ(d.latest_confirmed_dtc_status, 0U);
    }
  }
  EXPECT_EQ(diag_frames, 10U);  // every 100 ms
  EXPECT_EQ(plant.counters().tcu_diag_rejected, 0U);
  EXPECT_FALSE(dtcs_seen.empty()) << "no DTC raised without ECUs";
  // U0100: the engine ECU's messages never came (50 ms timeout).
  EXPECT_NE(
      node.state().shift_management.dem.event[tcu::dem_index(tcu::DemEvent::CanTimeoutEms)].status & tcu::kDtcConfirmed,
      0U);
}

TEST(TcuDiag, ThePlantNodeRejectsATcuDiagFrameFailingE2e) {
  MemoryCanChannel::Pair bus = MemoryCanChannel::make_pair(16, false);
  PlantNode plant(plant::lupo_amt_parameters(), calib::default_vehicle_shift_setup());
  tcu::E2eP01SenderState e2e{};
  tcu::e2e_p01_sender_init(e2e);
  const tcu::CanTxSignals sig{tcu::Gear::First, tcu::Gear::First, 0U, 0.0F, false, 2U, 4U, true, 0x175000U, 0xAFU};
  tcu::CanFrame f{};
  tcu::can_pack_tcu_diag(sig, e2e, f);
  ASSERT_TRUE(bus.a->write(from_tcu(f), std::chrono::milliseconds(0)).ok());
  ASSERT_TRUE(plant.receive_and_advance(*bus.b));
  ASSERT_NE(plant.tcu_diag(), nullptr);
  EXPECT_EQ(plant.tcu_diag()->latest_confirmed_dtc, 0x175000U);
  EXPECT_EQ(plant.tcu_diag()->latest_confirmed_dtc_status, 0xAFU);
  EXPECT_EQ(plant.tcu_diag()->active_dtc_count, 2U);
  EXPECT_EQ(plant.tcu_diag()->fault_reaction, 4U);
  EXPECT_TRUE(plant.tcu_diag()->warning_lamp);
  // The next frame with a flipped DTC bit: CRC mismatch, rejected, the last good values held.
  tcu::can_pack_tcu_diag(sig, e2e, f);
  f.data[5] ^= 0x01U;
  ASSERT_TRUE(bus.a->write(from_tcu(f), std::chrono::milliseconds(0)).ok());
  ASSERT_TRUE(plant.receive_and_advance(*bus.b));
  EXPECT_EQ(plant.counters().tcu_diag_frames, 2U);
  EXPECT_EQ(plant.counters().tcu_diag_rejected, 1U);
  EXPECT_EQ(plant.tcu_diag()->latest_confirmed_dtc, 0x175000U);
}

}  // namespace
}  // namespace amtcal::bus
