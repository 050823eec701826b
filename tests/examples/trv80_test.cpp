// The TRV-80 example aircraft (examples/trv80): the description encodes the
// parameters of shared/data/trv80.md and the choices documented in
// examples/trv80/README.md (individual-blade rotors, trv80.urdf; the same
// aircraft with disk rotors, trv80_disk.urdf, for comparison), it trims in
// hover with the physics the closed forms predict (Pitt-Peters inflow and the
// coaxial interference of its four pairs: the lower and upper rotors trim at
// different speeds, with their torques balanced by the mixer's yaw channel),
// its mixer moves the aircraft the way the pilot-input convention says, and its
// rotor modes are the blade's flap equation. The hover values are checked
// against an independent blade-element and coaxial momentum model
// (tests/support/hover_bemt.hpp) and closed forms, and the design point of
// README.md (mean hover speed the nominal 418 rad/s of trv80.md, hover at 75 %
// of the pack's nominal voltage) is tested. The comparison of time marching,
// trim and linear model is tests/examples/trv80_consistency_test.cpp.
// These check the example (its numbers and its wiring); the blocks have their
// own tests.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "colibri/colibri.hpp"
#include "colibri/components/blade_element_rotor.hpp"
#include "support/hover_bemt.hpp"
#include "support/revolution_mean.hpp"

namespace {

const std::string kDir = std::string(COLIBRI_SOURCE_DIR) + "/examples/trv80/";
const std::string kUrdf = kDir + "trv80.urdf";
const std::string kDiskUrdf = kDir + "trv80_disk.urdf";
constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.80665;   // standard gravity, the environment's default
constexpr double kRho = 1.225;   // the description's fixed density [kg/m^3]
constexpr double kR = 0.33782;   // rotor radius [m], trv80.md
constexpr double kChord = 0.055474;  // blade chord [m], trv80.md
constexpr double kA = 5.73;      // lift slope [1/rad], trv80.md
constexpr double kX0 = 0.15;     // root cutout (README.md)
constexpr double kE = 0.10;      // hinge offset (README.md)
constexpr double kMass = 27.99;  // aircraft mass [kg], trv80.md (61.7 lb)
// Motor parameters of trv80.urdf (SI, direct drive; README.md "Design point").
constexpr double kKe = 0.075, kRa = 0.105, kB = 5e-5;
// The collective of components/trv80_rotor.xml (README.md "Design point") and
// the rest of trv80.md's blade (twist, drag polar d0 + d2 alpha^2 with d2 =
// 350 (sigma a / 6)^2 rounded to 3.49 as the file writes it).
constexpr double kTheta0 = 16.65 * kPi / 180, kTwist = -12.35 * kPi / 180;
constexpr double kDrag0 = 0.01, kDrag2 = 3.49;
// trv80.md: the nominal rotor speed of the source file, 418 rad/s (3992 RPM),
// which the design point makes the mean of the eight hover speeds.
constexpr double kNominal = 418.0;
// The 12S pack (README.md): 44.4 V nominal; the mixer bias of trv80.urdf.
constexpr double kPackNominal = 44.4, kBias = 33.2;
// The mixer's volts per unit col and ped (trv80.urdf: +5 col on every motor,
// ped +5 on the lower, -5 on the upper ones).
constexpr double kColGain = 5.0, kPedGain = 5.0;

// The TRV-80 blade for the independent hover model (tests/support/hover_bemt.hpp).
colibri::testing::HoverBlade Trv80Blade() {
  colibri::testing::HoverBlade b;
  b.blades = 2;
  b.radius = kR;
  b.chord = kChord;
  b.lift_slope = kA;
  b.drag0 = kDrag0;
  b.drag2 = kDrag2;
  b.theta0 = kTheta0;
  b.twist = kTwist;
  b.root_cutout = kX0;
  b.rho = kRho;
  return b;
}

std::string Rotor(int k) { return "rotor" + std::to_string(k); }
std::string Motor(int k) { return "motor" + std::to_string(k); }

const colibri::BladeElementRotor& BladeRotor(const colibri::Aircraft& ac, int k) {
  const auto* r = dynamic_cast<const colibri::BladeElementRotor*>(ac.FindBlock(Rotor(k)));
  if (r == nullptr) throw std::runtime_error(Rotor(k) + " is not a BladeElementRotor");
  return *r;
}

// The description's rigid body (its mass and inertia about the CG, read from the URDF).
const colibri::RigidBodyConfig& Body(const colibri::AircraftDescription& d) {
  const auto bodies = d.All<colibri::RigidBodyElement>();
  if (bodies.size() != 1) throw std::runtime_error("the description has no single rigid body");
  return bodies[0]->config;
}

int Row(const colibri::LinearModel& lm, const std::string& n) {
  const auto it = std::find(lm.states.begin(), lm.states.end(), n);
  if (it == lm.states.end()) throw std::runtime_error("no state " + n);
  return static_cast<int>(it - lm.states.begin());
}
int In(const colibri::LinearModel& lm, const std::string& n) {
  return static_cast<int>(std::find(lm.inputs.begin(), lm.inputs.end(), n) - lm.inputs.begin());
}

// The body modes: the eigenvalues slower than 10 rad/s that are not neutral
// (|lambda| > 1e-7: the neutral ones are zero to round-off, <= 2e-10 here),
// upper half-plane only, sorted by frequency.
std::vector<std::complex<double>> BodyModes(const colibri::LinearModel& lm) {
  std::vector<std::complex<double>> out;
  for (const auto& m : lm.modes)
    if (m.frequency > 1e-7 && m.frequency < 10.0 && m.eigenvalue.imag() >= 0.0)
      out.push_back(m.eigenvalue);
  return out;
}

TEST(Trv80Description, EncodesTheDataFileGeometry) {
  const auto ac = colibri::LoadAircraft(kUrdf);
  // trv80.md, read as FRD: x = [+ + + + - - - -] 0.65124 m, y = [+ + - - + + - -]
  // 0.40052 m, z = +0.026822 m (lower) for rotors 1, 3, 5, 7 and -0.026822 m
  // for 2, 4, 6, 8; senses [+1 -1 ...] read as ccw, cw, ... The file writes
  // these values to the digits given, and the CG is at the origin by symmetry
  // (round-off 1e-17 m), so the positions match to 1e-12 m.
  const double xs[8] = {1, 1, 1, 1, -1, -1, -1, -1}, ys[8] = {1, 1, -1, -1, 1, 1, -1, -1};
  for (int k = 0; k < 8; ++k) {
    const colibri::BladeElementRotor& rotor = BladeRotor(*ac, k + 1);
    const colibri::BladeElementRotorConfig& r = rotor.config();
    SCOPED_TRACE(r.name);
    EXPECT_NEAR(r.position.x(), xs[k] * 0.65124, 1e-12);
    EXPECT_NEAR(r.position.y(), ys[k] * 0.40052, 1e-12);
    EXPECT_NEAR(r.position.z(), (k % 2 == 0 ? 1 : -1) * 0.026822, 1e-12);
    EXPECT_EQ(r.sense, k % 2 == 0 ? colibri::RotationSense::kCcw : colibri::RotationSense::kCw);
    // trv80.md: 2 blades, R = 0.33782 m, c = 0.055474 m, twist -12.35 deg, a = 5.73.
    EXPECT_EQ(r.num_blades, 2);
    EXPECT_DOUBLE_EQ(r.radius, kR);
    EXPECT_DOUBLE_EQ(r.chord, kChord);
    EXPECT_LE(r.tip_chord, 0.0);  // constant chord
    EXPECT_NEAR(r.twist, -12.35 * kPi / 180.0, 1e-15);
    EXPECT_EQ(r.airfoil, colibri::AirfoilModel::kLinear);
    EXPECT_DOUBLE_EQ(r.lift_slope, kA);
    EXPECT_DOUBLE_EQ(r.drag0, 0.01);
    EXPECT_DOUBLE_EQ(r.drag1, 0.0);
    // drag2 = delta2 (sigma a / 6)^2 with delta2 = 350 (trv80.md's polar in C_T)
    // and sigma = 2 c / (pi R) = 0.1045 (trv80.md): 3.486; the file rounds it to 3.49.
    EXPECT_NEAR(rotor.solidity(), 2.0 * kChord / (kPi * kR), 1e-12);
    EXPECT_NEAR(rotor.solidity(), 0.1045, 5e-5);
    EXPECT_NEAR(r.drag2, 350.0 * std::pow(rotor.solidity() * kA / 6.0, 2), 0.005);
    // README.md: Pitt-Peters inflow, lower rotors (odd) paired below the upper
    // ones (even) by <colibri:coaxial>, spacing from the links.
    EXPECT_EQ(r.inflow.model, colibri::InflowModel::kPittPeters);
    EXPECT_EQ(r.inflow.coaxial.partner, Rotor(k % 2 == 0 ? k + 2 : k));
    EXPECT_EQ(r.inflow.coaxial.upper, k % 2 == 1);
    // README.md: no tip loss, no induced-power factor (kappa 1), root cutout
    // 0.15, hinge offset 0.10, every rotor starting at azimuth 0.
    EXPECT_EQ(r.tip_loss, colibri::TipLossModel::kNone);
    EXPECT_DOUBLE_EQ(r.induced_power_factor, 1.0);
    EXPECT_DOUBLE_EQ(r.root_cutout, kX0);
    EXPECT_DOUBLE_EQ(r.hinge_offset, kE);
    EXPECT_DOUBLE_EQ(r.initial_azimuth, 0.0);
    EXPECT_EQ(r.flap, colibri::FlapModel::kHinged);
    // The collective of README.md's design point (the independent hover model
    // below uses this value).
    EXPECT_NEAR(r.theta0, kTheta0, 1e-15);
  }
}

// The two 40 g blades of each of the eight rotors as the time mean of a
// two-bladed rotor about the aircraft's CG: at each hub p, the polar inertia
// 2 I_z (I_z = M (eR)² + 2 eR S_β + I_β per blade) about the shaft and I_z
// about each in-plane axis, plus the parallel-axis term 2M (p² 1 − p pᵀ).
// The disk model's URDF carries them in its rotor links; the individual-blade
// rotor owns them (blade_element_rotor.hpp), so trv80.urdf's links do not.
Eigen::Matrix3d BladesTimeMean(const colibri::AircraftDescription& d, double* mass) {
  const double mb = 0.040, len = (1 - kE) * kR, ib = mb * len * len / 3, sb = mb * len / 2;
  const double iz = mb * kE * kR * kE * kR + 2 * kE * kR * sb + ib;
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  *mass = 0.0;
  for (const colibri::RotorElement* rd : d.All<colibri::RotorElement>()) {
    const Eigen::Vector3d p = rd->shared().position;
    sum += Eigen::Vector3d(iz, iz, 2 * iz).asDiagonal();
    sum += 2 * mb * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
    *mass += 2 * mb;
  }
  return sum;
}

TEST(Trv80Description, BladeAndDiskFilesDifferOnlyInTheRotorModel) {
  // trv80_disk.urdf is trv80.urdf with the disk component: the same rotor
  // geometry, parsed from separate files (exact), and the same aircraft mass
  // properties once the individual-blade rotors' own blades are added to the
  // blade file's rigid body (the URDF writes the blades' share to 4-5 digits:
  // 2e-6 kg m² per element and rotor, 8 rotors).
  const colibri::AircraftDescription b = colibri::ParseAircraftFile(kUrdf);
  const colibri::AircraftDescription d = colibri::ParseAircraftFile(kDiskUrdf);
  double blade_mass = 0.0;
  const Eigen::Matrix3d blades = BladesTimeMean(b, &blade_mass);
  EXPECT_NEAR(Body(b).mass + blade_mass, Body(d).mass, 1e-12);
  EXPECT_LT((Body(b).inertia + blades - Body(d).inertia).cwiseAbs().maxCoeff(), 2e-5);
  const auto br = b.All<colibri::RotorElement>(), dr = d.All<colibri::RotorElement>();
  const auto bb = b.All<colibri::BladeElementRotorElement>();
  const auto dd = d.All<colibri::DiskRotorElement>();
  ASSERT_EQ(dr.size(), 8u);
  ASSERT_EQ(br.size(), 8u);
  ASSERT_EQ(bb.size(), 8u);  // every rotor of the blade file is model="blades"
  ASSERT_EQ(dd.size(), 8u);  // every rotor of the disk file is model="disk"
  for (size_t k = 0; k < 8; ++k) {
    EXPECT_EQ(br[k]->model, "blades");
    EXPECT_EQ(dr[k]->model, "disk");
    const colibri::RotorConfig& bs = br[k]->shared();
    const colibri::RotorConfig& ds = dr[k]->shared();
    EXPECT_TRUE(bs.position == ds.position);
    EXPECT_EQ(bs.rotor_inertia, ds.rotor_inertia);
    EXPECT_EQ(bs.theta0, ds.theta0);
    EXPECT_EQ(bb[k]->config.drag2, dd[k]->config.drag2);
    EXPECT_EQ(bs.inflow.model, ds.inflow.model);
    EXPECT_EQ(bs.inflow.coaxial.partner, ds.inflow.coaxial.partner);
  }
}

TEST(Trv80Description, InertiaIsTheDocumentedMassBreakdown) {
  const colibri::AircraftDescription d = colibri::ParseAircraftFile(kUrdf);
  // trv80.md: 61.7 lb = 27.99 kg. The URDF masses (fuselage 19.99, arms 4 x 0.5,
  // stations 8 x 0.67) and the rotors' own blades (8 x 2 x 0.040) add up to
  // it; rounding of the inputs only.
  double blade_mass = 0.0;
  const Eigen::Matrix3d blades = BladesTimeMean(d, &blade_mass);
  EXPECT_NEAR(Body(d).mass + blade_mass, kMass, 1e-12);
  // README.md's breakdown, recomputed here from its parts about the CG (which
  // is at the origin by symmetry):
  // fuselage box 19.99 kg, 0.60 x 0.40 x 0.30 m: I = m/12 (b^2 + c^2), ...
  const double mf = 19.99;
  Eigen::Matrix3d expected = Eigen::Vector3d(mf / 12 * (0.40 * 0.40 + 0.30 * 0.30),
                                             mf / 12 * (0.60 * 0.60 + 0.30 * 0.30),
                                             mf / 12 * (0.60 * 0.60 + 0.40 * 0.40))
                                 .asDiagonal();
  // four 0.5 kg arms from the CG to the pair axes: a thin rod from the origin
  // along unit d, length L: (m L^2/3)(1 - d d^T), plus the tube's own m r^2
  // (r = 20 mm) about its axis;
  const double x = 0.65124, y = 0.40052, len2 = x * x + y * y;
  for (int sx : {1, -1})
    for (int sy : {1, -1}) {
      const Eigen::Vector3d u = Eigen::Vector3d(sx * x, sy * y, 0.0) / std::sqrt(len2);
      expected += 0.5 * len2 / 3.0 * (Eigen::Matrix3d::Identity() - u * u.transpose()) +
                  0.5 * 0.02 * 0.02 * u * u.transpose();
    }
  // eight 0.67 kg stations at the hubs (parallel axis), each with its own
  // inertia: a 0.60 kg motor cylinder (radius 50 mm, height 50 mm) and the
  // hub as a flat ring of polar inertia 0.00026 (the blades are the rotors').
  const double ihub = 0.00026;
  const double mm = 0.60, rm = 0.05, hm = 0.05;
  const Eigen::Matrix3d own = Eigen::Vector3d(mm * (3 * rm * rm + hm * hm) / 12 + ihub / 2,
                                              mm * (3 * rm * rm + hm * hm) / 12 + ihub / 2,
                                              0.5 * mm * rm * rm + ihub)
                                  .asDiagonal();
  for (const colibri::RotorElement* rd : d.All<colibri::RotorElement>()) {
    const Eigen::Vector3d p = rd->shared().position;
    expected += own + 0.67 * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
  }
  // The URDF writes each part's elements to 5-6 significant digits (e.g.
  // 0.41646 for 0.416458): at most 5e-6 kg m^2 per element and part, 13 parts.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(Body(d).inertia(i, j), expected(i, j), 7e-5) << "element " << i << j;
  // README.md states the aircraft's inertia, blades included as their time
  // mean: diag(1.509, 3.600, 4.798) kg m^2 (to its 4 digits).
  const Eigen::Matrix3d total = Body(d).inertia + blades;
  EXPECT_NEAR(total(0, 0), 1.509, 5e-4);
  EXPECT_NEAR(total(1, 1), 3.600, 5e-4);
  EXPECT_NEAR(total(2, 2), 4.798, 5e-4);
}

TEST(Trv80Description, BladeIsAPlausibleHinglessBladeAndOwnershipIsConsistent) {
  const auto ac = colibri::LoadAircraft(kUrdf);
  const colibri::BladeElementRotor& rotor = BladeRotor(*ac, 1);
  const colibri::BladeElementRotorConfig& r = rotor.config();
  // A uniform 40 g blade outboard of the hinge (README.md): I_beta = M L^2/3,
  // S_beta = M L/2 with L = (1 - e) R (blade_element_rotor.hpp); exact up to
  // the rounding of a double.
  const double len = (1 - kE) * kR;
  EXPECT_DOUBLE_EQ(r.blade_mass, 0.040);
  EXPECT_NEAR(rotor.flap_inertia(), 0.040 * len * len / 3, 1e-15);
  EXPECT_NEAR(rotor.flap_moment(), 0.040 * len / 2, 1e-15);
  // trv80.md asks for a Lock number gamma = rho a c R^4 / I_beta of order 3-6
  // and a rotating flap frequency of 1.1-1.3 /rev. With the hinge offset
  // nu^2 = 1 + e R S_beta / I_beta + K_beta / (I_beta Omega^2)
  // (blade_element_rotor.hpp; Padfield eq. 3.9), here at the nominal 418 rad/s.
  // README.md: gamma = 4.11, nu = 1.200 (the last digits are the rounding of
  // K_beta to 59 N m/rad).
  const double ib = rotor.flap_inertia();
  const double gamma = kRho * kA * kChord * std::pow(kR, 4) / ib;
  const double nu = std::sqrt(1.0 + kE * kR * rotor.flap_moment() / ib +
                              r.flap_stiffness / (ib * 418.0 * 418.0));
  EXPECT_GE(gamma, 3.0);
  EXPECT_LE(gamma, 6.0);
  EXPECT_NEAR(gamma, 4.115, 0.001);
  EXPECT_GE(nu, 1.1);
  EXPECT_LE(nu, 1.3);
  EXPECT_NEAR(nu, 1.200, 0.001);
  // Ownership (blade_element_rotor.hpp): the blades' mass is in the URDF
  // stations, rotor_inertia is the polar inertia of everything spinning with
  // the rotor (the motor bell is the motor's J): two blades of
  // I_z = M (eR)^2 + 2 eR S_beta + I_beta and the hub's 0.00026 = 0.003638,
  // written 0.00364 (README.md); it must exceed Nb I_beta (the format's rule).
  const double iz = 0.040 * kE * kR * kE * kR + 2 * kE * kR * rotor.flap_moment() + ib;
  EXPECT_NEAR(r.rotor_inertia, 2 * iz + 0.00026, 5e-6);
  EXPECT_GT(r.rotor_inertia, 2 * ib);
  // The disk comparison rotor (trv80_rotor_disk.xml): the same I_beta and, with
  // its central hinge, the stiffness that gives the same nu at 418 rad/s:
  // K = (nu^2 - 1) I_beta Omega^2 = 94.9, written 95 (nu differs by 5e-4).
  const colibri::AircraftDescription dd = colibri::ParseAircraftFile(kDiskUrdf);
  ASSERT_FALSE(dd.All<colibri::DiskRotorElement>().empty());
  const colibri::DiskRotorConfig& dr = dd.All<colibri::DiskRotorElement>().front()->config;
  EXPECT_NEAR(dr.flap_inertia, ib, 1e-7);
  EXPECT_NEAR(std::sqrt(1.0 + dr.flap_stiffness / (dr.flap_inertia * 418.0 * 418.0)), nu, 1e-3);
}

class Trv80Hover : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    using Clock = std::chrono::steady_clock;
    ac_ = colibri::LoadAircraft(kUrdf).release();
    auto t0 = Clock::now();
    trim_ = new colibri::TrimResult(colibri::Trim(*ac_, colibri::TrimSpec{}));
    const double t_trim = std::chrono::duration<double>(Clock::now() - t0).count();
    colibri::LinearizeOptions lo;
    lo.bare_airframe = true;
    t0 = Clock::now();
    bare_ = new colibri::LinearModel(colibri::Linearize(*ac_, trim_->op, lo));
    const double t_lin = std::chrono::duration<double>(Clock::now() - t0).count();
    lo.bare_airframe = false;
    sas_ = new colibri::LinearModel(colibri::Linearize(*ac_, trim_->op, lo));
    lo.bare_airframe = true;
    lo.quasi_static_rotors = true;
    qs_ = new colibri::LinearModel(colibri::Linearize(*ac_, trim_->op, lo));
    disk_ = colibri::LoadAircraft(kDiskUrdf).release();
    dtrim_ = new colibri::TrimResult(colibri::Trim(*disk_, colibri::TrimSpec{}));
    lo.quasi_static_rotors = false;
    dbare_ = new colibri::LinearModel(colibri::Linearize(*disk_, dtrim_->op, lo));
    // The independent hover model of one pair (tests/support/hover_bemt.hpp):
    // a quarter of the weight, the model's coaxial coefficients (checked
    // against an independent quadrature in InducedVelocityIsCoaxialMomentumTheory).
    pair_ = new colibri::testing::CoaxialHover(colibri::testing::SolveCoaxialHover(
        Trv80Blade(), kMass * kG / 4, Delta(1), Delta(2), kNominal));
    std::printf("[timing] periodic trim of 8 blade rotors %.3f s (%d iterations), full "
                "linearization %.3f s (%zu states)\n",
                t_trim, trim_->iterations, t_lin, bare_->states.size());
  }
  static void TearDownTestSuite() {
    for (auto* p : {sas_, bare_, qs_, dbare_}) delete p;
    delete trim_;
    delete dtrim_;
    delete pair_;
    delete ac_;
    delete disk_;
  }
  static double X(const std::string& n) { return trim_->op.x[ac_->StateIndex(n)]; }
  static double Xd(const std::string& n) { return dtrim_->op.x[disk_->StateIndex(n)]; }
  // Rotor k's coaxial partner (1 <-> 2, 3 <-> 4, ...), the interference
  // coefficient delta the model uses on rotor k (inflow.hpp), and the total
  // induced velocity v0 + delta v0_partner [m/s] through rotor k (hover: the
  // wake overlap f = 1).
  static int Partner(int k) { return k % 2 == 1 ? k + 1 : k - 1; }
  static double Delta(int k) {
    return colibri::inflow::CoaxialCoefficient(BladeRotor(*ac_, k).config().inflow.coaxial);
  }
  static double VTotal(int k) {
    return X(Rotor(k) + ".v0") + Delta(k) * X(Rotor(Partner(k)) + ".v0");
  }
  // Outputs averaged over each rotor's revolution (the trim's orbit).
  static double Y(const std::string& n) {
    return colibri::RevolutionAveragedOutputs(*ac_, trim_->op)[ac_->OutputIndex(n)];
  }

  static colibri::Aircraft* ac_;
  static colibri::Aircraft* disk_;
  static colibri::TrimResult* trim_;
  static colibri::TrimResult* dtrim_;
  static colibri::LinearModel* bare_;
  static colibri::LinearModel* sas_;
  static colibri::LinearModel* qs_;
  static colibri::LinearModel* dbare_;
  static colibri::testing::CoaxialHover* pair_;
  // The independent model's values for rotor k (odd: lower, even: upper).
  static const colibri::testing::HoverLoads& Bemt(int k) { return pair_->loads[k % 2 ? 0 : 1]; }
  static double BemtOmega(int k) { return pair_->omega[k % 2 ? 0 : 1]; }
  // The steady Malpica motor (plugins/malpica_dc_motor, direct drive),
  // 0 = (K_e/R_a)(V - K_e Omega) - B Omega - Q, written for V at a speed and
  // torque, and for Omega at a voltage and torque.
  static double MotorVoltage(double omega, double q) { return kKe * omega + kRa * (q + kB * omega) / kKe; }
  static double MotorSpeed(double v, double q) { return (kKe * v - kRa * q) / (kKe * kKe + kRa * kB); }
};
colibri::Aircraft* Trv80Hover::ac_ = nullptr;
colibri::Aircraft* Trv80Hover::disk_ = nullptr;
colibri::TrimResult* Trv80Hover::trim_ = nullptr;
colibri::TrimResult* Trv80Hover::dtrim_ = nullptr;
colibri::LinearModel* Trv80Hover::bare_ = nullptr;
colibri::LinearModel* Trv80Hover::sas_ = nullptr;
colibri::LinearModel* Trv80Hover::qs_ = nullptr;
colibri::LinearModel* Trv80Hover::dbare_ = nullptr;
colibri::testing::CoaxialHover* Trv80Hover::pair_ = nullptr;

TEST_F(Trv80Hover, TrimBalancesWeightAndTorquesWithTwoRotorSpeeds) {
  ASSERT_TRUE(trim_->converged) << trim_->message;
  ASSERT_TRUE(dtrim_->converged) << dtrim_->message;
  ASSERT_TRUE(pair_->converged);
  // The periodic trim carries the blade harmonics (4 per blade state, the default).
  EXPECT_EQ(trim_->op.periodic_harmonics, 4);
  const double om_lower = X("motor1.omega"), om_upper = X("motor2.omega");
  for (int k = 1; k <= 8; ++k) {
    // The four pairs are alike (the aircraft's symmetry): every lower rotor at
    // one speed, every upper one at another, to the trim's convergence
    // (1e-8 scaled) and below.
    EXPECT_NEAR(X(Motor(k) + ".omega"), k % 2 ? om_lower : om_upper, 1e-7 * om_lower) << Motor(k);
  }
  // The speeds, thrusts and torques that carry the weight with each pair's
  // torques balanced, from the independent blade-element and coaxial momentum
  // model (tests/support/hover_bemt.hpp: a quarter of the weight per pair,
  // Q_lower = Q_upper, T_i = 2 rho A v_i (v_i + delta_i v_j)). The trim
  // imposes the force and yaw balance; what is tested is the rotor physics
  // that then fixes two speeds. That model leaves out the coning (beta0 ~
  // 0.6-0.7 deg: 1 - cos beta = 6-8e-5 on U_T, U_P and the thrust direction) and
  // integrates with Simpson's rule (1e-10) against the blade model's Gauss
  // rule: the loads at a given speed and inflow agree to ~1e-4, hence 5e-4 on
  // thrust and torque; the speeds, with T ~ Omega^2 at the trimmed inflow,
  // move by half the thrust error and the torque split by the same order:
  // 2e-4 (0.09 rad/s).
  for (int k : {1, 2}) {
    SCOPED_TRACE(Rotor(k));
    std::printf("[hover] %s: omega %.4f rad/s (independent model %.4f), thrust %.4f N (%.4f), "
                "torque %.5f N m (%.5f)\n", Rotor(k).c_str(), X(Motor(k) + ".omega"),
                BemtOmega(k), X(Rotor(k) + ".thrust"), Bemt(k).thrust, X(Rotor(k) + ".torque"),
                Bemt(k).torque);
    EXPECT_NEAR(X(Motor(k) + ".omega"), BemtOmega(k), 2e-4 * BemtOmega(k));
    EXPECT_NEAR(X(Rotor(k) + ".thrust"), Bemt(k).thrust, 5e-4 * Bemt(k).thrust);
    EXPECT_NEAR(X(Rotor(k) + ".torque"), Bemt(k).torque, 5e-4 * Bemt(k).torque);
  }
  // The lower rotor works in the upper one's wake (delta = 1 against 0.70 the
  // other way): at equal torque it carries less thrust at a higher speed.
  EXPECT_GT(om_lower, om_upper);
  EXPECT_LT(X("rotor1.thrust"), X("rotor2.thrust"));
  // The mixer's yaw channel sets the torque balance: the lower (odd) motors get
  // +5 V per unit ped, the upper ones -5 V (trv80.urdf), so their voltages
  // differ by 10 ped exactly (the mixer is linear; rounding only) ...
  const double ped = trim_->op.u[ac_->InputIndex("ped")];
  const double col = trim_->op.u[ac_->InputIndex("col")];
  EXPECT_NEAR(X("motor1.voltage") - X("motor2.voltage"), 2 * kPedGain * ped, 1e-9);
  // ... and the pedal and collective the trim needs are those of the voltages
  // that the steady motor equation gives at the independent model's speeds and
  // torque: V_l - V_u = 10 ped, (V_l + V_u)/2 = bias + 5 col. dV/dOmega = K_e
  // = 0.075 V s/rad times 2e-4 Omega (0.086 rad/s) is 6.5e-3 V, dV/dQ = R_a/K_e
  // = 1.4 V/(N m) times 5e-4 Q is 1e-3 V: 7.5e-3 V on each voltage, so 1.5e-3
  // on ped (the difference over 10) and on col (the mean over 5).
  const double vl = MotorVoltage(BemtOmega(1), Bemt(1).torque);
  const double vu = MotorVoltage(BemtOmega(2), Bemt(2).torque);
  EXPECT_GT(ped, 0.0);  // more voltage on the faster, lower rotors
  EXPECT_NEAR(ped, (vl - vu) / (2 * kPedGain), 1.5e-3);
  EXPECT_NEAR(col, (0.5 * (vl + vu) - kBias) / kColGain, 1.5e-3);
  // By symmetry no lateral or longitudinal input and a level attitude.
  for (const char* in : {"lat", "lon"})
    EXPECT_NEAR(trim_->op.u[ac_->InputIndex(in)], 0.0, 1e-9) << in;
  EXPECT_NEAR(X("body.phi"), 0.0, 1e-9);
  EXPECT_NEAR(X("body.theta"), 0.0, 1e-9);
  // The disk model shares the geometry, airfoil and inflow models: its hover
  // speeds differ only through the hinge (coning about an offset hinge, cos
  // beta ~ 1 - 8e-5), its lift law (a/2) sin 2 alpha against a alpha (a
  // relative 2 alpha^2 / 3 ~ 1e-3 at the mean alpha ~ 0.04 rad, hence 5e-4 on
  // the speed) and the quadrature; 0.2 % bounds these; a different blade or
  // inflow would be percents.
  EXPECT_NEAR(om_lower, Xd("motor1.omega"), 0.002 * Xd("motor1.omega"));
  EXPECT_NEAR(om_upper, Xd("motor2.omega"), 0.002 * Xd("motor2.omega"));
}

TEST_F(Trv80Hover, HoversAtTheNominalSpeed) {
  // README.md's design point: the mean of the eight hover speeds is
  // trv80.md's nominal rotor speed, 418 rad/s (3992 RPM). The collective is
  // written to 0.01 deg (components/trv80_rotor.xml), so the rounding leaves
  // the mean within 0.005 deg x |d mean / d theta0| of 418; the slope is
  // taken from the independent hover model (central difference, +-0.05 deg).
  ASSERT_TRUE(pair_->converged);
  double mean = 0.0;
  for (int k = 1; k <= 8; ++k) mean += X(Motor(k) + ".omega") / 8;
  colibri::testing::HoverBlade up = Trv80Blade(), dn = Trv80Blade();
  const double dth = 0.05 * kPi / 180;
  up.theta0 += dth;
  dn.theta0 -= dth;
  const auto pu = colibri::testing::SolveCoaxialHover(up, kMass * kG / 4, Delta(1), Delta(2), kNominal);
  const auto pd = colibri::testing::SolveCoaxialHover(dn, kMass * kG / 4, Delta(1), Delta(2), kNominal);
  ASSERT_TRUE(pu.converged && pd.converged);
  const double slope =  // rad/s per deg of collective
      (pu.omega[0] + pu.omega[1] - pd.omega[0] - pd.omega[1]) / 2 / (2 * 0.05);
  std::printf("[design] mean hover speed %.4f rad/s (%.2f rpm); d mean/d theta0 %.2f rad/s per "
              "deg\n", mean, mean * 30 / kPi, slope);
  EXPECT_LT(slope, 0.0);  // more pitch, less speed for the same thrust
  EXPECT_NEAR(mean, kNominal, 0.005 * std::abs(slope));
  // The independent model's mean, to the same rounding and its own 2e-4.
  EXPECT_NEAR(0.5 * (BemtOmega(1) + BemtOmega(2)), kNominal,
              0.005 * std::abs(slope) + 2e-4 * kNominal);
  // The nominal speed lies between the pair's two speeds (the lower rotor
  // faster, in the upper one's wake).
  EXPECT_GT(X("motor1.omega"), kNominal);
  EXPECT_LT(X("motor2.omega"), kNominal);
}

TEST_F(Trv80Hover, HoverLeavesTheDesignVoltageMargin) {
  // README.md's design point: K_e for a mean hover voltage of 75 % of the 12S
  // pack's nominal 44.4 V (33.3 V), R_a = K_e^2 / K_m^2 with the reference
  // motor's K_m^2 = 0.08^2/0.12, K_e rounded to 0.001 V s/rad (+-0.67 % of
  // 0.075, which moves the voltage in proportion: +-0.5 points) and R_a to
  // 0.005 ohm (+-2.4 % of the 1.9 V resistive drop: 0.1 point); hence
  // 75 +- 0.6 %.
  double vmean = 0.0, vmax = 0.0;
  for (int k = 1; k <= 8; ++k) {
    const double v = X(Motor(k) + ".voltage");
    vmean += v / 8;
    vmax = std::max(vmax, v);
  }
  EXPECT_NEAR(vmean / kPackNominal, 0.75, 0.006);
  // The faster (lower) motors need the most, still below 80 % of the nominal
  // voltage (the margin README.md asks for); and a full pack (50.4 V) is the
  // mixer's limit, far above.
  EXPECT_LT(vmax / kPackNominal, 0.80);
  // The mixer bias is the mean hover voltage written to 0.1 V: within 0.05 V,
  // so col trims within 0.01 of zero.
  EXPECT_NEAR(vmean, kBias, 0.05);
}

TEST_F(Trv80Hover, InducedVelocityIsCoaxialMomentumTheory) {
  // The interference coefficients at the TRV-80's spacing, 2 x 0.026822 m =
  // 0.1588 R (inflow.hpp): 1 on the lower rotor, and on the upper one the
  // flux fraction delta_ul(s) = (2/pi) int_s^inf [(2/k - k) K(k) - (2/k) E(k)]
  // dh, k^2 = 4/(4 + h^2): 0.70423 by an independent adaptive quadrature
  // (scipy.integrate.quad with scipy.special.ellipk/ellipe, computed for this
  // test); the model's 200-point Gauss rule agrees to 1e-5.
  const colibri::CoaxialConfig& upper = BladeRotor(*ac_, 2).config().inflow.coaxial;
  EXPECT_NEAR(upper.spacing, 2 * 0.026822 / kR, 1e-12);
  EXPECT_NEAR(Delta(2), 0.70423, 1e-5);
  EXPECT_DOUBLE_EQ(Delta(1), 1.0);
  // Steady Pitt-Peters in hover is momentum theory with the partner's flow
  // added (inflow.hpp: C_T = 2 lambda0 (lambda0 + lambda_int)): dimensional,
  // T = 2 rho A v0 (v0 + delta v0_partner) on each rotor. The inflow rows
  // converge to 1e-8 of their scale (C_T): 1e-7 relative.
  const double area = kPi * kR * kR;
  for (int k = 1; k <= 8; ++k) {
    const double t = X(Rotor(k) + ".thrust");
    EXPECT_NEAR(2 * kRho * area * X(Rotor(k) + ".v0") * VTotal(k), t, 1e-7 * t) << Rotor(k);
    // No first-harmonic inflow in hover (no hub moments).
    EXPECT_NEAR(X(Rotor(k) + ".v1c"), 0.0, 1e-9);
    EXPECT_NEAR(X(Rotor(k) + ".v1s"), 0.0, 1e-9);
  }
  // The lower rotor's own induced velocity is smaller than the upper one's
  // (it carries less thrust in more inflow); both are the independent hover
  // model's (tests/support/hover_bemt.hpp), to half its 5e-4 on the thrust
  // (v ~ sqrt(T)) and the torque split: 5e-4.
  EXPECT_LT(X("rotor1.v0"), X("rotor2.v0"));
  EXPECT_NEAR(X("rotor1.v0"), pair_->v[0], 5e-4 * pair_->v[0]);
  EXPECT_NEAR(X("rotor2.v0"), pair_->v[1], 5e-4 * pair_->v[1]);
  // The pair's induced-power factor: induced power sum T (v0 + v_int) over
  // that of two isolated rotors sharing its thrust, 2 (T/2)^1.5/sqrt(2 rho A).
  // The model's bounds (theory.md 7.3): 1.309 far apart (delta_ul = 0) and
  // sqrt(2) coplanar (delta = 1 both ways). The independent model's value
  // from its own thrusts and inflows, to their 5e-4 each: 1e-3.
  const double tp = X("rotor1.thrust") + X("rotor2.thrust");
  const double pi = X("rotor1.thrust") * VTotal(1) + X("rotor2.thrust") * VTotal(2);
  const double ideal = 2 * std::pow(tp / 2, 1.5) / std::sqrt(2 * kRho * area);
  const double kint = pi / ideal;
  const double kint_bemt =
      (Bemt(1).thrust * pair_->total[0] + Bemt(2).thrust * pair_->total[1]) / ideal;
  EXPECT_GT(kint, 1.309);
  EXPECT_LT(kint, std::sqrt(2.0));
  EXPECT_NEAR(kint, kint_bemt, 1e-3 * kint_bemt);
  // Rotor power: the revolution-mean aerodynamic power of the rotors against
  // the independent model's sum of Q Omega (its 5e-4 on Q and 2e-4 on Omega:
  // 1e-3), and the figure of merit against isolated rotors, the ideal power
  // 8 (T/8)^1.5 / sqrt(2 rho A) over it.
  double p_rotor = 0.0;
  for (int k = 1; k <= 8; ++k) p_rotor += Y(Rotor(k) + ".power");
  const double p_bemt = 4 * (Bemt(1).torque * BemtOmega(1) + Bemt(2).torque * BemtOmega(2));
  EXPECT_NEAR(p_rotor, p_bemt, 1e-3 * p_bemt);
  const double fm = 8 * std::pow(kMass * kG / 8, 1.5) / std::sqrt(2 * kRho * area) / p_rotor;
  std::printf("[hover] induced-power factor of a pair %.4f, rotor power %.1f W, figure of merit "
              "%.4f\n", kint, p_rotor, fm);
}

TEST_F(Trv80Hover, ConingAboutTheOffsetHingeIsTheMomentBalance) {
  // Steady hover coning of a hinged blade (small angles, blade_element_rotor.hpp
  // flap equation with beta_dot = 0): I_beta nu^2 Omega^2 beta0 = M_a, the
  // aerodynamic moment about the hinge. Blade element theory with the uniform
  // total inflow lambda = (v0 + v_int)/(Omega R): dT ~ (theta(r) r^2 - lambda r)
  // dr on [x0, 1], so M_a ~ R int (r - e) dT. The disk model's blade is
  // centrally hinged: M_a ~ R int r dT, with the same I_beta and (nearly) the
  // same nu. Hence, for the same rotor k of the two aircraft,
  //   beta0_blades / beta0_disk = [int (r - e) w / int r w] (nu_d / nu_b)^2
  //                               x (T_b / T_d) ... ~ 1,
  // w = theta(r) r^2 - lambda r, the speed ratio squared cancelling against
  // the thrust (equal to 1e-4 between the models). Both are small-angle
  // estimates of the same kind, and the ratio cancels most of what they
  // neglect (drag, phi^2 ~ 0.4 %); 2 %. Checked on a lower and an upper rotor,
  // whose inflow ratios differ (0.054 and 0.050).
  const double th0 = kTheta0, tw = kTwist;
  const colibri::BladeElementRotor& rotor = BladeRotor(*ac_, 1);
  const double ib = rotor.flap_inertia();
  for (int k : {1, 2}) {
    const double beta_b = Y(Rotor(k) + ".beta0"), beta_d = Xd(Rotor(k) + ".beta0");
    const double om_b = X(Motor(k) + ".omega"), om_d = Xd(Motor(k) + ".omega");
    const double lam = VTotal(k) / (om_b * kR);
    double num = 0.0, den = 0.0;
    for (int i = 0; i < 2000; ++i) {  // midpoint rule, error ~1e-7
      const double r = kX0 + (1 - kX0) * (i + 0.5) / 2000;
      const double w = (th0 + tw * r) * r * r - lam * r;
      num += (r - kE) * w;
      den += r * w;
    }
    const double nu2_b = 1 + kE * kR * rotor.flap_moment() / ib +
                         rotor.config().flap_stiffness / (ib * om_b * om_b);
    const double nu2_d = 1 + 95.0 / (ib * om_d * om_d);  // trv80_rotor_disk.xml: K_beta = 95
    EXPECT_NEAR(beta_b / beta_d, num / den * nu2_d / nu2_b, 0.02 * beta_b / beta_d) << Rotor(k);
  }
  // The blade model's coning itself, from its steady flap equation
  // (blade_element_rotor.hpp; beta_dot = 0, body still):
  // Omega^2 sin beta (eR S_beta + I_beta cos beta) + K_beta beta + S_beta g
  // = M_a (the blade's weight, which the rotor owns), i.e.
  // beta0 = (M_a - S_beta g) / (I_beta nu^2 Omega^2) to (2/3) beta^2 ~ 6e-5, with M_a the
  // thrust moment about the hinge of the independent hover model at its own
  // speed and inflow (tests/support/hover_bemt.hpp: its 5e-4 on the loads and
  // 2e-4 on Omega^2); 1e-3.
  for (int k : {1, 2}) {
    const double om = BemtOmega(k);
    const double ma =
        colibri::testing::BladeElementHover(Trv80Blade(), om, pair_->total[k % 2 ? 0 : 1], kE)
            .flap_moment;
    const double nu2 =
        1 + kE * kR * rotor.flap_moment() / ib + rotor.config().flap_stiffness / (ib * om * om);
    const double beta = (ma - rotor.flap_moment() * 9.80665) / (ib * nu2 * om * om);
    EXPECT_NEAR(Y(Rotor(k) + ".beta0"), beta, 1e-3 * beta) << Rotor(k);
  }
}

TEST_F(Trv80Hover, MotorsTurnAtTheSpeedTheirSteadyEquationGives) {
  // The steady Malpica DC motor (plugins/malpica_dc_motor, direct drive),
  // 0 = (K_e/R_a)(V - K_e Omega) - B Omega - Q, solved for the speed at the
  // trimmed voltage and the torque of the independent hover model
  // (tests/support/hover_bemt.hpp, not the trim's own torque state):
  // Omega = (K_e V - R_a Q)/(K_e^2 + R_a B). Its 5e-4 on Q (6.6e-4 N m) moves
  // Omega by R_a/K_e^2 x 6.6e-4 = 0.012 rad/s; 0.015.
  for (int k = 1; k <= 8; ++k) {
    const double v = X(Motor(k) + ".voltage");
    EXPECT_NEAR(X(Motor(k) + ".omega"), MotorSpeed(v, Bemt(k).torque), 0.015) << Motor(k);
  }
  // Energy: the electrical power V i = Q Omega + i^2 R_a + B Omega^2 in steady
  // state (the plugin's energy statement), with the steady current
  // i = (Q + B Omega)/K_e, from the independent model's Q and Omega: their
  // 5e-4 and 2e-4, 1e-3 of the total.
  double p = 0.0, expected = 0.0;
  for (int k = 1; k <= 8; ++k) {
    p += Y(Motor(k) + ".electrical_power");
    const double om = BemtOmega(k), q = Bemt(k).torque, i = (q + kB * om) / kKe;
    expected += q * om + i * i * kRa + kB * om * om;
  }
  EXPECT_NEAR(p, expected, 1e-3 * expected);
  std::printf("[hover] electrical power %.1f W\n", p);
}

// The second Markov parameter A B: the initial angular (or heave) acceleration
// curvature per unit input, since a voltage moves the rotor speed first.
TEST_F(Trv80Hover, PilotInputsMoveTheAircraftTheConventionalWay) {
  const colibri::LinearModel& lm = *bare_;
  const Eigen::MatrixXd ab = lm.A * lm.B;
  const int p = Row(lm, "body.p"), q = Row(lm, "body.q"), r = Row(lm, "body.r"),
            w = Row(lm, "body.w");
  // Conventions of examples/quadrotor: lat + rolls right, lon + pitches nose up,
  // col + climbs (w < 0 in FRD), ped + yaws nose right.
  EXPECT_GT(ab(p, In(lm, "lat")), 0.0);
  EXPECT_GT(ab(q, In(lm, "lon")), 0.0);
  EXPECT_LT(ab(w, In(lm, "col")), 0.0);
  // Yaw: a voltage step changes the current, hence the motor torque and its
  // reaction on the airframe, at once (no armature inductance): B itself.
  EXPECT_GT(lm.B(r, In(lm, "ped")), 0.0);
  // Each input is nearly decoupled from the other axes. Not exactly: every lower
  // rotor turns ccw and every upper one cw, so the hub z offsets (+-0.027 m)
  // couple roll and pitch through the flapping (README.md); 1e-3 of the
  // on-axis value bounds it (observed below 1e-15: the mirror-image pairs cancel it).
  EXPECT_LT(std::abs(ab(q, In(lm, "lat"))), 1e-3 * ab(p, In(lm, "lat")));
  EXPECT_LT(std::abs(ab(r, In(lm, "lat"))), 1e-3 * ab(p, In(lm, "lat")));
  EXPECT_LT(std::abs(ab(p, In(lm, "lon"))), 1e-3 * ab(q, In(lm, "lon")));
  EXPECT_LT(std::abs(ab(r, In(lm, "lon"))), 1e-3 * ab(q, In(lm, "lon")));
  // The pedal moves the heave too: it speeds the lower rotors and slows the
  // upper ones, which work at different speeds and inflows, so their thrust
  // changes no longer cancel (they did to 1e-4 without interference).
  // Observed 5.2 % of the collective's effect; bounded at 10 %.
  EXPECT_LT(std::abs(ab(w, In(lm, "ped"))), 0.1 * std::abs(ab(w, In(lm, "col"))));
}

TEST_F(Trv80Hover, HeaveDampingIsTheCoaxialBladeElementMomentumValue) {
  // Z_w with the rotor speeds held, the blades in their quasi-static flap (the
  // quasi-static-rotor model) and the inflow quasi-steady too: the inflow
  // states (first-order lags of ~13 ms) residualized from that model's A,
  // Z_w = A_ww - A_wI A_II^-1 A_Iw.
  // Per pair in hover (dimensional, climb velocity w up the shaft):
  //   blade element:  dT_i = -rho A Omega_i R s (dw + dv_i + delta_i dv_j),
  //   momentum:       dT_i = 2 rho A [dv_i V_i + v_i (dw + dv_i + delta_i dv_j)],
  // V_i = v_i + delta_i v_j the total inflow, s = (sigma a / 4)(1 - x0^2) (the
  // small-angle thrust slope with root cutout x0 = 0.15; Padfield, Helicopter
  // Flight Dynamics, eq. 4.47 for x0 = 0 and one rotor), solved for dT_1 +
  // dT_2 per unit dw; Z_w = 4 (dT_1 + dT_2)/dw / m. The closed form is
  // small-angle and drops the drag's share of the thrust: inflow angles
  // phi ~ lambda/x ~ 0.06 (phi^2 ~ 0.4 %) and c_d/c_l phi ~ 0.4 %, so 2 %.
  const double sigma = 2 * kChord / (kPi * kR);
  const double s = sigma * kA / 4 * (1 - kX0 * kX0);
  const double area = kPi * kR * kR;
  // Unknowns (dv_1, dv_2) for dw = 1: each rotor's two relations give
  //   [2 rho A (V_i + v_i) + rho A Omega_i R s] dv_i
  //     + [2 rho A v_i + rho A Omega_i R s] delta_i dv_j = -(2 rho A v_i + rho A Omega_i R s).
  Eigen::Matrix2d m;
  Eigen::Vector2d rhs;
  const int rk[2] = {1, 2};
  for (int i = 0; i < 2; ++i) {
    const int k = rk[i];
    const double v = X(Rotor(k) + ".v0"), vt = VTotal(k);
    const double be = kRho * area * X(Motor(k) + ".omega") * kR * s;
    m(i, i) = 2 * kRho * area * (vt + v) + be;
    m(i, 1 - i) = (2 * kRho * area * v + be) * Delta(k);
    rhs[i] = -(2 * kRho * area * v + be);
  }
  const Eigen::Vector2d dv = m.partialPivLu().solve(rhs);
  double dtdw = 0.0;
  for (int i = 0; i < 2; ++i) {
    const int k = rk[i];
    dtdw += -kRho * area * X(Motor(k) + ".omega") * kR * s * (1 + dv[i] + Delta(k) * dv[1 - i]);
  }
  const double zw = 4 * dtdw / kMass;
  std::vector<int> inflow;
  for (size_t i = 0; i < qs_->states.size(); ++i) {
    const std::string& n = qs_->states[i];
    if (n.find(".v0") != std::string::npos || n.find(".v1") != std::string::npos)
      inflow.push_back(static_cast<int>(i));
  }
  // 8 rotors x 3 Pitt-Peters states, each as 2H + 1 = 9 harmonics of its own
  // rotor's azimuth (H = 4, periodic.hpp): 216.
  ASSERT_EQ(inflow.size(), 216u);
  const int w = Row(*qs_, "body.w");
  const long ni = static_cast<long>(inflow.size());
  Eigen::MatrixXd aii(ni, ni);
  Eigen::VectorXd awi(ni), aiw(ni);
  for (long a = 0; a < ni; ++a) {
    awi[a] = qs_->A(w, inflow[size_t(a)]);
    aiw[a] = qs_->A(inflow[size_t(a)], w);
    for (long b = 0; b < ni; ++b) aii(a, b) = qs_->A(inflow[size_t(a)], inflow[size_t(b)]);
  }
  const double heave = qs_->A(w, w) - awi.dot(aii.partialPivLu().solve(aiw));
  EXPECT_NEAR(heave, zw, 0.02 * std::abs(zw));
  std::printf("[hover] heave damping %.5f /s, closed form %.5f /s\n", heave, zw);
}

TEST_F(Trv80Hover, BareAirframeHasTheClassicHoverModes) {
  // A multirotor in hover: an unstable low-frequency oscillation in pitch and one
  // in roll (speed stability M_u, L_v against the damping M_q, L_p), a heave
  // subsidence, everything else stable or neutral (position, heading, the
  // azimuths).
  int unstable_pairs = 0;
  for (const auto& mode : bare_->modes)
    if (mode.eigenvalue.real() > 1e-7 && mode.eigenvalue.imag() > 0.0) ++unstable_pairs;
  EXPECT_EQ(unstable_pairs, 2) << "one hover oscillation in pitch, one in roll";
  EXPECT_EQ(bare_->states.size(), 532u)
      << "12 body, 8 motor, 8 azimuth, 8 x 3 x 9 inflow harmonics, 8 x 2 x 2 x 9 blade harmonics";
  // The oscillations are the classic hover cubic (Padfield, Helicopter Flight
  // Dynamics, 2nd ed., section 4.4: the roots of det(sI - A3) with A3 the
  // (u, q, theta) block, X_u, X_q, -g, M_u, M_q, and likewise (v, p, phi) in
  // roll) of the body-only model: the quasi-static-rotor model with its motor
  // and inflow states made quasi-steady (residualized) and the neutral states
  // (position, heading, azimuths; nothing depends on them, checked) left out.
  // Residualizing the motor lag (pole ~ -14 /s) and the inflow (~ -77 /s) in
  // loops at |lambda| ~ 1-1.3 rad/s changes the roots by O(|lambda| / 14) ~ 9 %:
  // 10 % of |lambda|. The quasi-static-rotor model's modes are compared (the
  // full model's differ from them by < 5 %: QuasiStaticRotorsKeepTheBodyModes).
  const colibri::LinearModel& m = *qs_;
  std::vector<int> keep, fast;
  for (const char* s : {"body.u", "body.v", "body.w", "body.p", "body.q", "body.r", "body.phi",
                        "body.theta"})
    keep.push_back(Row(m, s));
  for (size_t i = 0; i < m.states.size(); ++i) {
    const std::string& n = m.states[i];
    const bool neutral = n.find(".psi") != std::string::npos || n == "body.x" ||
                         n == "body.y" || n == "body.z";
    if (neutral) {  // no row depends on a neutral state
      EXPECT_LT(m.A.col(static_cast<long>(i)).cwiseAbs().maxCoeff(), 1e-9) << n;
    }
    if (n.rfind("body.", 0) == 0 || neutral) continue;
    fast.push_back(static_cast<int>(i));
  }
  ASSERT_EQ(fast.size(), 224u);  // 8 motor speeds, 8 x 3 x 9 inflow harmonics
  const auto block = [&](const std::vector<int>& r, const std::vector<int>& c) {
    Eigen::MatrixXd b(static_cast<long>(r.size()), static_cast<long>(c.size()));
    for (size_t i = 0; i < r.size(); ++i)
      for (size_t j = 0; j < c.size(); ++j) b(static_cast<long>(i), static_cast<long>(j)) = m.A(r[i], c[j]);
    return b;
  };
  const Eigen::MatrixXd ar = block(keep, keep) -
                             block(keep, fast) * block(fast, fast).partialPivLu().solve(block(fast, keep));
  const auto cubic = [&](int vel, int rate, int angle) {  // indices into keep
    Eigen::Matrix3d a3;
    const int idx[3] = {vel, rate, angle};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a3(i, j) = ar(idx[i], idx[j]);
    const Eigen::Vector3cd ev = Eigen::EigenSolver<Eigen::Matrix3d>(a3).eigenvalues();
    for (int i = 0; i < 3; ++i)
      if (ev[i].imag() > 0.0) return ev[i];
    return std::complex<double>(0.0, 0.0);
  };
  const auto qs = BodyModes(*qs_);
  const auto nearest = [&](std::complex<double> z) {
    std::complex<double> best = qs.front();
    for (const auto& q : qs)
      if (std::abs(q - z) < std::abs(best - z)) best = q;
    return best;
  };
  const std::complex<double> pitch = cubic(0, 4, 7), roll = cubic(1, 3, 6);
  std::printf("[modes] hover cubic: pitch %.4f%+.4fi (model %.4f%+.4fi), roll %.4f%+.4fi "
              "(model %.4f%+.4fi)\n",
              pitch.real(), pitch.imag(), nearest(pitch).real(), nearest(pitch).imag(),
              roll.real(), roll.imag(), nearest(roll).real(), nearest(roll).imag());
  for (const auto& z : {pitch, roll}) {
    ASSERT_GT(z.imag(), 0.0);
    EXPECT_GT(z.real(), 0.0);  // the cubic's oscillation is unstable too
    EXPECT_LT(std::abs(nearest(z) - z), 0.1 * std::abs(z)) << z << " " << nearest(z);
  }
}

// The flap-mode constants of the TRV-80 blade about its offset hinge
// (blade_element_rotor.hpp; U_P = beta' (r - e) R + v, U_T = Omega r R):
// J = int_{x0}^{1} r (r - e)^2 dr (flap damping about the hinge),
// K = int r^2 (r - e) dr (hinge moment of an inflow r v_1, and first moment of
// the lift of a flap rate), P = int r^3 dr (first moment of the lift of r v_1).
double FlapJ() {
  const auto f = [](double r) { return r * r * r * r / 4 - 2 * kE * r * r * r / 3 + kE * kE * r * r / 2; };
  return f(1.0) - f(kX0);
}
double FlapK() {
  const auto f = [](double r) { return r * r * r * r / 4 - kE * r * r * r / 3; };
  return f(1.0) - f(kX0);
}
double FlapP() { return (1.0 - kX0 * kX0 * kX0 * kX0) / 4; }
double Nu2(const colibri::BladeElementRotor& rotor, double om) {
  const double ib = rotor.flap_inertia();
  return 1 + kE * kR * rotor.flap_moment() / ib + rotor.config().flap_stiffness / (ib * om * om);
}
// The eigenvalue of the list nearest to z.
std::complex<double> Nearest(const colibri::LinearModel& lm, std::complex<double> z) {
  double best = 1e300;
  std::complex<double> found;
  for (const auto& m : lm.modes)
    if (std::abs(m.eigenvalue - z) < best) best = std::abs(m.eigenvalue - z), found = m.eigenvalue;
  return found;
}

TEST_F(Trv80Hover, RotorModesAreTheBladeFlapEquation) {
  // A blade flapping in hover about its offset hinge (small angles, body still,
  // blade_element_rotor.hpp): I_beta beta'' + I_beta nu^2 Omega^2 beta =
  // -(1/2) rho c a Omega R^4 (J beta' + K v/R) from dF_n = -1/2 rho c a U_T U_P,
  // with v the inflow perturbation along the blade (r v at station r).
  // Two-bladed rotor: the differential (teetering) mode beta_1 = -beta_2
  // changes no thrust, so v0 does not touch it. Tolerances (both checks): the
  // closed forms drop the inflow angle and the drag in dF_n/dU_P (phi alpha,
  // c_d/a: ~0.5 %), so 1.5 % on the real part; the frequency is nu Omega to
  // (1 - zeta^2) terms that they keep: 0.3 %. (The body, ~10^3 times the
  // blades' flap inertia, hardly moves at these frequencies.)
  const colibri::BladeElementRotor& rotor = BladeRotor(*ac_, 1);
  const double ib = rotor.flap_inertia();
  const double gamma = kRho * kA * kChord * std::pow(kR, 4) / ib;
  const double j = FlapJ(), kk = FlapK(), pp = FlapP();
  const double m1 = colibri::inflow::kApparentMass1;

  // (1) Where the closed form's premise holds: the same aircraft with uniform
  // inflow (no inflow harmonic at all), v = 0: lambda = -(gamma/4) J Omega
  // +- i sqrt(nu^2 Omega^2 - ((gamma/4) J Omega)^2). The harmonic model carries
  // it (and its copies + n i Omega).
  {
    colibri::AircraftDescription d = colibri::ParseAircraftFile(kUrdf);
    for (colibri::RotorElement* r : d.All<colibri::RotorElement>())
      r->shared().inflow.model = colibri::InflowModel::kUniform;
    const auto ac = colibri::BuildAircraft(d);
    const colibri::TrimResult t = colibri::Trim(*ac, colibri::TrimSpec{});
    colibri::LinearizeOptions lo;
    lo.bare_airframe = true;
    const colibri::LinearModel lm = colibri::Linearize(*ac, t.op, lo);
    const double om = t.op.x[ac->StateIndex("motor1.omega")];
    const double re = -gamma / 4 * j * om;
    const double im = std::sqrt(Nu2(rotor, om) * om * om - re * re);
    const std::complex<double> found = Nearest(lm, {re, im});
    std::printf("[modes] uniform inflow: teetering %.3f%+.3fi, closed form %.3f%+.3fi\n",
                found.real(), found.imag(), re, im);
    EXPECT_NEAR(found.real(), re, 0.015 * std::abs(re)) << found;
    EXPECT_NEAR(found.imag(), im, 0.003 * im) << found;
  }

  // (2) Pitt-Peters (the example): the tilted disc of the teetering mode has a
  // hub moment, and the first-harmonic inflow answers it. With W = (v1c + i
  // v1s) e^{-i psi} the inflow in the rotating frame (blade 1 feels r Re W,
  // blade 2 -r Re W), the forcing C_1c + i C_1s = sum_k int r e^{i psi_k} dF_k
  // / (rho pi R^3 (Omega R)^2) = -(c a / (pi Omega R^2)) e^{i psi} (K R beta' +
  // P Re W) (inflow.hpp's C_1c, C_1s) and the harmonic rows of (PP) in hover,
  // (M_1/Omega) dv_h/dt + (V/2) v_h = Omega R C_h with V = lambda + lambda_0
  // (lambda = lambda_0 + lambda_int), become time-invariant (isotropic M and L
  // in hover, the moment always along the blade):
  //   dW/dt = -(i Omega + Omega V / (2 M_1)) W - (Omega c a / (pi M_1)) (K beta' + P Re W / R),
  //   beta'' = -nu^2 Omega^2 beta - (gamma/2) Omega (J beta' + K Re W / R),
  // four real states (beta, beta', Re W, Im W). The inflow poles sit at
  // -Omega V / (2 M_1) +- i Omega in the rotating frame, near the flap mode's
  // nu Omega: the coupling moves the mode well beyond the tolerances (checked).
  // The root nearest the uncoupled one is the flap mode (observed -39.6 +
  // 499.0i on each lower rotor, against -83.2 + 506.3i uncoupled); the other
  // root is the inflow mode (-359 + 386i; the model's -357.5 + 386.8i). The
  // -79.3 + 500.1i the averaged-inflow test used to find is not this mode.
  const double om = X("motor1.omega");
  const double lam0 = X("rotor1.v0") / (om * kR);
  const double lam = lam0 + Delta(1) * X("rotor2.v0") / (om * kR);
  const double vm = lam + lam0;
  Eigen::Matrix4d a4 = Eigen::Matrix4d::Zero();
  const double g4 = om * kChord * kA / (kPi * m1);
  a4(0, 1) = 1.0;
  a4(1, 0) = -Nu2(rotor, om) * om * om;
  a4(1, 1) = -gamma / 2 * j * om;
  a4(1, 2) = -gamma / 2 * om * kk / kR;
  a4(2, 1) = -g4 * kk;
  a4(2, 2) = -om * vm / (2 * m1) - g4 * pp / kR;
  a4(2, 3) = om;
  a4(3, 2) = -om;
  a4(3, 3) = -om * vm / (2 * m1);
  const Eigen::Vector4cd ev = Eigen::EigenSolver<Eigen::Matrix4d>(a4).eigenvalues();
  const double re0 = -gamma / 4 * j * om;
  const std::complex<double> closed(re0, std::sqrt(Nu2(rotor, om) * om * om - re0 * re0));
  std::complex<double> red = ev[0];
  for (int i = 1; i < 4; ++i)
    if (std::abs(ev[i] - closed) < std::abs(red - closed)) red = ev[i];
  const std::complex<double> found = Nearest(*bare_, red);
  std::printf("[modes] Pitt-Peters: teetering %.3f%+.3fi, reduced model %.3f%+.3fi (its roots "
              "%.3f%+.3fi, %.3f%+.3fi), without the inflow %.3f%+.3fi\n",
              found.real(), found.imag(), red.real(), red.imag(), ev[0].real(), ev[0].imag(),
              ev[2].real(), ev[2].imag(), closed.real(), closed.imag());
  EXPECT_GT(std::abs(red.imag() - closed.imag()), 0.003 * closed.imag());  // the coupling matters
  EXPECT_NEAR(found.real(), red.real(), 0.015 * std::abs(red.real())) << found;
  EXPECT_NEAR(found.imag(), red.imag(), 0.003 * red.imag()) << found;

  // Every rotor and inflow mode is stable and well damped: the 288 blade
  // harmonics (8 rotors x 2 blades x 2 states x 9) and the 216 Pitt-Peters
  // harmonics (8 rotors x 3 states x 9) give the 504 modes faster than
  // 40 rad/s (nothing lies between 20 and 40 rad/s; the motor modes are at
  // 14), all with Re < -10 /s (the slowest, the fixed-frame copies, ~ -38 /s;
  // the inflow modes' lags are ~13 ms).
  int fast_modes = 0;
  for (const auto& m : bare_->modes)
    if (m.frequency > 40.0) {
      ++fast_modes;
      EXPECT_LT(m.eigenvalue.real(), -10.0) << m.eigenvalue;
    }
  EXPECT_EQ(fast_modes, 504);
}

TEST_F(Trv80Hover, QuasiStaticRotorsKeepTheBodyModes) {
  // The slowest blade modes (|lambda| ~ 82 rad/s, their fixed-frame copies
  // close to the Pitt-Peters inflow lag at 77 rad/s) are an order faster
  // than the body modes (< 7 rad/s): residualizing them (quasi-static rotors)
  // changes the body modes by O(|lambda_body| / |lambda_blade|) ~ 7 %, and less
  // where the rotor is not involved: 5 % (observed 2.8 % on the roll
  // subsidence, 0.6 % or less elsewhere). 244 states: 12 body, 8 motor,
  // 8 azimuth, 8 x 3 x 9 inflow harmonics (the inflow states are kept).
  EXPECT_EQ(qs_->states.size(), 244u);
  const auto full = BodyModes(*bare_), qs = BodyModes(*qs_);
  ASSERT_EQ(full.size(), qs.size());
  ASSERT_EQ(full.size(), 6u);  // yaw, heave, pitch and roll oscillations, 2 subsidences
  for (size_t i = 0; i < full.size(); ++i)
    EXPECT_LT(std::abs(full[i] - qs[i]), 0.05 * std::abs(full[i])) << full[i] << " " << qs[i];
}

TEST_F(Trv80Hover, OffsetHingeAddsRotorDampingOverTheDiskModel) {
  // README.md's comparison. Same nu, same I_beta; the offset hinge lowers the
  // blade's effective Lock number (the aerodynamic flap damping about the hinge
  // is int r (r - e)^2 = 0.188 against int r^3 = 0.250 for the central hinge),
  // so the tip-path plane lags a body rate more and the hub moment that damps
  // it is larger: stronger pitch and roll subsidences. With uniform inflow
  // the difference was 13 % (pitch) and 22 % (roll); with Pitt-Peters inflow
  // on both models the first-harmonic inflow answers the hub moment and takes
  // up part of it: observed -3.477 and -5.170 /s (blades) against -3.318 and
  // -4.861 (disk), 4.8 % and 6.4 %. Asked: at least 3 %.
  const auto b = BodyModes(*bare_), d = BodyModes(*dbare_);
  ASSERT_EQ(b.size(), 6u);
  ASSERT_EQ(d.size(), 6u);
  const auto subsidence = [](const std::vector<std::complex<double>>& m, int which) {
    std::vector<double> re;
    for (const auto& z : m)
      if (z.imag() == 0.0 && z.real() < -2.0) re.push_back(z.real());
    std::sort(re.begin(), re.end());  // roll (faster) first, then pitch
    return re.at(static_cast<size_t>(which));
  };
  EXPECT_LT(subsidence(b, 0), 1.03 * subsidence(d, 0));  // roll
  EXPECT_LT(subsidence(b, 1), 1.03 * subsidence(d, 1));  // pitch
  // Heave is the rotors' thrust only: the same subsidence to 1 % (observed
  // -0.5472 against -0.5460, 0.2 %).
  const auto heave = [](const std::vector<std::complex<double>>& m) {
    for (const auto& z : m)
      if (z.imag() == 0.0 && z.real() < -0.3 && z.real() > -1.0) return z.real();
    return 0.0;
  };
  EXPECT_NEAR(heave(b), heave(d), 0.01 * std::abs(heave(d)));
}

TEST(Trv80CentralHinge, BladeModelWithTheDiskHingeHasTheDiskBodyModes) {
  // The blade model given the disk model's flap (central hinge, K_beta = 95 N
  // m/rad, the same I_beta = 0.0012325) must have the disk model's body modes:
  // the two then differ only in the dynamic (two-bladed, periodic) against
  // quasi-steady flapping and in quadrature. The blade rotor owns its blades'
  // mass (blade_element_rotor.hpp), which the disk aircraft keeps in its
  // links (2 x 40 g a rotor): the blades keep their 40 g and S_beta (0.040 x
  // 0.9 R / 2) and are given I_beta explicitly, so both aircraft weigh 27.99
  // kg with the same blade mass at the hubs. (A uniform blade of that I_beta,
  // 3 I_beta / R^2 = 32.4 g, made the aircraft 0.12 kg lighter and its roll
  // inertia 1.5 % smaller.) Left: the blades' polar inertia, I_beta here
  // against the links' 0.001689 (8 x 2 x 0.00046 = 0.007 kg m^2, < 0.3 % of
  // any axis). Observed with uniform inflow on both: within 2.6 % (roll
  // subsidence); 4 %. With Pitt-Peters, the blade model's inflow harmonics
  // of H = 4 (the 2/rev inflow of two-bladed rotors, which the disk's
  // fixed-frame v0, v1c, v1s cannot carry) moved the yaw and roll
  // subsidences 5.6 % and 4.3 % from the disk's: physics the disk lacks, so
  // the comparison is made at H = 1 below, where the blade model carries
  // what the disk does (first-harmonic flapping, the inflow's mean).
  colibri::AircraftDescription d = colibri::ParseAircraftFile(kUrdf);
  ASSERT_EQ(d.All<colibri::BladeElementRotorElement>().size(), 8u);
  for (colibri::BladeElementRotorElement* r : d.All<colibri::BladeElementRotorElement>()) {
    r->config.hinge_offset = 0.0;
    r->config.blade_mass = 0.040;
    r->config.flap_moment = 0.040 * 0.9 * kR / 2;
    r->config.flap_inertia = 0.0012325;
    r->config.flap_stiffness = 95.0;
  }
  const auto ac = colibri::BuildAircraft(d);
  // H = 1: the blade model's content restricted to the disk model's — first-
  // harmonic flapping and inflow with its mean (a two-bladed rotor's inflow
  // has no 1/rev forcing in hover) — so that the premise holds.
  colibri::TrimSpec ts;
  ts.periodic.harmonics = 1;
  const colibri::TrimResult t = colibri::Trim(*ac, ts);
  colibri::LinearizeOptions lo;
  lo.bare_airframe = true;
  colibri::LinearizeOptions lo1 = lo;
  lo1.periodic.harmonics = 1;
  const colibri::LinearModel lm = colibri::Linearize(*ac, t.op, lo1);
  const auto disk = colibri::LoadAircraft(kDiskUrdf);
  const colibri::TrimResult td = colibri::Trim(*disk, colibri::TrimSpec{});
  const colibri::LinearModel ld = colibri::Linearize(*disk, td.op, lo);
  const auto b = BodyModes(lm), dm = BodyModes(ld);
  ASSERT_EQ(b.size(), dm.size());
  for (size_t i = 0; i < b.size(); ++i)
    EXPECT_LT(std::abs(b[i] - dm[i]), 0.04 * std::abs(dm[i])) << b[i] << " " << dm[i];
}

TEST_F(Trv80Hover, SasStabilizesEveryMode) {
  // With the SAS every mode is stable or neutral (|lambda| < 1e-7: position,
  // heading with yaw-rate feedback only, the azimuths), with a margin: no
  // non-neutral mode slower than 0.05 /s (a time to half of 14 s at most).
  for (const auto& mode : sas_->modes) {
    if (std::abs(mode.eigenvalue) < 1e-7) continue;
    EXPECT_LT(mode.eigenvalue.real(), -0.05) << mode.eigenvalue;
  }
  // Sensible damping (README.md's SAS design: attitude loops of ~5 rad/s with
  // damping 0.7 in a single-axis estimate): every oscillatory body mode
  // (below 20 rad/s) damped at least 0.5, the design's 0.7 less what the motor
  // lag (tau ~ 75 ms: 20-35 deg of phase at 5-10 rad/s) may take.
  int oscillatory = 0;
  for (const auto& mode : sas_->modes)
    if (mode.frequency < 20.0 && mode.eigenvalue.imag() > 1e-6) {
      ++oscillatory;
      EXPECT_GT(mode.damping, 0.5) << mode.eigenvalue;
    }
  EXPECT_EQ(oscillatory, 2) << "the pitch and roll attitude loops";
}

// The linear model against time marching: tests/examples/trv80_consistency_test.cpp.

}  // namespace
