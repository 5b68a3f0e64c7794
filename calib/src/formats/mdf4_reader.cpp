#include "amtcal/calib/formats/mdf4_reader.hpp"

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>

namespace amtcal::calib::mdf4 {
namespace {

// Deflate expands at most ~1032:1; a DZ block claiming more is corrupt (and would let a tiny
// file allocate gigabytes). The per-block cap bounds memory for one decompression.
constexpr std::uint64_t kMaxDeflateRatio = 1032;
constexpr std::uint64_t kMaxInflatedBlockBytes = std::uint64_t{64} << 20;

std::string xml_unescape(std::string_view s) {
  static const std::pair<std::string_view, char> kEntities[] = {
      {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    bool replaced = false;
    if (s[i] == '&') {
      for (const auto& [entity, c] : kEntities) {
        if (s.substr(i, entity.size()) == entity) {
          out += c;
          i += entity.size() - 1;
          replaced = true;
          break;
        }
      }
    }
    if (!replaced) out += s[i];
  }
  return out;
}

std::string_view trim(std::string_view s) {
  const std::size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

/// The text of a TX block, or the <TX> element of an MD block's XML.
std::string plain_text(const std::string& block_text) {
  const std::string_view t = trim(block_text);
  if (t.empty() || t.front() != '<') return block_text;
  const std::size_t open = t.find("<TX>");
  if (open == std::string_view::npos) return {};
  const std::size_t close = t.find("</TX>", open);
  if (close == std::string_view::npos) return {};
  return xml_unescape(trim(t.substr(open + 4, close - open - 4)));
}

/// <common_properties><e name="key">value</e>...</common_properties> of an HD comment. Only
/// flat <e> entries are read; <tree> and <list> nesting is skipped over.
void read_properties(std::string_view xml, std::vector<std::pair<std::string, std::string>>& out) {
  const std::size_t begin = xml.find("<common_properties>");
  if (begin == std::string_view::npos) return;
  const std::size_t end = xml.find("</common_properties>", begin);
  std::string_view body = xml.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin);
  for (std::size_t at = body.find("<e "); at != std::string_view::npos; at = body.find("<e ", at + 1)) {
    const std::size_t tag_end = body.find('>', at);
    if (tag_end == std::string_view::npos) return;
    const std::string_view tag = body.substr(at, tag_end - at);
    const std::size_t name_at = tag.find("name=");
    if (name_at == std::string_view::npos || name_at + 6 > tag.size()) continue;
    const char quote = tag[name_at + 5];
    const std::size_t name_end = tag.find(quote, name_at + 6);
    if (name_end == std::string_view::npos) continue;
    const std::string name = xml_unescape(tag.substr(name_at + 6, name_end - name_at - 6));
    if (tag.back() == '/') {
      out.emplace_back(name, "");
      continue;
    }
    const std::size_t value_end = body.find("</e>", tag_end);
    if (value_end == std::string_view::npos) return;
    out.emplace_back(name, xml_unescape(trim(body.substr(tag_end + 1, value_end - tag_end - 1))));
  }
}

std::string group_name(const Block& b) { return b.name() + " block at byte " + std::to_string(b.offset); }

/// The record bytes of one sorted data group: its DT block, or the DT/DZ blocks of a DL list
/// (optionally under an HL block), concatenated in list order.
class DataCollector {
 public:
  explicit DataCollector(const Image& image) : image_(image) {}

  std::vector<std::uint8_t> collect(std::uint64_t link) {
    std::vector<std::uint8_t> out;
    if (link == 0) return out;
    const Block b = visit(link, "DT|DZ|DL|HL|DV|DI", "##DG data");
    if (b.is("HL")) {
      list(visit(b.link(0), "DL", "##HL"), out);
    } else if (b.is("DL")) {
      list(b, out);
    } else {
      leaf(b, out);
    }
    return out;
  }

 private:
  Block visit(std::uint64_t link, std::string_view ids, std::string_view from) {
    if (!seen_.insert(link).second) image_.fail(link, from, "link cycle (block visited twice)");
    return image_.block(link, ids, 0, 0, from);
  }

  void list(Block dl, std::vector<std::uint8_t>& out) {
    for (;;) {
      if (dl.link_count < 1 || dl.data_size < 8) image_.fail(dl.offset, "##DL", "too short for a data list");
      const std::uint32_t count = load_u32(dl.data + 4);
      if (count > dl.link_count - 1) {
        image_.fail(
            dl.offset, "##DL",
            "lists " + std::to_string(count) + " blocks but has " + std::to_string(dl.link_count - 1) + " data links");
      }
      for (std::uint32_t i = 0; i < count; ++i) leaf(visit(dl.link(1 + i), "DT|DZ", "##DL"), out);
      if (dl.link(0) == 0) return;
      dl = visit(dl.link(0), "DL", "##DL next");
    }
  }

  void leaf(const Block& b, std::vector<std::uint8_t>& out) {
    if (b.is("DV") || b.is("DI")) image_.fail(b.offset, b.name(), "column-oriented data (DV/DI) unsupported");
    if (b.is("DT")) {
      out.insert(out.end(), b.data, b.data + b.data_size);
      return;
    }
    if (b.data_size < 24) image_.fail(b.offset, "##DZ", "too short for a DZ header");
    if (b.data[0] != 'D' || b.data[1] != 'T') image_.fail(b.offset, "##DZ", "compresses a block other than ##DT");
    const std::uint8_t zip_type = b.data[2];
    const std::uint32_t columns = load_u32(b.data + 4);
    const std::uint64_t original = load_u64(b.data + 8);
    const std::uint64_t zipped = load_u64(b.data + 16);
    if (zip_type != kZipDeflate && zip_type != kZipTransposedDeflate) {
      image_.fail(b.offset, "##DZ", "compression type " + std::to_string(zip_type) + " unsupported (deflate only)");
    }
    if (zipped > b.data_size - 24) image_.fail(b.offset, "##DZ", "compressed size runs past the block");
    if (original > kMaxInflatedBlockBytes || original > zipped * kMaxDeflateRatio + 64) {
      image_.fail(b.offset, "##DZ", "original size " + std::to_string(original) + " bytes implausible");
    }
    std::vector<std::uint8_t> inflated(static_cast<std::size_t>(original));
    uLongf got = static_cast<uLongf>(original);
    const int rc = uncompress(inflated.data(), &got, b.data + 24, static_cast<uLong>(zipped));
    if (rc != Z_OK || got != original) image_.fail(b.offset, "##DZ", "deflate data corrupt");
    if (zip_type == kZipTransposedDeflate) {
      if (columns == 0) image_.fail(b.offset, "##DZ", "transposition with 0 columns");
      // The first lines*columns bytes are stored column by column; the rest as is.
      const std::size_t lines = static_cast<std::size_t>(original / columns);
      std::vector<std::uint8_t> rows(inflated.size());
      for (std::size_t c = 0; c < columns && lines > 0; ++c) {
        for (std::size_t r = 0; r < lines; ++r) rows[r * columns + c] = inflated[c * lines + r];
      }
      std::copy(inflated.begin() + static_cast<std::ptrdiff_t>(lines * columns), inflated.end(),
                rows.begin() + static_cast<std::ptrdiff_t>(lines * columns));
      inflated.swap(rows);
    }
    out.insert(out.end(), inflated.begin(), inflated.end());
  }

  const Image& image_;
  std::set<std::uint64_t> seen_;
};

struct Conversion {
  std::uint8_t type = kConversionIdentity;
  double p[6] = {0, 0, 0, 0, 0, 0};
  double apply(double x) const {
    if (type == kConversionLinear) return p[1] * x + p[0];
    if (type == kConversionRational) return (p[0] * x * x + p[1] * x + p[2]) / (p[3] * x * x + p[4] * x + p[5]);
    return x;
  }
};

/// How one channel's raw value sits in a record, checked against the record size.
struct Layout {
  std::uint8_t channel_type = 0, sync_type = 0, data_type = 0, bit_offset = 0;
  std::uint32_t byte_offset = 0, bit_count = 0;
  Conversion conversion;
};

class GroupReader {
 public:
  GroupReader(const Image& image, std::set<std::uint64_t>& seen) : image_(image), seen_(seen) {}

  /// Name, unit, comment and layout of a CN block; sets channel.unsupported for what the
  /// reader does not decode.
  Layout channel(const Block& cn, std::uint32_t record_bytes, Channel& ch) {
    ch.name = plain_text(image_.text(cn.link(2), "##CN name"));
    ch.unit = plain_text(image_.text(cn.link(6), "##CN unit"));
    ch.comment = plain_text(image_.text(cn.link(7), "##CN comment"));
    Layout l;
    l.channel_type = cn.data[0];
    l.sync_type = cn.data[1];
    l.data_type = cn.data[2];
    l.bit_offset = cn.data[3];
    l.byte_offset = load_u32(cn.data + 4);
    l.bit_count = load_u32(cn.data + 8);
    const std::uint32_t flags = load_u32(cn.data + 12);
    const std::string where = image_.file() + ": " + group_name(cn) + ": ";
    if (cn.link(4) != 0) {
      const Block cc = image_.block(cn.link(4), "CC", 4, 24, "##CN conversion");
      if (ch.unit.empty()) ch.unit = plain_text(image_.text(cc.link(1), "##CC unit"));
      l.conversion.type = cc.data[0];
      const std::uint16_t values = load_u16(cc.data + 6);
      const std::size_t needed =
          l.conversion.type == kConversionLinear ? 2 : (l.conversion.type == kConversionRational ? 6 : 0);
      if (l.conversion.type > kConversionRational) {
        ch.unsupported = image_.file() + ": " + group_name(cc) + ": conversion type " +
                         std::to_string(l.conversion.type) + " unsupported (identity, linear and rational only)";
        return l;
      }
      if (values < needed || cc.data_size < 24 + 8 * std::uint64_t{values}) {
        image_.fail(cc.offset, "##CC",
                    "conversion type " + std::to_string(l.conversion.type) + " needs " + std::to_string(needed) +
                        " parameters");
      }
      for (std::size_t i = 0; i < needed; ++i) l.conversion.p[i] = load_f64(cc.data + 24 + 8 * i);
    }
    static const char* const kTypeNames[] = {"fixed-length",    "VLSD", "master",      "virtual master",
                                             "synchronization", "MLSD", "virtual data"};
    if (cn.link(1) != 0) {
      ch.unsupported = where + "composed channel (structure or array) unsupported";
    } else if (l.channel_type != kChannelTypeFixedLength && l.channel_type != kChannelTypeMaster &&
               l.channel_type != kChannelTypeVirtualMaster) {
      ch.unsupported = where +
                       (l.channel_type < 7 ? std::string(kTypeNames[l.channel_type]) + " channel"
                                           : "channel type " + std::to_string(l.channel_type)) +
                       " unsupported";
    } else if ((flags & 0x3u) != 0) {
      ch.unsupported = where + "invalidation bits unsupported";
    } else if (l.channel_type == kChannelTypeVirtualMaster) {
      // The record index through the conversion: no bytes in the record.
    } else if (l.data_type > kDataTypeFloatBe) {
      ch.unsupported =
          where + "data type " + std::to_string(l.data_type) + " unsupported (integers and IEEE floats only)";
    } else if (l.data_type >= kDataTypeFloatLe && !((l.bit_count == 32 || l.bit_count == 64) && l.bit_offset == 0)) {
      ch.unsupported = where + "float of " + std::to_string(l.bit_count) + " bits at bit offset " +
                       std::to_string(l.bit_offset) + " unsupported (byte-aligned 32 and 64 bits only)";
    } else if (l.bit_count == 0 || l.bit_offset > 7 || l.bit_count + l.bit_offset > 64) {
      ch.unsupported = where + "bit field of " + std::to_string(l.bit_count) + " bits at bit offset " +
                       std::to_string(l.bit_offset) + " unsupported";
    } else if (std::uint64_t{l.byte_offset} + (l.bit_offset + l.bit_count + 7) / 8 > record_bytes) {
      image_.fail(cn.offset, "##CN", "value lies outside the " + std::to_string(record_bytes) + "-byte record");
    }
    return l;
  }

  Block next(std::uint64_t link, std::string_view ids, std::uint64_t links, std::uint64_t data, std::string_view from) {
    if (!seen_.insert(link).second) image_.fail(link, from, "link cycle (block visited twice)");
    return image_.block(link, ids, links, data, from);
  }

 private:
  const Image& image_;
  std::set<std::uint64_t>& seen_;
};

double raw_value(const std::uint8_t* record, const Layout& l) {
  const std::uint8_t* p = record + l.byte_offset;
  const unsigned bytes = (l.bit_offset + l.bit_count + 7) / 8;
  const bool big_endian =
      l.data_type == kDataTypeUnsignedBe || l.data_type == kDataTypeSignedBe || l.data_type == kDataTypeFloatBe;
  std::uint64_t u = 0;
  for (unsigned i = 0; i < bytes; ++i) {
    const std::uint64_t byte = p[big_endian ? i : bytes - 1 - i];
    u = (u << 8) | byte;
  }
  u >>= l.bit_offset;
  if (l.bit_count < 64) u &= (std::uint64_t{1} << l.bit_count) - 1;
  if (l.data_type >= kDataTypeFloatLe) {
    if (l.bit_count == 64) {
      double d = 0.0;
      std::memcpy(&d, &u, sizeof d);
      return d;
    }
    const auto bits = static_cast<std::uint32_t>(u);
    float f = 0.0f;
    std::memcpy(&f, &bits, sizeof f);
    return static_cast<double>(f);
  }
  if ((l.data_type == kDataTypeSignedLe || l.data_type == kDataTypeSignedBe) && l.bit_count < 64 &&
      ((u >> (l.bit_count - 1)) & 1u) != 0) {
    u |= ~((std::uint64_t{1} << l.bit_count) - 1);  // sign extension
  }
  if (l.data_type == kDataTypeSignedLe || l.data_type == kDataTypeSignedBe) {
    std::int64_t s = 0;
    std::memcpy(&s, &u, sizeof s);
    return static_cast<double>(s);
  }
  return static_cast<double>(u);
}

void read_group(const Image& image, const Block& dg, std::set<std::uint64_t>& seen, Measurement& m) {
  GroupReader reader(image, seen);
  const std::uint8_t record_id_bytes = dg.data[0];
  if (record_id_bytes != 0 && record_id_bytes != 1 && record_id_bytes != 2 && record_id_bytes != 4 &&
      record_id_bytes != 8) {
    image.fail(dg.offset, "##DG", "record id size " + std::to_string(record_id_bytes) + " invalid");
  }
  struct Pending {
    ChannelGroup group;
    std::vector<Layout> layouts;  ///< per channel; the master's last
    std::uint64_t cycles = 0;
    std::uint64_t record_bytes = 0;
    std::string unsupported;
  };
  std::vector<Pending> groups;
  for (std::uint64_t at = dg.link(1); at != 0;) {
    const Block cg = reader.next(at, "CG", 6, 32, "##CG list");
    at = cg.link(0);
    Pending p;
    p.cycles = load_u64(cg.data + 8);
    const std::uint16_t flags = load_u16(cg.data + 16);
    const std::uint32_t data_bytes = load_u32(cg.data + 24);
    p.record_bytes = std::uint64_t{record_id_bytes} + data_bytes + load_u32(cg.data + 28);
    if ((flags & 0x1u) != 0) p.unsupported = image.file() + ": " + group_name(cg) + ": VLSD channel group unsupported";
    Layout master_layout;
    bool have_master = false;
    for (std::uint64_t cn_at = cg.link(1); cn_at != 0;) {
      const Block cn = reader.next(cn_at, "CN", 8, 72, "##CN list");
      cn_at = cn.link(0);
      Channel ch;
      const Layout l = reader.channel(cn, data_bytes, ch);
      const bool is_master = l.channel_type == kChannelTypeMaster || l.channel_type == kChannelTypeVirtualMaster;
      if (is_master && !have_master && l.sync_type == kSyncTypeTime) {
        p.group.master = ch;
        master_layout = l;
        have_master = true;
      } else {
        p.group.channels.push_back(ch);
        p.layouts.push_back(l);
      }
    }
    if (!have_master) p.group.master.unsupported = image.file() + ": " + group_name(cg) + ": no time master channel";
    p.layouts.push_back(master_layout);
    groups.push_back(std::move(p));
  }
  if (groups.size() > 1) {
    for (Pending& p : groups) {
      p.unsupported = image.file() + ": " + group_name(dg) + ": unsorted data group (" + std::to_string(groups.size()) +
                      " channel groups) unsupported";
    }
  }
  std::vector<std::uint8_t> data;
  std::string data_error;
  if (groups.size() == 1 && groups[0].unsupported.empty()) {
    try {
      DataCollector collector(image);
      data = collector.collect(dg.link(2));
    } catch (const Mdf4Error& e) {
      data_error = e.what();
    }
    Pending& p = groups[0];
    if (data_error.empty() && p.record_bytes == 0 && p.cycles != 0) {
      data_error = image.file() + ": " + group_name(dg) + ": records of 0 bytes";
    } else if (data_error.empty() && p.record_bytes != 0 && data.size() / p.record_bytes < p.cycles) {
      data_error = image.file() + ": " + group_name(dg) + ": data holds " +
                   std::to_string(data.size() / p.record_bytes) + " records, the channel group's cycle count is " +
                   std::to_string(p.cycles);
    }
    if (!data_error.empty()) p.unsupported = data_error;
  }
  for (Pending& p : groups) {
    std::vector<Channel*> channels;
    for (Channel& c : p.group.channels) channels.push_back(&c);
    channels.push_back(&p.group.master);
    for (std::size_t k = 0; k < channels.size(); ++k) {
      Channel& ch = *channels[k];
      if (ch.unsupported.empty()) ch.unsupported = p.unsupported;
      if (!ch.unsupported.empty()) continue;
      const Layout& l = p.layouts[k];
      ch.values.resize(static_cast<std::size_t>(p.cycles));
      for (std::size_t r = 0; r < ch.values.size(); ++r) {
        const double raw = l.channel_type == kChannelTypeVirtualMaster
                               ? static_cast<double>(r)
                               : raw_value(data.data() + r * p.record_bytes + record_id_bytes, l);
        ch.values[r] = l.conversion.apply(raw);
      }
    }
    m.groups.push_back(std::move(p.group));
  }
}

}  // namespace

Measurement parse_mdf4(const std::uint8_t* bytes, std::size_t size, const std::string& file) {
  const Image image(bytes, size, file);
  if (size < kIdBlockSize)
    throw Mdf4Error(file + ": not an MDF file (" + std::to_string(size) + " bytes, no ##ID block)");
  const std::string_view id(reinterpret_cast<const char*>(bytes), 8);
  if (id == "UnFinMF ") throw Mdf4Error(file + ": ##ID block at byte 0: unfinalized MDF file unsupported");
  if (id != "MDF     ") throw Mdf4Error(file + ": ##ID block at byte 0: not an MDF file (no \"MDF\" identifier)");
  Measurement m;
  m.version = load_u16(bytes + 28);
  if (m.version < 400 || m.version > 420) {
    throw Mdf4Error(file + ": ##ID block at byte 0: MDF version " + std::to_string(m.version) +
                    " unsupported (4.00 to 4.20)");
  }
  const Block hd = image.block(kIdBlockSize, "HD", 6, 32, "##ID");
  const std::string comment = image.text(hd.link(5), "##HD comment");
  m.header_text = plain_text(comment);
  read_properties(comment, m.properties);
  std::set<std::uint64_t> seen;
  for (std::uint64_t at = hd.link(0); at != 0;) {
    if (!seen.insert(at).second) image.fail(at, "##DG list", "link cycle (block visited twice)");
    const Block dg = image.block(at, "DG", 4, 8, "##DG list");
    at = dg.link(0);
    read_group(image, dg, seen, m);
  }
  return m;
}

Measurement read_mdf4(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open for reading");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error(path.string() + ": read error");
  return parse_mdf4(bytes.data(), bytes.size(), path.string());
}

}  // namespace amtcal::calib::mdf4
