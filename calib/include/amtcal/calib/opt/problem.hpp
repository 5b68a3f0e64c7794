// The optimization problem interface that the GA, MLIA and its peers share (pagmo's split of
// problem and algorithm): decision vector -> objective vector, all objectives minimized.
//
// A Problem is an immutable description; each worker thread asks it for its own Evaluator,
// which owns whatever mutable machinery an evaluation needs (a TCU and a plant for SiL), so
// no mutable state is shared between threads.
#ifndef AMTCAL_CALIB_OPT_PROBLEM_HPP
#define AMTCAL_CALIB_OPT_PROBLEM_HPP

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace amtcal::calib::opt {

using Vector = std::vector<double>;

struct Bounds {
  Vector lower;
  Vector upper;
};

/// The outcome of one evaluation. A failed simulation is not an error of the job: it is
/// scored with the problem's worst objectives and its cause is kept for the log.
struct Evaluation {
  Vector objectives;
  bool ok = true;
  std::string failure;
};

/// Evaluates decision vectors; one instance per worker thread, never shared.
class Evaluator {
 public:
  virtual ~Evaluator() = default;
  /// May throw; the batch evaluator turns an exception into a scored failure.
  virtual Evaluation evaluate(const Vector& x) = 0;
};

class Problem {
 public:
  virtual ~Problem() = default;
  virtual std::string name() const = 0;
  virtual Bounds bounds() const = 0;
  virtual std::size_t objective_count() const = 0;
  virtual std::unique_ptr<Evaluator> make_evaluator() const = 0;
  /// Objectives given to a failed evaluation: finite and worse than any real result, so
  /// selection, crowding and metrics stay well defined.
  virtual Vector worst_objectives() const { return Vector(objective_count(), 1e12); }

  std::size_t dimension() const { return bounds().lower.size(); }
};

/// Adapts a thread-safe pure function (no state) into a Problem: benchmark problems
/// (ZDT, DTLZ, sphere, Rastrigin) and tests.
class FunctionProblem : public Problem {
 public:
  using Function = Vector (*)(const Vector& x);
  FunctionProblem(std::string name, Bounds bounds, std::size_t objective_count, Function f)
      : name_(std::move(name)), bounds_(std::move(bounds)), objective_count_(objective_count), f_(f) {}
  std::string name() const override { return name_; }
  Bounds bounds() const override { return bounds_; }
  std::size_t objective_count() const override { return objective_count_; }
  std::unique_ptr<Evaluator> make_evaluator() const override;

 private:
  std::string name_;
  Bounds bounds_;
  std::size_t objective_count_;
  Function f_;
};

}  // namespace amtcal::calib::opt

#endif  // AMTCAL_CALIB_OPT_PROBLEM_HPP
