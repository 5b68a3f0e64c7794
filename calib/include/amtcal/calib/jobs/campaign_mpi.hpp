// A campaign spread over MPI ranks (`mpirun -np N amtcal-calib campaign ...`, Open MPI): rank 0
// reads the resume state, hands every rank the pending points (point k of the pending list
// goes to rank k mod N), receives each finished point as the serialized outcome the local run
// would have produced, and writes every output. Results are identical to a one-process run with
// the same seeds because a point's result depends only on the settings and the point.
// Only the main thread of each rank calls MPI (MPI_THREAD_FUNNELED); the points of a rank run
// on its worker threads.
#ifndef AMTCAL_CALIB_JOBS_CAMPAIGN_MPI_HPP
#define AMTCAL_CALIB_JOBS_CAMPAIGN_MPI_HPP

#include "amtcal/calib/jobs/campaign_distribution.hpp"

namespace amtcal::calib::jobs {

/// True when this process was started by mpirun / mpiexec (Open MPI, MPICH or PMIx variables).
bool launched_by_mpi();

/// MPI_Init_thread on construction, MPI_Finalize on destruction (one per process).
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Ends every rank (a rank that cannot go on would leave the others waiting forever).
  [[noreturn]] static void abort_all(int code);

 private:
  int rank_ = 0;
  int size_ = 1;
};

class MpiDistribution : public PointDistribution {
 public:
  MpiDistribution(const MpiSession& session, unsigned threads_per_rank);
  bool is_writer() const override { return rank_ == 0; }
  std::string describe() const override;
  std::vector<std::size_t> share(const std::vector<std::size_t>& pending_on_writer) override;
  void run(const std::vector<std::size_t>& pending, const ComputePoint& compute, const PointDone& done) override;
  int agree(int writer_value) override;

 private:
  int rank_;
  int size_;
  unsigned threads_;
};

}  // namespace amtcal::calib::jobs

#endif  // AMTCAL_CALIB_JOBS_CAMPAIGN_MPI_HPP
