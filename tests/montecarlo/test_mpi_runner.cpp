// MPI layer, single-process path (also in an MPI build, since ctest does not start it under
// mpirun): MpiInit stays inactive, RunIndicesDistributed is RunIndices, broadcasts are identity.
// The multi-rank path is covered by mpi_smoke (mpiexec -np 2) when MPI is found.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "montecarlo/executor.h"
#include "montecarlo/mpi_runner.h"

namespace mc = rocketsim::montecarlo;

namespace {

std::string Rows(long i) { return std::to_string(i) + "," + std::to_string(i * 31 % 101) + "\n"; }

bool UnderMpiLauncher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace

TEST(MpiRunner, DefaultContextIsSingleInactiveProcess) {
  const mc::MpiContext ctx;
  EXPECT_EQ(ctx.rank, 0);
  EXPECT_EQ(ctx.size, 1);
  EXPECT_FALSE(ctx.active);
  EXPECT_TRUE(ctx.IsRoot());
#ifdef ROCKETSIM_HAVE_MPI
  EXPECT_TRUE(mc::MpiAvailable());
#else
  EXPECT_FALSE(mc::MpiAvailable());
#endif
}

TEST(MpiRunner, InitWithoutLauncherIsInactive) {
  if (UnderMpiLauncher()) GTEST_SKIP() << "running under an MPI launcher";
  int argc = 1;
  char name[] = "test_mpi_runner";
  char* args[] = {name, nullptr};
  char** argv = args;
  const mc::MpiContext ctx = mc::MpiInit(&argc, &argv);
  EXPECT_FALSE(ctx.active);
  EXPECT_EQ(ctx.rank, 0);
  EXPECT_EQ(ctx.size, 1);
  EXPECT_EQ(argc, 1);
  mc::MpiFinalize(ctx);  // no-op
  EXPECT_EQ(mc::BroadcastInt(ctx, 2), 2);
  EXPECT_EQ(mc::BroadcastString(ctx, "bad input"), "bad input");
}

TEST(MpiRunner, InactiveIsRunIndices) {
  std::vector<long> indices;
  for (long i = 0; i < 120; ++i) indices.push_back((i * 7) % 120 + 10);
  std::map<long, std::string> reference;
  for (long i : indices) reference[i] = Rows(i);
  for (int jobs : {1, 3}) {
    std::map<long, std::string> sunk;
    std::atomic<int> in_sink{0};
    bool concurrent = false;
    const long n = mc::RunIndicesDistributed(
        mc::MpiContext{}, indices, jobs, [](long i) { return Rows(i); },
        [&](long i, const std::string& rows) {
          if (++in_sink != 1) concurrent = true;
          sunk[i] = rows;
          --in_sink;
        });
    EXPECT_EQ(n, 120) << "jobs " << jobs;
    EXPECT_EQ(sunk, reference) << "jobs " << jobs;
    EXPECT_FALSE(concurrent);
  }
}

TEST(MpiRunner, ActiveSizeOneIsRunIndices) {  // `mpirun -np 1`: no messages at all
  const mc::MpiContext ctx{0, 1, true};
  std::map<long, std::string> sunk;
  const long n = mc::RunIndicesDistributed(
      ctx, {5, 6, 7}, 2, [](long i) { return Rows(i); },
      [&](long i, const std::string& rows) { sunk[i] = rows; });
  EXPECT_EQ(n, 3);
  EXPECT_EQ(sunk.size(), 3u);
  EXPECT_EQ(mc::BroadcastInt(ctx, 7), 7);
}

TEST(MpiRunner, WorkFailurePropagates) {
  std::vector<long> indices;
  for (long i = 0; i < 40; ++i) indices.push_back(i);
  try {
    mc::RunIndicesDistributed(
        mc::MpiContext{}, indices, 2,
        [](long i) -> std::string {
          if (i == 13) throw std::runtime_error("run 13 diverged");
          return Rows(i);
        },
        [](long, const std::string&) {});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "run 13 diverged");
  }
}

TEST(MpiRunner, CancelStopsNewIndices) {
  std::vector<long> indices;
  for (long i = 0; i < 1000; ++i) indices.push_back(i);
  std::atomic<bool> cancel{false};
  long sunk = 0;
  const long n = mc::RunIndicesDistributed(
      mc::MpiContext{}, indices, 1,
      [&](long i) {
        if (i == 9) cancel = true;
        return Rows(i);
      },
      [&](long, const std::string&) { ++sunk; }, &cancel);
  EXPECT_EQ(n, 10);
  EXPECT_EQ(sunk, 10);
}

#ifndef ROCKETSIM_HAVE_MPI
TEST(MpiRunner, MultiRankContextWithoutMpiThrows) {
  EXPECT_THROW(mc::BroadcastInt(mc::MpiContext{0, 2, true}, 1), std::logic_error);
}
#endif
