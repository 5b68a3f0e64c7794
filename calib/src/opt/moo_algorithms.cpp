#include "amtcal/calib/opt/moo_algorithms.hpp"

#include <stdexcept>

#include "amtcal/calib/opt/mlia.hpp"
#include "amtcal/calib/opt/nnia.hpp"
#include "amtcal/calib/opt/nsga2.hpp"
#include "amtcal/calib/opt/spea2.hpp"

namespace amtcal::calib::opt {

namespace {
const MooAlgorithm kAll[] = {MooAlgorithm::nsga2,
                             MooAlgorithm::spea2,
                             MooAlgorithm::nnia,
                             MooAlgorithm::mlia_original,
                             MooAlgorithm::mlia_gp_hm,
                             MooAlgorithm::mlia_nlopt_bobyqa,
                             MooAlgorithm::mlia_nlopt_praxis};
}  // namespace

std::string algorithm_key(MooAlgorithm a) {
  switch (a) {
    case MooAlgorithm::nsga2:
      return "nsga2";
    case MooAlgorithm::spea2:
      return "spea2";
    case MooAlgorithm::nnia:
      return "nnia";
    case MooAlgorithm::mlia_original:
      return "mlia-original";
    case MooAlgorithm::mlia_gp_hm:
      return "mlia-gp-hm";
    case MooAlgorithm::mlia_nlopt_bobyqa:
      return "mlia-bobyqa";
    case MooAlgorithm::mlia_nlopt_praxis:
      return "mlia-praxis";
  }
  return "?";
}

MooAlgorithm parse_algorithm(const std::string& key) {
  std::string keys;
  for (MooAlgorithm a : kAll) {
    if (algorithm_key(a) == key) return a;
    keys += (keys.empty() ? "" : ", ") + algorithm_key(a);
  }
  throw std::invalid_argument("unknown algorithm '" + key + "' (allowed: " + keys + ")");
}

std::vector<std::string> algorithm_keys() {
  std::vector<std::string> keys;
  for (MooAlgorithm a : kAll) keys.push_back(algorithm_key(a));
  return keys;
}

std::vector<std::string> mutation_preset_keys() { return {"table-5.1", "one-over-n"}; }

MutationPreset parse_mutation_preset(const std::string& key) {
  if (key == "table-5.1") return MutationPreset::table_5_1;
  if (key == "one-over-n") return MutationPreset::one_over_n;
  throw std::invalid_argument("unknown mutation preset '" + key + "' (allowed: table-5.1, one-over-n)");
}

std::vector<MooAlgorithm> table_5_1_algorithms() {
  return {MooAlgorithm::nsga2, MooAlgorithm::spea2, MooAlgorithm::nnia, MooAlgorithm::mlia_original,
          MooAlgorithm::mlia_gp_hm};
}

namespace {

// The settings run_moo runs each algorithm with (one place, so moo_settings_error checks
// exactly what runs).
double ga_mutation_rate(MutationPreset preset) { return preset == MutationPreset::table_5_1 ? 0.1 : 0.0; }  // 0 = 1/n

Nsga2Settings nsga2_settings(std::size_t population, MutationPreset preset) {
  Nsga2Settings s;
  s.population = population;
  s.mutation.rate = ga_mutation_rate(preset);
  return s;
}

Spea2Settings spea2_settings(std::size_t population, MutationPreset preset) {
  Spea2Settings s;
  s.population = s.archive = population;
  s.mutation.rate = ga_mutation_rate(preset);
  return s;
}

NniaSettings nnia_settings(std::size_t population) {
  NniaSettings s;
  s.n_dominant = s.n_clones = population;
  s.n_active = population / 5;
  return s;
}

MliaSettings mlia_settings(MooAlgorithm a, std::size_t population) {
  MliaSettings s = a == MooAlgorithm::mlia_original ? MliaSettings::original() : MliaSettings{};
  if (a == MooAlgorithm::mlia_nlopt_bobyqa) s.local_search.method = LocalSearchMethod::nlopt_bobyqa;
  if (a == MooAlgorithm::mlia_nlopt_praxis) s.local_search.method = LocalSearchMethod::nlopt_praxis;
  s.n_dominant = s.n_clones = population;
  s.n_active = population / 5;
  return s;
}

}  // namespace

std::string moo_settings_error(MooAlgorithm a, std::size_t population, MutationPreset preset) {
  try {
    switch (a) {
      case MooAlgorithm::nsga2:
        nsga2_settings(population, preset).validate();
        break;
      case MooAlgorithm::spea2:
        spea2_settings(population, preset).validate();
        break;
      case MooAlgorithm::nnia:
        nnia_settings(population).validate();
        break;
      case MooAlgorithm::mlia_original:
      case MooAlgorithm::mlia_gp_hm:
      case MooAlgorithm::mlia_nlopt_bobyqa:
      case MooAlgorithm::mlia_nlopt_praxis:
        mlia_settings(a, population).validate();
        break;
    }
  } catch (const std::invalid_argument& e) {
    return algorithm_key(a) + " cannot run with population " + std::to_string(population) +
           " (nD = nC = population, nA = population / 5): " + e.what();
  }
  return "";
}

MooResult run_moo(MooAlgorithm a, BatchEvaluator& evaluator, std::size_t population, MutationPreset preset,
                  const RunControl& control) {
  switch (a) {
    case MooAlgorithm::nsga2:
      return nsga2(evaluator, nsga2_settings(population, preset), control);
    case MooAlgorithm::spea2:
      return spea2(evaluator, spea2_settings(population, preset), control);
    case MooAlgorithm::nnia:
      return nnia(evaluator, nnia_settings(population), control);
    case MooAlgorithm::mlia_original:
    case MooAlgorithm::mlia_gp_hm:
    case MooAlgorithm::mlia_nlopt_bobyqa:
    case MooAlgorithm::mlia_nlopt_praxis:
      return mlia(evaluator, mlia_settings(a, population), control);
  }
  throw std::invalid_argument("unknown algorithm");
}

}  // namespace amtcal::calib::opt
