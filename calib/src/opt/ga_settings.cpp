#include "amtcal/calib/opt/ga_settings.hpp"

#include <algorithm>
#include <cmath>

#include "number_text.hpp"

namespace amtcal::calib::opt {

namespace {

void check_count(std::vector<SettingError>& errors, const char* field, std::size_t v, std::size_t lo, std::size_t hi) {
  if (v < lo || v > hi) {
    errors.push_back({field, std::to_string(v) + " is out of range (allowed " + std::to_string(lo) + " .. " +
                                 std::to_string(hi) + ")"});
  }
}

/// [lo, hi], or (lo, hi] with open_low. Written so that NaN fails.
void check_real(std::vector<SettingError>& errors, const char* field, double v, double lo, double hi,
                bool open_low = false) {
  const bool low_ok = open_low ? (v > lo) : (v >= lo);
  if (!(low_ok && v <= hi)) {
    errors.push_back({field, format_double_exact(v) + " is out of range (allowed " + (open_low ? "(" : "[") +
                                 format_double_exact(lo) + ", " + format_double_exact(hi) + "])"});
  }
}

}  // namespace

std::vector<SettingError> validate(const GaSettings& s, std::size_t chromosome_bits) {
  std::vector<SettingError> errors;
  check_count(errors, "population_size", s.population_size, kGaMinPopulation, kGaMaxPopulation);
  check_count(errors, "max_generations", s.max_generations, kGaMinGenerations, kGaMaxGenerations);
  check_real(errors, "crossover_probability", s.crossover_probability, 0.0, 1.0);
  check_real(errors, "mutation_probability", s.mutation_probability, 0.0, 1.0);
  // At most the chromosome length (distinct bits); unknown here without a layout.
  if (s.bits_per_mutation < 1 || (chromosome_bits > 0 && s.bits_per_mutation > chromosome_bits)) {
    errors.push_back(
        {"bits_per_mutation", std::to_string(s.bits_per_mutation) + " is out of range (allowed 1 .. " +
                                  (chromosome_bits > 0 ? std::to_string(chromosome_bits) + ", the chromosome length"
                                                       : std::string("the chromosome length")) +
                                  ")"});
  }
  check_real(errors, "offspring_fraction", s.offspring_fraction, 0.0, 1.0, true);
  check_real(errors, "selective_pressure", s.selective_pressure, 1.0, 2.0);
  return errors;
}

std::size_t offspring_count(const GaSettings& s) {
  const double m = std::round(s.offspring_fraction * static_cast<double>(s.population_size));
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::max(0.0, m)));
}

}  // namespace amtcal::calib::opt
