// One evaluated candidate of a multi-objective search, and Pareto dominance between
// objective vectors (all objectives minimized, thesis eq. 5.4).
#ifndef AMTCAL_CALIB_OPT_INDIVIDUAL_HPP
#define AMTCAL_CALIB_OPT_INDIVIDUAL_HPP

#include <cstddef>
#include <vector>

#include "amtcal/calib/opt/problem.hpp"

namespace amtcal::calib::opt {

struct Individual {
  Vector x;  ///< decision vector (as evaluated: clipped and rounded to the grid)
  Vector f;  ///< objective vector
};

/// a dominates b (eq. 5.4): no objective worse, at least one better.
inline bool dominates(const Vector& a, const Vector& b) {
  bool better = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] > b[i]) return false;
    if (a[i] < b[i]) better = true;
  }
  return better;
}

/// a weakly dominates b (a ≽ b in eq. 5.16): no objective worse.
inline bool weakly_dominates(const Vector& a, const Vector& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] > b[i]) return false;
  }
  return true;
}

inline std::vector<Vector> objectives_of(const std::vector<Individual>& pop) {
  std::vector<Vector> f;
  f.reserve(pop.size());
  for (const Individual& p : pop) f.push_back(p.f);
  return f;
}

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_INDIVIDUAL_HPP
