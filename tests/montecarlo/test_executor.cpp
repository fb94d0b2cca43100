// Parallel executor: same results for any job count, each index once, serialized sink,
// failure and cancellation semantics.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "montecarlo/executor.h"

namespace mc = rocketsim::montecarlo;
using namespace std::chrono_literals;

namespace {

// Result depends only on the index (as a seeded run would).
std::string Rows(long i) { return std::to_string(i) + "," + std::to_string(i * i % 97) + "\n"; }

std::vector<long> Indices(long n) {  // non-contiguous, unsorted
  std::vector<long> v;
  for (long i = 0; i < n; ++i) v.push_back((i * 37) % n + 1000);
  return v;
}

}  // namespace

TEST(Executor, SameResultsForAnyJobsEachIndexOnce) {
  const std::vector<long> indices = Indices(300);
  std::map<long, std::string> reference;
  for (long i : indices) reference[i] = Rows(i);
  for (int jobs : {1, 2, 4, 0}) {
    std::map<long, std::atomic<int>> work_calls;
    for (long i : indices) work_calls[i] = 0;  // pre-built: no map insertion from threads
    std::map<long, std::string> sunk;
    std::map<long, int> sink_calls;
    std::atomic<int> in_sink{0};
    bool concurrent_sink = false;
    const long n = mc::RunIndices(
        indices, jobs,
        [&](long i) {
          ++work_calls.at(i);
          std::this_thread::sleep_for(std::chrono::microseconds(i % 7 * 20));  // mix order
          return Rows(i);
        },
        [&](long i, const std::string& rows) {
          if (++in_sink != 1) concurrent_sink = true;
          sunk[i] = rows;
          ++sink_calls[i];
          --in_sink;
        });
    EXPECT_EQ(n, static_cast<long>(indices.size())) << "jobs " << jobs;
    EXPECT_EQ(sunk, reference) << "jobs " << jobs;
    EXPECT_FALSE(concurrent_sink) << "jobs " << jobs;
    for (long i : indices) {
      EXPECT_EQ(work_calls.at(i).load(), 1) << "jobs " << jobs << " index " << i;
      EXPECT_EQ(sink_calls.at(i), 1) << "jobs " << jobs << " index " << i;
    }
  }
}

TEST(Executor, EmptyAndMoreJobsThanIndices) {
  int calls = 0;
  EXPECT_EQ(mc::RunIndices(
                {}, 4,
                [&](long) {
                  ++calls;
                  return std::string();
                },
                [](long, const std::string&) {}),
            0);
  EXPECT_EQ(calls, 0);
  std::vector<long> seen;
  EXPECT_EQ(
      mc::RunIndices({7, 3}, 16, Rows, [&](long i, const std::string&) { seen.push_back(i); }), 2);
  std::ranges::sort(seen);
  EXPECT_EQ(seen, (std::vector<long>{3, 7}));
}

TEST(Executor, WorkExceptionStopsAndIsRethrown) {
  // One job: indices run in vector order, so the stop point is exact.
  std::vector<long> started, sunk;
  EXPECT_THROW(
      {
        try {
          mc::RunIndices(
              {10, 11, 12, 13, 14}, 1,
              [&](long i) {
                started.push_back(i);
                if (i == 12) throw std::runtime_error("run 12 diverged");
                return Rows(i);
              },
              [&](long i, const std::string&) { sunk.push_back(i); });
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "run 12 diverged");
          throw;
        }
      },
      std::runtime_error);
  EXPECT_EQ(started, (std::vector<long>{10, 11, 12}));
  EXPECT_EQ(sunk, (std::vector<long>{10, 11}));
}

TEST(Executor, FailureWithManyJobsStartsNoFurtherIndices) {
  const std::vector<long> indices = Indices(1000);
  std::atomic<long> started{0};
  EXPECT_THROW(mc::RunIndices(
                   indices, 4,
                   [&](long i) {
                     ++started;
                     if (i == indices.front()) throw std::logic_error("first fails");
                     std::this_thread::sleep_for(1ms);
                     return Rows(i);
                   },
                   [](long, const std::string&) {}),
               std::logic_error);
  EXPECT_LT(started.load(), 100);  // a handful in flight, not the 1000
}

TEST(Executor, InFlightResultIsSunkAfterWorkFailure) {
  std::atomic<bool> second_started{false};
  std::vector<long> sunk;
  EXPECT_THROW(mc::RunIndices(
                   {0, 1, 2, 3}, 2,
                   [&](long i) {
                     if (i == 0) {
                       while (!second_started) std::this_thread::yield();
                       throw std::runtime_error("boom");
                     }
                     second_started = true;
                     std::this_thread::sleep_for(50ms);  // still running when 0 fails
                     return Rows(i);
                   },
                   [&](long i, const std::string&) { sunk.push_back(i); }),
               std::runtime_error);
  EXPECT_EQ(sunk, (std::vector<long>{1}));
}

TEST(Executor, SinkExceptionIsRethrownAndSinkNotCalledAgain) {
  int sink_calls = 0;
  std::vector<long> started;
  EXPECT_THROW(mc::RunIndices(
                   {0, 1, 2, 3, 4}, 1,
                   [&](long i) {
                     started.push_back(i);
                     return Rows(i);
                   },
                   [&](long i, const std::string&) {
                     ++sink_calls;
                     if (i == 2) throw std::runtime_error("disk full");
                   }),
               std::runtime_error);
  EXPECT_EQ(sink_calls, 3);
  EXPECT_EQ(started, (std::vector<long>{0, 1, 2}));
}

TEST(Executor, CancelStopsBetweenIndices) {
  std::atomic<bool> cancel{false};
  std::vector<long> sunk;
  const long n = mc::RunIndices(
      Indices(50), 1, Rows,
      [&](long i, const std::string&) {
        sunk.push_back(i);
        if (sunk.size() == 5) cancel = true;
      },
      &cancel);
  EXPECT_EQ(n, 5);
  EXPECT_EQ(sunk.size(), 5u);

  // Already cancelled: nothing starts.
  std::atomic<int> calls{0};
  EXPECT_EQ(mc::RunIndices(
                Indices(10), 4,
                [&](long i) {
                  ++calls;
                  return Rows(i);
                },
                [](long, const std::string&) {}, &cancel),
            0);
  EXPECT_EQ(calls.load(), 0);
}
