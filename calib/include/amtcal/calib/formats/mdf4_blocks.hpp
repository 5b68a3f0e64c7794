// ASAM MDF 4.x block layer: the block header every block starts with (##XX, reserved, length,
// link count), bounds-checked access to a block's links and data in an untrusted byte image,
// and the little-endian encoding the writer uses. No MDF semantics beyond the block frame:
// mdf4_reader.cpp and mdf4_writer.cpp give the blocks their meaning (docs/TRACE_FORMAT.md).
// Standalone (standard library only) so the fuzz target builds it without the calib library.
#ifndef AMTCAL_CALIB_MDF4_BLOCKS_HPP
#define AMTCAL_CALIB_MDF4_BLOCKS_HPP

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace amtcal::calib::mdf4 {

/// Bad or unsupported MDF input; the message is one line: "file: ##XX block at byte N: what".
class Mdf4Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::uint64_t kIdBlockSize = 64;      ///< the ##ID block has no block header
inline constexpr std::uint64_t kBlockHeaderSize = 24;  ///< "##XX", 4 reserved, u64 length, u64 link count

// Field values of ASAM MDF 4.2 (cn_type, cn_sync_type, cn_data_type, cc_type, dz_zip_type).
inline constexpr std::uint8_t kChannelTypeFixedLength = 0;
inline constexpr std::uint8_t kChannelTypeMaster = 2;
inline constexpr std::uint8_t kChannelTypeVirtualMaster = 3;
inline constexpr std::uint8_t kSyncTypeTime = 1;
inline constexpr std::uint8_t kDataTypeUnsignedLe = 0;
inline constexpr std::uint8_t kDataTypeUnsignedBe = 1;
inline constexpr std::uint8_t kDataTypeSignedLe = 2;
inline constexpr std::uint8_t kDataTypeSignedBe = 3;
inline constexpr std::uint8_t kDataTypeFloatLe = 4;
inline constexpr std::uint8_t kDataTypeFloatBe = 5;
inline constexpr std::uint8_t kConversionIdentity = 0;
inline constexpr std::uint8_t kConversionLinear = 1;
inline constexpr std::uint8_t kConversionRational = 2;
inline constexpr std::uint8_t kZipDeflate = 0;
inline constexpr std::uint8_t kZipTransposedDeflate = 1;

std::uint16_t load_u16(const std::uint8_t* p);
std::uint32_t load_u32(const std::uint8_t* p);
std::uint64_t load_u64(const std::uint8_t* p);
double load_f64(const std::uint8_t* p);

/// One block of an image, its frame validated against the image's size.
struct Block {
  std::uint64_t offset = 0;
  char id[2] = {0, 0};  ///< the XX of ##XX
  std::uint64_t link_count = 0;
  const std::uint8_t* links = nullptr;  ///< link_count little-endian u64
  const std::uint8_t* data = nullptr;   ///< the bytes after the links
  std::uint64_t data_size = 0;

  std::uint64_t link(std::uint64_t i) const { return i < link_count ? load_u64(links + 8 * i) : 0; }
  bool is(std::string_view two) const { return two.size() == 2 && id[0] == two[0] && id[1] == two[1]; }
  /// "##XX", with bytes outside printable ASCII shown as '?' (messages stay one line).
  std::string name() const;
};

/// An untrusted MDF image in memory; every access checks offsets and lengths.
class Image {
 public:
  Image(const std::uint8_t* bytes, std::size_t size, std::string file)
      : bytes_(bytes), size_(size), file_(std::move(file)) {}

  std::size_t size() const { return size_; }
  const std::uint8_t* bytes() const { return bytes_; }
  const std::string& file() const { return file_; }

  /// The block at `offset`; throws unless it lies in the image, its id is one of `ids`
  /// ("DT|DL|DZ" style, empty: any), and it has at least `min_links` links and `min_data` data bytes.
  Block block(std::uint64_t offset, std::string_view ids, std::uint64_t min_links, std::uint64_t min_data,
              std::string_view linked_from) const;

  /// The text of a ##TX or ##MD block (up to the first NUL), "" for link 0.
  std::string text(std::uint64_t offset, std::string_view linked_from) const;

  [[noreturn]] void fail(std::uint64_t offset, std::string_view block_name, const std::string& what) const;

 private:
  const std::uint8_t* bytes_;
  std::size_t size_;
  std::string file_;
};

// Writer side: appends little-endian fields to a byte string.
void put_u8(std::string& out, std::uint8_t v);
void put_u16(std::string& out, std::uint16_t v);
void put_u32(std::string& out, std::uint32_t v);
void put_u64(std::string& out, std::uint64_t v);
void put_f64(std::string& out, double v);
/// A block header: "##" + id, reserved, total length, link count.
void put_block_header(std::string& out, std::string_view id, std::uint64_t length, std::uint64_t link_count);

}  // namespace amtcal::calib::mdf4

#endif  // AMTCAL_CALIB_MDF4_BLOCKS_HPP
