// Deterministic parallel executor for independent Monte Carlo runs.
//
// Determinism comes from the work function: each result must depend only on its index (seed
// every run's random streams from the index, never from a shared generator or the thread).
// The executor only decides which thread runs an index and the order in which results reach
// the sink (completion order), so results are identical as a set for any number of jobs.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace rocketsim::montecarlo {

// Runs work(index) for every element of `indices` on `jobs` std::threads (jobs <= 0: one per
// std::thread::hardware_concurrency(), at least 1; never more threads than indices). Threads
// take the next element from a shared atomic counter, in vector order.
//
// sink(index, rows) is called with work's result as soon as that index finishes, under a
// mutex (never concurrently, in completion order), so it can append to a file and flush.
//
// Failure: the first exception thrown by work or by sink is captured; no new index is started
// afterwards, the threads finish their current index and are joined, then the exception is
// rethrown in the caller. Results of indices still in flight are still passed to the sink,
// unless the sink itself has thrown (it is never called again then).
//
// Cancellation: if `cancel` is non-null and becomes true (e.g. set from a SIGINT handler;
// std::atomic<bool> is lock-free, so that is allowed), no new index is started; indices in
// flight finish and are sunk, and the function returns normally.
//
// Returns the number of indices passed to the sink. Duplicate elements of `indices` are run
// once per occurrence.
long RunIndices(const std::vector<long>& indices, int jobs,
                const std::function<std::string(long index)>& work,
                const std::function<void(long index, const std::string& rows)>& sink,
                const std::atomic<bool>* cancel = nullptr);

}  // namespace rocketsim::montecarlo
