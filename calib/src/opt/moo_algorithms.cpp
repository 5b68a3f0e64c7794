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

std::vector<MooAlgorithm> table_5_1_algorithms() {
  return {MooAlgorithm::nsga2, MooAlgorithm::spea2, MooAlgorithm::nnia, MooAlgorithm::mlia_original,
          MooAlgorithm::mlia_gp_hm};
}

MooResult run_moo(MooAlgorithm a, BatchEvaluator& evaluator, std::size_t population, MutationPreset preset,
                  const RunControl& control) {
  const double ga_mutation = preset == MutationPreset::table_5_1 ? 0.1 : 0.0;  // 0 = 1/n
  switch (a) {
    case MooAlgorithm::nsga2: {
      Nsga2Settings s;
      s.population = population;
      s.mutation.rate = ga_mutation;
      return nsga2(evaluator, s, control);
    }
    case MooAlgorithm::spea2: {
      Spea2Settings s;
      s.population = s.archive = population;
      s.mutation.rate = ga_mutation;
      return spea2(evaluator, s, control);
    }
    case MooAlgorithm::nnia: {
      NniaSettings s;
      s.n_dominant = s.n_clones = population;
      s.n_active = population / 5;
      return nnia(evaluator, s, control);
    }
    case MooAlgorithm::mlia_original:
    case MooAlgorithm::mlia_gp_hm:
    case MooAlgorithm::mlia_nlopt_bobyqa:
    case MooAlgorithm::mlia_nlopt_praxis: {
      MliaSettings s = a == MooAlgorithm::mlia_original ? MliaSettings::original() : MliaSettings{};
      if (a == MooAlgorithm::mlia_nlopt_bobyqa) s.local_search.method = LocalSearchMethod::nlopt_bobyqa;
      if (a == MooAlgorithm::mlia_nlopt_praxis) s.local_search.method = LocalSearchMethod::nlopt_praxis;
      s.n_dominant = s.n_clones = population;
      s.n_active = population / 5;
      return mlia(evaluator, s, control);
    }
  }
  throw std::invalid_argument("unknown algorithm");
}

}  // namespace amtcal::calib::opt
