// CvodeIntegrator against closed forms (exponential decay, a root of a linear motion), its
// error paths, and ownership of its SUNDIALS handles: a constructor that throws after
// creating them must free them all (the sanitizer build runs these tests under
// LeakSanitizer, which fails the test executable on any leak).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "dynamics/cvode_integrator.h"

namespace rocketsim::dynamics {
namespace {

OdeProblem Decay() {
  OdeProblem p;
  p.rhs = [](double, const double* y, double* ydot) {
    ydot[0] = -y[0];
    return 0;
  };
  return p;
}

IntegratorOptions Options(IntegratorOptions::Method m) {
  IntegratorOptions o;
  o.method = m;
  o.rel_tol = 1e-10;
  o.abs_tol = {1e-12};
  return o;
}

TEST(CvodeIntegrator, ExponentialDecayMatchesTheClosedForm) {
  for (const auto m : {IntegratorOptions::Method::Adams, IntegratorOptions::Method::Bdf}) {
    CvodeIntegrator in(Decay(), Options(m), 0.0, {1.0});
    ASSERT_EQ(in.Advance(2.0), CvodeIntegrator::Status::ReachedTime);
    EXPECT_DOUBLE_EQ(in.t(), 2.0);
    EXPECT_NEAR(in.y()[0], std::exp(-2.0), 1e-8);
    EXPECT_GT(in.num_steps(), 0);
  }
}

TEST(CvodeIntegrator, StopsAtTheRootOfALinearMotion) {
  OdeProblem p;
  p.rhs = [](double, const double*, double* ydot) {
    ydot[0] = 2.0;  // y = 2 t
    return 0;
  };
  p.num_roots = 1;
  p.roots = [](double, const double* y, double* g) {
    g[0] = y[0] - 0.5;  // at t = 0.25
    return 0;
  };
  p.root_directions = {+1};
  CvodeIntegrator in(p, Options(IntegratorOptions::Method::Adams), 0.0, {0.0});
  ASSERT_EQ(in.Advance(1.0), CvodeIntegrator::Status::Root);
  EXPECT_NEAR(in.t(), 0.25, 1e-9);
  EXPECT_EQ(in.roots_found()[0], 1);
}

TEST(CvodeIntegrator, AnExceptionInTheRightHandSideReachesTheCaller) {
  OdeProblem p = Decay();
  p.rhs = [](double t, const double*, double* ydot) {
    if (t > 0.5) throw std::domain_error("rhs refused");
    ydot[0] = 0.0;
    return 0;
  };
  CvodeIntegrator in(p, Options(IntegratorOptions::Method::Adams), 0.0, {1.0});
  EXPECT_THROW(in.Advance(1.0), std::domain_error);
}

// The root-direction check comes after every handle (context, vectors, CVODE memory,
// nonlinear and, for BDF, dense linear solver and matrix) has been created.
TEST(CvodeIntegrator, AConstructorThatThrowsLateFreesItsHandles) {
  for (const auto m : {IntegratorOptions::Method::Adams, IntegratorOptions::Method::Bdf}) {
    OdeProblem p = Decay();
    p.num_roots = 1;
    p.roots = [](double, const double* y, double* g) {
      g[0] = y[0];
      return 0;
    };
    p.root_directions = {1, -1};  // two directions for one root
    EXPECT_THROW(CvodeIntegrator(p, Options(m), 0.0, {1.0}), IntegratorError);
  }
}

TEST(CvodeIntegrator, ToleranceSizeMismatchIsRefused) {
  IntegratorOptions o = Options(IntegratorOptions::Method::Adams);
  o.abs_tol = {1e-12, 1e-12};
  EXPECT_THROW(CvodeIntegrator(Decay(), o, 0.0, {1.0}), IntegratorError);
}

}  // namespace
}  // namespace rocketsim::dynamics
