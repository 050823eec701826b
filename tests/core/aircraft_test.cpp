// Assembly of blocks into one implicit system: layout, reference resolution,
// errors at Finalize, Jacobians (Jet versus finite differences), and the
// promise that evaluating the residual does not allocate.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "colibri/colibri.hpp"
#include "colibri/testing/block_harness.hpp"
#include "quadrotor.hpp"
#include "support/matchers.hpp"

// ---- allocation counter for the no-allocation test --------------------------
// The replaced global operator new/delete pair malloc and free, which GCC's
// -Wmismatched-new-delete cannot see through once they are inlined.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace
void* operator new(std::size_t n) {
  if (g_counting.load()) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
// The nothrow forms too (std::stable_sort's temporary buffer uses them and
// frees through the plain delete above): with only the plain ones replaced,
// AddressSanitizer's own nothrow new would be paired with free.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (g_counting.load()) ++g_allocations;
  return std::malloc(n ? n : 1);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace {

using colibri::Aircraft;
using colibri::Block;
using colibri::EvalContext;
using colibri::LocalView;
using colibri::RefKind;
using colibri::StateKind;
using colibri::StateSpec;

// A first-order lag ẏ = (k u − y)/τ written once as a template: the Jacobian is
// exact through Jets.
class Lag final : public Block {
 public:
  Lag(const std::string& name, std::string input, double tau) : Block(name), tau_(tau) {
    StateSpec s;
    s.name = name + ".y";
    s.unit = "-";
    DeclareState(s);
    DeclareParam({name + ".k", "-", 2.0, "gain"});
    DeclareRef(std::move(input));
    DeclareOutput({name + ".ydot", "1/s", "derivative"});
  }
  std::string type_name() const override { return "Lag"; }
  template <typename T>
  void Residual(const EvalContext&, const LocalView<T>& in, T* r) const {
    r[0] = tau_ * in.xdot(0) - (in.p(0) * in.ref(0) - in.x(0));
  }
  template <typename T>
  void Outputs(const EvalContext&, const LocalView<T>& in, T* y) const {
    y[0] = in.xdot(0);
  }
  COLIBRI_AUTODIFF_BLOCK()
  double tau_;
};
COLIBRI_DEFINE_AUTODIFF_BLOCK(Lag)

// The same equations in double precision only: differentiated by the finite
// difference fallback. It also reads the derivative of another block's state.
class LagDoubleOnly final : public Block {
 public:
  LagDoubleOnly(const std::string& name, std::string input, std::string rate_of)
      : Block(name) {
    StateSpec s;
    s.name = name + ".y";
    DeclareState(s);
    StateSpec z;
    z.name = name + ".z";
    z.kind = StateKind::kAlgebraic;
    DeclareState(z);
    DeclareRef(std::move(input));
    DeclareRef(std::move(rate_of), RefKind::kDerivative);
  }
  std::string type_name() const override { return "LagDoubleOnly"; }

 protected:
  void DoCalcResidual(const EvalContext&, const LocalView<double>& in, double* r) const override {
    r[0] = 0.5 * in.xdot(0) - (std::sin(in.ref(0)) - in.x(0) * in.x(1));
    r[1] = in.x(1) - 3.0 * in.ref(1) - in.x(0) * in.x(0);
  }
};

std::unique_ptr<Aircraft> MakeToy() {
  auto ac = std::make_unique<Aircraft>();
  ac->AddInput({"u1", "-", 0.3, "input"});
  ac->Add(std::make_unique<Lag>("lag", "u1", 0.5));
  ac->Add(std::make_unique<LagDoubleOnly>("dbl", "lag.y", "lag.y"));
  ac->Finalize();
  return ac;
}

TEST(Aircraft, LayoutFollowsDeclarationOrder) {
  auto ac = MakeToy();
  // lag owns 1 state, dbl owns 2: offsets 0 and 1, three states in all.
  EXPECT_EQ(ac->num_states(), 3);
  EXPECT_EQ(ac->state_offset(1), 1);
  EXPECT_EQ(ac->StateIndex("dbl.z"), 2);
  EXPECT_FALSE(ac->is_differential(2));
  EXPECT_EQ(ac->ParamIndex("lag.k"), 0);
  EXPECT_EQ(ac->OutputIndex("lag.ydot"), 0);
  EXPECT_NE(ac->Describe().find("d/dt lag.y"), std::string::npos);
}

TEST(Aircraft, ResidualAgainstHandValues) {
  auto ac = MakeToy();
  colibri::OperatingPoint op = ac->DefaultOperatingPoint();
  op.x << 0.2, 0.7, -0.4;
  op.xdot << 1.5, -0.3, 9.0;  // ẋ of the algebraic state must not matter
  op.u << 0.3;
  const Eigen::VectorXd f = ac->Residual(op);
  // Hand values: lag row 0.5·1.5 − (2·0.3 − 0.2) = 0.35;
  // dbl rows 0.5·(−0.3) − (sin 0.2 − 0.7·(−0.4)) and −0.4 − 3·1.5 − 0.7².
  EXPECT_NEAR(f[0], 0.35, 1e-15);
  EXPECT_NEAR(f[1], -0.15 - (std::sin(0.2) + 0.28), 1e-15);
  EXPECT_NEAR(f[2], -0.4 - 4.5 - 0.49, 1e-15);
}

TEST(Aircraft, JacobiansExactAndFiniteDifferenceFallback) {
  auto ac = MakeToy();
  colibri::OperatingPoint op = ac->DefaultOperatingPoint();
  op.x << 0.2, 0.7, -0.4;
  op.xdot << 1.5, -0.3, 0.0;
  op.u << 0.3;
  const colibri::SystemJacobians j = ac->Jacobians(op);
  // lag (Jet, exact): ∂/∂ẏ = τ = 0.5, ∂/∂y = 1, ∂/∂u = −k = −2, ∂/∂k = −u = −0.3.
  EXPECT_DOUBLE_EQ(j.dxdot(0, 0), 0.5);
  EXPECT_DOUBLE_EQ(j.dx(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(j.du(0, 0), -2.0);
  EXPECT_DOUBLE_EQ(j.dp(0, 0), -0.3);
  // dbl (central differences, step 1e-6): truncation error O(h²·f''') ≈ 1e-12,
  // rounding ≈ 1e-16/1e-6 = 1e-10; hence 1e-8.
  EXPECT_NEAR(j.dx(1, 0), -std::cos(0.2), 1e-8);     // ∂r0/∂(lag.y)
  EXPECT_NEAR(j.dx(1, 1), -0.4, 1e-8);               // ∂r0/∂y = z
  EXPECT_NEAR(j.dx(1, 2), 0.7, 1e-8);                // ∂r0/∂z = y
  EXPECT_NEAR(j.dxdot(1, 1), 0.5, 1e-8);
  EXPECT_NEAR(j.dxdot(2, 0), -3.0, 1e-8);            // derivative reference
  EXPECT_EQ(j.dxdot(2, 2), 0.0);                     // algebraic: no ẋ column
  EXPECT_NEAR(j.dx(2, 1), -1.4, 1e-8);
}

TEST(Aircraft, FinalizeErrorsNameTheCulprit) {
  {
    Aircraft ac;
    ac.Add(std::make_unique<Lag>("lag", "nowhere", 0.5));
    COLIBRI_EXPECT_THROW_WITH(ac.Finalize(), colibri::ConfigError, "block 'lag'", "'nowhere'",
                              "no block, input or parameter");
  }
  {
    Aircraft ac;
    ac.AddInput({"u1", "-", 0.0, ""});
    ac.Add(std::make_unique<Lag>("lag", "u1", 0.5));
    COLIBRI_EXPECT_THROW_WITH(ac.Add(std::make_unique<Lag>("lag", "u1", 0.5)),
                              colibri::ConfigError, "two blocks are named 'lag'");
  }
  {
    // An input and a state with the same name collide in the shared name space.
    Aircraft ac;
    ac.AddInput({"lag.y", "-", 0.0, ""});
    ac.Add(std::make_unique<Lag>("lag", "lag.y", 0.5));
    COLIBRI_EXPECT_THROW_WITH(ac.Finalize(), colibri::ConfigError, "'lag.y'", "declared twice");
  }
  {
    // The derivative of an algebraic state does not exist.
    Aircraft ac;
    ac.AddInput({"u1", "-", 0.0, ""});
    ac.Add(std::make_unique<Lag>("lag", "u1", 0.5));
    ac.Add(std::make_unique<LagDoubleOnly>("a", "u1", "lag.y"));
    ac.Add(std::make_unique<LagDoubleOnly>("b", "u1", "a.z"));
    COLIBRI_EXPECT_THROW_WITH(ac.Finalize(), colibri::ConfigError, "block 'b'",
                              "derivative of 'a.z'", "algebraic");
  }
  {
    Aircraft ac;
    COLIBRI_EXPECT_THROW_WITH(ac.Finalize(), colibri::ConfigError, "no states");
    COLIBRI_EXPECT_THROW_WITH(ac.DefaultStates(), colibri::ConfigError, "before Finalize");
  }
  auto ac = MakeToy();
  COLIBRI_EXPECT_THROW_WITH(ac->StateIndex("lag.q"), colibri::ConfigError, "no state named",
                            "lag.y");
}

TEST(Aircraft, NonFiniteResidualIsReportedWithBlockAndState) {
  auto ac = MakeToy();
  colibri::OperatingPoint op = ac->DefaultOperatingPoint();
  op.x[0] = std::numeric_limits<double>::quiet_NaN();
  COLIBRI_EXPECT_THROW_WITH(ac->Residual(op), colibri::ModelError, "'lag.y'", "block 'lag'",
                            "not finite");
}

// The quadrotor's Jacobian from Jets against central differences of the whole
// residual, at a generic (untrimmed) state with every coupling active.
TEST(Aircraft, QuadrotorJacobianMatchesFiniteDifferences) {
  auto ac = quadrotor::Build();
  colibri::OperatingPoint op = ac->DefaultOperatingPoint();
  for (int i = 0; i < ac->num_states(); ++i) {
    op.x[i] += 0.01 * ac->state(i).scale * std::sin(1.0 + i);
    op.xdot[i] = 0.1 * std::cos(2.0 + i);
  }
  op.u << 0.02, -0.03, 0.05, 0.01;
  const colibri::SystemJacobians j = ac->Jacobians(op);
  const int n = ac->num_states();
  Eigen::MatrixXd fx(n, n), fxd(n, n);
  for (int c = 0; c < n; ++c) {
    for (int which = 0; which < 2; ++which) {
      Eigen::VectorXd& v = which == 0 ? op.x : op.xdot;
      const double v0 = v[c], h = 1e-6 * std::max(1.0, std::abs(v0));
      v[c] = v0 + h;
      const Eigen::VectorXd fp = ac->Residual(op);
      v[c] = v0 - h;
      const Eigen::VectorXd fm = ac->Residual(op);
      v[c] = v0;
      (which == 0 ? fx : fxd).col(c) = (fp - fm) / (2 * h);
    }
  }
  // Entries are O(1e3) at most (rotor loads in N against rad/s); central
  // differences with h = 1e-6 carry errors of ~1e-10 relative to the function
  // scale ~1e2 / 1e-6 → allow 1e-5 relative to the largest entry of each matrix.
  EXPECT_LT((j.dx - fx).cwiseAbs().maxCoeff(), 1e-5 * fx.cwiseAbs().maxCoeff());
  for (int c = 0; c < n; ++c)
    if (!ac->is_differential(c)) fxd.col(c).setZero();  // not a Jet column by design
  EXPECT_LT((j.dxdot - fxd).cwiseAbs().maxCoeff(), 1e-5 * std::max(1.0, fxd.cwiseAbs().maxCoeff()));
}

// SPEC §2.2: the evaluation of F must not allocate memory. Counted with a
// replaced global operator new around repeated residual (and Jacobian)
// evaluations of the quadrotor, once its workspace exists.
TEST(Aircraft, ResidualAndJacobianDoNotAllocate) {
  auto ac = quadrotor::Build(quadrotor::Options{});
  colibri::OperatingPoint op = ac->DefaultOperatingPoint();
  colibri::Workspace ws = ac->MakeWorkspace();
  Eigen::VectorXd f(ac->num_states());
  colibri::SystemJacobians jac;
  const EvalContext ctx = ac->Context(0.0);
  ac->Jacobians(ctx, op.xdot.data(), op.x.data(), op.u.data(), op.p.data(), &jac, ws);  // sizes
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 10; ++k) {
    ac->Residual(ctx, op.xdot.data(), op.x.data(), op.u.data(), op.p.data(), f.data(), ws);
    ac->Jacobians(ctx, op.xdot.data(), op.x.data(), op.u.data(), op.p.data(), &jac, ws);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  // The counter itself works: a vector allocates.
  g_counting = true;
  { std::vector<double> v(10); (void)v; }
  g_counting = false;
  EXPECT_GT(g_allocations.load(), 0);
}

// A block used alone through the harness (no aircraft).
TEST(BlockHarness, EvaluatesABlockAlone) {
  Lag lag("lag", "u1", 0.5);
  colibri::testing::BlockHarness h(lag);
  h.SetState("lag.y", 0.25);
  h.SetStateDot("lag.y", 1.0);
  h.SetRef("u1", 0.5);
  // 0.5·1 − (2·0.5 − 0.25) = −0.25.
  EXPECT_DOUBLE_EQ(h.Residual()[0], -0.25);
  EXPECT_DOUBLE_EQ(h.Output("lag.ydot"), 1.0);
  const Eigen::MatrixXd je = h.Jacobian(), jf = h.FiniteDifferenceJacobian();
  EXPECT_LT((je - jf).cwiseAbs().maxCoeff(), 1e-9);  // linear in z except k·u: FD exact to rounding
}

}  // namespace
