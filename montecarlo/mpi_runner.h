// Optional MPI layer over the deterministic executor: `mpirun -np K rocketsim montecarlo ...`
// splits the runs statically across the K ranks and rank 0 alone receives every result (and so
// alone writes the output files).
//
// Built without MPI (CMake option ROCKETSIM_MPI off, or MPI not found; ROCKETSIM_HAVE_MPI is
// then undefined) every function exists and behaves as a single process: rank 0 of size 1.
//
// Threading: all MPI calls are made from the thread that calls these functions, which must be
// the thread that called MpiInit (MPI_THREAD_FUNNELED is enough); the work threads never call
// MPI.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace rocketsim::montecarlo {

struct MpiContext {
  int rank = 0, size = 1;
  bool active = false;  // true only when MPI was initialised (launched by mpirun/mpiexec/srun)
  bool IsRoot() const { return rank == 0; }
};

// True if this binary was built with MPI support (ROCKETSIM_HAVE_MPI).
bool MpiAvailable();

// If built with MPI and the process was started by an MPI launcher (environment variable
// OMPI_COMM_WORLD_SIZE, PMI_SIZE, PMIX_RANK or MPI_LOCALNRANKS set; or MPI already
// initialised), calls MPI_Init_thread (argc/argv may be modified) and returns the rank and size
// in MPI_COMM_WORLD with active = true. Otherwise does nothing and returns {0, 1, false}, so a
// plain `rocketsim montecarlo ...` never touches MPI. Throws std::runtime_error if MPI does not
// provide at least MPI_THREAD_FUNNELED.
MpiContext MpiInit(int* argc, char*** argv);

// MPI_Finalize if ctx.active and MpiInit initialised MPI (once; later calls do nothing).
// Call it on every rank before returning from main, also on error paths.
void MpiFinalize(const MpiContext& ctx);

// Distributed RunIndices. Rank r runs indices[i] for every i with i % ctx.size == r (a static,
// deterministic split), on `jobs` local threads via RunIndices. Non-zero ranks send every
// finished (index, rows) to rank 0 as soon as it is done; rank 0 calls sink for its own and the
// received results, under one mutex (never concurrently, in arrival order), and returns once
// every rank has finished. sink is called on rank 0 only. All ranks must call this collectively
// with the same indices.
//
// Failure: the first exception from work (on any rank) or from sink (rank 0) stops the whole
// campaign: rank 0 tells every rank to start no new index, in-flight results are still sunk
// (unless the sink threw), and once all ranks have finished, the call throws on EVERY rank.
// On rank 0 a local exception is rethrown as is; a remote one as std::runtime_error
// "MPI rank R: <what()>". On the other ranks a std::runtime_error with the same message (their
// own exception is rethrown as is). Nothing hangs and no MPI_Abort is needed: callers print the
// message on rank 0 only, call MpiFinalize and exit non-zero on every rank.
//
// Cancellation: if `cancel` (local to each rank) becomes true, that rank starts no new index;
// if it is rank 0's, rank 0 also tells every rank to stop. Results in flight are still sunk and
// the call returns normally.
//
// Returns the total number of results passed to the sink (the same value on every rank).
// When ctx.active is false or ctx.size == 1 this is exactly RunIndices(indices, jobs, ...).
long RunIndicesDistributed(const MpiContext& ctx, const std::vector<long>& indices, int jobs,
                           const std::function<std::string(long index)>& work,
                           const std::function<void(long index, const std::string& rows)>& sink,
                           const std::atomic<bool>* cancel = nullptr);

// Broadcasts an int from rank 0 (MPI_Bcast on MPI_COMM_WORLD) and returns it on every rank,
// e.g. rank 0 validates the input and all ranks exit with status 2 if it is bad:
//   if (int st = BroadcastInt(ctx, ctx.IsRoot() ? Validate() : 0); st != 0) { ...; return st; }
// Collective: every rank must call it. Inactive context: returns value_on_root.
int BroadcastInt(const MpiContext& ctx, int value_on_root);

// Broadcasts a string from rank 0 (e.g. an error message to print, or resolved settings).
// Collective like BroadcastInt. Inactive context: returns value_on_root.
std::string BroadcastString(const MpiContext& ctx, const std::string& value_on_root);

}  // namespace rocketsim::montecarlo
