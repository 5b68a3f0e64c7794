#include "amtcal/calib/opt/nondominated_sort.hpp"

#include "amtcal/calib/opt/individual.hpp"

namespace amtcal::calib::opt {

std::vector<std::vector<std::size_t>> nondominated_fronts(const std::vector<Vector>& f) {
  const std::size_t n = f.size();
  std::vector<std::vector<std::size_t>> dominated_by(n);  // S_p: indices p dominates
  std::vector<std::size_t> domination_count(n, 0);        // n_p: how many dominate p
  for (std::size_t p = 0; p < n; ++p) {
    for (std::size_t q = p + 1; q < n; ++q) {
      if (dominates(f[p], f[q])) {
        dominated_by[p].push_back(q);
        ++domination_count[q];
      } else if (dominates(f[q], f[p])) {
        dominated_by[q].push_back(p);
        ++domination_count[p];
      }
    }
  }
  std::vector<std::vector<std::size_t>> fronts;
  std::vector<std::size_t> current;
  for (std::size_t p = 0; p < n; ++p) {
    if (domination_count[p] == 0) current.push_back(p);
  }
  std::vector<bool> in_next(n, false);
  while (!current.empty()) {
    std::vector<std::size_t> next;
    for (std::size_t p : current) {
      for (std::size_t q : dominated_by[p]) {
        if (--domination_count[q] == 0) in_next[q] = true;
      }
    }
    for (std::size_t q = 0; q < n; ++q) {  // ascending index order, independent of visit order
      if (in_next[q]) {
        next.push_back(q);
        in_next[q] = false;
      }
    }
    fronts.push_back(std::move(current));
    current = std::move(next);
  }
  return fronts;
}

std::vector<std::size_t> nondominated_indices(const std::vector<Vector>& f) {
  std::vector<std::size_t> out;
  for (std::size_t p = 0; p < f.size(); ++p) {
    bool dominated = false;
    for (std::size_t q = 0; q < f.size() && !dominated; ++q) dominated = q != p && dominates(f[q], f[p]);
    if (!dominated) out.push_back(p);
  }
  return out;
}

}  // namespace amtcal::calib::opt
