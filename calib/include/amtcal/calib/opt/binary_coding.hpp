// Binary coding of the GA's decision parameters (thesis §3.3.1, eq. 3.18-3.19).
//
// A chromosome is one bit string: the genes' bit fields one after another (Fig. 3.14), each
// gene most significant bit first, so the string "011" of a 3-bit gene is the value 3 (the
// thesis writes the fuzzy output sets NB..PB as 000..111 the same way, §3.3.2).
//
// A gene is described by name, range [min, max] and precision eps; its length follows from
// eq. 3.18 and its value from eq. 3.19. Integer, boolean and set-index genes (the fuzzy rule
// table: 2 outputs x 49 rules x 3 bits = 294 bits) are the same coding with eps = 1, the
// decoded value rounded to the nearest integer.
#ifndef AMTCAL_CALIB_OPT_BINARY_CODING_HPP
#define AMTCAL_CALIB_OPT_BINARY_CODING_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "amtcal/calib/opt/problem.hpp"

namespace amtcal::calib::opt {

/// One bit per entry, each 0 or 1.
using Chromosome = std::vector<std::uint8_t>;

/// Longest gene: its code must be exact in a double and an uint64.
constexpr unsigned kMaxGeneBits = 52;

/// eq. 3.18: l = ceil(log2((max - min)/eps + 1)), i.e. the fewest bits whose resolution
/// (max - min)/(2^l - 1) is at most eps. Computed with integers (a quotient within 1e-9 of an
/// integer counts as that integer), so 7/1 + 1 = 8 gives 3 bits, not 4 from rounding noise.
/// Throws std::invalid_argument for min >= max, eps <= 0, non-finite values or more than
/// kMaxGeneBits bits.
unsigned bits_for_range(double min, double max, double precision);

enum class GeneKind { kReal, kInteger };

struct Gene {
  std::string name;
  GeneKind kind = GeneKind::kReal;
  double min = 0.0;
  double max = 1.0;
  double precision = 1.0;  ///< eps of eq. 3.18 (1 for integer genes)
  unsigned bits = 0;       ///< l of eq. 3.18

  /// A real parameter in [min, max] with precision eps (eq. 3.18).
  static Gene real(std::string name, double min, double max, double precision);
  /// An integer in [min, max] (eps = 1); min and max must be integers.
  static Gene integer(std::string name, long long min, long long max);
  /// 0 or 1, one bit.
  static Gene boolean(std::string name);
  /// An index 0 .. count-1 into a set of labels, e.g. the 8 fuzzy output sets NB..PB (3 bits).
  static Gene set_index(std::string name, unsigned count);

  /// The spacing of the decoded values, (max - min)/(2^l - 1) <= precision.
  double resolution() const;
};

/// The genes of a chromosome in order, with their bit offsets.
class GeneLayout {
 public:
  GeneLayout() = default;
  explicit GeneLayout(std::vector<Gene> genes);

  void add(Gene gene);
  const std::vector<Gene>& genes() const { return genes_; }
  std::size_t gene_count() const { return genes_.size(); }
  /// L_c of eq. 3.18, the sum of the gene lengths.
  std::size_t chromosome_bits() const { return total_bits_; }
  std::size_t offset(std::size_t gene) const { return offsets_.at(gene); }
  /// The layout's ranges as optimization bounds.
  Bounds bounds() const;

  /// eq. 3.19 for every gene (integer genes rounded). Throws std::invalid_argument if the
  /// chromosome has the wrong length.
  Vector decode(const Chromosome& c) const;
  /// The code of the representable value nearest to each x (clamped to the range): the
  /// inverse of decode on the grid, used to seed a population with known parameters.
  Chromosome encode(const Vector& x) const;

 private:
  std::vector<Gene> genes_;
  std::vector<std::size_t> offsets_;
  std::size_t total_bits_ = 0;
};

/// The unsigned integer of bits [offset, offset + bits), most significant bit first.
std::uint64_t read_code(const Chromosome& c, std::size_t offset, unsigned bits);
/// Writes code into bits [offset, offset + bits), most significant bit first.
void write_code(Chromosome& c, std::size_t offset, unsigned bits, std::uint64_t code);

/// eq. 3.19 for one gene: min + code * (max - min)/(2^l - 1), rounded for integer genes.
double decode_gene(const Gene& gene, std::uint64_t code);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_BINARY_CODING_HPP
