// Verification of BladeElementRotor: rotating flap frequency in vacuum, hover
// coning, the 90° phase lag of cyclic flapping, agreement with DiskRotor in
// hover and forward flight, exact Jacobian vs finite differences, the cw/ccw
// mirror, time marching through colibri::Simulate, and configuration errors.
//
// Notation: r radius / R, ψ azimuth, γ = ρ a c R⁴ / I_β (Lock number),
// ν_β the rotating flap frequency / Ω, θ = θ0 + θ_tw r + θ1c cos ψ + θ1s sin ψ.
//
// Most tests march the rotor alone with a fourth-order Runge–Kutta scheme on
// its explicit form (the flap row has a unit coefficient on β̈ and the induced
// inflow is solved by Newton at every evaluation), in steps of 2° of azimuth:
// the RK4 error per revolution is ~ (ν h)^4 ~ 1e-6 relative, below every
// tolerance used here.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "colibri/aero/airfoil.hpp"
#include "colibri/components/blade_element_rotor.hpp"
#include "colibri/components/disk_rotor.hpp"
#include "colibri/components/rigid_body.hpp"
#include "colibri/core/aircraft.hpp"
#include "colibri/core/errors.hpp"
#include "colibri/description/aircraft_description.hpp"
#include "colibri/solvers/simulate.hpp"
#include "colibri/testing/block_harness.hpp"
#include "support/matchers.hpp"

namespace {

using colibri::AirfoilModel;
using colibri::BladeElementRotor;
using colibri::BladeElementRotorConfig;
using colibri::ConfigError;
using colibri::DiskRotor;
using colibri::DiskRotorConfig;
using colibri::Environment;
using colibri::FlapModel;
using colibri::ModelError;
using colibri::RotationSense;
using colibri::SpeedSource;
using colibri::TipLossModel;
using colibri::testing::BlockHarness;

constexpr double kRho = 1.225;
constexpr double kOmega = 40.0;  // rad/s, ΩR = 200 m/s

// Generic four-bladed helicopter rotor (as DiskRotor's tests): R = 5 m,
// c = 0.3 m, σ = 4·0.3/(5π) = 0.0764, uniform 20 kg blades:
// I_β = 20·5²/3 = 166.7 kg m², γ = 1.225·5.73·0.3·625/166.7 = 7.90.
BladeElementRotorConfig Helicopter() {
  BladeElementRotorConfig c;
  c.name = "rotor";
  c.speed = SpeedSource::Constant(kOmega);
  c.num_blades = 4;
  c.radius = 5.0;
  c.chord = 0.3;
  c.twist = -0.10;
  c.theta0 = 0.15;
  c.lift_slope = 5.73;
  c.drag0 = 0.01;
  c.small_angle = true;
  c.flap = FlapModel::kHinged;
  c.blade_mass = 20.0;
  c.radial_points = 12;
  c.body_accelerations = false;
  return c;
}

// The closed forms below (flap frequency, coning, harmonic balance, the disk
// rotor) have no gravity: the blades' weight, which the rotor owns (their mass
// is not in a rigid body), is switched off here and tested on its own
// (BladeInertia.* below).
Environment Air(double rho = kRho) {
  Environment e;
  e.fixed_density = rho;
  e.gravity = 0.0;
  return e;
}

double Lock(const BladeElementRotor& r, double rho) {
  const auto& c = r.config();
  return rho * c.lift_slope * c.chord * std::pow(c.radius, 4) / r.flap_inertia();
}

// The rotor alone, marched in time on its explicit form.
class Marcher {
 public:
  Marcher(const BladeElementRotor& rotor, Environment env) : rotor_(rotor), h_(rotor, env) {
    for (const char* s : {"u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "z"})
      h_.SetRef(std::string("body.") + s, 0.0);
  }
  BlockHarness& harness() { return h_; }
  int ns() const { return rotor_.num_states(); }
  int nb() const { return rotor_.config().num_blades; }
  bool hinged() const { return rotor_.config().flap == FlapModel::kHinged; }
  int nd() const { return 1 + (hinged() ? 2 * nb() : 0); }  // differential states

  // Solves the momentum row for λ_i (Newton, exact Jacobian) and sets the load
  // states from their explicit rows, at the current x and ẋ.
  void SolveAlgebraic() {
    std::vector<double>& z = h_.local();
    const int il = rotor_.lambda_index();
    // Newton with a central-difference slope (the row is smooth in λ_i); stop
    // at rounding level of the row (C_T ~ 1e-3 in air, ~1e-12 in vacuum).
    for (int it = 0; it < 30; ++it) {
      const double lam = z[ns() + il];
      const double r0 = h_.Residual()[il];
      if (std::abs(r0) < 1e-15) break;
      const double d = 1e-7;
      z[ns() + il] = lam + d;
      const double rp = h_.Residual()[il];
      z[ns() + il] = lam - d;
      const double rm = h_.Residual()[il];
      const double dx = -r0 / ((rp - rm) / (2.0 * d));
      z[ns() + il] = lam + dx;
      if (std::abs(dx) < 1e-14) break;
    }
    const Eigen::VectorXd r = h_.Residual();
    for (int i = il + 1; i < ns(); ++i) z[ns() + i] -= r[i];
  }
  // Time derivative of the differential states y = (ψ, β_1, β̇_1, ...).
  Eigen::VectorXd Deriv(const Eigen::VectorXd& y) {
    std::vector<double>& z = h_.local();
    for (int i = 0; i < nd(); ++i) z[ns() + i] = y[i], z[i] = 0.0;
    SolveAlgebraic();
    // Rows are ẋ − f (ψ, β) and β̈ + g (β_dot): with ẋ = 0 the derivative is −r.
    const Eigen::VectorXd r = h_.Residual();
    return -r.head(nd());
  }
  Eigen::VectorXd State() const {
    Eigen::VectorXd y(nd());
    for (int i = 0; i < nd(); ++i) y[i] = const_cast<Marcher*>(this)->h_.local()[ns() + i];
    return y;
  }
  void SetState(const Eigen::VectorXd& y) {
    for (int i = 0; i < nd(); ++i) h_.local()[ns() + i] = y[i];
  }
  // One RK4 step of dt; leaves the harness at the new state, derivatives set.
  void Step(double dt) {
    const Eigen::VectorXd y = State();
    const Eigen::VectorXd k1 = Deriv(y);
    const Eigen::VectorXd k2 = Deriv(y + 0.5 * dt * k1);
    const Eigen::VectorXd k3 = Deriv(y + 0.5 * dt * k2);
    const Eigen::VectorXd k4 = Deriv(y + dt * k3);
    const Eigen::VectorXd y1 = y + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    const Eigen::VectorXd d = Deriv(y1);
    for (int i = 0; i < nd(); ++i) h_.local()[i] = d[i];
  }

 private:
  const BladeElementRotor& rotor_;
  BlockHarness h_;
};

// Newton on the blade-state and λ_i rows for a steady hover with identical
// blades (β̇ = β̈ = 0): unknowns β_1..β_Nb and λ_i, rows the flap rows and the
// momentum row.
void SolveSteadyHover(Marcher& m, const BladeElementRotor& rotor) {
  BlockHarness& h = m.harness();
  std::vector<double>& z = h.local();
  const int ns = rotor.num_states();
  std::vector<int> unk, rows;
  if (m.hinged())
    for (int k = 0; k < m.nb(); ++k) unk.push_back(rotor.beta_index(k)), rows.push_back(rotor.beta_index(k) + 1);
  unk.push_back(rotor.lambda_index());
  rows.push_back(rotor.lambda_index());
  const int n = static_cast<int>(unk.size());
  for (int it = 0; it < 50; ++it) {
    const Eigen::VectorXd r = h.Residual();
    const Eigen::MatrixXd j = h.Jacobian();
    Eigen::MatrixXd a(n, n);
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) {
      b[i] = r[rows[i]];
      for (int k = 0; k < n; ++k) a(i, k) = j(rows[i], ns + unk[k]);
    }
    const Eigen::VectorXd dx = -a.partialPivLu().solve(b);
    for (int k = 0; k < n; ++k) z[ns + unk[k]] += dx[k];
    if (dx.lpNorm<Eigen::Infinity>() < 1e-15) break;
  }
  m.SolveAlgebraic();
}

// ---- 1. rotating flap frequency in vacuum ---------------------------------------

// Measures ν_β from the zero crossings of blade 1's free response in vacuum.
double VacuumFlapFrequency(double e, double k_over_i_omega2) {
  BladeElementRotorConfig c = Helicopter();
  c.hinge_offset = e;
  c.root_cutout = e;
  c.theta0 = 0.0;
  c.twist = 0.0;
  const double len = (1.0 - e) * c.radius;
  c.flap_stiffness = k_over_i_omega2 * (c.blade_mass * len * len / 3.0) * kOmega * kOmega;
  const BladeElementRotor rotor(c);
  // Environment refuses density 0 (fixed_density = 0 selects the ISA): 1e-9
  // kg/m³ gives γ ~ 6e-9, an aerodynamic damping ratio γ/16 ~ 4e-10, which
  // shifts ν by ~1e-19: vacuum for this test.
  Marcher m(rotor, Air(1e-9));
  Eigen::VectorXd y = m.State();
  y.setZero();
  y[1] = 0.002;  // β_1 = 0.002 rad from rest, the others at zero
  m.SetState(y);
  const double dt = (2.0 * M_PI / 180.0) / kOmega;
  std::vector<double> crossings;
  double t = 0.0, prev = y[1];
  while (crossings.size() < 9 && t < 20.0) {
    m.Step(dt);
    t += dt;
    const double b = m.State()[1];
    if ((prev < 0.0) != (b < 0.0)) crossings.push_back(t - dt * b / (b - prev));
    prev = b;
  }
  EXPECT_EQ(crossings.size(), 9u);
  // Zero crossings are half a period apart: 8 half periods.
  const double period = (crossings.back() - crossings.front()) / 4.0;
  return 2.0 * M_PI / period / kOmega;
}

TEST(BladeElementRotor, VacuumFlapFrequencyMatchesClosedForm) {
  // ν_β² = 1 + 3e/(2(1−e)) + K_β/(I_β Ω²) for a uniform blade (Padfield,
  // Helicopter Flight Dynamics, eq. 3.9). The model keeps sin β cos β: for
  // e = K = 0 that is a pendulum in 2β, whose frequency falls by (2A)²/16 = A²/4
  // = 1e-6 at the amplitude A = 0.002 rad used; zero-crossing interpolation
  // with 2° steps and RK4 err by < 1e-7. Tolerance 1e-5 relative.
  const struct { double e, k; } cases[] = {{0.0, 0.0}, {0.05, 0.0}, {0.04, 0.1}, {0.1, 0.3}};
  for (const auto& cs : cases) {
    const double nu2 = 1.0 + 1.5 * cs.e / (1.0 - cs.e) + cs.k;
    const double nu = VacuumFlapFrequency(cs.e, cs.k);
    EXPECT_NEAR(nu, std::sqrt(nu2), 1e-5 * std::sqrt(nu2)) << "e=" << cs.e << " K=" << cs.k;
  }
}

// ---- 2. hover coning -------------------------------------------------------------

TEST(BladeElementRotor, HoverConingMatchesClosedForm) {
  // e = 0, K = 0, uniform blade, linear airfoil, small-angle, no tip loss, no
  // cutout. In hover U_T = ΩRr cos β and U_P = v_i cos β, so every aerodynamic
  // term carries cos²β and the flap equation Ω² I_β sin β cos β = M_a gives
  //     tan β0 = γ (θ0/8 + θ_tw/10 − λ/6)     (Johnson, Helicopter Theory, eq. 5.43
  // with the cos²β kept), with λ the model's own inflow; the 12-point Gauss
  // rule integrates the cubic exactly: rounding only (1e-12).
  const BladeElementRotorConfig c = Helicopter();
  const BladeElementRotor rotor(c);
  Marcher m(rotor, Air());
  SolveSteadyHover(m, rotor);
  BlockHarness& h = m.harness();
  const double lambda = h.State("rotor.lambda_i");
  const double beta = h.State("rotor.beta_1");
  const double gamma = Lock(rotor, kRho);
  const double rhs = gamma * (c.theta0 / 8.0 + c.twist / 10.0 - lambda / 6.0);
  EXPECT_NEAR(std::tan(beta), rhs, 1e-12);
  // The textbook small-angle β0 (same expression, no tan) differs by β³/3 ~ 3e-5.
  EXPECT_NEAR(beta, rhs, 1e-4);
  // Every blade cones the same (hover is axisymmetric).
  for (int k = 2; k <= 4; ++k)
    EXPECT_NEAR(h.State("rotor.beta_" + std::to_string(k)), beta, 1e-12);
  // The inflow is momentum: λ_i = √(C_T/2) with the blade-element thrust
  // C_T = (σa/2)(θ0/3 + θ_tw/4 − λ/2) cos³β (Johnson, Helicopter Theory, §2.4,
  // with the cos²β of the velocities and the cos β of the tilted blade normal
  // n̂·ẑ kept): rounding.
  const double sigma = rotor.solidity();
  const double ct = 0.5 * sigma * c.lift_slope * (c.theta0 / 3.0 + c.twist / 4.0 - lambda / 2.0) *
                    std::pow(std::cos(beta), 3);
  // The momentum row's √(λ² + 1e-12) shifts λ by 0.5e-12/λ² relative = 5e-10 ×
  // 0.032 = 1.6e-11: tolerance 3e-11.
  EXPECT_NEAR(lambda, std::sqrt(ct / 2.0), 3e-11);
  EXPECT_NEAR(h.Output("rotor.ct"), ct, 1e-12);
  // Thrust along the shaft is C_T ρπR²(ΩR)² (the thrust state, set from its row).
  EXPECT_NEAR(h.State("rotor.thrust"), ct * kRho * M_PI * 25.0 * 200.0 * 200.0, 1e-7);
  // Multiblade coning output = β (rounding).
  EXPECT_NEAR(h.Output("rotor.beta0"), beta, 1e-14);
}

// ---- 3. 90° phase lag of cyclic flapping -----------------------------------------

// Steady 1/rev response of blade 1 to θ1s in hover, by Fourier over one
// revolution after the transient has decayed; returns (β1c, β1s).
Eigen::Vector2d CyclicResponse(double nu2_minus_1, double theta1s, double* gamma,
                               Eigen::Vector2d* hub_moment = nullptr, double* stiffness = nullptr,
                               double* torque = nullptr) {
  BladeElementRotorConfig c = Helicopter();
  c.theta0 = 0.0;
  c.twist = 0.0;
  c.theta1s = theta1s;
  c.flap_stiffness = nu2_minus_1 * (c.blade_mass * 25.0 / 3.0) * kOmega * kOmega;
  const BladeElementRotor rotor(c);
  *gamma = Lock(rotor, kRho);
  if (stiffness) *stiffness = c.flap_stiffness;
  Marcher m(rotor, Air());
  const int steps = 180;  // per revolution: 2°
  const double dt = 2.0 * M_PI / kOmega / steps;
  // The flap transient decays as exp(−(γ/16) Ω t): by e^{−0.49·2π} = 0.045 per
  // revolution; 12 revolutions leave 1e-16 of the initial error.
  for (int i = 0; i < 12 * steps; ++i) m.Step(dt);
  Eigen::Vector2d b(0, 0);
  if (hub_moment) hub_moment->setZero();
  if (torque) *torque = 0.0;
  for (int i = 0; i < steps; ++i) {
    m.Step(dt);
    const Eigen::VectorXd y = m.State();
    if (hub_moment) {
      m.SolveAlgebraic();  // loads at the new state (ẋ from the step)
      *hub_moment += Eigen::Vector2d(m.harness().State("rotor.Mx"), m.harness().State("rotor.My")) / steps;
      if (torque) *torque += m.harness().State("rotor.torque") / steps;
    }
    // Trapezoidal rule on a periodic sample: exact for harmonics below 180.
    b[0] += 2.0 / steps * y[1] * std::cos(y[0]);
    b[1] += 2.0 / steps * y[1] * std::sin(y[0]);
  }
  return b;
}

TEST(BladeElementRotor, CyclicFlappingLagsNinetyDegreesNearResonance) {
  // Linear hover flap equation (Johnson, Helicopter Theory, §5.5; Padfield
  // eq. 3.16) with θ0 = 0 (λ ≈ 0, no coning):
  //   β** + (γ/8) β* + ν² β = (γ/8) θ1s sin ψ
  // gives (ν² − 1) β1c + (γ/8) β1s = 0, (ν² − 1) β1s − (γ/8) β1c = (γ/8) θ1s:
  // the response lags the pitch by Δ = atan2(γ/8, ν² − 1), 90° at ν = 1.
  // Neglected by the closed form: terms of second order in β ~ θ1s = 0.01 rad
  // (cos²β factors, β̇ s in U_P ... relative 1e-4) and the small thrust and
  // inflow of the cyclic alone (C_T ~ σaθ1s²-level, λ ~ 3e-3 enters as
  // λ θ-products ~ 1e-4 relative). Tolerances: 2e-3 rad on the lag, 2e-3 relative on
  // the amplitude.
  const double theta1s = 0.01;
  for (double dnu2 : {0.0, 0.05}) {
    double gamma = 0.0;
    const Eigen::Vector2d b = CyclicResponse(dnu2, theta1s, &gamma);
    const double g8 = gamma / 8.0;
    const double lag = std::atan2(-b[0], b[1]);  // β = B sin(ψ − Δ)
    EXPECT_NEAR(lag, std::atan2(g8, dnu2), 2e-3) << "nu^2 - 1 = " << dnu2;
    const double amp = g8 * theta1s / std::hypot(dnu2, g8);
    EXPECT_NEAR(std::hypot(b[0], b[1]), amp, 2e-3 * amp);
  }
}

TEST(BladeElementRotor, HubMomentOfAHingelessRotorIsTheSpringMomentOfTheTilt) {
  // e = 0, K_β > 0: once the flap rows hold, the flap-axis moment a blade
  // transmits is K_β β (header comment), so the spring gives a revolution-mean
  // hub moment (Nb/2) K_β (β1s, −β1c) in H (Johnson, Helicopter Theory, §9.3:
  // the hub moment of a hingeless rotor with an equivalent spring). The blade
  // torque Q_b = Q_A/Nb acts about the flapped lag axis n̂, whose in-plane part
  // −sin β ê_r adds Σ Q_b β_k ê_r,k = (Nb/2) Q_b (β1c, β1s) (the profile drag
  // acting above the hub plane): with θ0 = 0 that is the profile torque
  // Q_b = ½ρcδ0(ΩR)²R²/4 = 459 N m, 3 % of the spring's 266 N m, so it is kept.
  // Level ccw rotor at the CG: body Mx = −M_H,x, My = M_H,y. Left out: the
  // 2/rev torque ripple times β (~26 N m × 0.01 × 2 = 0.5 N m) and third-order
  // terms: 3e-3 of the moment (0.8 N m).
  double gamma = 0.0, k = 0.0, q = 0.0;
  Eigen::Vector2d hub;
  const Eigen::Vector2d b = CyclicResponse(0.05, 0.01, &gamma, &hub, &k, &q);
  const double qb = q / 4.0;
  const Eigen::Vector2d m_h(2.0 * (k * b[1] + qb * b[0]), 2.0 * (-k * b[0] + qb * b[1]));
  const Eigen::Vector2d expect(-m_h[0], m_h[1]);
  // ½ρcδ0(ΩR)²R²/4 = ½·1.225·0.3·0.01·200²·25/4 = 459.375 N m; the flapping's
  // induced share nearly vanishes at ν ≈ 1 (the flapping cancels the cyclic
  // angle of attack) and cos²β ~ 1 − 1e-4: 0.1 N m.
  EXPECT_NEAR(qb, 459.375, 0.1);
  EXPECT_NEAR(hub[0], expect[0], 3e-3 * expect.norm());
  EXPECT_NEAR(hub[1], expect[1], 3e-3 * expect.norm());
}

// ---- 4. agreement with DiskRotor ----------------------------------------------------

DiskRotorConfig MatchingDisk(const BladeElementRotorConfig& b) {
  DiskRotorConfig d;
  d.name = "disk";
  d.speed = b.speed;
  d.num_blades = b.num_blades;
  d.radius = b.radius;
  d.chord = b.chord;
  d.twist = b.twist;
  d.theta0 = b.theta0;
  d.theta1c = b.theta1c;
  d.theta1s = b.theta1s;
  d.lift_slope = b.lift_slope;
  d.drag0 = b.drag0;
  d.small_angle = b.small_angle;
  d.root_cutout = b.root_cutout;
  d.radial_points = b.radial_points;
  d.azimuth_points = 24;
  d.body_accelerations = false;
  d.flap = b.flap;
  d.flap_inertia = b.blade_mass * b.radius * b.radius / 3.0;
  // The disk rotor's rotor_inertia includes its blades (N_b I_β); the BE
  // rotor's has its own value (its gyroscopic term is compared separately).
  d.rotor_inertia = std::max(b.rotor_inertia, d.num_blades * d.flap_inertia);
  d.flap_stiffness = b.flap_stiffness;
  d.precone = b.precone;
  return d;
}

// Solves the disk rotor's implicit rows (λ_i and, hinged, β0 β1c β1s) and sets its loads.
void SolveDisk(BlockHarness& h, const DiskRotor& d) {
  const int ns = d.num_states();
  const int k = d.config().flap == FlapModel::kHinged ? 4 : 1;
  std::vector<double>& z = h.local();
  for (int it = 0; it < 50; ++it) {
    const Eigen::VectorXd r = h.Residual();
    const Eigen::MatrixXd j = h.Jacobian();
    const Eigen::VectorXd dx = -j.block(0, ns, k, k).partialPivLu().solve(r.head(k));
    for (int i = 0; i < k; ++i) z[ns + i] += dx[i];
    if (dx.lpNorm<Eigen::Infinity>() < 1e-15) break;
  }
  const Eigen::VectorXd r = h.Residual();
  for (int i = k; i < ns; ++i) z[ns + i] -= r[i];
}

void SetBody(BlockHarness& h, double u, double w) {
  for (const char* s : {"u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "z"})
    h.SetRef(std::string("body.") + s, 0.0);
  h.SetRef("body.u", u);
  h.SetRef("body.w", w);
}

TEST(BladeElementRotor, AgreesWithDiskRotorInHover) {
  // Same geometry, linear small-angle airfoil, uniform inflow. Hover is
  // axisymmetric, so the disk's azimuthal mean equals every blade's load and
  // both models solve the same equations: agreement to rounding (1e-12 relative).
  for (FlapModel flap : {FlapModel::kRigid, FlapModel::kHinged}) {
    BladeElementRotorConfig bc = Helicopter();
    bc.flap = flap;
    bc.flap_stiffness = flap == FlapModel::kHinged ? 2.0e4 : 0.0;
    const BladeElementRotor be(bc);
    const DiskRotor disk(MatchingDisk(bc));
    Marcher m(be, Air());
    SolveSteadyHover(m, be);
    BlockHarness hd(disk, Air());
    SetBody(hd, 0.0, 0.0);
    SolveDisk(hd, disk);
    BlockHarness& hb = m.harness();
    const double t = hd.State("disk.thrust"), q = hd.State("disk.torque");
    EXPECT_NEAR(hb.State("rotor.thrust"), t, 1e-12 * t);
    EXPECT_NEAR(hb.State("rotor.torque"), q, 1e-12 * q);
    EXPECT_NEAR(hb.State("rotor.lambda_i"), hd.State("disk.lambda_i"), 1e-14);
    EXPECT_NEAR(hb.State("rotor.Fz"), hd.State("disk.Fz"), 1e-12 * t);
    EXPECT_NEAR(hb.State("rotor.Mz"), hd.State("disk.Mz"), 1e-12 * q);
    if (flap == FlapModel::kHinged) {
      EXPECT_NEAR(hb.State("rotor.beta_1"), hd.State("disk.beta0"), 1e-13);
    }
    EXPECT_NEAR(hb.Output("rotor.ct_over_sigma"), hd.Output("disk.ct_over_sigma"), 1e-13);
  }
}

TEST(BladeElementRotor, AgreesWithDiskRotorInForwardFlightOverARevolution) {
  // μ = 0.15, rigid blades. With the inflow λ_i held at the disk's value, the
  // revolution mean of the blade-element loads is the disk's azimuthal mean:
  // 4 blades at 36 azimuths sample ψ at 144 points, the disk at 24; the loads
  // are trigonometric polynomials of degree ≤ 3 in ψ (small-angle forms), which
  // both rules integrate exactly: rounding (1e-10 relative).
  BladeElementRotorConfig bc = Helicopter();
  bc.flap = FlapModel::kRigid;
  bc.theta1s = -0.05;
  bc.theta1c = 0.02;
  // Root cutout 0.2 ≥ μ: no station in reverse flow, where the loads have a
  // kink in ψ and are no longer trigonometric polynomials.
  bc.root_cutout = 0.2;
  const BladeElementRotor be(bc);
  const DiskRotor disk(MatchingDisk(bc));
  BlockHarness hd(disk, Air());
  SetBody(hd, 30.0, 2.0);
  SolveDisk(hd, disk);
  BlockHarness hb(be, Air());
  SetBody(hb, 30.0, 2.0);
  const int ns = be.num_states();
  const int n_psi = 36;
  auto mean_loads = [&](bool solve_inflow) {
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(ns);
    for (int i = 0; i < n_psi; ++i) {
      hb.SetState("rotor.psi", 2.0 * M_PI * i / n_psi / bc.num_blades);
      hb.SetState("rotor.lambda_i", hd.State("disk.lambda_i"));
      std::vector<double>& z = hb.local();
      if (solve_inflow) {
        for (int it = 0; it < 30; ++it) {
          const Eigen::VectorXd r = hb.Residual();
          const Eigen::MatrixXd j = hb.Jacobian();
          z[ns + be.lambda_index()] -= r[be.lambda_index()] / j(be.lambda_index(), ns + be.lambda_index());
        }
      }
      const Eigen::VectorXd r = hb.Residual();
      for (int k = be.thrust_index(); k < ns; ++k) z[ns + k] -= r[k];
      for (int k = 0; k < ns; ++k) mean[k] += z[ns + k] / n_psi;
    }
    return mean;
  };
  // Blades repeat every 2π/Nb, so ψ ∈ [0, 2π/Nb) covers the revolution.
  const Eigen::VectorXd fixed = mean_loads(false);
  const char* loads[] = {"thrust", "torque", "Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  const double t = hd.State("disk.thrust");
  const double q = hd.State("disk.torque");
  for (const char* l : loads) {
    const double ref = std::string(l)[0] == 'M' || std::string(l) == "torque" ? q : t;
    EXPECT_NEAR(fixed[hb.StateIndex(std::string("rotor.") + l)],
                hd.State(std::string("disk.") + l), 1e-10 * ref)
        << l;
  }
  // With its own instantaneous inflow, the blade-element rotor's λ_i follows
  // the 4/rev thrust ripple δ; the mean loads then differ at second order in δ
  // (the first order averages out). Four blades at μ = 0.15 ripple by well under
  // 1 % (measured agreement ~1e-6): tolerance 1e-4 relative, i.e. δ up to 1 %.
  const Eigen::VectorXd own = mean_loads(true);
  EXPECT_NEAR(own[be.thrust_index()], t, 1e-4 * t);
  EXPECT_NEAR(own[be.torque_index()], q, 1e-4 * q);
  EXPECT_NEAR(own[be.lambda_index()], hd.State("disk.lambda_i"), 1e-4 * hd.State("disk.lambda_i"));
}

TEST(BladeElementRotor, HingedRotorInForwardFlightFlapsLikeTheDiskHarmonicBalance) {
  // μ = 0.15, central hinge with a spring (ν² = 1.05), small-angle linear
  // airfoil. The blade-element rotor is marched to its periodic response (12
  // revolutions: the transient decays by 0.045 per revolution, see the phase
  // test) and blade 1's first harmonics over the next revolution are compared
  // with DiskRotor's quasi-steady harmonic balance of the same flap equation.
  // The disk keeps only the first harmonic of β and a constant λ_i; the blade
  // rotor has all harmonics and the instantaneous λ_i. Their difference is of
  // order μ² ~ 2 % of the flapping (Johnson, Helicopter Theory, §5.7: the
  // second harmonics are O(μ²) of the first). Tolerances: 2 % of |β1| on β1c,
  // β1s (measured 0.2 % and 0.5 %); the coning and the mean loads feel the
  // higher harmonics only through products with β1, 0.5 % (measured ≤ 1.2e-4).
  BladeElementRotorConfig bc = Helicopter();
  bc.flap_stiffness = 0.05 * (bc.blade_mass * 25.0 / 3.0) * kOmega * kOmega;
  bc.theta1s = -0.04;
  const BladeElementRotor be(bc);
  const DiskRotor disk(MatchingDisk(bc));
  BlockHarness hd(disk, Air());
  SetBody(hd, 30.0, 1.0);
  SolveDisk(hd, disk);
  Marcher m(be, Air());
  m.harness().SetRef("body.u", 30.0);
  m.harness().SetRef("body.w", 1.0);
  const int steps = 180;
  const double dt = 2.0 * M_PI / kOmega / steps;
  for (int i = 0; i < 12 * steps; ++i) m.Step(dt);
  double b0 = 0, b1c = 0, b1s = 0, t = 0, q = 0;
  for (int i = 0; i < steps; ++i) {
    m.Step(dt);
    m.SolveAlgebraic();
    const Eigen::VectorXd y = m.State();
    b0 += y[1] / steps;
    b1c += 2.0 / steps * y[1] * std::cos(y[0]);
    b1s += 2.0 / steps * y[1] * std::sin(y[0]);
    t += m.harness().State("rotor.thrust") / steps;
    q += m.harness().State("rotor.torque") / steps;
  }
  const double d1c = hd.State("disk.beta1c"), d1s = hd.State("disk.beta1s");
  const double mag = std::hypot(d1c, d1s);
  EXPECT_NEAR(b0, hd.State("disk.beta0"), 0.005 * std::abs(hd.State("disk.beta0")));
  EXPECT_NEAR(b1c, d1c, 0.02 * mag);
  EXPECT_NEAR(b1s, d1s, 0.02 * mag);
  EXPECT_NEAR(t, hd.State("disk.thrust"), 0.005 * hd.State("disk.thrust"));
  EXPECT_NEAR(q, hd.State("disk.torque"), 0.005 * hd.State("disk.torque"));
  EXPECT_GT(mag, 0.005);  // the case does flap (|β1| of a few 1e-2 rad)
}

TEST(BladeElementRotor, TaperedBladeSolidityAndSectionTableMatchTheLinearBlade) {
  // Harrington rotor 1 (/work/shared/data/harrington_rotor1.md): Nb = 2,
  // R = 3.81 m, chord 0.287 m at the cutout 0.133 R tapering linearly to
  // 0.112 m at the tip. With c = A + B r extended to the centre, the
  // thrust-weighted chord is c_e = 3∫₀¹ c r² dr = A + 3B/4:
  // B = (0.112 − 0.287)/0.867, A = 0.287 − 0.133 B, σ = 2 c_e/(π 3.81) = 0.02715;
  // the report's σ = 0.027 (two figures): ±0.0005. The model's σ equals the
  // closed form to rounding (its Gauss rule is exact for c r²).
  BladeElementRotorConfig c = Helicopter();
  c.num_blades = 2;
  c.radius = 3.81;
  c.root_cutout = 0.133;
  c.chord = 0.287;
  c.tip_chord = 0.112;
  c.twist = -0.05;
  c.thickness = 0.30;
  c.tip_thickness = 0.12;
  c.small_angle = false;
  c.airfoil = AirfoilModel::kTable;
  c.table = std::make_shared<colibri::AirfoilTable>(
      colibri::AirfoilTable::Load(colibri::GenericAirfoilPath()));
  const BladeElementRotor linear(c);
  const double b = (0.112 - 0.287) / 0.867, a = 0.287 - 0.133 * b;
  const double sigma = 2.0 * (a + 0.75 * b) / (M_PI * 3.81);
  EXPECT_NEAR(linear.solidity(), sigma, 1e-14);
  EXPECT_NEAR(linear.solidity(), 0.027, 0.0005);
  // The same blade as a two-section table (twist θ_tw r written out): the
  // same stations, so the same residual at any state (rounding, 1e-12 relative).
  BladeElementRotorConfig t = c;
  t.sections = {{0.133, 0.287, -0.05 * 0.133, 0.30}, {1.0, 0.112, -0.05, 0.12}};
  const BladeElementRotor table(t);
  EXPECT_NEAR(table.solidity(), sigma, 1e-14);
  BlockHarness h1(linear, Air()), h2(table, Air());
  for (BlockHarness* h : {&h1, &h2}) {
    SetBody(*h, 15.0, 1.0);
    h->SetState("rotor.psi", 0.3);
    h->SetState("rotor.beta_1", 0.04);
    h->SetState("rotor.beta_2", 0.02);
    h->SetState("rotor.lambda_i", 0.05);
  }
  const Eigen::VectorXd r1 = h1.Residual(), r2 = h2.Residual();
  EXPECT_LT((r1 - r2).lpNorm<Eigen::Infinity>(), 1e-12 * r1.lpNorm<Eigen::Infinity>());
}

// ---- 5. Jacobian, mirror, Simulate, errors -------------------------------------------

TEST(BladeElementRotor, ExactJacobianMatchesFiniteDifferences) {
  // A general point: table airfoil with thickness taper, Prandtl tip loss,
  // hinge offset, spring and damper, cw sense, tilted shaft, body rates and
  // accelerations, wind, climb, flapping and flap rates, mixed pitch.
  BladeElementRotorConfig c = Helicopter();
  c.sense = RotationSense::kCw;
  c.orientation = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).toRotationMatrix();
  c.position = Eigen::Vector3d(0.3, -0.1, -1.0);
  c.small_angle = false;
  c.airfoil = AirfoilModel::kTable;
  c.table = std::make_shared<colibri::AirfoilTable>(
      colibri::AirfoilTable::Load(colibri::GenericAirfoilPath()));
  c.thickness = 0.20;
  c.tip_thickness = 0.13;
  c.tip_loss = TipLossModel::kPrandtl;
  c.hinge_offset = 0.05;
  c.root_cutout = 0.15;
  c.flap_stiffness = 3.0e4;
  c.flap_damping = 200.0;
  c.precone = 0.02;
  c.rotor_inertia = 800.0;  // the four blades' 701 kg m² and a hub
  c.body_accelerations = true;
  c.theta1s_effector = "mixer.theta1s";
  c.speed = SpeedSource::Control("mixer.omega", kOmega);
  const BladeElementRotor rotor(c);
  Environment env = Air();
  env.gravity = 9.80665;  // the blades' weight enters the loads and the flap rows
  env.wind_ned = Eigen::Vector3d(3.0, -2.0, 0.5);
  BlockHarness h(rotor, env);
  const char* refs[] = {"u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "z"};
  const double vals[] = {25.0, -3.0, 2.0, 0.1, -0.2, 0.15, 0.05, -0.08, 0.3, -100.0};
  for (int i = 0; i < 10; ++i) h.SetRef(std::string("body.") + refs[i], vals[i]);
  h.SetRef("body.p", 0.3, colibri::RefKind::kDerivative);
  h.SetRef("body.q", -0.2, colibri::RefKind::kDerivative);
  h.SetRef("body.r", 0.1, colibri::RefKind::kDerivative);
  h.SetRef("body.u", 0.4, colibri::RefKind::kDerivative);   // the hub's acceleration
  h.SetRef("body.v", -0.3, colibri::RefKind::kDerivative);  // acts on the blades' mass
  h.SetRef("body.w", 0.6, colibri::RefKind::kDerivative);
  h.SetRef("mixer.omega", kOmega * 1.02);
  h.SetState("rotor.speed", kOmega * 1.01);  // the speed loop: Ω and Ω̇ (spin-up loads)
  h.SetStateDot("rotor.speed", 2.5);
  h.SetRef("mixer.theta1s", -0.04);
  h.SetState("rotor.psi", 0.7);
  for (int k = 1; k <= 4; ++k) {
    h.SetState("rotor.beta_" + std::to_string(k), 0.03 + 0.01 * k);
    h.SetState("rotor.beta_dot_" + std::to_string(k), 0.5 - 0.3 * k);
    h.SetStateDot("rotor.beta_dot_" + std::to_string(k), 20.0 * k);
    h.SetStateDot("rotor.beta_" + std::to_string(k), 0.1 * k);
  }
  h.SetStateDot("rotor.psi", kOmega);
  h.SetState("rotor.lambda_i", 0.04);
  const Eigen::MatrixXd j = h.Jacobian();
  const Eigen::MatrixXd fd = h.FiniteDifferenceJacobian(1e-6);
  // Central differences with relative step 1e-6 err by ~h² f''' + ε f/h:
  // 1e-12·O(f''') + 1e-16·|f|/1e-6. Per row, relative to the row's largest
  // entry, 1e-6 covers both with margin; the exact Jacobian itself is exact.
  for (int i = 0; i < j.rows(); ++i) {
    const double scale = std::max(1.0, j.row(i).lpNorm<Eigen::Infinity>());
    EXPECT_LT((j.row(i) - fd.row(i)).lpNorm<Eigen::Infinity>(), 1e-6 * scale)
        << "row " << rotor.states()[i].name;
  }
  // Outputs too.
  const Eigen::MatrixXd jo = h.Jacobian(true);
  const Eigen::MatrixXd fo = h.FiniteDifferenceJacobian(1e-6, true);
  EXPECT_LT((jo - fo).lpNorm<Eigen::Infinity>(), 1e-6 * std::max(1.0, jo.lpNorm<Eigen::Infinity>()));
}

TEST(BladeElementRotor, CwRotorIsTheMirrorImageOfCcw) {
  // rotor_common.hpp: for a level rotor the cw hub frame is the ccw one with
  // y mirrored, so at the same ψ, β, controls and a symmetric flight condition
  // (u, w only): Fx, Fz, My equal; Fy, Mx, Mz opposite (rounding, 1e-9 relative).
  // Pinned signs: a ccw rotor yaws the airframe nose-right (Mz > 0, FRD), and
  // positive θ1s raises the pitch at ψ = 90° (right side for ccw): on a rigid
  // rotor that rolls left (Mx < 0).
  Eigen::VectorXd loads[2];
  int i = 0;
  for (RotationSense s : {RotationSense::kCcw, RotationSense::kCw}) {
    BladeElementRotorConfig c = Helicopter();
    c.flap = FlapModel::kRigid;
    c.theta1s = 0.05;
    c.sense = s;
    const BladeElementRotor rotor(c);
    BlockHarness h(rotor, Air());
    SetBody(h, 10.0, 1.0);
    h.SetState("rotor.psi", 0.4);
    h.SetState("rotor.lambda_i", 0.05);
    const Eigen::VectorXd r = h.Residual();
    loads[i] = Eigen::VectorXd(6);
    for (int k = 0; k < 6; ++k)
      loads[i][k] = h.State(rotor.states()[rotor.force_index() + k].name) - r[rotor.force_index() + k];
    ++i;
  }
  const double sign[6] = {1, -1, 1, -1, 1, -1};
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(loads[1][k], sign[k] * loads[0][k], 1e-9 * loads[0].lpNorm<Eigen::Infinity>()) << k;
  EXPECT_GT(loads[0][5], 0.0);
  EXPECT_LT(loads[0][3], 0.0);
}

TEST(BladeElementRotor, SimulateOnAClampedStandGivesTheVacuumFlapFrequency) {
  // colibri::Simulate (IDA) on an aircraft: a clamped rigid body (test stand)
  // and one rotor in vacuum (density 1e-9 kg/m³, see test 1), e = 0.05, K = 0:
  // ν² = 1 + 3·0.05/(2·0.95) = 1.0789. IDA's BDF at rtol 1e-9 with steps of at
  // most 3° keeps the phase within 1e-4 over the 4 periods measured.
  colibri::Aircraft ac;
  colibri::RigidBodyConfig body;
  body.mass = 100.0;
  body.inertia = Eigen::Matrix3d::Identity() * 50.0;
  body.load_sources = {"rotor"};
  body.clamped = true;
  ac.Add(std::make_unique<colibri::RigidBody>(body));
  BladeElementRotorConfig c = Helicopter();
  c.hinge_offset = 0.05;
  c.root_cutout = 0.05;
  c.theta0 = 0.0;
  c.twist = 0.0;
  ac.Add(std::make_unique<BladeElementRotor>(c));
  ac.environment().fixed_density = 1e-9;
  ac.Finalize();
  colibri::OperatingPoint op = ac.DefaultOperatingPoint();
  op.x[ac.StateIndex("rotor.beta_1")] = 0.002;
  op.xdot[ac.StateIndex("rotor.psi")] = kOmega;
  colibri::SimulationOptions opt;
  opt.duration = 1.0;
  opt.output_interval = 0.25 / kOmega;
  opt.max_step = (3.0 * M_PI / 180.0) / kOmega;
  opt.relative_tolerance = 1e-9;
  opt.absolute_tolerance = 1e-9;
  const colibri::TimeHistory th = colibri::Simulate(ac, op, {}, opt);
  const Eigen::VectorXd b = th.Series("rotor.beta_1");
  const Eigen::VectorXd psi = th.Series("rotor.psi");
  // The clock runs at Ω: ψ(t) = Ω t (IDA's error on a linear row: rounding-level
  // growth, 1e-6 rad over 40 rad).
  EXPECT_NEAR(psi[psi.size() - 1] - psi[0], kOmega * (th.time.back() - th.time.front()), 1e-6);
  std::vector<double> cross;
  for (int k = 1; k < b.size(); ++k)
    if ((b[k - 1] < 0) != (b[k] < 0))
      cross.push_back(th.time[k] - (th.time[k] - th.time[k - 1]) * b[k] / (b[k] - b[k - 1]));
  ASSERT_GE(cross.size(), 9u);
  // Samples every 0.25 rad of azimuth: linear interpolation of a zero crossing
  // of a sine errs by ~(νΔψ)³/… ~ 1e-3 of a step, ~5e-6 s: 1e-4 relative on ν.
  const double period = (cross[8] - cross[0]) / 4.0;
  const double nu = 2.0 * M_PI / period / kOmega;
  EXPECT_NEAR(nu, std::sqrt(1.0 + 1.5 * 0.05 / 0.95), 1e-4 * nu);
}

TEST(BladeElementRotor, ConfigErrorsNameTheField) {
  auto fails = [](auto mutate, const char* what) {
    BladeElementRotorConfig c = Helicopter();
    mutate(c);
    COLIBRI_EXPECT_THROW_WITH(BladeElementRotor{c}, ConfigError, "rotor: ", what);
  };
  fails([](auto& c) { c.radius = 0.0; }, "radius must be > 0 m");
  fails([](auto& c) { c.num_blades = 0; }, "num_blades must be in [1, 64]");
  fails([](auto& c) { c.hinge_offset = 0.5; }, "hinge_offset must be in [0, 0.5)");
  fails([](auto& c) { c.hinge_offset = 0.1, c.root_cutout = 0.05; }, "root_cutout must be in [hinge_offset, 1)");
  fails([](auto& c) { c.radial_points = 65; }, "radial_points must be in [1, 64]");
  fails([](auto& c) { c.radial_points = 0; }, "radial_points must be in [1, 64]");
  fails([](auto& c) { c.speed = SpeedSource::Constant(0.0); }, "must be > 0 rad/s");
  fails([](auto& c) { c.speed = SpeedSource::Control("", kOmega); }, "need the name of the signal");
  fails([](auto& c) { c.speed = SpeedSource::State("m.omega", kOmega), c.speed.squared = true; },
        "only speed mode 'control' can read an omega_squared effector");
  fails([](auto& c) { c.position.x() = NAN; }, "pose must be finite");
  fails([](auto& c) { c.orientation(0, 0) = 2.0; }, "orientation must be a rotation matrix");
  fails([](auto& c) { c.initial_azimuth = INFINITY; }, "initial_azimuth must be finite");
  fails([](auto& c) { c.rotor_inertia = -1.0; }, "rotor_inertia must be >= 0");
  fails([](auto& c) { c.precone = 0.6; }, "precone must be within");
  fails([](auto& c) { c.chord = 6.0; }, "chord must be > 0 and smaller than the radius");
  fails([](auto& c) { c.tip_chord = -0.1; }, "tip_chord must be >= 0");
  fails([](auto& c) { c.thickness = 0.0; }, "thickness must be in (0, 1)");
  fails([](auto& c) { c.tip_thickness = 1.0; }, "tip_thickness must be in [0, 1)");
  fails([](auto& c) { c.sections = {{0.0, 0.3, 0.0, 0.12}}; }, "at least two sections");
  fails([](auto& c) { c.sections = {{0.5, 0.3, 0.0, 0.12}, {0.4, 0.3, 0.0, 0.12}}; },
        "section 2: r must increase");
  fails([](auto& c) { c.sections = {{0.0, 0.0, 0.0, 0.12}, {1.0, 0.3, 0.0, 0.12}}; },
        "section 1: chord must be > 0");
  fails([](auto& c) { c.sections = {{0.0, 0.3, 0.0, 1.2}, {1.0, 0.3, 0.0, 0.12}}; },
        "section 1: thickness must be in (0, 1)");
  fails([](auto& c) { c.sections = {{0.0, 0.3, NAN, 0.12}, {1.0, 0.3, 0.0, 0.12}}; },
        "section 1: twist must be finite");
  fails([](auto& c) { c.sections = {{0.2, 0.3, 0.0, 0.12}, {1.0, 0.3, 0.0, 0.12}}; },
        "the sections must cover [root_cutout, 1]");
  fails([](auto& c) { c.lift_slope = 0.0; }, "lift_slope must be > 0");
  fails([](auto& c) { c.drag2 = -1.0; }, "drag0 and drag2 must be >= 0");
  fails([](auto& c) { c.airfoil = AirfoilModel::kTable; }, "needs an airfoil table");
  fails([](auto& c) { c.tip_loss = TipLossModel::kFactor, c.tip_loss_factor = 1.0; },
        "tip_loss_factor B must be in (root_cutout, 1)");
  fails([](auto& c) { c.induced_power_factor = 0.9; }, "induced_power_factor must be in [1, 3]");
  fails([](auto& c) { c.blade_mass = -1.0; }, "blade_mass, flap_inertia and flap_moment must be >= 0");
  fails([](auto& c) { c.flap_damping = -1.0; }, "flap_stiffness and flap_damping must be >= 0");
  fails([](auto& c) { c.blade_mass = 0.0; }, "a hinged rotor needs blade_mass > 0 kg or flap_inertia");
  fails([](auto& c) { c.blade_mass = 0.0, c.flap_inertia = 100.0, c.hinge_offset = 0.05, c.root_cutout = 0.05; },
        "a hinge offset needs blade_mass > 0 kg or flap_moment");
  fails([](auto& c) {
    c.sections = {{0.0, 0.3, 0.0, 0.12}, {1.0, 0.3, 0.0, 0.12}};
    c.airfoil = AirfoilModel::kTable;
    c.table = std::make_shared<colibri::AirfoilTable>(
        colibri::AirfoilTable::Load(colibri::GenericAirfoilPath()));
  }, "small_angle applies to the linear airfoil only");
}

TEST(BladeElementRotor, RefusesSpeedsBelowTheMinimumAndDeclaresItsClock) {
  BladeElementRotorConfig c = Helicopter();
  c.speed = SpeedSource::Control("mixer.omega", kOmega);
  const BladeElementRotor rotor(c);
  BlockHarness h(rotor, Air());
  // Default minimum: 5 % of nominal, on the commanded speed (the speed loop's
  // input) and on the rotor's own speed state alike (rotor_common.hpp).
  h.SetRef("mixer.omega", 0.04 * kOmega);
  COLIBRI_EXPECT_THROW_WITH(h.Residual(), ModelError, "rotor: commanded rotor speed",
                            "below the minimum");
  h.SetRef("mixer.omega", kOmega);
  h.SetState("rotor.speed", 0.04 * kOmega);
  COLIBRI_EXPECT_THROW_WITH(h.Residual(), ModelError, "rotor: rotor speed", "below the minimum");
  h.SetState("rotor.speed", kOmega);
  // State declarations the periodic solvers rely on (block.hpp).
  const auto& s = rotor.states();
  EXPECT_EQ(s[0].name, "rotor.psi");
  EXPECT_TRUE(s[0].azimuth_clock && s[0].absolute_tolerance_only);
  const char* expect[] = {"rotor.beta_1", "rotor.beta_dot_1", "rotor.beta_2", "rotor.beta_dot_2"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(s[1 + i].name, expect[i]);
    EXPECT_EQ(s[1 + i].clock, "rotor.psi");
    EXPECT_EQ(s[1 + i].blade, i / 2);
    EXPECT_EQ(s[1 + i].num_blades, 4);
    EXPECT_EQ(s[1 + i].kind, colibri::StateKind::kDifferential);
  }
  EXPECT_EQ(s[rotor.lambda_index()].name, "rotor.lambda_i");
  EXPECT_EQ(s[rotor.lambda_index()].kind, colibri::StateKind::kAlgebraic);
  // In speed mode control the speed is the rotor's own speed-loop state, the
  // last one it declares.
  const int ns = rotor.num_states();
  EXPECT_EQ(s[ns - 1].name, "rotor.speed");
  EXPECT_EQ(s[ns - 1].kind, colibri::StateKind::kDifferential);
  // ψ's row is exactly ψ̇ − Ω: unit coefficient on ψ̇, −1 on the speed state
  // (local column ns + its index), nothing else.
  const Eigen::MatrixXd j = h.Jacobian();
  const int speed_col = ns + (ns - 1);
  EXPECT_EQ(j(0, 0), 1.0);
  EXPECT_EQ(j(0, speed_col), -1.0);
  for (int k = 1; k < rotor.local_size(); ++k)
    if (k != speed_col) {
      EXPECT_EQ(j(0, k), 0.0) << k;
    }
  // The speed-loop row τ Ω̇ + Ω − Ω_c: τ on Ω̇, 1 on Ω, −1 on the command (the
  // last reference here), τ = 0.02 s by default (SpeedSource::time_constant).
  EXPECT_EQ(j(ns - 1, ns - 1), 0.02);
  EXPECT_EQ(j(ns - 1, speed_col), 1.0);
  EXPECT_EQ(j(ns - 1, rotor.local_size() - 1), -1.0);
}

}  // namespace

// ---- Description: <colibri:rotor model="blades"> ---------------------------------------

namespace {

const std::string kData = std::string(COLIBRI_SOURCE_DIR) + "/tests/description/data/";

TEST(BladeElementRotorDescription, ParsesEveryBladeParameterInSi) {
  const colibri::AircraftDescription d = colibri::ParseAircraftFile(kData + "blade_rotor.urdf");
  ASSERT_EQ(d.All<colibri::RotorElement>().size(), 2u);
  const auto blade_rotors = d.All<colibri::BladeElementRotorElement>();
  ASSERT_EQ(blade_rotors.size(), 2u);  // both rotors are model="blades"
  const auto& u = *blade_rotors[0];
  EXPECT_EQ(u.model, "blades");
  EXPECT_EQ(u.config.flap, FlapModel::kHinged);
  EXPECT_EQ(u.config.airfoil, AirfoilModel::kTable);
  ASSERT_TRUE(u.config.table);
  EXPECT_EQ(u.config.table->num_polars(), 6);  // the generic set: 6 thicknesses
  EXPECT_EQ(u.config.tip_loss, TipLossModel::kFactor);
  // Every number below is the file's literal times its unit (exact or 1e-15).
  EXPECT_NEAR(u.config.tip_chord, 0.10, 1e-15);
  EXPECT_EQ(u.config.thickness, 0.24);
  EXPECT_EQ(u.config.tip_thickness, 0.12);
  EXPECT_EQ(u.config.hinge_offset, 0.05);
  EXPECT_EQ(u.config.blade_mass, 4.0);
  EXPECT_EQ(u.config.flap_moment, 3.8);  // kg*m, SI as written
  EXPECT_EQ(u.config.flap_damping, 20.0);
  EXPECT_EQ(u.config.tip_loss_factor, 0.97);
  EXPECT_EQ(u.config.induced_power_factor, 1.15);
  EXPECT_NEAR(u.config.initial_azimuth, M_PI / 6.0, 1e-15);
  EXPECT_EQ(u.config.radial_points, 10);
  const auto& l = *blade_rotors[1];
  EXPECT_EQ(l.config.tip_loss, TipLossModel::kPrandtl);
  EXPECT_EQ(l.config.drag1, 0.001);
  EXPECT_EQ(l.config.radial_points, 12);  // the blade model's default
  ASSERT_TRUE(l.config.table);
  EXPECT_NE(l.config.table->source().find("generic_symmetric.csv"), std::string::npos);

  // It builds: the blocks are blade-element rotors with their clock and blades.
  const auto ac = colibri::BuildAircraft(d);
  const colibri::Block* b = ac->FindBlock("upper");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->type_name(), "BladeElementRotor");
  const int psi = ac->StateIndex("upper.psi");
  EXPECT_TRUE(ac->state(psi).azimuth_clock);
  EXPECT_NEAR(ac->DefaultStates()[psi], M_PI / 6.0, 1e-15);  // azimuth0 = 30 deg
  EXPECT_GE(ac->FindState("upper.beta_dot_3"), 0);
  EXPECT_LT(ac->FindState("lower.beta_1"), 0);  // rigid: no blade states
  EXPECT_GE(ac->FindState("lower.psi"), 0);
  const auto* ub = dynamic_cast<const BladeElementRotor*>(b);
  ASSERT_NE(ub, nullptr);
  // Uniform 4 kg blade from the hinge: I_β = M L²/3, L = 0.95·2 m = 1.9 m.
  EXPECT_NEAR(ub->flap_inertia(), 4.0 * 1.9 * 1.9 / 3.0, 1e-13);
  // Hub 0.8 m above the CG (the base origin; one massive link).
  EXPECT_NEAR(ub->config().position.z(), -0.8, 1e-15);
  EXPECT_NEAR(ub->config().speed.omega, 20.0 * M_PI, 1e-12);  // 600 rpm
}

std::string Slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Variant(const std::string& from, const std::string& to,
                    const std::string& from2 = "", const std::string& to2 = "") {
  std::string xml = Slurp(kData + "blade_rotor.urdf");
  for (const auto& [f, t] : {std::pair{from, to}, std::pair{from2, to2}}) {
    if (f.empty()) continue;
    const size_t at = xml.find(f);
    EXPECT_NE(at, std::string::npos) << f;
    if (at != std::string::npos) xml.replace(at, f.size(), t);
  }
  // In a scratch folder: every error below is raised at the upper rotor (or at
  // the lower one's parameters), before the lower rotor's relative airfoil path
  // would be resolved.
  const std::string path = ::testing::TempDir() + "blade_rotor_variant.urdf";
  std::ofstream(path) << xml;
  return path;
}

TEST(BladeElementRotorDescription, BadValuesAreLocated) {
  using colibri::ParseAircraftFile;
  // Line numbers: the upper rotor element starts at line 35 of the file,
  // its hinge_offset at 45, tip_loss_factor at 51; the lower rotor at 62.
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(Variant("model=\"blades\" flap", "model=\"vanes\" flap")),
                            ConfigError, ":35:", "rotor model 'vanes' is not known (accepted: disk, blades)");
  COLIBRI_EXPECT_THROW_WITH(
      ParseAircraftFile(Variant("\"hinge_offset\" value=\"0.05\"", "\"hinge_offset\" value=\"0.6\"")),
      ConfigError, ":45:", "parameter 'hinge_offset' must be in [0, 0.5)");
  COLIBRI_EXPECT_THROW_WITH(
      ParseAircraftFile(Variant("\"hinge_offset\" value=\"0.05\"", "\"hinge_offset\" value=\"0.2\"")),
      ConfigError, "parameter 'root_cutout' must be >= hinge_offset");
  COLIBRI_EXPECT_THROW_WITH(
      ParseAircraftFile(Variant("\"tip_loss_factor\" value=\"0.97\"", "\"tip_loss_factor\" value=\"1.5\"")),
      ConfigError, ":51:", "parameter 'tip_loss_factor' must be in (root_cutout, 1)");
  COLIBRI_EXPECT_THROW_WITH(
      ParseAircraftFile(Variant("\"induced_power_factor\" value=\"1.15\"", "\"induced_power_factor\" value=\"0.5\"")),
      ConfigError, "parameter 'induced_power_factor' must be in [1, 3]");
  COLIBRI_EXPECT_THROW_WITH(
      ParseAircraftFile(Variant("\"blade_mass\" value=\"4\"", "\"blade_mass\" value=\"0\"")),
      ConfigError, "parameter 'blade_mass' must be > 0 kg (or give flap_inertia > 0) for a hinged rotor");
  COLIBRI_EXPECT_THROW_WITH(
      ParseAircraftFile(Variant("\"thickness\" value=\"0.24\"", "\"thickness\" value=\"1.24\"")),
      ConfigError, "parameter 'thickness' must be in (0, 1)");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(Variant("tip_loss=\"factor\"", "tip_loss=\"glauert\"")),
                            ConfigError, ":35:", "attribute 'tip_loss' must be 'none', 'prandtl' or 'factor'");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(Variant("airfoil=\"generic\"", "airfoil=\"missing.csv\"")),
                            ConfigError, ":35:", "missing.csv", "cannot open the airfoil table");
  COLIBRI_EXPECT_THROW_WITH(
      ParseAircraftFile(Variant("airfoil=\"generic\" tip_loss=\"factor\"", "airfoil=\"generic\" small_angle=\"true\"")),
      ConfigError, "small_angle=\"true\" applies to airfoil=\"linear\" only");
  // A disk rotor refuses the blade model's attributes and parameters: its
  // element accepts only the disk model's (the lower rotor, line 62).
  COLIBRI_EXPECT_THROW_WITH(
      ParseAircraftFile(Variant("sense=\"cw\" model=\"blades\"", "sense=\"cw\" model=\"disk\"",
                                "\"drag1\"", "\"drag2\"")),
      ConfigError, ":62:", "<colibri:rotor name='lower'>", "unknown attribute 'airfoil'",
      "(accepted: name, link, sense, model");
  // Without the blade-only attributes, the first refused is the parameter.
  COLIBRI_EXPECT_THROW_WITH(
      ParseAircraftFile(Variant("sense=\"cw\" model=\"blades\"", "sense=\"cw\" model=\"disk\"",
                                "\n                 airfoil=\"../../../data/airfoils/generic_symmetric.csv\" "
                                "tip_loss=\"prandtl\"",
                                "")),
      ConfigError, "<colibri:rotor name='lower'>", "unknown parameter 'drag1'");
  std::remove((::testing::TempDir() + "blade_rotor_variant.urdf").c_str());
}

}  // namespace
