#pragma once
// A small fixed-pitch, RPM-controlled quadrotor assembled in C++ from colibri
// blocks: a rigid body, four solid-disk rotors, a mixer from pilot inputs to
// rotor speeds, and an optional attitude SAS. The numbers describe a generic
// 1.5 kg quadrotor with 10-inch two-bladed propellers (not a particular
// product): they are chosen to be physically plausible, and the tests that use
// this aircraft compare colibri against closed forms and against itself, not
// against data for it.
//
// Layout (body FRD, X configuration, hubs 3 cm above the CG):
//   rotor1 front-right ccw   rotor3 front-left cw
//   rotor4 rear-right  cw    rotor2 rear-left  ccw
// Pilot inputs (dimensionless): lat (+ rolls right), lon (+ pitches nose up),
// col (+ climbs), ped (+ yaws nose right). Effectors rotorK.omega [rad/s].

#include <cmath>
#include <memory>
#include <string>

#include "colibri/colibri.hpp"

namespace quadrotor {

struct Options {
  bool sas = true;           ///< attitude SAS on the lat/lon/ped channels
  bool small_angle = false;  ///< classical small-angle blade-element forms
  bool hinged = false;       ///< flapping blades instead of rigid propellers
  double mass = 1.5;         ///< kg
  double rotor_inertia = 2.5e-5;  ///< kg m² (propeller and motor rotor)
  Eigen::Vector3d drag_area = Eigen::Vector3d(0.01, 0.01, 0.02);  ///< m²
  double omega_nominal = 620.0;  ///< rad/s, mixer bias
};

constexpr double kArm = 0.18;       // m, hub offset along x and y
constexpr double kHubHeight = 0.03; // m, above the CG
constexpr double kSpeedPerUnit = 50.0;     // rad/s of rotor speed per unit of lat/lon/ped
constexpr double kCollectivePerUnit = 100.0;  // rad/s per unit of col

inline colibri::DiskRotorConfig RotorConfig(const std::string& name, double x, double y,
                                            colibri::RotationSense sense, const Options& o) {
  colibri::DiskRotorConfig c;
  c.name = name;
  c.position = Eigen::Vector3d(x, y, -kHubHeight);
  c.sense = sense;
  c.speed = colibri::SpeedSource::Control(name + ".omega", o.omega_nominal);
  c.num_blades = 2;
  c.radius = 0.127;      // 10-inch propeller
  c.chord = 0.02;        // σ = 0.100
  c.twist = -0.20;       // rad, root to tip
  c.root_cutout = 0.15;
  c.theta0 = 0.35;       // rad at the root (0.20 rad at 0.75 R)
  c.lift_slope = 5.73;
  c.drag0 = 0.012;
  c.drag2 = 0.6;
  c.rotor_inertia = o.rotor_inertia;
  c.small_angle = o.small_angle;
  if (o.hinged) {
    c.flap = colibri::FlapModel::kHinged;
    c.flap_inertia = 6e-6;       // kg m²: Lock number ≈ 4
    c.flap_stiffness = 0.8;      // N m/rad: ν_β ≈ 1.2 /rev at 620 rad/s
  }
  return c;
}

inline std::unique_ptr<colibri::Aircraft> Build(const Options& o = {}) {
  using colibri::RotationSense;
  auto ac = std::make_unique<colibri::Aircraft>();
  struct R {
    const char* name;
    double x, y;
    RotationSense sense;
  };
  const R rotors[4] = {{"rotor1", kArm, kArm, RotationSense::kCcw},
                       {"rotor2", -kArm, -kArm, RotationSense::kCcw},
                       {"rotor3", kArm, -kArm, RotationSense::kCw},
                       {"rotor4", -kArm, kArm, RotationSense::kCw}};
  colibri::RigidBodyConfig body;
  body.mass = o.mass;
  body.inertia = Eigen::Vector3d(0.029, 0.029, 0.055).asDiagonal();
  body.drag_area = o.drag_area;
  for (const R& r : rotors) body.load_sources.push_back(r.name);
  ac->Add(std::make_unique<colibri::RigidBody>(body));
  for (const R& r : rotors)
    ac->Add(std::make_unique<colibri::DiskRotor>(RotorConfig(r.name, r.x, r.y, r.sense, o)));

  for (const char* in : {"lat", "lon", "col", "ped"}) ac->AddInput({in, "-", 0.0, "pilot input"});
  colibri::MixerConfig mix;
  for (const char* in : {"lat", "lon", "col", "ped"})
    mix.signals.push_back(o.sas ? std::string("sas.") + in : std::string(in));
  mix.k.resize(4, 4);
  mix.bias = Eigen::VectorXd::Constant(4, o.omega_nominal);
  for (int i = 0; i < 4; ++i) {
    const R& r = rotors[i];
    mix.effectors.push_back({std::string(r.name) + ".omega", "rad/s", 150.0, 1200.0});
    // Roll right: the left rotors (y < 0) speed up. Pitch up: the front rotors.
    // Yaw right: the ccw rotors, whose drive reaction yaws the body nose right.
    mix.k(i, 0) = r.y < 0 ? kSpeedPerUnit : -kSpeedPerUnit;
    mix.k(i, 1) = r.x > 0 ? kSpeedPerUnit : -kSpeedPerUnit;
    mix.k(i, 2) = kCollectivePerUnit;
    mix.k(i, 3) = r.sense == RotationSense::kCcw ? kSpeedPerUnit : -kSpeedPerUnit;
  }
  ac->Add(std::make_unique<colibri::Mixer>(mix));
  if (o.sas) {
    colibri::SasConfig sas;
    sas.inputs = {"lat", "lon", "col", "ped"};
    sas.feedback = {"body.p", "body.q", "body.r", "body.phi", "body.theta"};
    sas.gains = Eigen::MatrixXd::Zero(4, 5);
    sas.gains(0, 0) = 0.5;  // lat from roll rate   [1/(rad/s)]
    sas.gains(0, 3) = 2.0;  // lat from roll angle  [1/rad]
    sas.gains(1, 1) = 0.5;  // lon from pitch rate
    sas.gains(1, 4) = 2.0;  // lon from pitch angle
    sas.gains(3, 2) = 3.0;  // ped from yaw rate
    ac->Add(std::make_unique<colibri::Sas>(sas));
  }
  ac->Finalize();
  return ac;
}

}  // namespace quadrotor
