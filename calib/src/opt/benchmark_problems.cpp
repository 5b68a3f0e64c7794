#include "amtcal/calib/opt/benchmark_problems.hpp"

#include <cmath>
#include <stdexcept>

#include "amtcal/calib/opt/constants.hpp"
#include "amtcal/calib/opt/hypervolume.hpp"

namespace amtcal::calib::opt {

namespace {

// g of ZDT1-3: 1 + 9 Σ_{i>=2} x_i / (n − 1).
double zdt_g_linear(const Vector& x) {
  double s = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) s += x[i];
  return 1.0 + 9.0 * s / static_cast<double>(x.size() - 1);
}

double zdt6_f1(double x1) { return 1.0 - std::exp(-4.0 * x1) * std::pow(std::sin(6.0 * kPi * x1), 6.0); }

// The smallest f1 of ZDT6 (its front starts there): a grid, then golden-section refinement.
double zdt6_f1_min() {
  double best_x = 0.0;
  double best = zdt6_f1(0.0);
  for (int i = 1; i <= 20000; ++i) {
    const double x = 0.25 * i / 20000.0;
    if (zdt6_f1(x) < best) {
      best = zdt6_f1(x);
      best_x = x;
    }
  }
  double a = best_x - 0.25 / 20000.0;
  double b = best_x + 0.25 / 20000.0;
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 100; ++i) {
    const double c = b - r * (b - a);
    const double d = a + r * (b - a);
    if (zdt6_f1(c) < zdt6_f1(d)) {
      b = d;
    } else {
      a = c;
    }
  }
  return zdt6_f1(0.5 * (a + b));
}

std::vector<Vector> front_of_f1(std::size_t n, double f1_lo, double (*f2)(double)) {
  std::vector<Vector> p;
  if (n < 2) n = 2;
  for (std::size_t i = 0; i < n; ++i) {
    const double f1 = f1_lo + (1.0 - f1_lo) * static_cast<double>(i) / static_cast<double>(n - 1);
    p.push_back({f1, f2(f1)});
  }
  return p;
}

double convex_front(double f1) { return 1.0 - std::sqrt(f1); }
double concave_front(double f1) { return 1.0 - f1 * f1; }
double zdt3_curve(double f1) { return 1.0 - std::sqrt(f1) - f1 * std::sin(10.0 * kPi * f1); }

std::vector<Vector> sample_zdt1(std::size_t n) { return front_of_f1(n, 0.0, convex_front); }
std::vector<Vector> sample_zdt2(std::size_t n) { return front_of_f1(n, 0.0, concave_front); }
std::vector<Vector> sample_zdt6(std::size_t n) { return front_of_f1(n, zdt6_f1_min(), concave_front); }
// ZDT3's front is the non-dominated part of its curve (five pieces): a 5x denser grid, filtered.
std::vector<Vector> sample_zdt3(std::size_t n) {
  // The curve is sampled by ascending f1, so a point is non-dominated iff its f2 is below all before it.
  std::vector<Vector> out;
  for (const Vector& p : front_of_f1(5 * n, 0.0, zdt3_curve)) {
    if (out.empty() || p[1] < out.back()[1]) out.push_back(p);
  }
  return out;
}
// DTLZ2: the positive octant of the unit sphere, by a simplex lattice (Das & Dennis) projected on it.
std::vector<Vector> sample_dtlz2(std::size_t n) {
  std::size_t h = 1;
  while ((h + 2) * (h + 1) / 2 < n) ++h;
  std::vector<Vector> out;
  for (std::size_t i = 0; i <= h; ++i) {
    for (std::size_t j = 0; i + j <= h; ++j) {
      Vector w{static_cast<double>(i), static_cast<double>(j), static_cast<double>(h - i - j)};
      const double norm = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
      for (double& v : w) v /= norm;
      out.push_back(w);
    }
  }
  return out;
}

BenchmarkProblem make(const std::string& name, std::size_t n, double lo0, double lo, double hi, std::size_t m,
                      FunctionProblem::Function f, double optimal_hv, std::vector<Vector> (*sampler)(std::size_t)) {
  Bounds b{Vector(n, lo), Vector(n, hi)};
  b.lower[0] = lo0;
  b.upper[0] = 1.0;
  return {std::make_unique<FunctionProblem>(name, b, m, f), Vector(m, 1.1), optimal_hv, sampler};
}

}  // namespace

Vector zdt1(const Vector& x) {
  const double g = zdt_g_linear(x);
  return {x[0], g * (1.0 - std::sqrt(x[0] / g))};
}

Vector zdt2(const Vector& x) {
  const double g = zdt_g_linear(x);
  return {x[0], g * (1.0 - (x[0] / g) * (x[0] / g))};
}

Vector zdt3(const Vector& x) {
  const double g = zdt_g_linear(x);
  return {x[0], g * (1.0 - std::sqrt(x[0] / g) - x[0] / g * std::sin(10.0 * kPi * x[0]))};
}

Vector zdt4(const Vector& x) {
  double g = 1.0 + 10.0 * static_cast<double>(x.size() - 1);
  for (std::size_t i = 1; i < x.size(); ++i) g += x[i] * x[i] - 10.0 * std::cos(4.0 * kPi * x[i]);
  return {x[0], g * (1.0 - std::sqrt(x[0] / g))};
}

Vector zdt6(const Vector& x) {
  const double f1 = zdt6_f1(x[0]);
  double s = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i) s += x[i];
  const double g = 1.0 + 9.0 * std::pow(s / static_cast<double>(x.size() - 1), 0.25);
  return {f1, g * (1.0 - (f1 / g) * (f1 / g))};
}

Vector dtlz2(const Vector& x) {
  double g = 0.0;
  for (std::size_t i = 2; i < x.size(); ++i) g += (x[i] - 0.5) * (x[i] - 0.5);
  const double a = 0.5 * kPi * x[0];
  const double b = 0.5 * kPi * x[1];
  return {(1.0 + g) * std::cos(a) * std::cos(b), (1.0 + g) * std::cos(a) * std::sin(b), (1.0 + g) * std::sin(a)};
}

std::vector<std::string> benchmark_names() { return {"zdt1", "zdt2", "zdt3", "zdt4", "zdt6", "dtlz2", "zdt1-3"}; }

BenchmarkProblem make_benchmark(const std::string& name) {
  // Optimal hypervolumes with reference 1.1 in every objective: 1.1^m minus the part of the
  // box not dominated by the front. ZDT1/4: 1.21 − ∫0..1 (1 − √f1) = 1.21 − 1/3; ZDT2:
  // 1.21 − 2/3; ZDT6 (front from a = min f1): 0.1 (1 − a) + (1 − a³)/3 + 0.11; DTLZ2:
  // 1.331 − π/6 (the sphere's octant); ZDT3 numerically from 200,000 front points.
  if (name == "zdt1") return make(name, 30, 0.0, 0.0, 1.0, 2, zdt1, 1.21 - 1.0 / 3.0, sample_zdt1);
  if (name == "zdt1-3") return make(name, 3, 0.0, 0.0, 1.0, 2, zdt1, 1.21 - 1.0 / 3.0, sample_zdt1);
  if (name == "zdt2") return make(name, 30, 0.0, 0.0, 1.0, 2, zdt2, 1.21 - 2.0 / 3.0, sample_zdt2);
  if (name == "zdt3") {
    return make(name, 30, 0.0, 0.0, 1.0, 2, zdt3, hypervolume(sample_zdt3(200000), {1.1, 1.1}), sample_zdt3);
  }
  if (name == "zdt4") return make(name, 10, 0.0, -5.0, 5.0, 2, zdt4, 1.21 - 1.0 / 3.0, sample_zdt1);
  if (name == "zdt6") {
    const double a = zdt6_f1_min();
    return make(name, 10, 0.0, 0.0, 1.0, 2, zdt6, 0.1 * (1.0 - a) + (1.0 - a * a * a) / 3.0 + 0.11, sample_zdt6);
  }
  if (name == "dtlz2") return make(name, 12, 0.0, 0.0, 1.0, 3, dtlz2, 1.331 - kPi / 6.0, sample_dtlz2);
  throw std::invalid_argument("unknown benchmark problem '" + name + "' (zdt1, zdt2, zdt3, zdt4, zdt6, dtlz2, zdt1-3)");
}

}  // namespace amtcal::calib::opt
