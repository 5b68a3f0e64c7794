#include "amtcal/calib/opt/hypervolume.hpp"

#include <algorithm>

#include "amtcal/calib/opt/nondominated_sort.hpp"

namespace amtcal::calib::opt {

namespace {

// 2-D sweep over points sorted by the first objective.
double hv2(std::vector<Vector> p, const Vector& ref) {
  std::sort(p.begin(), p.end(),
            [](const Vector& a, const Vector& b) { return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]); });
  double volume = 0.0;
  double ceiling = ref[1];  // the lowest f2 seen so far bounds the next strip from above
  for (const Vector& v : p) {
    if (v[1] < ceiling) {
      volume += (ref[0] - v[0]) * (ceiling - v[1]);
      ceiling = v[1];
    }
  }
  return volume;
}

// Slices along the last objective: between consecutive values of it, the (d-1)-dimensional
// hypervolume of the points at or below the slice.
double hv_recursive(std::vector<Vector> p, const Vector& ref) {
  const std::size_t d = ref.size();
  if (p.empty()) return 0.0;
  if (d == 1) {
    double best = ref[0];
    for (const Vector& v : p) best = std::min(best, v[0]);
    return ref[0] - best;
  }
  if (d == 2) return hv2(std::move(p), ref);
  std::sort(p.begin(), p.end(), [d](const Vector& a, const Vector& b) { return a[d - 1] < b[d - 1]; });
  const Vector sub_ref(ref.begin(), ref.end() - 1);
  std::vector<Vector> below;
  double volume = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    below.emplace_back(p[i].begin(), p[i].end() - 1);
    const double top = i + 1 < p.size() ? p[i + 1][d - 1] : ref[d - 1];
    const double height = top - p[i][d - 1];
    if (height > 0.0) {
      if (d > 3) {  // the 2-D sweep ignores dominated points by itself; higher slices are kept small
        std::vector<Vector> nd;
        for (std::size_t k : nondominated_indices(below)) nd.push_back(below[k]);
        below = nd;
      }
      volume += hv_recursive(below, sub_ref) * height;
    }
  }
  return volume;
}

}  // namespace

double hypervolume(const std::vector<Vector>& points, const Vector& reference) {
  std::vector<Vector> inside;
  for (const Vector& v : points) {
    bool better = v.size() == reference.size();
    for (std::size_t i = 0; better && i < v.size(); ++i) better = v[i] < reference[i];
    if (better) inside.push_back(v);
  }
  if (reference.size() <= 3) return hv_recursive(std::move(inside), reference);  // sweep/slices skip dominated points
  std::vector<Vector> nd;
  for (std::size_t k : nondominated_indices(inside)) nd.push_back(inside[k]);
  return hv_recursive(std::move(nd), reference);
}

}  // namespace amtcal::calib::opt
