// The rotor-speed and azimuth rows of the HeliUM report (its §3.2–3.3,
// eqs. (2)–(9), Figs. 6–7) from a real two-rotor description
// (tests/solvers/data/two_rotor_stand.urdf): rotor1 at a constant speed,
// rotor2 driven by the Malpica DC motor (speed mode 'state'), both with
// individual flapping blades and azimuth clocks, on a clamped stand.
//
// Report eq. (9), in deviation form about a trim, for the states
// (Ω2, ψ1, ψ2):
//     [1 0 0; 0 1 0; 0 0 1] (δΩ̇2, δψ̇1, δψ̇2) + [a 0 0; 0 0 0; −1 0 0] (δΩ2, δψ1, δψ2) = 0,
// i.e. the block of A on those states is [[−a, 0, 0], [0, 0, 0], [1, 0, 0]]:
// δψ̇1 = δΩ1 = 0 (constant speed), δψ̇2 = δΩ2 (eq. (8)), and the motor row
// (eq. (6) with eq. (1) in its physical SI form, SPEC §5.6)
//     (I_r + J r²) Ω̇2 = (K_e r/R_a)(V − K_e r Ω2) − B r² Ω2 − Q_A(Ω2),
// so a = (K_e² r²/R_a + B r² + dQ_A/dΩ)/(I_r + J r²) and the input column
// B(Ω2, V) = K_e r/(R_a (I_r + J r²)).

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "colibri/colibri.hpp"
#include "colibri/components/blade_element_rotor.hpp"

namespace colibri {
namespace {

const std::string kFile = std::string(COLIBRI_SOURCE_DIR) + "/tests/solvers/data/two_rotor_stand.urdf";
// Parameters of that file.
constexpr double kKe = 0.05, kRa = 0.05, kB = 1e-5, kJ = 1e-4, kGear = 1.0, kIr = 0.0038;
constexpr double kOmega2 = 2500.0 * M_PI / 30.0;

TrimResult TrimAt(const Aircraft& ac, double rpm2) {
  TrimSpec s;
  s.targets = {{"rotor2.rpm", rpm2}};  // report §4: trimmed to exactly 2500 RPM
  return Trim(ac, s);
}

int Index(const std::vector<std::string>& v, const std::string& n) {
  const auto it = std::find(v.begin(), v.end(), n);
  EXPECT_NE(it, v.end()) << n;
  return static_cast<int>(it - v.begin());
}

TEST(RotorSpeedEquations, TrimSolvesTheVoltageForTheTargetSpeed) {
  const auto ac = LoadAircraft(kFile);
  const TrimResult t = TrimAt(*ac, 2500.0);
  ASSERT_TRUE(t.converged) << t.message;
  // ψ̇ of each clock is its rotor's speed (report eq. (2)): the constant one
  // and the motor state that the trim set through the voltage.
  EXPECT_DOUBLE_EQ(t.op.xdot[ac->StateIndex("rotor1.psi")], 2000.0 * M_PI / 30.0);
  // Target met to the trim tolerance: 1e-8 × (2500 · 1e-3) rpm.
  EXPECT_NEAR(t.op.x[ac->StateIndex("motor2.omega")], kOmega2, 1e-8);
  EXPECT_NEAR(t.op.xdot[ac->StateIndex("rotor2.psi")], kOmega2, 1e-8);
  // Torque balance of the motor (eq. (1), Ω̇ = 0): V = R_a (Q_A + B r² Ω)/(K_e r) + K_e r Ω
  // with Q_A the revolution-mean torque of rotor2.
  const double q = t.op.x[ac->StateIndex("rotor2.torque")];
  const double v = kRa * (q + kB * kGear * kGear * kOmega2) / (kKe * kGear) + kKe * kGear * kOmega2;
  EXPECT_NEAR(t.op.u[ac->InputIndex("motor2.voltage")], v, 1e-9 * v);
}

TEST(RotorSpeedEquations, DeviationFormReproducesReportEquationNine) {
  const auto ac = LoadAircraft(kFile);
  const TrimResult t = TrimAt(*ac, 2500.0);
  ASSERT_TRUE(t.converged) << t.message;
  LinearizeOptions lo;
  lo.quasi_static_rotors = true;  // residualized blades: Q_A(Ω2) along the quasi-static rotor
  const LinearModel lm = Linearize(*ac, t.op, lo);
  const int w2 = Index(lm.states, "motor2.omega"), p1 = Index(lm.states, "rotor1.psi"),
            p2 = Index(lm.states, "rotor2.psi");
  const int v = Index(lm.inputs, "motor2.voltage");
  // dQ_A/dΩ2 of the quasi-static rotor, by central differences of re-trimmed
  // revolution-mean torques at 2500 ± 1 rpm (truncation O(δ²) ≈ 1e-7 relative).
  const double d = 1.0;
  const TrimResult tp = TrimAt(*ac, 2500.0 + d), tm = TrimAt(*ac, 2500.0 - d);
  ASSERT_TRUE(tp.converged && tm.converged);
  const double dq = (tp.op.x[ac->StateIndex("rotor2.torque")] - tm.op.x[ac->StateIndex("rotor2.torque")]) /
                    (2.0 * d * M_PI / 30.0);
  // The inertia the speed equation sees: I_r + J r², less what the coned
  // blades' polar inertia lacks against its value at the precone angle
  // (rotor_inertia is everything spinning at rest; the blades' own spin-up
  // torque is in their inertial loads at the actual β0, blade_element_rotor.hpp):
  // N_b [J_b(β0) − J_b(0)], J_b(β) = M (eR)² + 2 eR S_β cos β + I_β cos² β.
  // Coning 0.9° makes that −2e-4 of the total (the test holds 1e-6).
  const auto* r2 = dynamic_cast<const BladeElementRotor*>(ac->FindBlock("rotor2"));
  ASSERT_NE(r2, nullptr);
  double beta0 = 0.0;
  for (int k = 1; k <= 2; ++k) beta0 += 0.5 * t.op.x[ac->StateIndex("rotor2.beta_" + std::to_string(k))];
  const double inertia = kIr + kJ * kGear * kGear +
                         2.0 * (r2->BladePolarInertia(beta0) - r2->BladePolarInertia(0.0));
  const double a = (kKe * kKe * kGear * kGear / kRa + kB * kGear * kGear + dq) / inertia;
  // Eq. (9)'s block of A: −a (to the central difference's 1e-6), the rest
  // exact (the clock rows are ψ̇ − Ω: entries 0 and 1 to round-off).
  EXPECT_NEAR(lm.A(w2, w2), -a, 1e-6 * a);
  EXPECT_EQ(lm.A(w2, p1), 0.0);
  EXPECT_NEAR(lm.A(w2, p2), 0.0, 1e-9 * a);  // a hovering rotor's mean torque does not depend on its phase
  EXPECT_EQ(lm.A.row(p1).cwiseAbs().maxCoeff(), 0.0);  // δψ̇1 = δΩ1 = 0
  for (int c = 0; c < lm.A.cols(); ++c)
    EXPECT_NEAR(lm.A(p2, c), c == w2 ? 1.0 : 0.0, 1e-12) << lm.states[static_cast<size_t>(c)];  // δψ̇2 = δΩ2
  // The voltage enters the motor row only: K_e r/(R_a (I_r + J r²)) (eq. (1)).
  EXPECT_NEAR(lm.B(w2, v), kKe * kGear / (kRa * inertia), 1e-12 * kKe / (kRa * inertia));
  EXPECT_EQ(lm.B(p1, v), 0.0);
  EXPECT_EQ(lm.B(p2, v), 0.0);
  // Both clocks are neutral (nothing depends on the phase of a hovering
  // rotor's mean loads): --drop-neutral removes them and keeps Ω2.
  lo.drop_neutral = true;
  const LinearModel dropped = Linearize(*ac, t.op, lo);
  EXPECT_EQ(std::count(dropped.states.begin(), dropped.states.end(), "rotor1.psi"), 0);
  EXPECT_EQ(std::count(dropped.states.begin(), dropped.states.end(), "rotor2.psi"), 0);
  EXPECT_EQ(std::count(dropped.states.begin(), dropped.states.end(), "motor2.omega"), 1);
}

TEST(RotorSpeedEquations, FullModelKeepsBladeHarmonicsAndTheMotorPole) {
  // With the blade harmonics kept (harmonic decomposition, H = 4: 2 rotors ×
  // 2 blades × (β, β̇) × 9), the motor pole stays close to the quasi-static
  // −a: the flapping modes are ~50× faster, so residualizing them moves it by
  // a few per cent at most (bound 5 %).
  const auto ac = LoadAircraft(kFile);
  const TrimResult t = TrimAt(*ac, 2500.0);
  ASSERT_TRUE(t.converged) << t.message;
  const LinearModel full = Linearize(*ac, t.op, {});
  LinearizeOptions qs;
  qs.quasi_static_rotors = true;
  const LinearModel reduced = Linearize(*ac, t.op, qs);
  EXPECT_EQ(full.states.size(), reduced.states.size() + 2 * 2 * 2 * 9);
  const double a = -reduced.A(Index(reduced.states, "motor2.omega"), Index(reduced.states, "motor2.omega"));
  double best = 1e300;
  for (const auto& m : full.modes)
    if (std::abs(m.eigenvalue.imag()) < 1e-9) best = std::min(best, std::abs(m.eigenvalue.real() + a));
  EXPECT_LT(best, 0.05 * a);
}

}  // namespace
}  // namespace colibri
