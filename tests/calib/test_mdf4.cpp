// MDF4 reader and writer (docs/TRACE_FORMAT.md "MDF4 measurements"). The writer's output is
// read back by the C++ reader here and by asammdf in tests/calib/mdf4_asammdf.py.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "amtcal/calib/formats/input_error.hpp"
#include "amtcal/calib/formats/mdf4_blocks.hpp"
#include "amtcal/calib/formats/mdf4_reader.hpp"
#include "amtcal/calib/formats/mdf4_writer.hpp"
#include "amtcal/calib/formats/trace_mdf4.hpp"
#include "shift_trace_builder.hpp"

using namespace amtcal::calib;
using namespace amtcal::calib::mdf4;

namespace {

std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

Measurement parse(const std::string& bytes) {
  return parse_mdf4(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), "m.mf4");
}

std::string error_of(const std::string& bytes) {
  try {
    const Measurement m = parse(bytes);
    for (const ChannelGroup& g : m.groups) {
      if (!g.master.unsupported.empty()) return g.master.unsupported;
      for (const Channel& c : g.channels) {
        if (!c.unsupported.empty()) return c.unsupported;
      }
    }
  } catch (const Mdf4Error& e) {
    return e.what();
  }
  return {};
}

/// Offset of the n-th block with this id (blocks are 8-byte aligned).
std::size_t find_block(const std::string& bytes, const char* id, int n = 0) {
  for (std::size_t at = 64; at + 4 <= bytes.size(); at += 8) {
    if (bytes.compare(at, 4, id) == 0 && n-- == 0) return at;
  }
  return std::string::npos;
}

void store_u64(std::string& bytes, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) bytes[at + static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xFFu);
}

/// Appends a ##CC block (type, parameters) and links the n-th ##CN block's conversion to it.
std::string with_conversion(std::string bytes, int cn, std::uint8_t type, const std::vector<double>& p) {
  const std::size_t cc_at = bytes.size();
  std::string cc;
  put_block_header(cc, "CC", kBlockHeaderSize + 4 * 8 + 24 + 8 * p.size(), 4);
  for (int i = 0; i < 4; ++i) put_u64(cc, 0);
  put_u8(cc, type);
  put_u8(cc, 0);
  put_u16(cc, 0);
  put_u16(cc, 0);
  put_u16(cc, static_cast<std::uint16_t>(p.size()));
  put_f64(cc, 0.0);
  put_f64(cc, 0.0);
  for (const double v : p) put_f64(cc, v);
  bytes += cc;
  store_u64(bytes, find_block(bytes, "##CN", cn) + kBlockHeaderSize + 4 * 8, cc_at);
  return bytes;
}

struct Columns {
  std::vector<double> t{0.0, 0.001, 0.002, 0.003};
  std::vector<double> a{-0.0, 1.0 / 3.0, std::numeric_limits<double>::denorm_min(), 1e308};
  std::vector<double> b{std::nan(""), -2.5, 6.02214076e23, -1e-300};
  std::string bytes() const {
    OutputMeasurement m;
    m.header_text = "a <test> & more";
    m.properties = {{"neutral_position_mm", "20"}, {"note", "x<y&z\"q"}};
    m.time_s = &t;
    m.channels = {{"a_mm", "mm", "first", &a}, {"b", "N·m", "", &b}};
    return format_mdf4(m);
  }
};

}  // namespace

TEST(Mdf4, WriteThenReadIsBitIdenticalWithUnitsAndHeader) {
  const Columns c;
  const Measurement m = parse(c.bytes());
  EXPECT_EQ(m.version, 410);
  EXPECT_EQ(m.header_text, "a <test> & more");
  ASSERT_EQ(m.properties.size(), 2u);
  EXPECT_EQ(m.properties[1].first, "note");
  EXPECT_EQ(m.properties[1].second, "x<y&z\"q");
  ASSERT_EQ(m.groups.size(), 1u);
  const ChannelGroup& g = m.groups[0];
  EXPECT_EQ(g.master.name, "t");
  EXPECT_EQ(g.master.unit, "s");
  ASSERT_EQ(g.channels.size(), 2u);
  EXPECT_EQ(g.channels[0].name, "a_mm");
  EXPECT_EQ(g.channels[0].unit, "mm");
  EXPECT_EQ(g.channels[0].comment, "first");
  EXPECT_EQ(g.channels[1].unit, "N·m");
  const std::vector<const std::vector<double>*> want{&c.t, &c.a, &c.b};
  const std::vector<const std::vector<double>*> got{&g.master.values, &g.channels[0].values, &g.channels[1].values};
  for (std::size_t k = 0; k < want.size(); ++k) {
    ASSERT_EQ(got[k]->size(), want[k]->size());
    for (std::size_t i = 0; i < want[k]->size(); ++i)
      EXPECT_EQ(bits((*got[k])[i]), bits((*want[k])[i])) << k << " " << i;
  }
}

TEST(Mdf4, LinearAndRationalConversionsApply) {
  const Columns c;
  // Channel 1 (a_mm) through 3x + 2; channel 2 (b) through (x + 1) / 2 as a rational function.
  const std::string bytes = with_conversion(with_conversion(c.bytes(), 1, kConversionLinear, {2.0, 3.0}), 2,
                                            kConversionRational, {0.0, 1.0, 1.0, 0.0, 0.0, 2.0});
  const Measurement m = parse(bytes);
  EXPECT_EQ(m.groups[0].channels[0].values[1], 3.0 * (1.0 / 3.0) + 2.0);
  EXPECT_EQ(m.groups[0].channels[1].values[1], (-2.5 + 1.0) / 2.0);
}

TEST(Mdf4, BadFilesGiveOneLineErrorsNamingFileAndBlock) {
  const std::string good = Columns().bytes();
  const std::string truncated = error_of(good.substr(0, good.size() - 9));
  EXPECT_NE(truncated.find("m.mf4: ##DT block at byte "), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("runs past the end of the file"), std::string::npos) << truncated;

  std::string bad_link = good;
  store_u64(bad_link, 64 + kBlockHeaderSize, good.size() + 64);  // HD -> first DG
  const std::string link = error_of(bad_link);
  EXPECT_NE(link.find("m.mf4: ##DG list block at byte " + std::to_string(good.size() + 64) + ": link outside the file"),
            std::string::npos)
      << link;

  const std::string conversion = error_of(with_conversion(good, 1, 7, {}));
  EXPECT_NE(conversion.find("##CC block at byte " + std::to_string(good.size()) + ": conversion type 7 unsupported"),
            std::string::npos)
      << conversion;

  std::string version = good;
  version[28] = static_cast<char>(330 & 0xFF);
  version[29] = static_cast<char>(330 >> 8);
  EXPECT_EQ(error_of(version), "m.mf4: ##ID block at byte 0: MDF version 330 unsupported (4.00 to 4.20)");
  for (const std::string& e : {truncated, link, conversion}) EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(Mdf4, TraceRoundTripKeepsColumnsAndSettings) {
  amtcal::test::SyntheticShift s;
  s.dt_s = 1e-3;
  s.burst2_m_s2 = 1.7;
  const ShiftTrace tr = s.build();
  EvaluationSettings st = amtcal::test::SyntheticShift::settings();
  st.k_sign = -1;
  st.evaluate_from_s = 0.05;
  const TraceFile back = trace_from_mdf4(parse(format_trace_mdf4(tr, st)), "m.mf4", default_channel_mapping());
  for (const ShiftTraceColumn& c : kShiftTraceColumns) EXPECT_EQ(back.trace.*c.member, tr.*c.member) << c.name;
  EXPECT_EQ(back.settings.sync_position_mm, st.sync_position_mm);
  EXPECT_EQ(back.settings.k_sign, -1);
  EXPECT_EQ(back.settings.evaluate_from_s, 0.05);
  EXPECT_EQ(back.metadata_keys.count("neutral_position_mm"), 1u);
}

TEST(Mdf4, OffGridChannelsAreInterpolatedOntoTheMillisecondGrid) {
  // 0.4 ms samples of linear functions from 0.3 ms: the grid starts at 0.3 ms, every 1 ms.
  ShiftTrace tr;
  for (int i = 0; i < 30; ++i) {
    const double t = 0.0003 + 0.0004 * i;
    tr.time_s.push_back(t);
    tr.gear_position_mm.push_back(20.0 + 100.0 * t);
    tr.sync_speed_difference_rad_s.push_back(-40.0 + 1000.0 * t);
    tr.seat_accel_m_s2.push_back(2.0 * t);
  }
  const TraceFile back = trace_from_mdf4(parse(format_trace_mdf4(tr, {})), "m.mf4", default_channel_mapping());
  ASSERT_EQ(back.trace.size(), 12u);  // 0.3 ms ... 11.3 ms within the last sample at 11.9 ms
  for (std::size_t k = 0; k < back.trace.size(); ++k) {
    const double t = 0.0003 + 0.001 * static_cast<double>(k);
    EXPECT_NEAR(back.trace.time_s[k], t, 1e-15);
    EXPECT_NEAR(back.trace.gear_position_mm[k], 20.0 + 100.0 * t, 1e-12);
    EXPECT_NEAR(back.trace.sync_speed_difference_rad_s[k], -40.0 + 1000.0 * t, 1e-12);
  }
  EXPECT_TRUE(back.metadata_keys.count("neutral_position_mm") == 1u);
}

TEST(Mdf4, UnitMismatchAndNonMonotoneTimeAreErrors) {
  ShiftTrace tr;
  for (int i = 0; i < 5; ++i) {
    tr.time_s.push_back(0.001 * i);
    tr.gear_position_mm.push_back(20.0);
    tr.sync_speed_difference_rad_s.push_back(1.0);
    tr.seat_accel_m_s2.push_back(0.0);
  }
  std::vector<ChannelMapping> mapping = default_channel_mapping();
  for (ChannelMapping& m : mapping) {
    if (m.column == "gear_position_mm") m.units = {"cm"};
  }
  try {
    trace_from_mdf4(parse(format_trace_mdf4(tr, {})), "m.mf4", mapping);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "m.mf4: gear_position_mm: unit 'mm' found, 'cm' expected (mapped to gear_position_mm)");
  }
  tr.time_s[3] = tr.time_s[2];
  try {
    trace_from_mdf4(parse(format_trace_mdf4(tr, {})), "m.mf4", default_channel_mapping());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "m.mf4: gear_position_mm: time master 't' does not increase strictly at sample 3 (non-monotone time)");
  }
}

TEST(Mdf4, DataListOfPlainAndDeflatedBlocksIsReadInOrder) {
  // The writer's single DT split into a DL of a DT (first record) and a DZ (deflate, the rest).
  const Columns c;
  std::string bytes = c.bytes();
  const std::size_t dt = find_block(bytes, "##DT");
  const std::size_t record = 8 * 3;
  const std::string records = bytes.substr(dt + kBlockHeaderSize, record * c.t.size());
  const std::size_t dt1_at = bytes.size();
  put_block_header(bytes, "DT", kBlockHeaderSize + record, 0);
  bytes += records.substr(0, record);
  const std::string rest = records.substr(record);
  std::vector<Bytef> zipped(compressBound(static_cast<uLong>(rest.size())));
  uLongf zipped_size = static_cast<uLongf>(zipped.size());
  ASSERT_EQ(compress(zipped.data(), &zipped_size, reinterpret_cast<const Bytef*>(rest.data()),
                     static_cast<uLong>(rest.size())),
            Z_OK);
  const std::size_t dz_at = bytes.size();
  const std::uint64_t dz_size = kBlockHeaderSize + 24 + zipped_size;
  put_block_header(bytes, "DZ", dz_size, 0);
  bytes += "DT";
  put_u8(bytes, kZipDeflate);
  put_u8(bytes, 0);
  put_u32(bytes, 0);
  put_u64(bytes, rest.size());
  put_u64(bytes, zipped_size);
  bytes.append(reinterpret_cast<const char*>(zipped.data()), zipped_size);
  bytes.resize((bytes.size() + 7) / 8 * 8, '\0');
  const std::size_t dl_at = bytes.size();
  put_block_header(bytes, "DL", kBlockHeaderSize + 3 * 8 + 8, 3);
  put_u64(bytes, 0);
  put_u64(bytes, dt1_at);
  put_u64(bytes, dz_at);
  put_u8(bytes, 0);  // flags: offsets (unused by the reader: blocks are concatenated in order)
  bytes.append(3, '\0');
  put_u32(bytes, 2);
  store_u64(bytes, find_block(bytes, "##DG") + kBlockHeaderSize + 2 * 8, dl_at);
  const Measurement m = parse(bytes);
  ASSERT_EQ(m.groups[0].channels[0].values.size(), c.a.size());
  for (std::size_t i = 0; i < c.a.size(); ++i) {
    EXPECT_EQ(bits(m.groups[0].master.values[i]), bits(c.t[i]));
    EXPECT_EQ(bits(m.groups[0].channels[0].values[i]), bits(c.a[i]));
  }
}

TEST(Mdf4, UnsortedDataGroupIsRejectedForTheChannelsItHolds) {
  std::string bytes = Columns().bytes();
  const std::size_t cg = find_block(bytes, "##CG");
  const std::size_t second = bytes.size();
  bytes += bytes.substr(cg, kBlockHeaderSize + 6 * 8 + 32);  // a second channel group ...
  store_u64(bytes, second + kBlockHeaderSize + 8, 0);        // ... without channels
  store_u64(bytes, cg + kBlockHeaderSize, second);           // first CG -> next CG
  const Measurement m = parse(bytes);
  ASSERT_EQ(m.groups.size(), 2u);
  ASSERT_EQ(m.groups[0].channels.size(), 2u);
  EXPECT_EQ(m.groups[0].channels[0].unsupported, "m.mf4: ##DG block at byte " +
                                                     std::to_string(find_block(bytes, "##DG")) +
                                                     ": unsorted data group (2 channel groups) unsupported");
  EXPECT_TRUE(m.groups[0].channels[0].values.empty());
}
