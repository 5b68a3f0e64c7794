#include "amtcal/calib/formats/mdf4_writer.hpp"

#include <stdexcept>

#include "amtcal/calib/formats/mdf4_blocks.hpp"

namespace amtcal::calib::mdf4 {
namespace {

constexpr std::uint64_t kHdSize = kBlockHeaderSize + 6 * 8 + 32;
constexpr std::uint64_t kFhSize = kBlockHeaderSize + 2 * 8 + 16;
constexpr std::uint64_t kDgSize = kBlockHeaderSize + 4 * 8 + 8;
constexpr std::uint64_t kCgSize = kBlockHeaderSize + 6 * 8 + 32;
constexpr std::uint64_t kCnSize = kBlockHeaderSize + 8 * 8 + 72;

std::string xml_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '&') {
      out += "&amp;";
    } else if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else if (c == '"') {
      out += "&quot;";
    } else {
      out += c;
    }
  }
  return out;
}

/// Lays blocks out one after the other, each 8-byte aligned, and hands out their offsets.
class Layout {
 public:
  std::uint64_t reserve(std::uint64_t size) {
    const std::uint64_t at = end_;
    end_ += (size + 7) / 8 * 8;
    return at;
  }
  /// A ##TX or ##MD block of `text` (NUL-terminated, padded); 0 for no text.
  std::uint64_t text(std::string_view id, const std::string& text) {
    if (text.empty()) return 0;
    const std::uint64_t size = kBlockHeaderSize + (text.size() + 1 + 7) / 8 * 8;
    const std::uint64_t at = reserve(size);
    std::string b;
    put_block_header(b, id, size, 0);
    b += text;
    b.resize(size, '\0');
    pending_.emplace_back(at, std::move(b));
    return at;
  }
  std::uint64_t end() const { return end_; }
  std::vector<std::pair<std::uint64_t, std::string>>& pending() { return pending_; }

 private:
  std::uint64_t end_ = kIdBlockSize;
  std::vector<std::pair<std::uint64_t, std::string>> pending_;
};

void put_cn(std::string& out, std::uint64_t next, std::uint64_t name, std::uint64_t unit, std::uint64_t comment,
            std::uint8_t channel_type, std::uint8_t sync_type, std::uint32_t byte_offset) {
  put_block_header(out, "CN", kCnSize, 8);
  for (const std::uint64_t link :
       {next, std::uint64_t{0}, name, std::uint64_t{0}, std::uint64_t{0}, std::uint64_t{0}, unit, comment}) {
    put_u64(out, link);
  }
  put_u8(out, channel_type);
  put_u8(out, sync_type);
  put_u8(out, kDataTypeFloatLe);
  put_u8(out, 0);  // bit offset
  put_u32(out, byte_offset);
  put_u32(out, 64);  // bit count
  put_u32(out, 0);   // flags: no invalidation bits, no ranges
  put_u32(out, 0);   // invalidation bit position
  put_u8(out, 0);    // precision
  put_u8(out, 0);
  put_u16(out, 0);                                // attachments
  for (int i = 0; i < 6; ++i) put_f64(out, 0.0);  // ranges and limits, flagged invalid
}

}  // namespace

std::string format_mdf4(const OutputMeasurement& m) {
  const std::size_t samples = m.time_s->size();
  for (const OutputChannel& c : m.channels) {
    if (c.values == nullptr || c.values->size() != samples) {
      throw std::invalid_argument("MDF channel " + c.name + " does not have one value per time sample");
    }
  }
  Layout layout;
  const std::uint64_t hd = layout.reserve(kHdSize);
  const std::uint64_t fh = layout.reserve(kFhSize);
  const std::uint64_t dg = layout.reserve(kDgSize);
  const std::uint64_t cg = layout.reserve(kCgSize);
  std::string hd_xml = "<HDcomment><TX>" + xml_escape(m.header_text) + "</TX><common_properties>";
  for (const auto& [key, value] : m.properties) {
    hd_xml += "<e name=\"" + xml_escape(key) + "\">" + xml_escape(value) + "</e>";
  }
  hd_xml += "</common_properties></HDcomment>";
  const std::uint64_t hd_md = layout.text("MD", hd_xml);
  const std::uint64_t fh_md =
      layout.text("MD",
                  "<FHcomment><TX>written by amtcal</TX><tool_id>amtcal</tool_id><tool_vendor>amtcal</tool_vendor>"
                  "<tool_version>1</tool_version></FHcomment>");
  // The master first, then the columns in order; each CN's name, unit and comment blocks.
  struct Cn {
    std::uint64_t at, name, unit, comment;
  };
  std::vector<Cn> cns;
  cns.push_back({layout.reserve(kCnSize), layout.text("TX", "t"), layout.text("TX", "s"), layout.text("TX", "time")});
  for (const OutputChannel& c : m.channels) {
    cns.push_back(
        {layout.reserve(kCnSize), layout.text("TX", c.name), layout.text("TX", c.unit), layout.text("TX", c.comment)});
  }
  const std::uint64_t record_bytes = 8 * (1 + m.channels.size());
  const std::uint64_t dt_size = kBlockHeaderSize + record_bytes * samples;
  const std::uint64_t dt = layout.reserve(dt_size);

  std::string out;
  out.reserve(static_cast<std::size_t>(layout.end()));
  // ##ID: file id, version text, program, reserved, version number, reserved, unfinalized flags.
  out += "MDF     4.10    amtcal  ";
  put_u32(out, 0);
  put_u16(out, 410);
  out.append(30, '\0');
  put_u16(out, 0);
  put_u16(out, 0);

  std::vector<std::pair<std::uint64_t, std::string>> blocks = std::move(layout.pending());
  std::string b;
  put_block_header(b, "HD", kHdSize, 6);
  for (const std::uint64_t link : {dg, fh, std::uint64_t{0}, std::uint64_t{0}, std::uint64_t{0}, hd_md})
    put_u64(b, link);
  put_u64(b, 0);  // start time, ns since 1970 (UTC): fixed, so equal traces give equal files
  put_u16(b, 0);
  put_u16(b, 0);
  put_u8(b, 0);  // time flags
  put_u8(b, 0);  // time class
  put_u8(b, 0);  // flags: start angle and distance invalid
  put_u8(b, 0);
  put_f64(b, 0.0);
  put_f64(b, 0.0);
  blocks.emplace_back(hd, b);

  b.clear();
  put_block_header(b, "FH", kFhSize, 2);
  put_u64(b, 0);
  put_u64(b, fh_md);
  put_u64(b, 0);
  put_u16(b, 0);
  put_u16(b, 0);
  put_u8(b, 0);
  b.append(3, '\0');
  blocks.emplace_back(fh, b);

  b.clear();
  put_block_header(b, "DG", kDgSize, 4);
  for (const std::uint64_t link : {std::uint64_t{0}, cg, dt, std::uint64_t{0}}) put_u64(b, link);
  put_u8(b, 0);  // no record ids: one channel group
  b.append(7, '\0');
  blocks.emplace_back(dg, b);

  b.clear();
  put_block_header(b, "CG", kCgSize, 6);
  for (const std::uint64_t link :
       {std::uint64_t{0}, cns.front().at, std::uint64_t{0}, std::uint64_t{0}, std::uint64_t{0}, std::uint64_t{0}}) {
    put_u64(b, link);
  }
  put_u64(b, 0);        // record id
  put_u64(b, samples);  // cycle count
  put_u16(b, 0);        // flags
  put_u16(b, 0);        // path separator
  put_u32(b, 0);
  put_u32(b, static_cast<std::uint32_t>(record_bytes));
  put_u32(b, 0);  // invalidation bytes
  blocks.emplace_back(cg, b);

  for (std::size_t k = 0; k < cns.size(); ++k) {
    b.clear();
    const std::uint64_t next = k + 1 < cns.size() ? cns[k + 1].at : 0;
    put_cn(b, next, cns[k].name, cns[k].unit, cns[k].comment, k == 0 ? kChannelTypeMaster : kChannelTypeFixedLength,
           k == 0 ? kSyncTypeTime : 0, static_cast<std::uint32_t>(8 * k));
    blocks.emplace_back(cns[k].at, b);
  }

  b.clear();
  b.reserve(static_cast<std::size_t>(dt_size));
  put_block_header(b, "DT", dt_size, 0);
  for (std::size_t i = 0; i < samples; ++i) {
    put_f64(b, (*m.time_s)[i]);
    for (const OutputChannel& c : m.channels) put_f64(b, (*c.values)[i]);
  }
  blocks.emplace_back(dt, b);

  out.resize(static_cast<std::size_t>(layout.end()), '\0');
  for (const auto& [at, bytes] : blocks) out.replace(static_cast<std::size_t>(at), bytes.size(), bytes);
  return out;
}

}  // namespace amtcal::calib::mdf4
