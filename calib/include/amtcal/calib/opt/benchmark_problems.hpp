// Multi-objective benchmark problems with analytic Pareto fronts, in their standard sizes:
// ZDT1-ZDT4 and ZDT6 (Zitzler, Deb, Thiele 2000; 30 variables for ZDT1-3, 10 for ZDT4 and
// ZDT6) and DTLZ2 (Deb, Thiele, Laumanns, Zitzler 2002; 3 objectives, 12 variables).
#ifndef AMTCAL_CALIB_OPT_BENCHMARK_PROBLEMS_HPP
#define AMTCAL_CALIB_OPT_BENCHMARK_PROBLEMS_HPP

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "amtcal/calib/opt/problem.hpp"

namespace amtcal::calib::opt {

struct BenchmarkProblem {
  std::unique_ptr<FunctionProblem> problem;
  Vector reference_point;      ///< hypervolume reference: 1.1 in every objective (literature)
  double optimal_hypervolume;  ///< HV of the analytic front w.r.t. reference_point
  /// About n points of the analytic front (the IGD reference), non-dominated.
  std::vector<Vector> (*sample_front)(std::size_t n);
};

/// "zdt1", "zdt2", "zdt3", "zdt4", "zdt6", "dtlz2", and "zdt1-3": ZDT1 with 3 variables (not a
/// standard size: the shift problem's, for Table 5.1-sized runs); std::invalid_argument otherwise.
BenchmarkProblem make_benchmark(const std::string& name);
std::vector<std::string> benchmark_names();

// The objective functions themselves (x must have the standard size).
Vector zdt1(const Vector& x);
Vector zdt2(const Vector& x);
Vector zdt3(const Vector& x);
Vector zdt4(const Vector& x);
Vector zdt6(const Vector& x);
Vector dtlz2(const Vector& x);

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_BENCHMARK_PROBLEMS_HPP
