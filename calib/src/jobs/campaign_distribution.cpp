#include "amtcal/calib/jobs/campaign_distribution.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace amtcal::calib::jobs {

unsigned resolve_threads(unsigned threads) {
  if (threads > 0) return threads;
  return std::max(1U, std::thread::hardware_concurrency());
}

void run_on_threads(const std::vector<std::size_t>& indices, unsigned threads, const ComputePoint& compute,
                    const PointDone& done) {
  std::atomic<std::size_t> next{0};
  std::mutex mutex;  // guards done and first_error
  std::exception_ptr first_error;
  const auto worker = [&] {
    for (;;) {
      const std::size_t k = next.fetch_add(1);
      if (k >= indices.size()) return;
      try {
        const std::string outcome = compute(indices[k]);
        const std::lock_guard<std::mutex> lock(mutex);
        if (!first_error) done(indices[k], outcome);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!first_error) first_error = std::current_exception();
        next.store(indices.size());
      }
    }
  };
  const unsigned n =
      std::min<unsigned>(resolve_threads(threads), static_cast<unsigned>(std::max<std::size_t>(indices.size(), 1)));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (first_error) std::rethrow_exception(first_error);
}

LocalDistribution::LocalDistribution(unsigned threads) : threads_(resolve_threads(threads)) {}

std::string LocalDistribution::describe() const {
  return "one process, " + std::to_string(threads_) + " thread" + (threads_ == 1 ? "" : "s");
}

}  // namespace amtcal::calib::jobs
