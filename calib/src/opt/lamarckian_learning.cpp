#include "amtcal/calib/opt/lamarckian_learning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "amtcal/calib/opt/chebyshev.hpp"
#include "amtcal/calib/opt/nlopt_local_search.hpp"
#include "amtcal/calib/opt/settings_check.hpp"

namespace amtcal::calib::opt {

void LocalSearchSettings::validate() const {
  require_setting(step_ratio > 0.0, "local search", "step_ratio", "> 0");
  require_setting(max_direction_steps >= 1, "local search", "max_direction_steps", ">= 1");
  require_setting(max_interpolations >= 1, "local search", "max_interpolations", ">= 1");
  require_setting(min_step > 0.0 && min_step < 1.0, "local search", "min_step",
                  "in (0, 1) (normalized decision space)");
  require_setting(nlopt_max_evaluations >= 1, "local search", "nlopt_max_evaluations", ">= 1");
}

namespace {

// Maps between the problem's box and the unit box the search works in.
struct UnitBox {
  Vector lo, width;
  Vector to_unit(const Vector& x) const {
    Vector u(x.size());
    for (std::size_t j = 0; j < x.size(); ++j) u[j] = width[j] > 0.0 ? (x[j] - lo[j]) / width[j] : 0.0;
    return u;
  }
  Vector from_unit(const Vector& u) const {
    Vector x(u.size());
    for (std::size_t j = 0; j < u.size(); ++j) x[j] = lo[j] + u[j] * width[j];
    return x;
  }
};

// The largest s >= 0 with u + s d inside the unit box.
double room_along(const Vector& u, const Vector& d) {
  double s = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < u.size(); ++j) {
    if (d[j] > 0.0) s = std::min(s, (1.0 - u[j]) / d[j]);
    if (d[j] < 0.0) s = std::min(s, -u[j] / d[j]);
  }
  return std::max(0.0, s);
}

struct LinePoint {
  double s;  // position along the search direction (normalized units)
  double g;  // Chebyshev value, eq. 5.9
};

// The line search of one clone as a state machine, so that all clones can be advanced one
// evaluation at a time in a common batch (Fig. 5.7-5.9; assumptions in the header).
class LineSearch {
 public:
  LineSearch(const Individual& clone, const UnitBox& box, Vector lambda, Vector z_star, Vector d0, double h,
             const LocalSearchSettings& settings)
      : box_(box),
        lambda_(std::move(lambda)),
        z_(std::move(z_star)),
        u_c_(box.to_unit(clone.x)),
        d_(std::move(d0)),
        h_(h),
        settings_(settings),
        best_(clone),
        g_c_(chebyshev(clone.f, lambda_, z_)),
        best_g_(g_c_),
        clone_f_(clone.f) {
    next_s_ = std::min(h_, room_along(u_c_, d_));
    if (!(next_s_ > 0.0)) phase_ = Phase::finished;
  }

  bool done() const { return phase_ == Phase::finished; }
  bool found_hollow() const { return hollow_; }
  const Individual& best() const { return best_; }
  bool improved() const { return best_g_ < g_c_; }
  void stop() { phase_ = Phase::finished; }

  Vector request() const {
    Vector u = u_c_;
    for (std::size_t j = 0; j < u.size(); ++j) u[j] += next_s_ * d_[j];
    return box_.from_unit(u);
  }

  void tell(const Individual& p) {
    const double g = chebyshev(p.f, lambda_, z_);
    if (g < best_g_) {
      best_g_ = g;
      best_ = p;
    }
    const LinePoint point{next_s_, g};
    switch (phase_) {
      case Phase::probe:
        if (dominates(p.f, clone_f_)) {  // keep d_init: P1 is P_rand
          table_ = {{0.0, g_c_}, point};
          start_expanding();
        } else {  // reverse: P_rand lies at -s on the new direction
          for (double& v : d_) v = -v;
          table_ = {{0.0, g_c_}};
          if (settings_.probe_in_table) table_.insert(table_.begin(), {-point.s, g});
          next_s_ = std::min(h_, room_along(u_c_, d_));
          phase_ = next_s_ > 0.0 ? Phase::first_step : Phase::finished;
        }
        break;
      case Phase::first_step:
        table_.push_back(point);
        if (!check_hollow()) start_expanding();
        break;
      case Phase::expand:
        table_.push_back(point);
        ++direction_steps_;
        if (!check_hollow()) advance_expansion();
        break;
      case Phase::refine:
        refine_with(point);
        break;
      case Phase::finished:
        break;
    }
  }

 private:
  enum class Phase { probe, first_step, expand, refine, finished };

  void start_expanding() {
    step_ = table_.back().s - table_[table_.size() - 2].s;
    phase_ = Phase::expand;
    advance_expansion();
  }

  // Fig. 5.7: h = 2h, Pnew = last + h d, within the iteration limit and the box.
  void advance_expansion() {
    const double last = table_.back().s;
    const double limit = room_along(u_c_, d_);
    if (direction_steps_ >= settings_.max_direction_steps || last >= limit) {
      phase_ = Phase::finished;
      return;
    }
    step_ *= 2.0;
    next_s_ = std::min(last + step_, limit);
  }

  // The last three values form a hollow: the middle one strictly below both neighbours.
  bool check_hollow() {
    const std::size_t n = table_.size();
    if (n < 3 || !(table_[n - 2].g < table_[n - 3].g && table_[n - 2].g < table_[n - 1].g)) return false;
    hollow_ = true;
    bracket_ = {table_[n - 3], table_[n - 2], table_[n - 1]};
    if (settings_.method != LocalSearchMethod::powell) {
      phase_ = Phase::finished;  // original MLIA: the hollow's middle point (the best) is kept
      return true;
    }
    phase_ = Phase::refine;
    plan_interpolation();
    return true;
  }

  // Fig. 5.9: the vertex of the parabola through the three points (sorted by position).
  void plan_interpolation() {
    std::sort(bracket_.begin(), bracket_.end(), [](const LinePoint& a, const LinePoint& b) { return a.s < b.s; });
    const LinePoint& a = bracket_[0];
    const LinePoint& b = bracket_[1];
    const LinePoint& c = bracket_[2];
    const double curvature = ((c.g - b.g) / (c.s - b.s) - (b.g - a.g) / (b.s - a.s)) / (c.s - a.s);
    if (!(curvature > 0.0) || !std::isfinite(curvature)) {
      phase_ = Phase::finished;
      return;
    }
    const double num = (b.s - a.s) * (b.s - a.s) * (b.g - c.g) - (b.s - c.s) * (b.s - c.s) * (b.g - a.g);
    const double den = (b.s - a.s) * (b.g - c.g) - (b.s - c.s) * (b.g - a.g);
    double s = b.s - 0.5 * num / den;
    Vector minus = d_;
    for (double& v : minus) v = -v;
    s = std::clamp(s, -room_along(u_c_, minus), room_along(u_c_, d_));
    best_s_ = std::min_element(bracket_.begin(), bracket_.end(), [](const LinePoint& p, const LinePoint& q) {
                return p.g < q.g;
              })->s;
    for (const LinePoint& p : bracket_) {
      if (std::fabs(p.s - s) < 1e-12) {  // an evaluated point again: nothing left to learn
        phase_ = Phase::finished;
        return;
      }
    }
    next_s_ = s;
  }

  void refine_with(const LinePoint& point) {
    ++interpolations_;
    const double moved = std::fabs(point.s - best_s_);  // distance to the previous best (unit d)
    bracket_.push_back(point);
    const auto worst = std::max_element(bracket_.begin(), bracket_.end(),
                                        [](const LinePoint& p, const LinePoint& q) { return p.g < q.g; });
    bracket_.erase(worst);
    if (interpolations_ >= settings_.max_interpolations || moved < settings_.min_step) {
      phase_ = Phase::finished;
      return;
    }
    plan_interpolation();
  }

  const UnitBox& box_;
  Vector lambda_;
  Vector z_;
  Vector u_c_;
  Vector d_;
  double h_;
  const LocalSearchSettings& settings_;
  Individual best_;
  double g_c_;
  double best_g_;
  Vector clone_f_;
  Phase phase_ = Phase::probe;
  double next_s_ = 0.0;
  double step_ = 0.0;
  double best_s_ = 0.0;
  std::vector<LinePoint> table_;    // search_table of Fig. 5.7
  std::vector<LinePoint> bracket_;  // the points of the Powell refinement
  std::size_t direction_steps_ = 0;
  std::size_t interpolations_ = 0;
  bool hollow_ = false;
};

// h: step ratio times the smallest distance between two active antibodies (normalized).
double initial_step(const std::vector<Individual>& active, const UnitBox& box, const LocalSearchSettings& s) {
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < active.size(); ++i) {
    const Vector ui = box.to_unit(active[i].x);
    for (std::size_t j = i + 1; j < active.size(); ++j) {
      const Vector uj = box.to_unit(active[j].x);
      double d2 = 0.0;
      for (std::size_t k = 0; k < ui.size(); ++k) d2 += (ui[k] - uj[k]) * (ui[k] - uj[k]);
      closest = std::min(closest, std::sqrt(d2));
    }
  }
  if (!std::isfinite(closest)) closest = 0.0;
  return std::max(s.step_ratio * closest, s.min_step);
}

// A unit vector from the clone towards a uniformly random point of the box (d_init).
Vector random_direction(const Vector& u_c, Random& rng) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    Vector d(u_c.size());
    double norm = 0.0;
    for (std::size_t j = 0; j < d.size(); ++j) {
      d[j] = rng.uniform() - u_c[j];
      norm += d[j] * d[j];
    }
    norm = std::sqrt(norm);
    if (norm > 1e-12) {
      for (double& v : d) v /= norm;
      return d;
    }
  }
  return Vector(u_c.size(), 0.0);
}

}  // namespace

LearningStats lamarckian_learning(RunContext& ctx, std::vector<Individual>& clones,
                                  const std::vector<Individual>& active, const LocalSearchSettings& settings) {
  settings.validate();
  LearningStats stats;
  if (settings.method == LocalSearchMethod::none || clones.empty()) return stats;
  UnitBox box{ctx.bounds().lower, Vector(ctx.dimension())};
  for (std::size_t j = 0; j < ctx.dimension(); ++j) box.width[j] = ctx.bounds().upper[j] - ctx.bounds().lower[j];
  const double h = initial_step(active, box, settings);
  const Vector z_star = ctx.ideal();  // fixed for this generation's learning
  const std::uint64_t before = ctx.evaluations();

  auto weights_for = [&](const Individual& c) {
    double scale = 1.0;
    for (double v : c.f) scale = std::max(scale, std::fabs(v));
    return chebyshev_weights(c.f, z_star, 1e-9 * scale);
  };

  if (settings.method == LocalSearchMethod::nlopt_bobyqa || settings.method == LocalSearchMethod::nlopt_praxis) {
    for (Individual& c : clones) {
      if (ctx.budget_exhausted()) break;
      const NloptSearchOutcome out = nlopt_local_search(ctx, c, weights_for(c), z_star, h, settings);
      if (out.improved) {
        c = out.best;
        ++stats.improved;
      }
    }
    stats.evaluations = ctx.evaluations() - before;
    return stats;
  }

  std::vector<LineSearch> searches;
  searches.reserve(clones.size());
  for (const Individual& c : clones) {
    const Vector d0 = random_direction(box.to_unit(c.x), ctx.rng());
    searches.emplace_back(c, box, weights_for(c), z_star, d0, h, settings);
  }
  // Rounds: one evaluation per still-searching clone, in clone order, as one batch.
  for (;;) {
    std::vector<std::size_t> who;
    std::vector<Vector> xs;
    for (std::size_t i = 0; i < searches.size(); ++i) {
      if (!searches[i].done()) {
        who.push_back(i);
        xs.push_back(searches[i].request());
      }
    }
    if (who.empty()) break;
    const std::vector<Individual> results = ctx.evaluate(xs);
    for (std::size_t k = 0; k < who.size(); ++k) {
      if (k < results.size()) {
        searches[who[k]].tell(results[k]);
      } else {
        searches[who[k]].stop();  // budget exhausted
      }
    }
  }
  for (std::size_t i = 0; i < clones.size(); ++i) {
    if (searches[i].found_hollow()) ++stats.hollows;
    if (searches[i].improved()) {
      clones[i] = searches[i].best();
      ++stats.improved;
    }
  }
  stats.evaluations = ctx.evaluations() - before;
  return stats;
}

}  // namespace amtcal::calib::opt
