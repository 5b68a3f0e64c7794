// CAN reception (E2E check, range check, timeout) and transmission (period, counter, CRC),
// driven by frames built in the test from the DBC tables.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "amtcal/tcu/can_rx.hpp"
#include "amtcal/tcu/can_tx.hpp"

using namespace amtcal::tcu;

namespace {

/// A simulated remote ECU: packs one message with E2E protection.
struct RemoteSender {
  CanMessage message;
  E2eP01SenderState e2e{};
  explicit RemoteSender(CanMessage m) : message(m) { e2e_p01_sender_init(e2e); }
  CanFrame frame(const std::vector<std::pair<CanSignal, float>>& values) {
    CanFrame f = can_frame_for(message);
    for (const auto& v : values) {
      can_encode_signal(f.data, f.dlc, can_signal(v.first), v.second);
    }
    e2e_p01_protect(can_message(message).e2e, e2e, f.data);
    return f;
  }
};

struct Bus {
  CanRxState rx{};
  Bus() { can_rx_init(rx); }
  void step(const std::vector<CanFrame>& frames) {
    can_rx_step(rx, frames.empty() ? nullptr : frames.data(), static_cast<uint32_t>(frames.size()));
  }
  const CanRxMessageStatus& status(CanMessage m) const { return rx.message[static_cast<uint32_t>(m)]; }
};

}  // namespace

TEST(CanRx, GoodFramesAreDecodedIntoCanInputs) {
  Bus bus;
  RemoteSender ems(CanMessage::EmsEngine);
  RemoteSender pedal(CanMessage::EmsPedal);
  RemoteSender esc(CanMessage::EscWheels);
  bus.step({ems.frame({{CanSignal::EngineSpeed, 1660.0F}, {CanSignal::EngineTorque, -42.3F}}),
            pedal.frame({{CanSignal::AcceleratorPedal, 36.0F}}),
            esc.frame({{CanSignal::BrakePressed, 1.0F},
                       {CanSignal::WheelSpeedFL, 144.0F},
                       {CanSignal::WheelSpeedFR, 144.5F},
                       {CanSignal::WheelSpeedRL, 143.5F},
                       {CanSignal::WheelSpeedRR, 1999.5F}})});
  EXPECT_TRUE(bus.rx.can.engine_message_valid);
  EXPECT_TRUE(bus.rx.can.pedal_message_valid);
  EXPECT_TRUE(bus.rx.can.brake_message_valid);
  EXPECT_FALSE(bus.rx.driver_message_valid);
  EXPECT_FLOAT_EQ(bus.rx.can.engine_speed_rpm, 1660.0F);
  EXPECT_NEAR(bus.rx.can.engine_torque_Nm, -42.3F, 0.05F);
  EXPECT_NEAR(bus.rx.can.accelerator_pedal_pct, 36.0F, 0.2F);
  EXPECT_TRUE(bus.rx.can.brake_pressed);
  EXPECT_FLOAT_EQ(bus.rx.can.wheel_speed_front_left_rpm, 144.0F);
  EXPECT_FLOAT_EQ(bus.rx.can.wheel_speed_front_right_rpm, 144.5F);
  EXPECT_FLOAT_EQ(bus.rx.can.wheel_speed_rear_left_rpm, 143.5F);
  EXPECT_FLOAT_EQ(bus.rx.can.wheel_speed_rear_right_rpm, 1999.5F);
  EXPECT_EQ(bus.status(CanMessage::EmsEngine).e2e.status, E2eP01Status::Initial);
}

TEST(CanRx, DriverMessageSetsModeLeverAndTips) {
  Bus bus;
  RemoteSender scu(CanMessage::ScuDriver);
  bus.step({scu.frame({{CanSignal::SelectorLever, 4.0F}, {CanSignal::DrivingMode, 2.0F}, {CanSignal::TipUp, 1.0F}})});
  EXPECT_TRUE(bus.rx.driver_message_valid);
  EXPECT_EQ(bus.rx.driver.lever, SelectorLever::Manual);
  EXPECT_EQ(bus.rx.driver.mode, DrivingMode::Sport);
  EXPECT_TRUE(bus.rx.driver.tip_up);
  EXPECT_FALSE(bus.rx.driver.tip_down);
  // Timeout: the tip request must not persist.
  for (int k = 0; k < 100; ++k) {
    bus.step({});
  }
  EXPECT_FALSE(bus.rx.driver_message_valid);
  EXPECT_FALSE(bus.rx.driver.tip_up);
  EXPECT_EQ(bus.rx.driver.mode, DrivingMode::Sport) << "last good value held";
}

TEST(CanRx, WrongChecksumIsRejectedCountedAndValuesHeld) {
  Bus bus;
  RemoteSender ems(CanMessage::EmsEngine);
  bus.step({ems.frame({{CanSignal::EngineSpeed, 2000.0F}})});
  ASSERT_TRUE(bus.rx.can.engine_message_valid);
  CanFrame bad = ems.frame({{CanSignal::EngineSpeed, 6000.0F}});
  bad.data[0] = static_cast<uint8_t>(bad.data[0] ^ 0x5AU);
  bus.step({bad});
  EXPECT_FALSE(bus.rx.can.engine_message_valid);
  EXPECT_TRUE(bus.status(CanMessage::EmsEngine).rejected_this_step);
  EXPECT_EQ(bus.status(CanMessage::EmsEngine).crc_errors, 1U);
  EXPECT_FLOAT_EQ(bus.rx.can.engine_speed_rpm, 2000.0F);
  // A flipped payload bit with the old CRC is caught as well.
  CanFrame flipped = ems.frame({{CanSignal::EngineSpeed, 2000.0F}});
  flipped.data[3] = static_cast<uint8_t>(flipped.data[3] ^ 0x01U);
  bus.step({flipped});
  EXPECT_EQ(bus.status(CanMessage::EmsEngine).crc_errors, 2U);
  // The next good frame (two counter steps later: the bad ones count as lost) is accepted.
  bus.step({ems.frame({{CanSignal::EngineSpeed, 2500.0F}})});
  EXPECT_TRUE(bus.rx.can.engine_message_valid);
  EXPECT_EQ(bus.status(CanMessage::EmsEngine).e2e.status, E2eP01Status::OkSomeLost);
  EXPECT_FLOAT_EQ(bus.rx.can.engine_speed_rpm, 2500.0F);
}

TEST(CanRx, WrongCounterIsRejectedAndCounted) {
  Bus bus;
  RemoteSender ems(CanMessage::EmsEngine);
  bus.step({ems.frame({{CanSignal::EngineSpeed, 1000.0F}})});
  bus.step({ems.frame({{CanSignal::EngineSpeed, 1010.0F}})});
  ASSERT_EQ(bus.status(CanMessage::EmsEngine).e2e.status, E2eP01Status::Ok);
  // Skip five counter values (frames lost beyond the allowed delta).
  for (int k = 0; k < 5; ++k) {
    static_cast<void>(ems.frame({}));
  }
  bus.step({ems.frame({{CanSignal::EngineSpeed, 7000.0F}})});
  EXPECT_FALSE(bus.rx.can.engine_message_valid);
  EXPECT_EQ(bus.status(CanMessage::EmsEngine).sequence_errors, 1U);
  EXPECT_FLOAT_EQ(bus.rx.can.engine_speed_rpm, 1010.0F);
  // A repeated frame is not new data: not accepted, counted as repeated.
  const CanFrame f = ems.frame({{CanSignal::EngineSpeed, 1020.0F}});
  bus.step({f});
  EXPECT_TRUE(bus.rx.can.engine_message_valid);
  bus.step({f});
  EXPECT_FALSE(bus.rx.can.engine_message_valid);
  EXPECT_EQ(bus.status(CanMessage::EmsEngine).repeated_frames, 1U);
}

TEST(CanRx, OutOfRangeSignalRejectsTheFrame) {
  Bus bus;
  RemoteSender ems(CanMessage::EmsEngine);
  CanFrame f = can_frame_for(CanMessage::EmsEngine);
  can_set_raw(f.data, f.dlc, can_signal(CanSignal::EngineSpeed), 0xFFFFU);  // 16383.75 rpm > 8000
  e2e_p01_protect(can_message(CanMessage::EmsEngine).e2e, ems.e2e, f.data);
  bus.step({f});
  EXPECT_FALSE(bus.rx.can.engine_message_valid);
  EXPECT_EQ(bus.status(CanMessage::EmsEngine).range_errors, 1U);
  EXPECT_FLOAT_EQ(bus.rx.can.engine_speed_rpm, 0.0F);
}

TEST(CanRx, MissingMessageTimesOutAfterItsTimeoutAndRecovers) {
  Bus bus;
  RemoteSender ems(CanMessage::EmsEngine);
  const uint32_t timeout_ms = can_message(CanMessage::EmsEngine).rx_timeout_ms;  // 50 ms per DBC
  // Regular traffic every 10 ms for 100 ms.
  for (int ms = 0; ms < 100; ++ms) {
    if (ms % 10 == 0) {
      bus.step({ems.frame({{CanSignal::EngineSpeed, 3000.0F}})});
    } else {
      bus.step({});
    }
    EXPECT_TRUE(bus.rx.can.engine_message_valid) << ms;
  }
  // Last frame at ms 90. Silence: valid until timeout_ms after it, then timed out once.
  int invalid_from = -1;
  for (int ms = 100; ms < 300; ++ms) {
    bus.step({});
    if (!bus.rx.can.engine_message_valid && invalid_from < 0) {
      invalid_from = ms;
    }
  }
  EXPECT_EQ(invalid_from, 90 + static_cast<int>(timeout_ms));
  EXPECT_TRUE(bus.status(CanMessage::EmsEngine).timed_out);
  EXPECT_EQ(bus.status(CanMessage::EmsEngine).timeouts, 1U);
  EXPECT_FLOAT_EQ(bus.rx.can.engine_speed_rpm, 3000.0F) << "values hold the last good ones";
  // The sender comes back (its counter continued): NoNewData checks widened the accepted
  // delta, so the first frame is accepted again.
  bus.step({ems.frame({{CanSignal::EngineSpeed, 3100.0F}})});
  EXPECT_TRUE(bus.rx.can.engine_message_valid);
  EXPECT_FALSE(bus.status(CanMessage::EmsEngine).timed_out);
}

TEST(CanRx, NeverReceivedMessageTimesOutAfterInit) {
  Bus bus;
  for (uint32_t ms = 1; ms <= 100U; ++ms) {
    bus.step({});
    for (uint32_t m = 0; m < kCanRxMessageCount; ++m) {
      EXPECT_EQ(bus.rx.message[m].timed_out, ms >= kCanMessages[m].rx_timeout_ms) << kCanMessages[m].name << " " << ms;
      EXPECT_FALSE(bus.rx.message[m].valid);
    }
  }
}

TEST(CanRx, UnknownAndExcessFramesAreCounted) {
  Bus bus;
  std::vector<CanFrame> frames(kCanRxMaxFramesPerStep + 3U, CanFrame{0x7FFU, 8U, {}});
  bus.step(frames);
  EXPECT_EQ(bus.rx.unknown_frames, kCanRxMaxFramesPerStep);
  EXPECT_EQ(bus.rx.dropped_frames, 3U);
}

TEST(CanTx, PeriodsCountersCrcAndSignals) {
  CanTxState tx{};
  can_tx_init(tx);
  CanTxSignals sig{Gear::Second, Gear::Third, 7U, 900.0F, true, 3U, 4U, true, 0x171000U, 0x2FU};
  E2eP01ReceiverState status_rx{};
  E2eP01ReceiverState diag_rx{};
  e2e_p01_receiver_init(status_rx);
  e2e_p01_receiver_init(diag_rx);
  uint32_t n_status = 0;
  uint32_t n_diag = 0;
  for (uint32_t ms = 0; ms < 200U; ++ms) {
    CanFrame out[kCanTxMessageCount];
    const uint32_t n = can_tx_step(tx, sig, out);
    for (uint32_t k = 0; k < n; ++k) {
      const CanFrame& f = out[k];
      if (f.id == can_message(CanMessage::TcuStatus).can_id) {
        EXPECT_EQ(ms % 10U, 0U);
        const E2eP01Status s = e2e_p01_check(can_message(CanMessage::TcuStatus).e2e, status_rx, true, f.data, f.dlc);
        EXPECT_EQ(s, (n_status == 0U) ? E2eP01Status::Initial : E2eP01Status::Ok);
        EXPECT_EQ(f.data[1] & 0x0FU, n_status % 15U);
        EXPECT_FLOAT_EQ(can_decode_signal(f.data, f.dlc, can_signal(CanSignal::CurrentGear)).value, 2.0F);
        EXPECT_FLOAT_EQ(can_decode_signal(f.data, f.dlc, can_signal(CanSignal::TargetGear)).value, 3.0F);
        EXPECT_FLOAT_EQ(can_decode_signal(f.data, f.dlc, can_signal(CanSignal::ShiftState)).value, 7.0F);
        EXPECT_FLOAT_EQ(can_decode_signal(f.data, f.dlc, can_signal(CanSignal::TorqueRequest)).value, 500.0F)
            << "900 Nm clamps to the DBC maximum";
        EXPECT_FLOAT_EQ(can_decode_signal(f.data, f.dlc, can_signal(CanSignal::TorqueInterventionActive)).value, 1.0F);
        ++n_status;
      } else {
        ASSERT_EQ(f.id, can_message(CanMessage::TcuDiag).can_id);
        EXPECT_EQ(ms % 100U, 0U);
        const E2eP01Status s = e2e_p01_check(can_message(CanMessage::TcuDiag).e2e, diag_rx, true, f.data, f.dlc);
        EXPECT_TRUE(e2e_p01_data_usable(s));
        EXPECT_FLOAT_EQ(can_decode_signal(f.data, f.dlc, can_signal(CanSignal::ActiveDtcCount)).value, 3.0F);
        EXPECT_FLOAT_EQ(can_decode_signal(f.data, f.dlc, can_signal(CanSignal::FaultReaction)).value, 4.0F);
        EXPECT_FLOAT_EQ(can_decode_signal(f.data, f.dlc, can_signal(CanSignal::WarningLamp)).value, 1.0F);
        // P1710 in bytes 4..6 (Intel: 00 10 17), its status byte in byte 7.
        EXPECT_EQ(f.data[4], 0x00U);
        EXPECT_EQ(f.data[5], 0x10U);
        EXPECT_EQ(f.data[6], 0x17U);
        EXPECT_EQ(f.data[7], 0x2FU);
        ++n_diag;
      }
    }
  }
  EXPECT_EQ(n_status, 20U);
  EXPECT_EQ(n_diag, 2U);
}
