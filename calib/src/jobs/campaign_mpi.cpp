#include "amtcal/calib/jobs/campaign_mpi.hpp"

#include <mpi.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace amtcal::calib::jobs {
namespace {

constexpr int kResultTag = 7;
/// The receiving main thread polls instead of blocking in MPI_Recv: Open MPI's blocking wait
/// spins a core, which the rank's own worker threads need.
constexpr std::chrono::milliseconds kPollInterval{5};

std::vector<std::size_t> mine(const std::vector<std::size_t>& pending, int rank, int size) {
  std::vector<std::size_t> v;
  for (std::size_t k = static_cast<std::size_t>(rank); k < pending.size(); k += static_cast<std::size_t>(size)) {
    v.push_back(pending[k]);
  }
  return v;
}

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI error in ") + what);
}

}  // namespace

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}

MpiSession::MpiSession() {
  int provided = 0;
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("the MPI library does not support MPI_THREAD_FUNNELED");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void MpiSession::abort_all(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();  // not reached: MPI_Abort ends the process
}

MpiDistribution::MpiDistribution(const MpiSession& session, unsigned threads_per_rank)
    : rank_(session.rank()), size_(session.size()), threads_(resolve_threads(threads_per_rank)) {}

std::string MpiDistribution::describe() const {
  return "MPI, " + std::to_string(size_) + " rank" + (size_ == 1 ? "" : "s") + " x " + std::to_string(threads_) +
         " thread" + (threads_ == 1 ? "" : "s");
}

std::vector<std::size_t> MpiDistribution::share(const std::vector<std::size_t>& pending_on_writer) {
  std::uint64_t n = pending_on_writer.size();
  check(MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast");
  std::vector<std::uint64_t> v(pending_on_writer.begin(), pending_on_writer.end());
  v.resize(n);
  if (n > 0) check(MPI_Bcast(v.data(), static_cast<int>(n), MPI_UINT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return std::vector<std::size_t>(v.begin(), v.end());
}

void MpiDistribution::run(const std::vector<std::size_t>& pending, const ComputePoint& compute, const PointDone& done) {
  const std::vector<std::size_t> local = mine(pending, rank_, size_);
  std::mutex mutex;  // done (writer) / the queue (others)
  std::condition_variable ready;
  std::deque<std::pair<std::size_t, std::string>> queue;
  std::exception_ptr error;
  bool finished = false;
  const PointDone local_done = [&](std::size_t i, const std::string& text) {
    const std::lock_guard<std::mutex> lock(mutex);
    if (rank_ == 0) {
      done(i, text);
    } else {
      queue.emplace_back(i, text);
      ready.notify_one();
    }
  };
  std::thread worker([&] {
    try {
      run_on_threads(local, threads_, compute, local_done);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex);
      error = std::current_exception();
    }
    const std::lock_guard<std::mutex> lock(mutex);
    finished = true;
    ready.notify_one();
  });
  try {
    if (rank_ == 0) {
      std::size_t remote = pending.size() - local.size();
      while (remote > 0) {
        int flag = 0;
        MPI_Status status;
        check(MPI_Iprobe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
        if (flag == 0) {
          std::this_thread::sleep_for(kPollInterval);
          continue;
        }
        int count = 0;
        MPI_Get_count(&status, MPI_CHAR, &count);
        std::string msg(static_cast<std::size_t>(count), '\0');
        check(MPI_Recv(msg.data(), count, MPI_CHAR, status.MPI_SOURCE, kResultTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
              "MPI_Recv");
        const std::size_t nl = msg.find('\n');
        if (nl == std::string::npos) throw std::runtime_error("malformed result message from an MPI rank");
        const std::size_t index = static_cast<std::size_t>(std::stoull(msg.substr(0, nl)));
        {
          const std::lock_guard<std::mutex> lock(mutex);
          done(index, msg.substr(nl + 1));
        }
        --remote;
      }
    } else {
      std::size_t sent = 0;
      while (sent < local.size()) {
        std::pair<std::size_t, std::string> item;
        {
          std::unique_lock<std::mutex> lock(mutex);
          ready.wait(lock, [&] { return !queue.empty() || finished; });
          if (queue.empty()) break;  // the worker stopped with an error
          item = std::move(queue.front());
          queue.pop_front();
        }
        const std::string msg = std::to_string(item.first) + "\n" + item.second;
        check(MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_CHAR, 0, kResultTag, MPI_COMM_WORLD), "MPI_Send");
        ++sent;
      }
    }
  } catch (...) {
    worker.join();
    throw;
  }
  worker.join();
  if (error) std::rethrow_exception(error);
}

int MpiDistribution::agree(int writer_value) {
  int v = writer_value;
  check(MPI_Bcast(&v, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return v;
}

}  // namespace amtcal::calib::jobs
