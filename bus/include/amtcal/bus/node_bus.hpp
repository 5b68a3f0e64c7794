// The bus of a node executable (amtcal-tcu-node, amtcal-plant-node), chosen by --channel:
//   "memory"     an in-memory queue pair; `peer` is the other end (a partner thread)
//   "socketpair" socketpair(AF_UNIX, SOCK_SEQPACKET); `peer` is the other end
//   otherwise    a raw CAN socket on interface_name; with socketcan_peer a second socket on the
//                same interface as `peer` (partners simulated in-process), else peer stays null
// status says why a channel could not be opened; the node then exits 2 with it. With a CAN log
// (log_node_bus) the node's end is used through it: node_channel().
#ifndef AMTCAL_BUS_NODE_BUS_HPP
#define AMTCAL_BUS_NODE_BUS_HPP

#include <memory>
#include <string>

#include "amtcal/bus/can_channel.hpp"
#include "amtcal/bus/can_log.hpp"
#include "amtcal/bus/can_status.hpp"
#include "amtcal/bus/memory_can_channel.hpp"
#include "amtcal/bus/seqpacket_can_channel.hpp"
#include "amtcal/bus/socketcan_channel.hpp"

namespace amtcal::bus {

/// The longest --duration-s a node executable accepts (one day).
inline constexpr double kMaxNodeRunTime_s = 86400.0;

struct NodeBus {
  std::unique_ptr<CanChannel> node, peer;
  CanStatus status;
  std::unique_ptr<CandumpLog> log;
  std::unique_ptr<LoggingCanChannel> logged;
  /// The node's end as the node loop uses it: through the CAN log when there is one.
  CanChannel& node_channel() { return logged ? static_cast<CanChannel&>(*logged) : *node; }
};

inline NodeBus open_node_bus(const std::string& channel, const std::string& interface_name, bool fd,
                             bool socketcan_peer) {
  constexpr std::size_t kMemoryQueueFrames = 1024;
  NodeBus b;
  if (channel == "memory") {
    auto p = MemoryCanChannel::make_pair(kMemoryQueueFrames, fd);
    b.node = std::move(p.a);
    b.peer = std::move(p.b);
  } else if (channel == "socketpair") {
    auto p = SeqpacketCanChannel::make_pair(fd);
    b.status = p.status;
    b.node = std::move(p.a);
    b.peer = std::move(p.b);
  } else {
    auto r = SocketCanChannel::open(interface_name, fd);
    b.status = r.status;
    b.node = std::move(r.channel);
    if (b.status.ok() && socketcan_peer) {
      auto s = SocketCanChannel::open(interface_name, fd);
      b.status = s.status;
      b.peer = std::move(s.channel);
    }
  }
  return b;
}

/// With a non-empty path, logs every frame the node's end sends and receives to that file under
/// the interface name `label`. False, with `error`, when the file cannot be created.
inline bool log_node_bus(NodeBus& b, const std::string& path, const std::string& label, std::string& error) {
  if (path.empty()) return true;
  b.log = CandumpLog::open(path, label, error);
  if (!b.log) return false;
  b.logged = std::make_unique<LoggingCanChannel>(*b.node, *b.log);
  return true;
}

}  // namespace amtcal::bus

#endif  // AMTCAL_BUS_NODE_BUS_HPP
