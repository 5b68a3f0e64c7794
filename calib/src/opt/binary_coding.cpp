#include "amtcal/calib/opt/binary_coding.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "number_text.hpp"

namespace amtcal::calib::opt {

namespace {

double max_code(unsigned bits) { return std::ldexp(1.0, static_cast<int>(bits)) - 1.0; }

}  // namespace

unsigned bits_for_range(double min, double max, double precision) {
  if (!std::isfinite(min) || !std::isfinite(max) || !std::isfinite(precision)) {
    throw std::invalid_argument("gene range and precision must be finite");
  }
  if (!(min < max))
    throw std::invalid_argument("gene min " + format_double_exact(min) + " must be below max " +
                                format_double_exact(max));
  if (!(precision > 0.0))
    throw std::invalid_argument("gene precision " + format_double_exact(precision) + " must be positive");
  double steps = (max - min) / precision;
  const double nearest = std::round(steps);
  if (std::fabs(steps - nearest) <= 1e-9 * std::max(1.0, nearest)) steps = nearest;
  // eq. 3.18: the smallest l with 2^l >= steps + 1, i.e. 2^l - 1 >= steps.
  unsigned l = 1;
  while (l <= kMaxGeneBits && max_code(l) < steps) ++l;
  if (l > kMaxGeneBits) {
    throw std::invalid_argument("gene range " + format_double_exact(max - min) + " at precision " +
                                format_double_exact(precision) + " needs more than " + std::to_string(kMaxGeneBits) +
                                " bits");
  }
  return l;
}

Gene Gene::real(std::string name, double min, double max, double precision) {
  Gene g;
  g.name = std::move(name);
  g.kind = GeneKind::kReal;
  g.min = min;
  g.max = max;
  g.precision = precision;
  try {
    g.bits = bits_for_range(min, max, precision);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(g.name + ": " + e.what());
  }
  return g;
}

Gene Gene::integer(std::string name, long long min, long long max) {
  Gene g = real(std::move(name), static_cast<double>(min), static_cast<double>(max), 1.0);
  g.kind = GeneKind::kInteger;
  return g;
}

Gene Gene::boolean(std::string name) { return integer(std::move(name), 0, 1); }

Gene Gene::set_index(std::string name, unsigned count) {
  if (count < 2) throw std::invalid_argument(name + ": a set index needs at least 2 labels");
  return integer(std::move(name), 0, static_cast<long long>(count) - 1);
}

double Gene::resolution() const { return (max - min) / max_code(bits); }

GeneLayout::GeneLayout(std::vector<Gene> genes) {
  for (Gene& g : genes) add(std::move(g));
}

void GeneLayout::add(Gene gene) {
  if (gene.bits == 0 || gene.bits > kMaxGeneBits) {
    throw std::invalid_argument(gene.name + ": gene length " + std::to_string(gene.bits) +
                                " out of range (allowed 1 .. " + std::to_string(kMaxGeneBits) + ")");
  }
  offsets_.push_back(total_bits_);
  total_bits_ += gene.bits;
  genes_.push_back(std::move(gene));
}

Bounds GeneLayout::bounds() const {
  Bounds b;
  for (const Gene& g : genes_) {
    b.lower.push_back(g.min);
    b.upper.push_back(g.max);
  }
  return b;
}

std::uint64_t read_code(const Chromosome& c, std::size_t offset, unsigned bits) {
  std::uint64_t code = 0;
  for (unsigned j = 0; j < bits; ++j) code = (code << 1U) | (c.at(offset + j) & 1U);
  return code;
}

void write_code(Chromosome& c, std::size_t offset, unsigned bits, std::uint64_t code) {
  for (unsigned j = 0; j < bits; ++j) {
    c.at(offset + bits - 1 - j) = static_cast<std::uint8_t>(code & 1U);
    code >>= 1U;
  }
}

double decode_gene(const Gene& gene, std::uint64_t code) {
  // eq. 3.19: p = min + sum_j 2^(j-1) b_j (max - min)/(2^l - 1); the sum is the code.
  const double top = max_code(gene.bits);
  // All ones give exactly max, whatever the rounding of min + (max - min).
  if (static_cast<double>(code) >= top) return gene.max;
  const double p = gene.min + static_cast<double>(code) * (gene.max - gene.min) / top;
  return gene.kind == GeneKind::kInteger ? std::round(p) : std::min(p, gene.max);
}

Vector GeneLayout::decode(const Chromosome& c) const {
  if (c.size() != total_bits_) {
    throw std::invalid_argument("chromosome has " + std::to_string(c.size()) + " bits, the layout " +
                                std::to_string(total_bits_));
  }
  Vector x(genes_.size());
  for (std::size_t i = 0; i < genes_.size(); ++i)
    x[i] = decode_gene(genes_[i], read_code(c, offsets_[i], genes_[i].bits));
  return x;
}

Chromosome GeneLayout::encode(const Vector& x) const {
  if (x.size() != genes_.size()) {
    throw std::invalid_argument("decision vector has " + std::to_string(x.size()) + " values, the layout " +
                                std::to_string(genes_.size()) + " genes");
  }
  Chromosome c(total_bits_, 0);
  for (std::size_t i = 0; i < genes_.size(); ++i) {
    const Gene& g = genes_[i];
    if (!std::isfinite(x[i])) throw std::invalid_argument(g.name + ": cannot encode a non-finite value");
    const double top = max_code(g.bits);
    const double code = std::clamp(std::round((x[i] - g.min) / (g.max - g.min) * top), 0.0, top);
    write_code(c, offsets_[i], g.bits, static_cast<std::uint64_t>(code));
  }
  return c;
}

}  // namespace amtcal::calib::opt
