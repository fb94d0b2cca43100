#include "montecarlo/executor.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>

namespace rocketsim::montecarlo {

long RunIndices(const std::vector<long>& indices, int jobs,
                const std::function<std::string(long index)>& work,
                const std::function<void(long index, const std::string& rows)>& sink,
                const std::atomic<bool>* cancel) {
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const auto threads = std::min<std::size_t>(static_cast<std::size_t>(jobs), indices.size());

  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;  // guards sink calls, error, sink_failed, sunk
  std::exception_ptr error;
  bool sink_failed = false;
  long sunk = 0;

  auto record = [&](std::exception_ptr e) {  // call with mutex held
    if (!error) error = e;
    failed = true;
  };
  auto worker = [&] {
    while (!failed && !(cancel && *cancel)) {
      const std::size_t i = next++;
      if (i >= indices.size()) return;
      const long index = indices[i];
      std::string rows;
      try {
        rows = work(index);
      } catch (...) {
        const std::lock_guard lock(mutex);
        record(std::current_exception());
        return;
      }
      const std::lock_guard lock(mutex);
      if (sink_failed) return;
      try {
        sink(index, rows);
        ++sunk;
      } catch (...) {
        sink_failed = true;
        record(std::current_exception());
        return;
      }
    }
  };

  {
    std::vector<std::jthread> pool;  // joined at the end of the scope
    pool.reserve(threads);
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
  }
  if (error) std::rethrow_exception(error);
  return sunk;
}

}  // namespace rocketsim::montecarlo
