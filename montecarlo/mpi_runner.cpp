#include "montecarlo/mpi_runner.h"

#include <stdexcept>

#include "montecarlo/executor.h"

#ifdef ROCKETSIM_HAVE_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only, no deprecated C++ bindings
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <chrono>
#include <climits>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <string_view>
#include <thread>
#include <utility>
#endif

namespace rocketsim::montecarlo {

#ifndef ROCKETSIM_HAVE_MPI

// ---- Built without MPI: a single process, rank 0 of size 1. ----

bool MpiAvailable() { return false; }

MpiContext MpiInit(int*, char***) { return {}; }

void MpiFinalize(const MpiContext&) {}

namespace {
void RequireSingleProcess(const MpiContext& ctx) {
  if (ctx.active && ctx.size > 1)
    throw std::logic_error("rocketsim was built without MPI; cannot run on " +
                           std::to_string(ctx.size) + " ranks");
}
}  // namespace

long RunIndicesDistributed(const MpiContext& ctx, const std::vector<long>& indices, int jobs,
                           const std::function<std::string(long index)>& work,
                           const std::function<void(long index, const std::string& rows)>& sink,
                           const std::atomic<bool>* cancel) {
  RequireSingleProcess(ctx);
  return RunIndices(indices, jobs, work, sink, cancel);
}

int BroadcastInt(const MpiContext& ctx, int value_on_root) {
  RequireSingleProcess(ctx);
  return value_on_root;
}

std::string BroadcastString(const MpiContext& ctx, const std::string& value_on_root) {
  RequireSingleProcess(ctx);
  return value_on_root;
}

#else  // ROCKETSIM_HAVE_MPI

// ---- MPI implementation. ----
//
// Protocol, on a private duplicate of MPI_COMM_WORLD (so user messages never match ours).
// Every message is [int64 kind][int64 value][payload bytes].
//   rank r -> 0, tag kTagData:    kResult (value = index, payload = rows), any number;
//                                 kError (payload = what()), at most one, as soon as a local
//                                 work failure is seen; then exactly one kEnd (value = count
//                                 of results sent) once the local RunIndices has returned.
//   rank 0 -> r, tag kTagControl: at most one kStop (start no new index), then exactly one
//                                 kFinalOk / kFinalError (value = total sunk, payload = error
//                                 message) after every rank's kEnd. Same tag, so kStop always
//                                 arrives before the final message (MPI non-overtaking rule)
//                                 and no message is ever left unreceived.
// Only the calling thread touches MPI; it polls (MPI_Iprobe + short sleeps) instead of
// blocking in MPI_Recv, which in Open MPI would spin a core the work threads need.

namespace {

bool g_initialized_by_us = false;

enum Kind : std::int64_t {
  kResult = 1,
  kError = 2,
  kEnd = 3,
  kStop = 4,
  kFinalOk = 5,
  kFinalError = 6,
};
constexpr int kTagData = 1;
constexpr int kTagControl = 2;
constexpr std::size_t kHeader = 2 * sizeof(std::int64_t);
constexpr std::size_t kMaxPayload = static_cast<std::size_t>(INT_MAX) - kHeader;

void Check(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(rc, text, &len);
  throw std::runtime_error(std::string(what) + " failed: " + std::string(text, len));
}

std::string Describe(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& x) {
    return x.what();
  } catch (...) {
    return "unknown exception";
  }
}

bool LaunchedByMpiLauncher() {
  // Open MPI's mpirun sets OMPI_COMM_WORLD_SIZE; MPICH/Hydra and Slurm's PMI set PMI_SIZE;
  // PMIx launchers set PMIX_RANK; Intel MPI and MPICH also MPI_LOCALNRANKS.
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"}) {
    const char* value = std::getenv(name);
    if (value && *value) return true;
  }
  return false;
}

struct Message {
  int source = 0;
  std::int64_t kind = 0;
  std::int64_t value = 0;
  std::string payload;
};

std::string Pack(std::int64_t kind, std::int64_t value, std::string_view payload) {
  if (payload.size() > kMaxPayload) throw std::length_error("MPI message too large");
  std::string buffer(kHeader + payload.size(), '\0');
  std::memcpy(buffer.data(), &kind, sizeof kind);
  std::memcpy(buffer.data() + sizeof kind, &value, sizeof value);
  if (!payload.empty()) std::memcpy(buffer.data() + kHeader, payload.data(), payload.size());
  return buffer;
}

void Send(MPI_Comm comm, int dest, int tag, std::int64_t kind, std::int64_t value,
          std::string_view payload = {}) {
  const std::string buffer = Pack(kind, value, payload);
  Check(MPI_Send(buffer.data(), static_cast<int>(buffer.size()), MPI_BYTE, dest, tag, comm),
        "MPI_Send");
}

// Receives one message from `source` (or MPI_ANY_SOURCE) with `tag` if one is pending.
std::optional<Message> TryReceive(MPI_Comm comm, int source, int tag) {
  int flag = 0;
  MPI_Status status;
  Check(MPI_Iprobe(source, tag, comm, &flag, &status), "MPI_Iprobe");
  if (!flag) return std::nullopt;
  int count = 0;
  Check(MPI_Get_count(&status, MPI_BYTE, &count), "MPI_Get_count");
  std::string buffer(static_cast<std::size_t>(count), '\0');
  // Only this thread receives on comm, so this matches the probed message.
  Check(MPI_Recv(buffer.data(), count, MPI_BYTE, status.MPI_SOURCE, tag, comm, MPI_STATUS_IGNORE),
        "MPI_Recv");
  if (buffer.size() < kHeader) throw std::runtime_error("malformed MPI message");
  Message m;
  m.source = status.MPI_SOURCE;
  std::memcpy(&m.kind, buffer.data(), sizeof m.kind);
  std::memcpy(&m.value, buffer.data() + sizeof m.kind, sizeof m.value);
  m.payload.assign(buffer, kHeader);
  return m;
}

// Idle wait of the polling loops: 20 us doubling up to 1 ms, reset on progress.
class Backoff {
 public:
  void Reset() { wait_ = kMin; }
  void Wait() {
    std::this_thread::sleep_for(wait_);
    wait_ = std::min(wait_ * 2, kMax);
  }

 private:
  static constexpr std::chrono::microseconds kMin{20}, kMax{1000};
  std::chrono::microseconds wait_ = kMin;
};

class CommDup {
 public:
  CommDup() { Check(MPI_Comm_dup(MPI_COMM_WORLD, &comm_), "MPI_Comm_dup"); }
  ~CommDup() { MPI_Comm_free(&comm_); }
  CommDup(const CommDup&) = delete;
  CommDup& operator=(const CommDup&) = delete;
  MPI_Comm get() const { return comm_; }

 private:
  MPI_Comm comm_ = MPI_COMM_NULL;
};

long RunRoot(const MpiContext& ctx, MPI_Comm comm, const std::vector<long>& mine, int jobs,
             const std::function<std::string(long)>& work,
             const std::function<void(long, const std::string&)>& sink,
             const std::atomic<bool>* cancel) {
  std::mutex mutex;  // guards sink calls, sunk, sink_failed
  long sunk = 0;
  bool sink_failed = false;
  std::atomic<bool> stop{false};          // cancel flag of the local RunIndices
  std::atomic<bool> local_failed{false};  // a local work or sink call threw
  std::atomic<bool> local_done{false};
  std::exception_ptr local_error;  // written before local_done is set

  auto local_work = [&](long index) {
    try {
      return work(index);
    } catch (...) {
      local_failed = true;
      throw;
    }
  };
  auto local_sink = [&](long index, const std::string& rows) {
    const std::lock_guard lock(mutex);
    if (sink_failed) return;
    try {
      sink(index, rows);
      ++sunk;
    } catch (...) {
      sink_failed = true;
      local_failed = true;
      throw;
    }
  };

  // Remote error / main-thread sink error, unless the local thread failed first.
  std::exception_ptr root_error;
  bool local_error_first = false;
  std::vector<std::string> stop_buffers;
  std::vector<MPI_Request> stop_requests;
  auto halt = [&] {
    stop = true;
    if (!stop_requests.empty()) return;
    stop_buffers.reserve(static_cast<std::size_t>(ctx.size - 1));
    for (int r = 1; r < ctx.size; ++r) {
      stop_buffers.push_back(Pack(kStop, 0, {}));
      MPI_Request request;
      Check(MPI_Isend(stop_buffers.back().data(), static_cast<int>(stop_buffers.back().size()),
                      MPI_BYTE, r, kTagControl, comm, &request),
            "MPI_Isend");
      stop_requests.push_back(request);
    }
  };
  auto record = [&](std::exception_ptr e) {
    if (!root_error && !local_error_first) root_error = std::move(e);
    halt();
  };

  {
    std::jthread local([&] {
      try {
        RunIndices(mine, jobs, local_work, local_sink, &stop);
      } catch (...) {
        local_error = std::current_exception();
      }
      local_done = true;
    });
    struct StopOnExit {  // if this thread throws (MPI error), do not wait for all the work
      std::atomic<bool>& stop;
      ~StopOnExit() { stop = true; }
    } stop_on_exit{stop};

    int remaining = ctx.size - 1;  // ranks whose kEnd has not arrived
    bool local_failure_seen = false;
    Backoff backoff;
    while (remaining > 0 || !local_done) {
      bool progress = false;
      if (auto m = TryReceive(comm, MPI_ANY_SOURCE, kTagData)) {
        progress = true;
        switch (m->kind) {
          case kResult: {
            const std::lock_guard lock(mutex);
            if (sink_failed) break;
            try {
              sink(static_cast<long>(m->value), m->payload);
              ++sunk;
            } catch (...) {
              sink_failed = true;
              record(std::current_exception());
            }
            break;
          }
          case kError:
            record(std::make_exception_ptr(
                std::runtime_error("MPI rank " + std::to_string(m->source) + ": " + m->payload)));
            break;
          case kEnd:
            --remaining;
            break;
          default:
            throw std::runtime_error("unexpected MPI message kind " + std::to_string(m->kind));
        }
      }
      if (local_failed && !local_failure_seen) {
        local_failure_seen = true;
        if (!root_error) local_error_first = true;  // rethrown as is once the thread is done
        halt();
      }
      if (cancel && *cancel) halt();
      if (progress) {
        backoff.Reset();
      } else {
        backoff.Wait();
      }
    }
  }  // joins the local thread (already done)

  if ((local_error_first || !root_error) && local_error) root_error = local_error;
  const std::string message = root_error ? Describe(root_error) : std::string();
  for (int r = 1; r < ctx.size; ++r)
    Send(comm, r, kTagControl, root_error ? kFinalError : kFinalOk, sunk, message);
  if (!stop_requests.empty())
    Check(MPI_Waitall(static_cast<int>(stop_requests.size()), stop_requests.data(),
                      MPI_STATUSES_IGNORE),
          "MPI_Waitall");
  if (root_error) std::rethrow_exception(root_error);
  return sunk;
}

long RunWorker(MPI_Comm comm, const std::vector<long>& mine, int jobs,
               const std::function<std::string(long)>& work, const std::atomic<bool>* cancel) {
  std::mutex mutex;  // guards everything below up to local_error
  std::condition_variable changed;
  std::deque<std::pair<long, std::string> > queue;
  bool local_done = false;
  bool failure_seen = false;
  std::string failure_message;  // first local work failure, to send as kError
  std::exception_ptr local_error;
  std::atomic<bool> stop{false};

  auto local_work = [&](long index) {
    try {
      return work(index);
    } catch (...) {
      {
        const std::lock_guard lock(mutex);
        if (!failure_seen) {
          failure_seen = true;
          failure_message = Describe(std::current_exception());
        }
      }
      changed.notify_one();
      throw;
    }
  };
  auto local_sink = [&](long index, const std::string& rows) {
    if (rows.size() > kMaxPayload)
      throw std::length_error("run " + std::to_string(index) + ": " + std::to_string(rows.size()) +
                              " bytes of rows, too large for MPI");
    {
      const std::lock_guard lock(mutex);
      queue.emplace_back(index, rows);
    }
    changed.notify_one();
  };

  long sent = 0;
  bool error_sent = false;
  {
    std::jthread local([&] {
      std::exception_ptr error;
      try {
        RunIndices(mine, jobs, local_work, local_sink, &stop);
      } catch (...) {
        error = std::current_exception();
      }
      {
        const std::lock_guard lock(mutex);
        local_error = error;
        local_done = true;
      }
      changed.notify_one();
    });
    struct StopOnExit {
      std::atomic<bool>& stop;
      ~StopOnExit() { stop = true; }
    } stop_on_exit{stop};

    for (;;) {
      while (auto m = TryReceive(comm, 0, kTagControl)) {
        if (m->kind != kStop)
          throw std::runtime_error("unexpected MPI control message kind " +
                                   std::to_string(m->kind));
        stop = true;
      }
      if (cancel && *cancel) stop = true;

      std::deque<std::pair<long, std::string> > batch;
      std::optional<std::string> error_to_send;
      bool done = false;
      {
        std::unique_lock lock(mutex);
        changed.wait_for(lock, std::chrono::milliseconds(1), [&] {
          return !queue.empty() || local_done || (failure_seen && !error_sent);
        });
        batch.swap(queue);
        done = local_done;  // then every result is in batch: the sink calls are over
        if (!error_sent) {
          if (failure_seen) {
            error_to_send = failure_message;
            error_sent = true;
          } else if (done && local_error) {  // e.g. a result too large to send
            error_to_send = Describe(local_error);
            error_sent = true;
          }
        }
      }
      // The error first: rank 0 stops every rank while the in-flight results still arrive.
      if (error_to_send)
        Send(comm, 0, kTagData, kError, 0, std::string_view(*error_to_send).substr(0, kMaxPayload));
      for (const auto& [index, rows] : batch) {
        Send(comm, 0, kTagData, kResult, index, rows);
        ++sent;
      }
      if (done) break;
    }
  }
  Send(comm, 0, kTagData, kEnd, sent);

  Backoff backoff;
  for (;;) {
    auto m = TryReceive(comm, 0, kTagControl);
    if (!m) {
      backoff.Wait();
      continue;
    }
    switch (m->kind) {
      case kStop:
        continue;
      case kFinalOk:
        return static_cast<long>(m->value);
      case kFinalError:
        if (local_error) std::rethrow_exception(local_error);
        throw std::runtime_error(m->payload);
      default:
        throw std::runtime_error("unexpected MPI control message kind " + std::to_string(m->kind));
    }
  }
}

}  // namespace

bool MpiAvailable() { return true; }

MpiContext MpiInit(int* argc, char*** argv) {
  int initialized = 0;
  Check(MPI_Initialized(&initialized), "MPI_Initialized");
  int provided = MPI_THREAD_SINGLE;
  if (!initialized) {
    if (!LaunchedByMpiLauncher()) return {};
    // SERIALIZED leaves callers room; this file itself only needs FUNNELED.
    Check(MPI_Init_thread(argc, argv, MPI_THREAD_SERIALIZED, &provided), "MPI_Init_thread");
    g_initialized_by_us = true;
  } else {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (finalized) return {};
    Check(MPI_Query_thread(&provided), "MPI_Query_thread");
  }
  if (provided < MPI_THREAD_FUNNELED) {
    if (g_initialized_by_us) {
      MPI_Finalize();
      g_initialized_by_us = false;
    }
    throw std::runtime_error("MPI provides no MPI_THREAD_FUNNELED support");
  }
  MpiContext ctx;
  Check(MPI_Comm_rank(MPI_COMM_WORLD, &ctx.rank), "MPI_Comm_rank");
  Check(MPI_Comm_size(MPI_COMM_WORLD, &ctx.size), "MPI_Comm_size");
  ctx.active = true;
  return ctx;
}

void MpiFinalize(const MpiContext& ctx) {
  if (!ctx.active || !g_initialized_by_us) return;
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
  g_initialized_by_us = false;
}

long RunIndicesDistributed(const MpiContext& ctx, const std::vector<long>& indices, int jobs,
                           const std::function<std::string(long index)>& work,
                           const std::function<void(long index, const std::string& rows)>& sink,
                           const std::atomic<bool>* cancel) {
  if (!ctx.active || ctx.size <= 1) return RunIndices(indices, jobs, work, sink, cancel);
  std::vector<long> mine;
  for (std::size_t i = static_cast<std::size_t>(ctx.rank); i < indices.size();
       i += static_cast<std::size_t>(ctx.size))
    mine.push_back(indices[i]);
  const CommDup comm;
  if (ctx.rank == 0) return RunRoot(ctx, comm.get(), mine, jobs, work, sink, cancel);
  return RunWorker(comm.get(), mine, jobs, work, cancel);
}

int BroadcastInt(const MpiContext& ctx, int value_on_root) {
  if (!ctx.active || ctx.size <= 1) return value_on_root;
  int value = value_on_root;
  Check(MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return value;
}

std::string BroadcastString(const MpiContext& ctx, const std::string& value_on_root) {
  if (!ctx.active || ctx.size <= 1) return value_on_root;
  long long size = ctx.rank == 0 ? static_cast<long long>(value_on_root.size()) : 0;
  if (ctx.rank == 0 && value_on_root.size() > static_cast<std::size_t>(INT_MAX)) size = -1;
  Check(MPI_Bcast(&size, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD), "MPI_Bcast");
  if (size < 0) throw std::length_error("BroadcastString: string too large");
  std::string value =
      ctx.rank == 0 ? value_on_root : std::string(static_cast<std::size_t>(size), '\0');
  if (size > 0)
    Check(MPI_Bcast(value.data(), static_cast<int>(size), MPI_CHAR, 0, MPI_COMM_WORLD),
          "MPI_Bcast");
  return value;
}

#endif  // ROCKETSIM_HAVE_MPI

}  // namespace rocketsim::montecarlo
