// Reads ASAM MDF 4.00-4.20 measurement files as asammdf writes them by default (sorted data
// groups; DT, DL and HL lists, DZ deflate / transposed deflate; integer and IEEE float channels;
// identity, linear and rational conversions). What is read and what is rejected:
// docs/TRACE_FORMAT.md "MDF4 measurements". Malformed structure (a link or length outside the
// file, a cycle of links) throws Mdf4Error; a channel the reader cannot decode is kept with its
// reason in `unsupported`, so a file is only rejected for the channels a caller uses.
#ifndef AMTCAL_CALIB_MDF4_READER_HPP
#define AMTCAL_CALIB_MDF4_READER_HPP

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "amtcal/calib/formats/mdf4_blocks.hpp"

namespace amtcal::calib::mdf4 {

struct Channel {
  std::string name, unit, comment;
  std::vector<double> values;  ///< physical values (conversion applied), one per record
  /// Empty when decoded; else the one-line reason ("file: ##CN block at byte N: VLSD channel").
  std::string unsupported;
};

struct ChannelGroup {
  /// The time master (cn_type master or virtual master, sync type time); values empty and
  /// master.unsupported set when the group has none or it cannot be decoded.
  Channel master;
  std::vector<Channel> channels;  ///< the other channels, in file order
};

struct Measurement {
  std::uint16_t version = 0;  ///< e.g. 410
  std::string header_text;    ///< the HD comment's <TX> (or the whole TX block)
  /// The HD comment's <common_properties> <e name="key">value</e> entries, in file order.
  std::vector<std::pair<std::string, std::string>> properties;
  std::vector<ChannelGroup> groups;
};

Measurement parse_mdf4(const std::uint8_t* bytes, std::size_t size, const std::string& file);

/// Throws Mdf4Error for a malformed file, std::runtime_error when it cannot be read.
Measurement read_mdf4(const std::filesystem::path& path);

}  // namespace amtcal::calib::mdf4

#endif  // AMTCAL_CALIB_MDF4_READER_HPP
