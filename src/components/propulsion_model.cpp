#include "colibri/components/propulsion_model.hpp"

#include <cmath>
#include <sstream>

#include "colibri/core/errors.hpp"

namespace colibri {

PropulsionModel::PropulsionModel(const PropulsionConfig& config, std::string model,
                                 const std::vector<PropulsionParamSpec>& specs,
                                 DriveInertia drive)
    : Block(config.name), config_(config), model_(std::move(model)), specs_(specs) {
  std::string accepted;
  for (const auto& s : specs_) accepted += (accepted.empty() ? "" : ", ") + std::string(s.name);
  for (const auto& [k, v] : config_.params) {
    bool known = false;
    for (const auto& s : specs_) known |= (k == s.name);
    if (!known)
      Fail("unknown parameter '" + k + "' (accepted: " + (accepted.empty() ? "none" : accepted) + ")");
    if (!std::isfinite(v)) Fail("parameter '" + k + "' is not finite");
  }
  for (const auto& s : specs_)
    if (s.required && !config_.params.count(s.name))
      Fail(std::string("missing required parameter '") + s.name + "' [" + SiUnit(s.dimension) +
           "]: " + s.description);
  if (config_.rotor.empty()) Fail("names no rotor to drive");
  if (!(config_.rotor_inertia >= 0.0)) Fail("rotor inertia must be >= 0 kg m^2");
  if (!(config_.omega_nominal > 0.0)) Fail("nominal rotor speed must be > 0 rad/s");
  if (!(drive.reflected >= 0.0) || !std::isfinite(drive.reflected))
    Fail("drive inertia (J r^2) must be >= 0 kg m^2");
  // |s J r| = sqrt(J · J r²): finite, and zero exactly when J r² is (r > 0).
  if (!std::isfinite(drive.momentum) || (drive.reflected == 0.0 && drive.momentum != 0.0))
    Fail("drive angular momentum per unit speed (s J r) must be finite, and 0 when J r^2 is 0");
  input_ = config_.input.empty() ? name() + ".voltage" : config_.input;
  StateSpec s;
  s.name = OmegaName();
  s.unit = "rad/s";
  s.kind = StateKind::kDifferential;
  s.initial = config_.omega_nominal;
  s.scale = config_.omega_nominal;
  s.residual_scale = 1.0;  // set by the model (a torque scale) if it likes
  s.description = "rotor speed (propulsion state)";
  omega_ = DeclareState(s);
  // The input is a command: a mixer effector drives it, or else it is an
  // input of the aircraft (a trim sets it); the description checks the
  // effector's unit and limits against this declaration.
  CommandSpec cmd;
  cmd.signal = input_;
  cmd.dimension = config_.input_dimension;
  cmd.min = config_.input_min;
  cmd.max = config_.input_max;
  cmd.input_if_unmixed = true;
  cmd.reader = "the propulsion model '" + model_ + "' of '" + name() + "'";
  cmd.declared = config_.input_declared;
  input_ref_ = DeclareCommand(cmd);
  torque_ref_ =
      DeclareRef(config_.load_torque.empty() ? config_.rotor + ".torque" : config_.load_torque);
  drive_inertia_param_ = DeclareParam({DriveInertiaName(), "kg m^2", drive.reflected,
                                       "drive inertia referred to the rotor shaft, J r^2"});
  drive_momentum_param_ =
      DeclareParam({DriveMomentumName(), "kg m^2", drive.momentum,
                    "drive angular momentum per unit rotor speed, s J r (read by the rotor)"});
  for (const auto& sp : specs_)
    DeclareParam({name() + "." + sp.name, SiUnit(sp.dimension), Param(sp.name), sp.description});
  // The result writers list a drive by these (trim.json "motors").
  mutable_facts().drive = DriveFacts{config_.rotor, OmegaName()};
}

int PropulsionModel::ParamSlot(const char* n) const {
  for (size_t k = 0; k < specs_.size(); ++k)
    if (std::string(specs_[k].name) == n) return drive_momentum_param_ + 1 + static_cast<int>(k);
  Fail(std::string("internal: no parameter spec '") + n + "'");
}

double PropulsionModel::Param(const char* n) const {
  auto it = config_.params.find(n);
  if (it != config_.params.end()) return it->second;
  for (const auto& s : specs_)
    if (std::string(s.name) == n) return s.default_value;
  Fail(std::string("internal: no parameter spec '") + n + "'");
}

double PropulsionModel::Sense(const char* n) const {
  const double s = Param(n);
  if (s != 1.0 && s != -1.0) {
    std::ostringstream os;
    os.precision(17);
    os << "parameter '" << n << "' = " << s
       << " must be +1 (the motor turns the same way as the rotor: direct drive, a belt, a "
          "planetary stage) or -1 (the opposite way: one external spur mesh)";
    Fail(os.str());
  }
  return s;
}

void PropulsionModel::Fail(const std::string& what) const {
  throw ConfigError((config_.where.empty() ? "" : config_.where + ": ") + model_ + " '" +
                    name() + "': " + what);
}

}  // namespace colibri
