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
  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0) throw IntegratorError("SUNContext_Create failed");
  ctx_.reset(ctx);
  const auto len = static_cast<sunindextype>(n_);
  y_.reset(N_VNew_Serial(len, ctx));
  abstol_.reset(N_VNew_Serial(len, ctx));
  if (y_ == nullptr || abstol_ == nullptr) throw IntegratorError("N_VNew_Serial failed");
  // Fused vector operations: CVODE's predictor, corrector and rescaling use one pass over
  // the Nordsieck array instead of many N_VLinearSum calls (a large share of the cost for a
  // state this small). Clones made by CVODE inherit the setting.
  if (N_VEnableFusedOps_Serial(y_.get(), SUNTRUE) != 0)
    throw IntegratorError("N_VEnableFusedOps_Serial failed");
  std::memcpy(N_VGetArrayPointer(y_.get()), y0.data(), n_ * sizeof(double));
  std::memcpy(N_VGetArrayPointer(abstol_.get()), options.abs_tol.data(), n_ * sizeof(double));

  const bool adams = options.method == IntegratorOptions::Method::Adams;
  mem_.reset(CVodeCreate(adams ? CV_ADAMS : CV_BDF, ctx));
  if (mem_ == nullptr) throw IntegratorError("CVodeCreate failed");
  Check(CVodeSetErrHandlerFn(mem_.get(), QuietErrorHandler, nullptr), "CVodeSetErrHandlerFn");
  Check(CVodeInit(mem_.get(), RhsTrampoline, t0, y_.get()), "CVodeInit");
  Check(CVodeSetUserData(mem_.get(), this), "CVodeSetUserData");
  Check(CVodeSVtolerances(mem_.get(), options.rel_tol, abstol_.get()), "CVodeSVtolerances");
  Check(CVodeSetMaxNumSteps(mem_.get(), options.max_num_steps), "CVodeSetMaxNumSteps");
  if (options.max_order > 0) Check(CVodeSetMaxOrd(mem_.get(), options.max_order), "CVodeSetMaxOrd");
  if (options.max_step_s > 0.0)
    Check(CVodeSetMaxStep(mem_.get(), options.max_step_s), "CVodeSetMaxStep");
  if (adams) {
    // Non-stiff: fixed-point (functional) iteration, no Jacobian needed.
    nls_.reset(SUNNonlinSol_FixedPoint(y_.get(), 0, ctx));
    if (nls_ == nullptr) throw IntegratorError("SUNNonlinSol_FixedPoint failed");
    Check(CVodeSetNonlinearSolver(mem_.get(), nls_.get()), "CVodeSetNonlinearSolver");
  } else {
    // BDF: Newton iteration with a dense difference-quotient Jacobian.
    nls_.reset(SUNNonlinSol_Newton(y_.get(), ctx));
    A_.reset(SUNDenseMatrix(len, len, ctx));
    ls_.reset(SUNLinSol_Dense(y_.get(), A_.get(), ctx));
    if (nls_ == nullptr || A_ == nullptr || ls_ == nullptr) {
      throw IntegratorError("dense linear solver creation failed");
    }
    Check(CVodeSetNonlinearSolver(mem_.get(), nls_.get()), "CVodeSetNonlinearSolver");
    Check(CVodeSetLinearSolver(mem_.get(), ls_.get(), A_.get()), "CVodeSetLinearSolver");
  }
  if (problem_.num_roots > 0) {
    Check(CVodeRootInit(mem_.get(), problem_.num_roots, RootTrampoline), "CVodeRootInit");
    Check(CVodeSetNoInactiveRootWarn(mem_.get()), "CVodeSetNoInactiveRootWarn");
    if (!problem_.root_directions.empty()) {
      if (problem_.root_directions.size() != static_cast<std::size_t>(problem_.num_roots)) {
        throw IntegratorError("CvodeIntegrator: root_directions size != num_roots");
      }
      Check(CVodeSetRootDirection(mem_.get(), problem_.root_directions.data()),
            "CVodeSetRootDirection");
    }
  }
  roots_found_.assign(static_cast<std::size_t>(problem_.num_roots), 0);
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
  Check(CVodeSetStopTime(mem_.get(), t_out), "CVodeSetStopTime");
  sunrealtype t_reached = t_;
  const int flag = CVode(mem_.get(), t_out, y_.get(), &t_reached, CV_NORMAL);
  RethrowStored();
  t_ = t_reached;
  if (flag == CV_ROOT_RETURN) {
    Check(CVodeGetRootInfo(mem_.get(), roots_found_.data()), "CVodeGetRootInfo");
    return Status::Root;
  }
  Check(flag, "CVode");
  t_ = t_out;  // CV_TSTOP_RETURN / CV_SUCCESS: exactly at the stop time
  return Status::ReachedTime;
}

void CvodeIntegrator::Reinitialize(double t, const std::vector<double>& y) {
  if (y.size() != n_) throw IntegratorError("Reinitialize: wrong state size");
  std::memcpy(N_VGetArrayPointer(y_.get()), y.data(), n_ * sizeof(double));
  t_ = t;
  Check(CVodeReInit(mem_.get(), t, y_.get()), "CVodeReInit");
}

CvodeIntegrator::Stats CvodeIntegrator::stats() const {
  Stats st;
  CVodeGetNumSteps(mem_.get(), &st.steps);
  CVodeGetNumRhsEvals(mem_.get(), &st.rhs_evals);
  CVodeGetNumErrTestFails(mem_.get(), &st.err_test_fails);
  CVodeGetNumNonlinSolvIters(mem_.get(), &st.nonlin_iters);
  CVodeGetNumNonlinSolvConvFails(mem_.get(), &st.nonlin_conv_fails);
  CVodeGetNumGEvals(mem_.get(), &st.root_evals);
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
