#include "amtcal/calib/formats/mdf4_blocks.hpp"

#include <cstring>

namespace amtcal::calib::mdf4 {

std::uint16_t load_u16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }

std::uint32_t load_u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

std::uint64_t load_u64(const std::uint8_t* p) {
  return static_cast<std::uint64_t>(load_u32(p)) | (static_cast<std::uint64_t>(load_u32(p + 4)) << 32);
}

double load_f64(const std::uint8_t* p) {
  const std::uint64_t bits = load_u64(p);
  double v = 0.0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

std::string Block::name() const {
  std::string s = "##";
  for (const char c : id) s += (c > ' ' && c < 0x7f) ? c : '?';
  return s;
}

void Image::fail(std::uint64_t offset, std::string_view block_name, const std::string& what) const {
  throw Mdf4Error(file_ + ": " + std::string(block_name) + " block at byte " + std::to_string(offset) + ": " + what);
}

Block Image::block(std::uint64_t offset, std::string_view ids, std::uint64_t min_links, std::uint64_t min_data,
                   std::string_view linked_from) const {
  const std::string from(linked_from);
  if (offset < kIdBlockSize || offset % 8 != 0 || offset > size_ || size_ - offset < kBlockHeaderSize) {
    fail(offset, from, "link outside the file or misaligned (file size " + std::to_string(size_) + " bytes)");
  }
  const std::uint8_t* p = bytes_ + offset;
  Block b;
  b.offset = offset;
  if (p[0] != '#' || p[1] != '#') fail(offset, from, "link does not point at a block (no ##)");
  b.id[0] = static_cast<char>(p[2]);
  b.id[1] = static_cast<char>(p[3]);
  bool wanted = ids.empty();
  for (std::size_t i = 0; i + 2 <= ids.size(); i += 3) wanted = wanted || b.is(ids.substr(i, 2));
  if (!wanted) fail(offset, b.name(), "expected ##" + std::string(ids) + " here (the " + from + " link)");
  const std::uint64_t length = load_u64(p + 8);
  b.link_count = load_u64(p + 16);
  if (length > size_ - offset)
    fail(offset, b.name(), "length " + std::to_string(length) + " runs past the end of the file");
  if (length < kBlockHeaderSize || b.link_count > (length - kBlockHeaderSize) / 8) {
    fail(offset, b.name(),
         "length " + std::to_string(length) + " too small for " + std::to_string(b.link_count) + " links");
  }
  b.links = p + kBlockHeaderSize;
  b.data = b.links + 8 * b.link_count;
  b.data_size = length - kBlockHeaderSize - 8 * b.link_count;
  if (b.link_count < min_links)
    fail(offset, b.name(), "has " + std::to_string(b.link_count) + " links, needs " + std::to_string(min_links));
  if (b.data_size < min_data) {
    fail(offset, b.name(),
         "data section has " + std::to_string(b.data_size) + " bytes, needs " + std::to_string(min_data));
  }
  return b;
}

std::string Image::text(std::uint64_t offset, std::string_view linked_from) const {
  if (offset == 0) return {};
  const Block b = block(offset, "TX|MD", 0, 0, linked_from);
  const char* s = reinterpret_cast<const char*>(b.data);
  return std::string(s, strnlen(s, static_cast<std::size_t>(b.data_size)));
}

void put_u8(std::string& out, std::uint8_t v) { out.push_back(static_cast<char>(v)); }

void put_u16(std::string& out, std::uint16_t v) {
  put_u8(out, static_cast<std::uint8_t>(v & 0xFFu));
  put_u8(out, static_cast<std::uint8_t>(v >> 8));
}

void put_u32(std::string& out, std::uint32_t v) {
  put_u16(out, static_cast<std::uint16_t>(v & 0xFFFFu));
  put_u16(out, static_cast<std::uint16_t>(v >> 16));
}

void put_u64(std::string& out, std::uint64_t v) {
  put_u32(out, static_cast<std::uint32_t>(v & 0xFFFFFFFFu));
  put_u32(out, static_cast<std::uint32_t>(v >> 32));
}

void put_f64(std::string& out, double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof v);
  put_u64(out, bits);
}

void put_block_header(std::string& out, std::string_view id, std::uint64_t length, std::uint64_t link_count) {
  out += "##";
  out += id;
  put_u32(out, 0);
  put_u64(out, length);
  put_u64(out, link_count);
}

}  // namespace amtcal::calib::mdf4
