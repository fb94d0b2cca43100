#include "dynamics/cvode_integrator.h"

#include <cvode/cvode_ls.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
#include <sunnonlinsol/sunnonlinsol_newton.h>

#include <cstdlib>
#include <cstring>

namespace rocketsim::dynamics {

namespace {
// Silence CVODE's own stderr printing: every failure reaches the caller as an exception.
void QuietErrorHandler(int, const char*, const char*, char*, void*) {}
}  // namespace

CvodeIntegrator::CvodeIntegrator(OdeProblem problem, const IntegratorOptions& options, double t0,
                                 const std::vector<double>& y0)
    : problem_(std::move(problem)), n_(y0.size()), t_(t0) {
  if (options.abs_tol.size() != n_) {
    throw IntegratorError("CvodeIntegrator: abs_tol has " + std::to_string(options.abs_tol.size()) +
                          " entries, state has " + std::to_string(n_));
  }
  if (SUNContext_Create(nullptr, &ctx_) != 0) throw IntegratorError("SUNContext_Create failed");
  const auto len = static_cast<sunindextype>(n_);
  y_ = N_VNew_Serial(len, ctx_);
  abstol_ = N_VNew_Serial(len, ctx_);
  if (y_ == nullptr || abstol_ == nullptr) throw IntegratorError("N_VNew_Serial failed");
  // Fused vector operations: CVODE's predictor, corrector and rescaling use one pass over
  // the Nordsieck array instead of many N_VLinearSum calls (a large share of the cost for a
  // state this small). Clones made by CVODE inherit the setting.
  if (N_VEnableFusedOps_Serial(y_, SUNTRUE) != 0)
    throw IntegratorError("N_VEnableFusedOps_Serial failed");
  std::memcpy(N_VGetArrayPointer(y_), y0.data(), n_ * sizeof(double));
  std::memcpy(N_VGetArrayPointer(abstol_), options.abs_tol.data(), n_ * sizeof(double));

  const bool adams = options.method == IntegratorOptions::Method::Adams;
  mem_ = CVodeCreate(adams ? CV_ADAMS : CV_BDF, ctx_);
  if (mem_ == nullptr) throw IntegratorError("CVodeCreate failed");
  Check(CVodeSetErrHandlerFn(mem_, QuietErrorHandler, nullptr), "CVodeSetErrHandlerFn");
  Check(CVodeInit(mem_, RhsTrampoline, t0, y_), "CVodeInit");
  Check(CVodeSetUserData(mem_, this), "CVodeSetUserData");
  Check(CVodeSVtolerances(mem_, options.rel_tol, abstol_), "CVodeSVtolerances");
  Check(CVodeSetMaxNumSteps(mem_, options.max_num_steps), "CVodeSetMaxNumSteps");
  if (options.max_order > 0) Check(CVodeSetMaxOrd(mem_, options.max_order), "CVodeSetMaxOrd");
  if (options.max_step_s > 0.0) Check(CVodeSetMaxStep(mem_, options.max_step_s), "CVodeSetMaxStep");
  if (adams) {
    // Non-stiff: fixed-point (functional) iteration, no Jacobian needed.
    nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
    if (nls_ == nullptr) throw IntegratorError("SUNNonlinSol_FixedPoint failed");
    Check(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver");
  } else {
    // BDF: Newton iteration with a dense difference-quotient Jacobian.
    nls_ = SUNNonlinSol_Newton(y_, ctx_);
    A_ = SUNDenseMatrix(len, len, ctx_);
    ls_ = SUNLinSol_Dense(y_, A_, ctx_);
    if (nls_ == nullptr || A_ == nullptr || ls_ == nullptr) {
      throw IntegratorError("dense linear solver creation failed");
    }
    Check(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver");
    Check(CVodeSetLinearSolver(mem_, ls_, A_), "CVodeSetLinearSolver");
  }
  if (problem_.num_roots > 0) {
    Check(CVodeRootInit(mem_, problem_.num_roots, RootTrampoline), "CVodeRootInit");
    Check(CVodeSetNoInactiveRootWarn(mem_), "CVodeSetNoInactiveRootWarn");
    if (!problem_.root_directions.empty()) {
      if (problem_.root_directions.size() != static_cast<std::size_t>(problem_.num_roots)) {
        throw IntegratorError("CvodeIntegrator: root_directions size != num_roots");
      }
      Check(CVodeSetRootDirection(mem_, problem_.root_directions.data()), "CVodeSetRootDirection");
    }
  }
  roots_found_.assign(static_cast<std::size_t>(problem_.num_roots), 0);
}

CvodeIntegrator::~CvodeIntegrator() {
  if (mem_ != nullptr) CVodeFree(&mem_);
  if (ls_ != nullptr) SUNLinSolFree(ls_);
  if (A_ != nullptr) SUNMatDestroy(A_);
  if (nls_ != nullptr) SUNNonlinSolFree(nls_);
  if (abstol_ != nullptr) N_VDestroy(abstol_);
  if (y_ != nullptr) N_VDestroy(y_);
  if (ctx_ != nullptr) SUNContext_Free(&ctx_);
}

void CvodeIntegrator::Check(int flag, const char* call) const {
  if (flag < 0) {
    // CVodeGetReturnFlagName returns a malloc'ed string that the caller frees.
    char* name = CVodeGetReturnFlagName(flag);
    const std::string flag_name = name != nullptr ? name : "unknown flag";
    std::free(name);
    throw IntegratorError(std::string(call) + " failed: " + flag_name +
                          " at t = " + std::to_string(t_) + " s");
  }
}

void CvodeIntegrator::RethrowStored() {
  if (stored_) {
    std::exception_ptr e = stored_;
    stored_ = nullptr;
    std::rethrow_exception(e);
  }
}

CvodeIntegrator::Status CvodeIntegrator::Advance(double t_out) {
  Check(CVodeSetStopTime(mem_, t_out), "CVodeSetStopTime");
  sunrealtype t_reached = t_;
  const int flag = CVode(mem_, t_out, y_, &t_reached, CV_NORMAL);
  RethrowStored();
  t_ = t_reached;
  if (flag == CV_ROOT_RETURN) {
    Check(CVodeGetRootInfo(mem_, roots_found_.data()), "CVodeGetRootInfo");
    return Status::Root;
  }
  Check(flag, "CVode");
  t_ = t_out;  // CV_TSTOP_RETURN / CV_SUCCESS: exactly at the stop time
  return Status::ReachedTime;
}

void CvodeIntegrator::Reinitialize(double t, const std::vector<double>& y) {
  if (y.size() != n_) throw IntegratorError("Reinitialize: wrong state size");
  std::memcpy(N_VGetArrayPointer(y_), y.data(), n_ * sizeof(double));
  t_ = t;
  Check(CVodeReInit(mem_, t, y_), "CVodeReInit");
}

CvodeIntegrator::Stats CvodeIntegrator::stats() const {
  Stats st;
  CVodeGetNumSteps(mem_, &st.steps);
  CVodeGetNumRhsEvals(mem_, &st.rhs_evals);
  CVodeGetNumErrTestFails(mem_, &st.err_test_fails);
  CVodeGetNumNonlinSolvIters(mem_, &st.nonlin_iters);
  CVodeGetNumNonlinSolvConvFails(mem_, &st.nonlin_conv_fails);
  CVodeGetNumGEvals(mem_, &st.root_evals);
  return st;
}

int CvodeIntegrator::RhsTrampoline(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* self = static_cast<CvodeIntegrator*>(user_data);
  try {
    return self->problem_.rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  } catch (...) {
    self->stored_ = std::current_exception();
    return -1;
  }
}

int CvodeIntegrator::RootTrampoline(sunrealtype t, N_Vector y, sunrealtype* g, void* user_data) {
  auto* self = static_cast<CvodeIntegrator*>(user_data);
  try {
    return self->problem_.roots(t, N_VGetArrayPointer(y), g);
  } catch (...) {
    self->stored_ = std::current_exception();
    return -1;
  }
}

}  // namespace rocketsim::dynamics
