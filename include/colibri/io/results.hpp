#pragma once
/// @file
/// Machine-readable result files. Numbers are written with round-trip
/// precision (17 significant digits).
///
/// - trim.json: converged, residual_norm, iterations, unknowns {name: value},
///   states {name: value}, inputs {name: value}, effectors {name: value},
///   rotors [{name, omega, rpm, thrust, torque, power, ct, cp, ct_over_sigma}],
///   mass [kg], weight [N], active_limits [...], message.
/// - linear_model.json: states, inputs, outputs (names), A, B, C, D (arrays of
///   rows), eigenvalues [{re, im, frequency, damping, dominant_states}], and the
///   trim it was taken about (states, inputs).

#include <string>

#include "colibri/core/aircraft.hpp"
#include "colibri/solvers/linearize.hpp"
#include "colibri/solvers/trim.hpp"

namespace colibri {

void WriteTrimJson(const Aircraft& aircraft, const TrimResult& trim, const std::string& path);
void WriteLinearModelJson(const Aircraft& aircraft, const LinearModel& model,
                          const std::string& path);

}  // namespace colibri
