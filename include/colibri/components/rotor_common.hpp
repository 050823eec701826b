#pragma once
/// @file
/// Rotor conventions shared by every rotor model (documented once, pinned by
/// tests in tests/components/rotor_conventions_test.cpp).
///
/// **Frames.** A rotor hangs from a link frame L whose orientation in the body
/// is R_BL. The shaft (thrust) axis is −z_L, so a rotor mounted with zero
/// rotation on an FRD body thrusts upward.
///
/// **Hub frame H** (the frame all rotor equations are written in): z_H = −z_L
/// (thrust axis), x_H = −x_L (azimuth ψ = 0, pointing aft for a level rotor
/// with x_L forward), and y_H = +y_L for a `ccw` rotor, y_H = −y_L for a `cw`
/// one. ψ is measured from x_H toward y_H, so it increases in the sense of
/// rotation for both senses: seen looking against the thrust (from above, for a
/// level rotor) a `ccw` rotor turns counter-clockwise. For `cw`, H is the
/// mirror image of the `ccw` hub frame (det = −1): the equations are identical,
/// and the mirror rule converts results. With G = R_BL · diag(−1, ±1, −1)
/// (columns: H axes in body components; sign + for ccw):
///     vectors (velocity, force):          v_H = Gᵀ v_B,       F_B = G F_H
///     pseudovectors (ω, moment, h):       ω_H = det G · Gᵀ ω_B, M_B = det G · G M_H
///
/// **Controls and flapping.** θ = θ0 + θ1c cos ψ + θ1s sin ψ + θ_tw r/R and
/// β = β0 + β1c cos ψ + β1s sin ψ, with ψ as above. For a `cw` rotor they
/// therefore mirror: positive θ1s raises the pitch on the *left* side (y_H =
/// −y_L) of a level cw rotor but on the *right* side of a level ccw one, and a
/// positive β1s tilts the tip-path plane the mirrored way. A mixer row that
/// commands the same body roll from both senses uses opposite θ1s signs.
///
/// **Torque.** Q_A ≥ 0 is the torque the rotor requires from its drive whatever
/// its sense. The drive reaction on the airframe is −(Q_A + I_r Ω̇) about z_H,
/// i.e. a `ccw` rotor yaws a level airframe nose-right (+N in FRD).
///
/// **Angular momentum.** The rotor block owns h = I_spin Ω ẑ_H of its spinning
/// parts (rotor and drive); the airframe feels −ω × h and the drive reaction
/// −(Q_A + I_spin Ω̇) ẑ_H (the stator, gear-housing and bearing reactions
/// summed), so that airframe plus rotors conserve angular momentum in every
/// speed mode. I_spin = I_r + s J r (Rotor::SpinMomentum): a motor of
/// inertia J geared r : 1 spins at r Ω in the sense s = ±1 relative to the
/// rotor, so its angular momentum is J s r Ω — not J r² Ω; J r² is the
/// reflected inertia of the speed equation (I_r + J r²) Ω̇ = r Q_m − Q_A, which
/// the propulsion model owns (propulsion_model.hpp). The reaction needs Ω̇: in
/// mode `state` it is the propulsion state's derivative; in mode `control` the
/// commanded speed Ω_c (the mixer's effector) is reached through a first-order
/// speed loop — what an ESC's governor does —
///     τ_Ω Ω̇ + Ω − Ω_c = 0,
/// with the rotor's own differential state `<rotor>.speed` = Ω and the tunable
/// parameter `<rotor>.speed_time_constant` τ_Ω (default 0.02 s, see
/// SpeedSource::time_constant). A step in Ω_c then exchanges exactly I_r ΔΩ
/// with the airframe over a few τ_Ω instead of losing it; a trim (Ω̇ = 0) gives
/// Ω = Ω_c as before. Mode `constant` has Ω̇ = 0 by definition.

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace colibri {

enum class RotationSense { kCcw, kCw };

/// How a rotor's speed is set (SPEC §3).
enum class SpeedMode {
  kConstant,  ///< a parameter `<rotor>.omega` (tunable, may differ per rotor)
  kControl,   ///< commanded by an effector of the mixer, reached through a speed loop
  kState,     ///< a differential state of a propulsion block
};

struct SpeedSource {
  SpeedMode mode = SpeedMode::kConstant;
  double omega = 0.0;        ///< rad/s: value (constant) or nominal value (others)
  std::string signal;        ///< control: effector name; state: propulsion state name
  bool squared = false;      ///< control: the effector is Ω² (rad²/s²)
  /// control: time constant τ_Ω [s] of the speed loop τ_Ω Ω̇ + Ω − Ω_c = 0.
  /// The default, 0.02 s, is of the order of a small multirotor's ESC and motor
  /// (the RotorS/PX4 simulation models use 0.0125 s spin-up and 0.025 s
  /// spin-down); large rotors are slower: give the measured value.
  double time_constant = 0.02;

  static SpeedSource Constant(double omega) { return {SpeedMode::kConstant, omega, "", false}; }
  static SpeedSource Control(std::string effector, double nominal, bool squared = false) {
    return {SpeedMode::kControl, nominal, std::move(effector), squared, 0.02};
  }
  static SpeedSource State(std::string state, double nominal) {
    return {SpeedMode::kState, nominal, std::move(state), false, 0.02};
  }
};

/// Hub-frame axes in body components (see file comment): G = R_BL diag(−1, ±1, −1).
inline Eigen::Matrix3d HubFrame(const Eigen::Matrix3d& r_bl, RotationSense sense) {
  Eigen::Vector3d d(-1.0, sense == RotationSense::kCcw ? 1.0 : -1.0, -1.0);
  return r_bl * d.asDiagonal();
}

/// Gauss–Legendre nodes and weights on [a, b].
void GaussLegendre(int n, double a, double b, Eigen::VectorXd* nodes, Eigen::VectorXd* weights);

}  // namespace colibri
