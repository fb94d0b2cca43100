// MPI smoke test of RunIndicesDistributed, run by ctest as
//   mpiexec -np K mpi_smoke --expect-ranks K OUTFILE      (distributed)
//   mpi_smoke --expect-ranks 1 OUTFILE                    (single process, for comparison)
//   mpiexec -np K mpi_smoke --expect-ranks K --fail-at I OUTFILE
//   mpiexec -np K mpi_smoke --expect-ranks K --cancel-after N OUTFILE
// 50 synthetic runs; work(i) returns a deterministic string of i (every tenth one ~300 kB, so
// both eager and rendezvous MPI messages are exercised). Rank 0 writes the rows sorted by index
// to OUTFILE; ctest compares the distributed and the single-process files byte for byte.
// Also checks the static split (each rank ran exactly its i % K share), that the sink saw each
// index once, BroadcastInt/BroadcastString and, with --fail-at, that a work exception on any
// rank fails the call on every rank with the message, stops the other ranks early and hangs
// nothing; with --cancel-after, that rank 0's cancel flag (set once its sink saw N results)
// stops every rank and the call returns normally with the same count on every rank. Exit 0
// iff every check passed, on every rank.
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "montecarlo/mpi_runner.h"

namespace mc = rocketsim::montecarlo;

namespace {

std::string Rows(long i) {
  std::string rows = std::to_string(i) + "," + std::to_string((i * 7919) % 1009) + "\n";
  if (i % 10 == 3) {
    std::string big(300000, 'a');
    for (std::size_t k = 0; k < big.size(); ++k)
      big[k] = static_cast<char>('a' + (k * 31 + i) % 26);
    rows += std::to_string(i) + ",big," + big + "\n";
  }
  return rows;
}

int Usage() {
  std::cerr << "usage: mpi_smoke --expect-ranks K [--runs N] [--fail-at INDEX | --cancel-after N] "
               "OUTFILE\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const mc::MpiContext ctx = mc::MpiInit(&argc, &argv);
  int expect_ranks = -1;
  long fail_at = -1;
  long cancel_after = -1;
  long runs = 50;  // --runs (manual checks of ranks without work)
  std::string out;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--expect-ranks" && a + 1 < argc) {
      expect_ranks = std::atoi(argv[++a]);
    } else if (arg == "--fail-at" && a + 1 < argc) {
      fail_at = std::atol(argv[++a]);
    } else if (arg == "--runs" && a + 1 < argc) {
      runs = std::atol(argv[++a]);
    } else if (arg == "--cancel-after" && a + 1 < argc) {
      cancel_after = std::atol(argv[++a]);
    } else if (out.empty() && arg.rfind("--", 0) != 0) {
      out = arg;
    } else {
      mc::MpiFinalize(ctx);
      return Usage();
    }
  }
  if (out.empty() || expect_ranks < 1) {
    mc::MpiFinalize(ctx);
    return Usage();
  }
  const std::string who =
      "mpi_smoke rank " + std::to_string(ctx.rank) + "/" + std::to_string(ctx.size) + ": ";
  int failures = 0;
  auto check = [&](bool ok, const std::string& what) {
    if (!ok) {
      std::cerr << who << "FAILED: " << what << "\n";
      ++failures;
    }
  };

  check(ctx.size == expect_ranks, "expected " + std::to_string(expect_ranks) + " ranks");
  check(ctx.active == (expect_ranks > 1), "MPI active iff launched with several ranks");
  check(mc::BroadcastInt(ctx, ctx.IsRoot() ? 42 : -1) == 42, "BroadcastInt");
  check(mc::BroadcastString(ctx, ctx.IsRoot() ? "from root" : "") == "from root",
        "BroadcastString");

  std::vector<long> indices;
  for (long i = 0; i < runs; ++i) indices.push_back(i);
  long share = 0;  // indices[i] with i % size == rank
  for (std::size_t i = 0; i < indices.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(ctx.size)) == ctx.rank) ++share;

  std::atomic<long> worked{0};
  std::atomic<bool> wrong_rank{false};
  auto work = [&](long i) {
    ++worked;
    if (i % ctx.size != ctx.rank) wrong_rank = true;
    if (fail_at >= 0 || cancel_after >= 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (i == fail_at) throw std::runtime_error("synthetic failure at index " + std::to_string(i));
    return Rows(i);
  };
  std::map<long, std::string> sunk;
  bool duplicate = false, sink_off_root = false;
  std::atomic<bool> cancel{false};
  auto sink = [&](long i, const std::string& rows) {
    if (!ctx.IsRoot()) sink_off_root = true;
    if (!sunk.emplace(i, rows).second) duplicate = true;
    if (cancel_after >= 0 && static_cast<long>(sunk.size()) >= cancel_after) cancel = true;
  };

  if (cancel_after >= 0) {
    long n = -1;
    try {
      n = mc::RunIndicesDistributed(ctx, indices, 2, work, sink, &cancel);
    } catch (const std::exception& e) {
      check(false, std::string("unexpected exception: ") + e.what());
    }
    check(n >= cancel_after && n < runs, "cancelled run returned " + std::to_string(n));
    check(n == mc::BroadcastInt(ctx, static_cast<int>(n)), "count differs between ranks");
    check(worked < share,
          "not stopped early: ran " + std::to_string(worked) + " of " + std::to_string(share));
    check(!sink_off_root && !duplicate, "sink misuse");
    if (ctx.IsRoot()) {
      check(static_cast<long>(sunk.size()) == n, "sink count differs from the result");
      std::ofstream(out, std::ios::trunc) << n << "\n";
      std::cerr << who << "cancelled after " << n << " results\n";
    }
  } else if (fail_at < 0) {
    long n = -1;
    try {
      n = mc::RunIndicesDistributed(ctx, indices, 2, work, sink);
    } catch (const std::exception& e) {
      check(false, std::string("unexpected exception: ") + e.what());
    }
    check(n == runs, "returned " + std::to_string(n) + " results, expected " +
                         std::to_string(runs) + " on every rank");
    check(worked == share,
          "ran " + std::to_string(worked) + " indices, share is " + std::to_string(share));
    check(!wrong_rank, "ran an index of another rank");
    check(!sink_off_root, "sink called off rank 0");
    check(!duplicate, "an index reached the sink twice");
    if (ctx.IsRoot()) {
      check(static_cast<long>(sunk.size()) == runs, "sink saw " + std::to_string(sunk.size()));
      for (const auto& [i, rows] : sunk)
        check(rows == Rows(i), "rows of index " + std::to_string(i));
      std::ofstream file(out, std::ios::binary | std::ios::trunc);
      for (const auto& [i, rows] : sunk) file << rows;
      check(static_cast<bool>(file), "cannot write " + out);
    }
  } else {
    const int owner = static_cast<int>(fail_at % ctx.size);
    const std::string expected = "synthetic failure at index " + std::to_string(fail_at);
    const std::string expected_root =
        owner == 0 ? expected : "MPI rank " + std::to_string(owner) + ": " + expected;
    std::string message;
    bool threw = false;
    try {
      mc::RunIndicesDistributed(ctx, indices, 2, work, sink);
    } catch (const std::exception& e) {
      threw = true;
      message = e.what();
    }
    check(threw, "no exception");
    if (ctx.IsRoot()) {
      check(message == expected_root,
            "root message '" + message + "', expected '" + expected_root + "'");
      std::cerr << who << "got the expected error: " << message << "\n";
    } else if (ctx.rank == owner) {
      check(message == expected, "owner message '" + message + "'");
    } else {
      check(message == expected_root, "message '" + message + "'");
    }
    // The failing index is among its owner's first few; every rank must stop well before
    // finishing its share (share * 20 ms / 2 threads).
    check(worked < share,
          "not stopped early: ran " + std::to_string(worked) + " of " + std::to_string(share));
    check(!sink_off_root && !duplicate, "sink misuse");
    if (ctx.IsRoot()) std::ofstream(out, std::ios::trunc) << message << "\n";
  }

  // Everyone agrees on the outcome, as a real campaign's exit status would.
  const int total_failures = mc::BroadcastInt(ctx, failures);  // root's count
  mc::MpiFinalize(ctx);
  if (failures != 0 || total_failures != 0) return 1;
  if (ctx.IsRoot()) std::cerr << who << "ok\n";
  return 0;
}
