#pragma once
// A four-rotor aircraft of individual-blade rotors running at four different
// constant speeds, controlled by collective and cyclic pitch (issue 5's
// dissimilar-speed case). The rotor speeds 140, 151.3, 163.7 and 172.9 rad/s
// have no common period (no ratio of small integers), two rotors have three
// blades and two have two, and the blades are hinged with an offset and a
// root spring. The numbers describe a generic 20 kg vehicle (not a
// particular product) and are chosen to be physically plausible:
//   R = 0.5 m, c = 0.07 m: σ = 0.134 (3 blades), 0.089 (2 blades);
//   tip speeds 70–86 m/s; hover C_T/σ ≈ 0.07–0.14;
//   blade mass 0.1 kg uniform outboard of e = 0.05: I_β = 0.0075 kg m²,
//   Lock number ρacR⁴/I_β ≈ 4.1; K_β = 20 N m/rad: ν_β ≈ 1.09–1.11 /rev.
// Layout (body FRD, X configuration, hubs 0.1 m above the CG):
//   rotor1 front-right ccw 3 blades   rotor3 front-left cw  2 blades
//   rotor4 rear-right  cw  2 blades   rotor2 rear-left  ccw 3 blades
// Pilot inputs lat (+ rolls right), lon (+ pitches nose up), col (+ climbs),
// ped (+ yaws nose right). Effectors rotorK.theta0, theta1c, theta1s [rad]:
// col → θ0; ped → θ0 of the ccw rotors up and the cw down (a ccw rotor's
// torque yaws the body nose right); lon → θ0 of the front rotors up and the
// rear down, and θ1s (the flapping lags the pitch by about 90°: pitch highest
// at ψ = 90° tilts the disk up at ψ = 180°, the front, for both senses);
// lat → θ0 of the left rotors up and the right down, and −θ1c for ccw, +θ1c
// for cw (highest pitch aft tilts the disk up at ψ = 90°: the right side of a
// ccw rotor, the left of a cw one).

#include <memory>
#include <string>

#include "colibri/components/blade_element_rotor.hpp"
#include "colibri/colibri.hpp"

namespace bladed_quadrotor {

struct Options {
  bool sas = true;
  double speeds[4] = {140.0, 151.3, 163.7, 172.9};  ///< rad/s, rotors 1–4
  double psi0[4] = {0.0, 0.7, 1.9, 2.6};            ///< initial azimuths, rad
};

constexpr double kArm = 0.75;      // m
constexpr double kHubHeight = 0.1;  // m above the CG

inline std::unique_ptr<colibri::Aircraft> Build(const Options& o = {}) {
  using colibri::RotationSense;
  auto ac = std::make_unique<colibri::Aircraft>();
  struct R {
    const char* name;
    double x, y;
    RotationSense sense;
    int blades;
  };
  const R rotors[4] = {{"rotor1", kArm, kArm, RotationSense::kCcw, 3},
                       {"rotor2", -kArm, -kArm, RotationSense::kCcw, 3},
                       {"rotor3", kArm, -kArm, RotationSense::kCw, 2},
                       {"rotor4", -kArm, kArm, RotationSense::kCw, 2}};
  colibri::RigidBodyConfig body;
  body.mass = 20.0;
  body.inertia = Eigen::Vector3d(1.2, 1.2, 2.0).asDiagonal();
  body.drag_area = Eigen::Vector3d(0.05, 0.05, 0.1);
  for (const R& r : rotors) body.load_sources.push_back(r.name);
  ac->Add(std::make_unique<colibri::RigidBody>(body));
  for (int i = 0; i < 4; ++i) {
    const R& r = rotors[i];
    colibri::BladeElementRotorConfig c;
    c.name = r.name;
    c.position = Eigen::Vector3d(r.x, r.y, -kHubHeight);
    c.sense = r.sense;
    c.speed = colibri::SpeedSource::Constant(o.speeds[i]);
    c.initial_azimuth = o.psi0[i];
    c.num_blades = r.blades;
    c.radius = 0.5;
    c.chord = 0.07;
    c.twist = -8.0 * M_PI / 180.0;
    c.root_cutout = 0.15;
    c.lift_slope = 5.73;
    c.drag0 = 0.01;
    c.drag2 = 0.5;
    c.flap = colibri::FlapModel::kHinged;
    c.hinge_offset = 0.05;
    c.blade_mass = 0.1;
    c.flap_stiffness = 20.0;
    // Everything spinning: the blades (≈ m R²/3 each) and a 0.005 kg m² hub.
    c.rotor_inertia = r.blades * 0.1 * 0.25 / 3.0 + 0.005;
    c.radial_points = 8;
    const std::string n = r.name;
    c.theta0_effector = n + ".theta0";
    c.theta1c_effector = n + ".theta1c";
    c.theta1s_effector = n + ".theta1s";
    ac->Add(std::make_unique<colibri::BladeElementRotor>(c));
  }
  for (const char* in : {"lat", "lon", "col", "ped"}) ac->AddInput({in, "-", 0.0, "pilot input"});
  colibri::MixerConfig mix;
  for (const char* in : {"lat", "lon", "col", "ped"})
    mix.signals.push_back(o.sas ? std::string("sas.") + in : std::string(in));
  mix.k = Eigen::MatrixXd::Zero(12, 4);
  mix.bias = Eigen::VectorXd::Zero(12);
  for (int i = 0; i < 4; ++i) {
    const R& r = rotors[i];
    const double ccw = r.sense == RotationSense::kCcw ? 1.0 : -1.0;
    const std::string n = r.name;
    mix.effectors.push_back({n + ".theta0", "rad", -0.1, 0.6});
    mix.effectors.push_back({n + ".theta1c", "rad", -0.2, 0.2});
    mix.effectors.push_back({n + ".theta1s", "rad", -0.2, 0.2});
    const int k = 3 * i;
    mix.bias[k] = 0.2;             // rad: collective near hover
    mix.k(k, 0) = r.y < 0 ? 0.02 : -0.02;  // lat: left rotors up
    mix.k(k, 1) = r.x > 0 ? 0.02 : -0.02;  // lon: front rotors up
    mix.k(k, 2) = 0.1;                     // col
    mix.k(k, 3) = 0.03 * ccw;              // ped
    mix.k(k + 1, 0) = -0.03 * ccw;         // lat
    mix.k(k + 2, 1) = 0.03;                // lon
  }
  ac->Add(std::make_unique<colibri::Mixer>(mix));
  if (o.sas) {
    colibri::SasConfig sas;
    sas.inputs = {"lat", "lon", "col", "ped"};
    sas.feedback = {"body.p", "body.q", "body.r", "body.phi", "body.theta"};
    sas.gains = Eigen::MatrixXd::Zero(4, 5);
    sas.gains(0, 0) = 0.3;  // lat from roll rate   [1/(rad/s)]
    sas.gains(0, 3) = 1.0;  // lat from roll angle  [1/rad]
    sas.gains(1, 1) = 0.3;  // lon from pitch rate
    sas.gains(1, 4) = 1.0;  // lon from pitch angle
    sas.gains(3, 2) = 1.0;  // ped from yaw rate
    ac->Add(std::make_unique<colibri::Sas>(sas));
  }
  ac->Finalize();
  return ac;
}

}  // namespace bladed_quadrotor
