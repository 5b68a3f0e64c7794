// Binary coding of thesis §3.3.1: chromosome length eq. 3.18, decoding eq. 3.19.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "amtcal/calib/opt/binary_coding.hpp"

using namespace amtcal::calib::opt;

namespace {

Chromosome bits_of(const char* s) {
  Chromosome c;
  for (; *s != '\0'; ++s) c.push_back(*s == '1' ? 1 : 0);
  return c;
}

}  // namespace

TEST(BinaryCoding, ThesisWorkedExampleGivesSixBits) {
  // §3.3.1: max p = 5, min p = 0, eps = 0.1 -> l = ceil(log2(5/0.1 + 1)) = ceil(log2 51) = 6.
  EXPECT_EQ(bits_for_range(0.0, 5.0, 0.1), 6U);
  EXPECT_EQ(Gene::real("p", 0.0, 5.0, 0.1).bits, 6U);
}

TEST(BinaryCoding, LengthIsTheFewestBitsWhoseResolutionMeetsThePrecision) {
  // eq. 3.18 means: 2^l - 1 >= (max - min)/eps > 2^(l-1) - 1. Checked independently over a
  // sweep of ranges and precisions, against the formula evaluated directly where the
  // quotient + 1 is not a power of two.
  for (double range : {0.3, 1.0, 5.0, 12.7, 100.0, 409.5, 1000.0}) {
    for (double eps : {0.001, 0.01, 0.1, 0.5, 1.0}) {
      const unsigned l = bits_for_range(-2.0, -2.0 + range, eps);
      const double steps = range / eps;
      EXPECT_GE(std::ldexp(1.0, static_cast<int>(l)) - 1.0, steps * (1.0 - 1e-12)) << range << " " << eps;
      if (l > 1) {
        EXPECT_LT(std::ldexp(1.0, static_cast<int>(l) - 1) - 1.0, steps) << range << " " << eps;
      }
      const double direct = std::log2(steps + 1.0);
      if (std::fabs(direct - std::round(direct)) > 1e-6) {
        EXPECT_EQ(l, static_cast<unsigned>(std::ceil(direct))) << range << " " << eps;
      }
      EXPECT_LE(Gene::real("p", -2.0, -2.0 + range, eps).resolution(), eps * (1.0 + 1e-12));
    }
  }
}

TEST(BinaryCoding, ExactPowersOfTwoAreNotInflatedByRounding) {
  // (7 - 0)/1 + 1 = 8 = 2^3 exactly; (0.7 - 0)/0.1 is 6.999... in binary floating point.
  EXPECT_EQ(bits_for_range(0.0, 7.0, 1.0), 3U);
  EXPECT_EQ(bits_for_range(0.0, 0.7, 0.1), 3U);
  EXPECT_EQ(bits_for_range(0.0, 1.0, 1.0), 1U);
  EXPECT_EQ(bits_for_range(0.0, 409.5, 0.1), 12U);  // 4095 steps -> 2^12
}

TEST(BinaryCoding, AllZeroAndAllOneChromosomesDecodeToTheBounds) {
  const GeneLayout layout({Gene::real("c1", 0.0, 5.0, 0.1), Gene::real("lambda", -3.7, 12.25, 0.01),
                           Gene::integer("n", -4, 9), Gene::boolean("on"), Gene::set_index("rule", 8),
                           Gene::real("W", 1e-3, 2.0e3, 0.1), Gene::real("t", 0.1, 0.7, 0.001),
                           Gene::real("u", -0.3, 1e-17, 1e-4)});
  const Vector lo = layout.decode(Chromosome(layout.chromosome_bits(), 0));
  const Vector hi = layout.decode(Chromosome(layout.chromosome_bits(), 1));
  const Bounds b = layout.bounds();
  EXPECT_EQ(lo, b.lower);
  EXPECT_EQ(hi, b.upper);
  EXPECT_EQ(lo, (Vector{0.0, -3.7, -4.0, 0.0, 0.0, 1e-3, 0.1, -0.3}));
  EXPECT_EQ(hi, (Vector{5.0, 12.25, 9.0, 1.0, 7.0, 2.0e3, 0.7, 1e-17}));
}

TEST(BinaryCoding, DecodingFollowsEquation319MostSignificantBitFirst) {
  // [0, 5] in 6 bits: p = 0 + code * 5/63 (eq. 3.19).
  const GeneLayout layout({Gene::real("p", 0.0, 5.0, 0.1), Gene::real("q", -1.0, 1.0, 0.5)});
  ASSERT_EQ(layout.chromosome_bits(), 9U);  // 6 + ceil(log2(2/0.5 + 1)) = 6 + 3
  const Vector x =
      layout.decode(bits_of("000011"
                            "110"));
  EXPECT_DOUBLE_EQ(x[0], 3.0 * 5.0 / 63.0);
  EXPECT_DOUBLE_EQ(x[1], -1.0 + 6.0 * 2.0 / 7.0);
  EXPECT_DOUBLE_EQ(layout.decode(bits_of("100000"
                                         "001"))[0],
                   32.0 * 5.0 / 63.0);
  EXPECT_EQ(layout.offset(1), 6U);
}

TEST(BinaryCoding, FuzzyRuleTableIs294BitsOfThreeBitSetIndices) {
  // §3.3.2 / Table 3.2: 2 outputs x 49 rules x 3 bits; output sets NB..PB coded 000..111.
  GeneLayout layout;
  for (int output = 0; output < 2; ++output) {
    for (int rule = 0; rule < 49; ++rule) layout.add(Gene::set_index("rule", 8));
  }
  EXPECT_EQ(layout.chromosome_bits(), 294U);
  EXPECT_EQ(layout.genes().front().bits, 3U);
  Chromosome c(294, 0);
  const char* codes[8] = {"000", "001", "010", "011", "100", "101", "110", "111"};  // NB NM NS NZ PZ PS PM PB
  for (std::size_t label = 0; label < 8; ++label) {
    const Chromosome code = bits_of(codes[label]);
    std::copy(code.begin(), code.end(), c.begin() + static_cast<std::ptrdiff_t>(3 * label));
  }
  const Vector x = layout.decode(c);
  for (std::size_t label = 0; label < 8; ++label) EXPECT_EQ(x[label], static_cast<double>(label)) << codes[label];
}

TEST(BinaryCoding, IntegerGenesReachEveryValueAndOnlyIntegers) {
  // 0..5 needs 3 bits (8 codes for 6 values): eq. 3.19 rounded maps the codes onto all six.
  const Gene g = Gene::integer("k", 0, 5);
  ASSERT_EQ(g.bits, 3U);
  std::set<double> values;
  for (std::uint64_t code = 0; code < 8; ++code) {
    const double v = decode_gene(g, code);
    EXPECT_EQ(v, std::round(v));
    values.insert(v);
  }
  EXPECT_EQ(values, (std::set<double>{0, 1, 2, 3, 4, 5}));
}

TEST(BinaryCoding, EncodeIsTheNearestGridPoint) {
  const GeneLayout layout({Gene::real("p", -2.0, 3.0, 0.01), Gene::integer("k", 0, 5), Gene::set_index("s", 8)});
  const double res = layout.genes()[0].resolution();
  for (double p : {-2.0, -1.234, 0.0, 0.5, 2.999, 3.0}) {
    for (double k : {0.0, 1.0, 2.0, 3.0, 4.0, 5.0}) {
      const Vector x = layout.decode(layout.encode({p, k, 6.0}));
      EXPECT_NEAR(x[0], p, 0.5 * res + 1e-12);
      EXPECT_EQ(x[1], k);
      EXPECT_EQ(x[2], 6.0);
    }
  }
  // Out of range values clamp to the bounds.
  EXPECT_EQ(layout.decode(layout.encode({-10.0, 99.0, -1.0})), (Vector{-2.0, 5.0, 0.0}));
}

TEST(BinaryCoding, BadGenesAndChromosomesAreRejectedWithTheGeneName) {
  auto message_of = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message_of([] { Gene::real("c2", 5.0, 5.0, 0.1); }).find("c2: gene min 5 must be below max 5"),
            std::string::npos);
  EXPECT_NE(message_of([] { Gene::real("W", 0.0, 5.0, 0.0); }).find("W: gene precision 0 must be positive"),
            std::string::npos);
  EXPECT_NE(message_of([] { Gene::real("W", 0.0, std::nan(""), 0.1); }).find("W: "), std::string::npos);
  EXPECT_NE(message_of([] { Gene::real("W", 0.0, 1e9, 1e-9); }).find("needs more than 52 bits"), std::string::npos);
  EXPECT_NE(message_of([] { Gene::set_index("r", 1); }).find("at least 2"), std::string::npos);
  const GeneLayout layout({Gene::real("p", 0.0, 5.0, 0.1)});
  EXPECT_NE(message_of([&] { layout.decode(Chromosome(5, 0)); }).find("chromosome has 5 bits, the layout 6"),
            std::string::npos);
}
