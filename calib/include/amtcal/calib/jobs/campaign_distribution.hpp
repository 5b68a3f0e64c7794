// Where a campaign's operating points run: on the threads of one process (LocalDistribution)
// or over MPI ranks (calib/jobs/campaign_mpi). A point's result is a function of the settings
// and the point only, so the distribution changes the wall time, never a result.
#ifndef AMTCAL_CALIB_JOBS_CAMPAIGN_DISTRIBUTION_HPP
#define AMTCAL_CALIB_JOBS_CAMPAIGN_DISTRIBUTION_HPP

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace amtcal::calib::jobs {

/// compute(i) returns point i's serialized outcome; done(i, text) receives it on the writer
/// (one call at a time, in completion order).
using ComputePoint = std::function<std::string(std::size_t index)>;
using PointDone = std::function<void(std::size_t index, const std::string& outcome)>;

class PointDistribution {
 public:
  virtual ~PointDistribution() = default;
  /// The process that reads the state and writes the outputs (MPI rank 0).
  virtual bool is_writer() const = 0;
  virtual std::string describe() const = 0;
  /// Every process gets the writer's list of pending points.
  virtual std::vector<std::size_t> share(const std::vector<std::size_t>& pending_on_writer) = 0;
  /// Runs every pending point somewhere; returns when all of them are done on the writer.
  virtual void run(const std::vector<std::size_t>& pending, const ComputePoint& compute, const PointDone& done) = 0;
  /// Every process returns the writer's value.
  virtual int agree(int writer_value) = 0;
};

/// Runs compute on `threads` worker threads over `indices` (each index once); done is called
/// under a lock. Exceptions from compute or done are rethrown after all workers stopped.
void run_on_threads(const std::vector<std::size_t>& indices, unsigned threads, const ComputePoint& compute,
                    const PointDone& done);

class LocalDistribution : public PointDistribution {
 public:
  explicit LocalDistribution(unsigned threads);  ///< 0 = hardware threads
  bool is_writer() const override { return true; }
  std::string describe() const override;
  std::vector<std::size_t> share(const std::vector<std::size_t>& pending) override { return pending; }
  void run(const std::vector<std::size_t>& pending, const ComputePoint& compute, const PointDone& done) override {
    run_on_threads(pending, threads_, compute, done);
  }
  int agree(int writer_value) override { return writer_value; }

 private:
  unsigned threads_;
};

/// 0 -> std::thread::hardware_concurrency() (at least 1).
unsigned resolve_threads(unsigned threads);

}  // namespace amtcal::calib::jobs

#endif  // AMTCAL_CALIB_JOBS_CAMPAIGN_DISTRIBUTION_HPP
