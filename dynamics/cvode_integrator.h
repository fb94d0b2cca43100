// RAII wrapper around SUNDIALS CVODE (6.x) for a fixed-size ODE y' = f(t, y) with root
// functions. Every CVODE flag is checked; a failure becomes an IntegratorError that names
// the flag (CVodeGetReturnFlagName). Exceptions thrown by the user callbacks never unwind
// through CVODE's C frames: the trampolines catch them, store them, return -1 and the
// wrapper rethrows after CVode() has returned.
#pragma once

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

#include <exception>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace rocketsim::dynamics {

class IntegratorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct IntegratorOptions {
  enum class Method { Adams, Bdf } method = Method::Adams;
  double rel_tol = 1e-10;
  std::vector<double> abs_tol;  // one per state component (required)
  double max_step_s = 0.0;      // 0: no limit
  long max_num_steps = 100000;  // per CVode() call
  int max_order = 0;            // 0: CVODE's default (12 Adams, 5 BDF)
};

// The problem seen by the integrator. Both callbacks must be free of side effects on the
// simulation (they may be called at trial states). Return 0 on success, > 0 for a
// recoverable failure (CVODE retries with a smaller step), < 0 for a fatal one.
struct OdeProblem {
  std::function<int(double t, const double* y, double* ydot)> rhs;
  int num_roots = 0;
  std::function<int(double t, const double* y, double* g)> roots;  // num_roots values
  std::vector<int> root_directions;  // empty, or one per root: +1 rising, -1 falling, 0 both
};

class CvodeIntegrator {
 public:
  CvodeIntegrator(OdeProblem problem, const IntegratorOptions& options, double t0,
                  const std::vector<double>& y0);
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  enum class Status { ReachedTime, Root };

  // Advances toward t_out without stepping past it (stop time = t_out). On return t() is
  // t_out (ReachedTime) or the time of the first root found (Root; see roots_found()).
  Status Advance(double t_out);

  // Restarts the integration at (t, y) after a discrete change (staging, burnout).
  void Reinitialize(double t, const std::vector<double>& y);

  double t() const { return t_; }
  const double* y() const { return N_VGetArrayPointer(y_.get()); }
  std::size_t size() const { return n_; }
  // roots_found()[i] != 0 when root i triggered the last Root return (sign: direction).
  const std::vector<int>& roots_found() const { return roots_found_; }

  struct Stats {
    long steps = 0, rhs_evals = 0, err_test_fails = 0, nonlin_iters = 0, nonlin_conv_fails = 0,
         root_evals = 0;
  };
  Stats stats() const;
  long num_steps() const { return stats().steps; }
  long num_rhs_evals() const { return stats().rhs_evals; }

 private:
  static int RhsTrampoline(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data);
  static int RootTrampoline(sunrealtype t, N_Vector y, sunrealtype* g, void* user_data);
  void Check(int flag, const char* call) const;
  void RethrowStored();

  OdeProblem problem_;
  std::size_t n_;
  // SUNDIALS handles, each owned (freed by its deleter) from the moment it is created, so
  // that a constructor that throws part-way frees what it had made. Declared in creation
  // order: destroyed in reverse (CVODE's memory first, the context last).
  struct ContextFree {
    void operator()(SUNContext c) const { SUNContext_Free(&c); }
  };
  struct VectorFree {
    void operator()(N_Vector v) const { N_VDestroy(v); }
  };
  struct NonlinearSolverFree {
    void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
  };
  struct MatrixFree {
    void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
  };
  struct LinearSolverFree {
    void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
  };
  struct CvodeFree {
    void operator()(void* mem) const { CVodeFree(&mem); }
  };
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextFree> ctx_;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorFree> y_;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorFree> abstol_;
  std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinearSolverFree> nls_;
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixFree> A_;
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverFree> ls_;
  std::unique_ptr<void, CvodeFree> mem_;
  double t_ = 0.0;
  std::vector<int> roots_found_;
  std::exception_ptr stored_;
};

}  // namespace rocketsim::dynamics
