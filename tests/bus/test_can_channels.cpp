// CAN channels without kernel CAN support: frame conversions, round trips through the
// in-memory pair and through socketpair(AF_UNIX, SOCK_SEQPACKET) (the fd code of the raw
// socket), timeouts, closed peers, bus-off error frames, and bad frames counted and ignored
// on their way into the TCU's can_rx.
#include <gtest/gtest.h>

#include <linux/can/error.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "amtcal/bus/memory_can_channel.hpp"
#include "amtcal/bus/seqpacket_can_channel.hpp"
#include "amtcal/bus/tcu_frame_receiver.hpp"
#include "amtcal/tcu/can_rx.hpp"
#include "amtcal/tcu/can_tx.hpp"

namespace amtcal::bus {
namespace {

using std::chrono::milliseconds;

/// A remote ECU of the test: one message with E2E protection, from the DBC tables.
struct RemoteSender {
  tcu::CanMessage message;
  tcu::E2eP01SenderState e2e{};
  explicit RemoteSender(tcu::CanMessage m) : message(m) { tcu::e2e_p01_sender_init(e2e); }
  tcu::CanFrame frame(tcu::CanSignal signal, float value) {
    tcu::CanFrame f = tcu::can_frame_for(message);
    tcu::can_encode_signal(f.data, f.dlc, tcu::can_signal(signal), value);
    tcu::e2e_p01_protect(tcu::can_message(message).e2e, e2e, f.data);
    return f;
  }
};

CanWireFrame fd_frame(canid_t id, uint8_t len) {
  CanWireFrame f;
  f.can_id = id;
  f.len = len;
  f.fd = true;
  f.fd_flags = CANFD_BRS;
  for (uint8_t i = 0; i < len; ++i) f.data[i] = static_cast<uint8_t>(0xA0U + i);
  return f;
}

void expect_same_frame(const CanWireFrame& a, const CanWireFrame& b) {
  EXPECT_EQ(a.can_id, b.can_id);
  EXPECT_EQ(a.len, b.len);
  EXPECT_EQ(a.fd, b.fd);
  EXPECT_EQ(a.fd_flags, b.fd_flags);
  for (uint8_t i = 0; i < a.len; ++i) EXPECT_EQ(a.data[i], b.data[i]) << "byte " << int(i);
}

// ---- conversions ----

TEST(CanWireFrame, TcuFrameSurvivesLinuxCanFrameAndDatagram) {
  tcu::CanTxSignals signals{tcu::Gear::First, tcu::Gear::Second, 7U, -12.5F, true, 2U, 1U, true, 0U, 0U};
  tcu::E2eP01SenderState e2e{};
  tcu::e2e_p01_sender_init(e2e);
  tcu::CanFrame status{};
  tcu::can_pack_tcu_status(signals, e2e, status);
  const CanWireFrame wire = from_tcu(status);
  EXPECT_EQ(wire.can_id, 0x200U);
  EXPECT_EQ(wire.len, 8U);
  struct can_frame linux_frame;
  ASSERT_TRUE(to_linux(wire, linux_frame).ok());
  EXPECT_EQ(linux_frame.can_id, 0x200U);
  EXPECT_EQ(std::memcmp(linux_frame.data, status.data, 8), 0);
  CanWireFrame parsed;
  ASSERT_TRUE(from_linux_datagram(reinterpret_cast<const uint8_t*>(&linux_frame), CAN_MTU, parsed).ok());
  tcu::CanFrame back{};
  ASSERT_EQ(to_tcu(parsed, back), TcuFrameReject::None);
  EXPECT_EQ(back.id, status.id);
  EXPECT_EQ(back.dlc, status.dlc);
  EXPECT_EQ(std::memcmp(back.data, status.data, 8), 0);
}

TEST(CanWireFrame, FramesTheTcuCannotTakeAreRejectedWithTheReason) {
  tcu::CanFrame untouched{0x123U, 2U, {1, 2, 0, 0, 0, 0, 0, 0}};
  CanWireFrame f;
  f.len = 8;
  f.can_id = 0x100U | CAN_EFF_FLAG;
  EXPECT_EQ(to_tcu(f, untouched), TcuFrameReject::ExtendedId);
  f.can_id = 0x100U | CAN_RTR_FLAG;
  EXPECT_EQ(to_tcu(f, untouched), TcuFrameReject::RemoteFrame);
  f.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  EXPECT_EQ(to_tcu(f, untouched), TcuFrameReject::ErrorFrame);
  EXPECT_EQ(to_tcu(fd_frame(0x100U, 8), untouched), TcuFrameReject::FdFrame);
  EXPECT_EQ(untouched.id, 0x123U);  // a reject leaves the output alone
}

TEST(CanWireFrame, DatagramsOfTheWrongSizeOrLengthAreBadFrames) {
  uint8_t bytes[CANFD_MTU] = {};
  CanWireFrame f;
  EXPECT_EQ(from_linux_datagram(bytes, 10, f).code, CanErrorCode::BadFrame);
  struct can_frame c {};
  c.len = 9;  // a classic frame carries at most 8 bytes
  EXPECT_EQ(from_linux_datagram(reinterpret_cast<const uint8_t*>(&c), CAN_MTU, f).code, CanErrorCode::BadFrame);
  struct canfd_frame d {};
  d.len = 13;  // not a CAN FD length (12 and 16 are)
  EXPECT_EQ(from_linux_datagram(reinterpret_cast<const uint8_t*>(&d), CANFD_MTU, f).code, CanErrorCode::BadFrame);
  d.len = 12;
  EXPECT_TRUE(from_linux_datagram(reinterpret_cast<const uint8_t*>(&d), CANFD_MTU, f).ok());
  EXPECT_TRUE(f.fd);
  EXPECT_FALSE(is_valid_fd_length(65));
  EXPECT_TRUE(is_valid_fd_length(64));
}

TEST(CanStatus, ErrnoValuesBecomeTheDocumentedCodesAndMessages) {
  const CanStatus no_can = can_status_from_errno("socket(PF_CAN) for vcan0", EAFNOSUPPORT);
  EXPECT_EQ(no_can.code, CanErrorCode::NoCanSupport);
  EXPECT_NE(no_can.message.find("this kernel has no CAN support"), std::string::npos) << no_can.message;
  EXPECT_EQ(can_status_from_errno("vcan9", ENODEV).code, CanErrorCode::NoSuchInterface);
  EXPECT_EQ(can_status_from_errno("write vcan0", ENETDOWN).code, CanErrorCode::InterfaceDown);
  EXPECT_EQ(can_status_from_errno("write can0", ENOBUFS).code, CanErrorCode::TxBufferFull);
  EXPECT_EQ(can_status_from_errno("x", EPIPE).code, CanErrorCode::Closed);
  EXPECT_EQ(can_status_from_errno("x", EACCES).code, CanErrorCode::System);
}

// ---- both channel pairs through the same tests ----

struct ChannelPair {
  std::unique_ptr<CanChannel> a, b;
};

using PairFactory = std::function<ChannelPair(bool fd)>;

ChannelPair memory_pair(bool fd) {
  auto p = MemoryCanChannel::make_pair(64, fd);
  return {std::move(p.a), std::move(p.b)};
}

ChannelPair seqpacket_pair(bool fd) {
  auto p = SeqpacketCanChannel::make_pair(fd);
  EXPECT_TRUE(p.status.ok()) << p.status.message;
  return {std::move(p.a), std::move(p.b)};
}

class CanChannelPair : public ::testing::TestWithParam<const char*> {
 protected:
  ChannelPair make(bool fd) { return std::string(GetParam()) == "memory" ? memory_pair(fd) : seqpacket_pair(fd); }
};

TEST_P(CanChannelPair, ClassicAndFdFramesArriveInOrderUnchangedBothWays) {
  ChannelPair p = make(true);
  RemoteSender ems(tcu::CanMessage::EmsEngine);
  const CanWireFrame classic = from_tcu(ems.frame(tcu::CanSignal::EngineSpeed, 1660.0F));
  const CanWireFrame fd64 = fd_frame(0x321U, 64);
  CanWireFrame ext = from_tcu(ems.frame(tcu::CanSignal::EngineSpeed, 900.0F));
  ext.can_id = 0x18FF0001U | CAN_EFF_FLAG;
  for (const CanWireFrame& f : {classic, fd64, ext}) ASSERT_TRUE(p.a->write(f, milliseconds(100)).ok());
  ASSERT_TRUE(p.b->write(classic, milliseconds(100)).ok());
  CanWireFrame got;
  for (const CanWireFrame& f : {classic, fd64, ext}) {
    const CanStatus s = p.b->read(got, milliseconds(100));
    ASSERT_TRUE(s.ok()) << s.message;
    expect_same_frame(got, f);
  }
  ASSERT_TRUE(p.a->read(got, milliseconds(100)).ok());
  expect_same_frame(got, classic);
}

TEST_P(CanChannelPair, ReadOnAnEmptyChannelTimesOut) {
  ChannelPair p = make(false);
  CanWireFrame got;
  EXPECT_EQ(p.a->read(got, milliseconds(0)).code, CanErrorCode::Timeout);
  const CanStatus waited = p.a->read(got, milliseconds(20));
  EXPECT_EQ(waited.code, CanErrorCode::Timeout);
  EXPECT_NE(waited.message.find("20 ms"), std::string::npos) << waited.message;
}

TEST_P(CanChannelPair, WriteOnAFullChannelTimesOutAndRecoversWhenRead) {
  ChannelPair p = make(false);
  const CanWireFrame f = fd_frame(0x100U, 0);
  CanWireFrame classic = f;
  classic.fd = false;
  classic.fd_flags = 0;
  classic.len = 8;
  // Bounded: the memory pair holds 64 frames, a socketpair's buffer some hundreds.
  int written = 0;
  CanStatus s;
  for (; written < 100000; ++written) {
    s = p.a->write(classic, milliseconds(0));
    if (!s.ok()) break;
  }
  EXPECT_EQ(s.code, CanErrorCode::Timeout) << s.message;
  EXPECT_GT(written, 0);
  CanWireFrame got;
  ASSERT_TRUE(p.b->read(got, milliseconds(0)).ok());
  EXPECT_TRUE(p.a->write(classic, milliseconds(100)).ok());
}

TEST_P(CanChannelPair, FdFramesNeedAnFdChannelAndValidLengths) {
  ChannelPair classic_only = make(false);
  EXPECT_EQ(classic_only.a->write(fd_frame(0x100U, 12), milliseconds(0)).code, CanErrorCode::FdNotSupported);
  ChannelPair fd = make(true);
  EXPECT_EQ(fd.a->write(fd_frame(0x100U, 13), milliseconds(0)).code, CanErrorCode::BadFrame);
  CanWireFrame nine = fd_frame(0x100U, 9);
  nine.fd = false;
  EXPECT_EQ(fd.a->write(nine, milliseconds(0)).code, CanErrorCode::BadFrame);
}

INSTANTIATE_TEST_SUITE_P(MemoryAndSocketpair, CanChannelPair, ::testing::Values("memory", "socketpair"));

// ---- socketpair: what only real descriptors show ----

TEST(SeqpacketCanChannel, AClosedPeerIsAnErrorValueNotASignal) {
  auto p = SeqpacketCanChannel::make_pair(false);
  ASSERT_TRUE(p.status.ok());
  p.b.reset();
  CanWireFrame got;
  EXPECT_EQ(p.a->read(got, milliseconds(10)).code, CanErrorCode::Closed);
  const CanStatus w = p.a->write(from_tcu(tcu::can_frame_for(tcu::CanMessage::EmsPedal)), milliseconds(10));
  EXPECT_EQ(w.code, CanErrorCode::Closed) << w.message;
}

TEST(SeqpacketCanChannel, BusOffAndControllerErrorFramesAreReported) {
  auto p = SeqpacketCanChannel::make_pair(false);
  ASSERT_TRUE(p.status.ok());
  struct can_frame err {};
  err.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  err.len = CAN_ERR_DLC;
  ASSERT_EQ(::send(p.b->native_handle(), &err, CAN_MTU, 0), static_cast<ssize_t>(CAN_MTU));
  err.can_id = CAN_ERR_FLAG | CAN_ERR_CRTL;
  ASSERT_EQ(::send(p.b->native_handle(), &err, CAN_MTU, 0), static_cast<ssize_t>(CAN_MTU));
  CanWireFrame got;
  const CanStatus bus_off = p.a->read(got, milliseconds(10));
  EXPECT_EQ(bus_off.code, CanErrorCode::BusOff);
  EXPECT_NE(bus_off.message.find("bus-off"), std::string::npos) << bus_off.message;
  EXPECT_EQ(p.a->read(got, milliseconds(10)).code, CanErrorCode::ControllerError);
}

TEST(TcuFrameReceiver, BadFramesAreCountedAndIgnoredAndTheTcuKeepsGoodValues) {
  auto p = SeqpacketCanChannel::make_pair(true);
  ASSERT_TRUE(p.status.ok());
  CanChannel& remote = *p.b;
  CanChannel& node = *p.a;
  tcu::CanRxState rx{};
  tcu::can_rx_init(rx);
  CanReceiveCounters counters;
  tcu::CanFrame frames[tcu::kCanRxMaxFramesPerStep];
  auto step = [&] {
    const uint32_t n = receive_tcu_frames(node, frames, tcu::kCanRxMaxFramesPerStep, counters);
    tcu::can_rx_step(rx, frames, n);
    return n;
  };
  const auto& ems_status = rx.message[static_cast<uint32_t>(tcu::CanMessage::EmsEngine)];

  RemoteSender ems(tcu::CanMessage::EmsEngine);
  const tcu::CanFrame good = ems.frame(tcu::CanSignal::EngineSpeed, 1660.0F);
  ASSERT_TRUE(remote.write(from_tcu(good), milliseconds(10)).ok());
  EXPECT_EQ(step(), 1U);
  ASSERT_TRUE(rx.can.engine_message_valid);
  EXPECT_FLOAT_EQ(rx.can.engine_speed_rpm, 1660.0F);

  // One step's worth of garbage: wrong DLC, unknown id, bad checksum (all for can_rx), a
  // datagram that is no CAN frame, an FD frame, an extended id, a controller error frame.
  tcu::CanFrame wrong_dlc = good;
  wrong_dlc.dlc = 6U;
  tcu::CanFrame unknown = good;
  unknown.id = 0x555U;
  tcu::CanFrame bad_crc = good;
  bad_crc.data[0] = static_cast<uint8_t>(bad_crc.data[0] ^ 0x5AU);
  bad_crc.data[2] = 0x00U;  // and a different engine speed the TCU must not take
  for (const tcu::CanFrame& f : {wrong_dlc, unknown, bad_crc})
    ASSERT_TRUE(remote.write(from_tcu(f), milliseconds(10)).ok());
  const uint8_t junk[10] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  ASSERT_EQ(::send(p.b->native_handle(), junk, sizeof junk, 0), static_cast<ssize_t>(sizeof junk));
  ASSERT_TRUE(remote.write(fd_frame(0x100U, 16), milliseconds(10)).ok());
  CanWireFrame ext = from_tcu(good);
  ext.can_id = 0x100U | CAN_EFF_FLAG;
  ASSERT_TRUE(remote.write(ext, milliseconds(10)).ok());
  struct can_frame err {};
  err.can_id = CAN_ERR_FLAG | CAN_ERR_PROT;
  err.len = CAN_ERR_DLC;
  ASSERT_EQ(::send(p.b->native_handle(), &err, CAN_MTU, 0), static_cast<ssize_t>(CAN_MTU));

  EXPECT_EQ(step(), 3U);  // the three classic frames reach can_rx
  EXPECT_EQ(counters.bad_datagrams, 1U);
  EXPECT_EQ(counters.not_for_tcu, 2U);
  EXPECT_EQ(counters.error_frames, 1U);
  EXPECT_EQ(counters.frames_in, 4U);
  EXPECT_EQ(rx.unknown_frames, 1U);
  EXPECT_EQ(ems_status.crc_errors, 2U);  // wrong DLC counts as a CRC error (can_rx.hpp)
  EXPECT_TRUE(ems_status.rejected_this_step);
  EXPECT_FLOAT_EQ(rx.can.engine_speed_rpm, 1660.0F);  // last accepted value held

  // The next good frame is taken again.
  ASSERT_TRUE(remote.write(from_tcu(ems.frame(tcu::CanSignal::EngineSpeed, 1700.0F)), milliseconds(10)).ok());
  EXPECT_EQ(step(), 1U);
  EXPECT_TRUE(rx.can.engine_message_valid);
  EXPECT_FLOAT_EQ(rx.can.engine_speed_rpm, 1700.0F);
}

TEST(TcuFrameReceiver, AFloodBeyondTheBufferIsDroppedAndCountedNotBlocking) {
  auto p = MemoryCanChannel::make_pair(256, false);
  const CanWireFrame f = from_tcu(tcu::can_frame_for(tcu::CanMessage::EmsPedal));
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(p.b->write(f, milliseconds(0)).ok());
  CanReceiveCounters counters;
  tcu::CanFrame frames[4];
  // Reads at most 4 x (capacity + 1) = 20 frames in one call: 4 taken, 16 dropped.
  EXPECT_EQ(receive_tcu_frames(*p.a, frames, 4, counters), 4U);
  EXPECT_EQ(counters.frames_in, 4U);
  EXPECT_EQ(counters.overflow_frames, 16U);
}

}  // namespace
}  // namespace amtcal::bus
