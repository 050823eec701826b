// BatteryPack's equations (battery_pack.hpp) and the component kind that reads
// <colibri:battery> and builds the block after the motors it feeds.

#include "battery_pack.hpp"

#include <cmath>
#include <set>

#include <colibri/core/errors.hpp>

namespace battery_example {

using colibri::ConfigError;
using colibri::Dimension;
using colibri::StateKind;
using colibri::StateSpec;

BatteryPack::BatteryPack(const BatteryConfig& c) : Block(c.name), config_(c) {
  auto fail = [&](const std::string& what) {
    throw ConfigError("battery '" + c.name + "': " + what);
  };
  if (c.loads.empty()) fail("feeds no load");
  if (!(c.capacity > 0.0) || !std::isfinite(c.capacity)) fail("capacity must be > 0 C");
  if (!(c.voltage_empty >= 0.0) || !(c.voltage_full > c.voltage_empty) ||
      !std::isfinite(c.voltage_full))
    fail("the open-circuit voltages must satisfy 0 <= voltage_empty < voltage_full");
  if (!(c.internal_resistance >= 0.0) || !std::isfinite(c.internal_resistance))
    fail("internal_resistance must be >= 0 ohm");
  if (!(c.state_of_charge > 0.0 && c.state_of_charge <= 1.0))
    fail("state_of_charge must be in (0, 1]");
  const double v0 = c.voltage_empty + (c.voltage_full - c.voltage_empty) * c.state_of_charge;

  StateSpec soc;
  soc.name = name() + ".soc";
  soc.unit = "-";
  soc.kind = StateKind::kDifferential;
  soc.initial = c.state_of_charge;
  soc.scale = 1.0;
  soc.residual_scale = c.capacity / 3600.0;  // the 1C current [A]: the row is a current
  soc.description = "state of charge, 1 full, 0 empty";
  soc_ = DeclareState(soc);
  StateSpec v;
  v.name = name() + ".voltage";
  v.unit = "V";
  v.kind = StateKind::kAlgebraic;
  v.initial = v0;
  v.scale = c.voltage_full;
  v.residual_scale = c.voltage_full;
  v.description = "terminal (bus) voltage";
  voltage_ = DeclareState(v);
  for (size_t k = 0; k < c.loads.size(); ++k) {
    StateSpec s;
    s.name = c.loads[k].supply;
    s.unit = "V";
    s.kind = StateKind::kAlgebraic;
    s.initial = v0;
    s.scale = c.voltage_full;
    s.residual_scale = c.voltage_full;
    s.description = "supply voltage of " + c.loads[k].block + "'s ESC (the bus voltage)";
    const int i = DeclareState(s);
    if (k == 0) first_supply_ = i;
  }
  capacity_ = DeclareParam({name() + ".capacity", "C", c.capacity, "capacity Q"});
  v_full_ = DeclareParam({name() + ".voltage_full", "V", c.voltage_full, "open-circuit voltage, full"});
  v_empty_ =
      DeclareParam({name() + ".voltage_empty", "V", c.voltage_empty, "open-circuit voltage, empty"});
  resistance_ = DeclareParam(
      {name() + ".internal_resistance", "ohm", c.internal_resistance, "internal resistance R_int"});
  for (size_t k = 0; k < c.loads.size(); ++k) {
    const int t = DeclareRef(c.loads[k].throttle);
    DeclareRef(c.loads[k].current);
    if (k == 0) first_ref_ = t;
  }
  DeclareOutput({name() + ".current", "A", "bus current I_bus = sum of throttle x motor current"});
  DeclareOutput({name() + ".power", "W", "power delivered at the terminals, V I_bus"});
  DeclareOutput({name() + ".open_circuit_voltage", "V", "open-circuit voltage V_oc(soc)"});
  DeclareOutput({name() + ".heat", "W", "power lost in the internal resistance, R_int I_bus^2"});
}

template <typename T>
void BatteryPack::Residual(const colibri::EvalContext&, const colibri::LocalView<T>& in,
                           T* r) const {
  T bus = T(0.0);  // (4)
  for (size_t k = 0; k < config_.loads.size(); ++k)
    bus += in.ref(first_ref_ + 2 * static_cast<int>(k)) * in.ref(first_ref_ + 2 * static_cast<int>(k) + 1);
  const T& soc = in.x(soc_);
  const T voc = in.p(v_empty_) + (in.p(v_full_) - in.p(v_empty_)) * soc;  // (1)
  r[soc_] = in.p(capacity_) * in.xdot(soc_) + bus;                          // (3)
  r[voltage_] = in.x(voltage_) - (voc - in.p(resistance_) * bus);           // (2)
  for (size_t k = 0; k < config_.loads.size(); ++k) {
    const int s = first_supply_ + static_cast<int>(k);
    r[s] = in.x(s) - in.x(voltage_);
  }
}

template <typename T>
void BatteryPack::Outputs(const colibri::EvalContext&, const colibri::LocalView<T>& in,
                          T* y) const {
  T bus = T(0.0);
  for (size_t k = 0; k < config_.loads.size(); ++k)
    bus += in.ref(first_ref_ + 2 * static_cast<int>(k)) * in.ref(first_ref_ + 2 * static_cast<int>(k) + 1);
  y[0] = bus;
  y[1] = in.x(voltage_) * bus;
  y[2] = in.p(v_empty_) + (in.p(v_full_) - in.p(v_empty_)) * in.x(soc_);
  y[3] = in.p(resistance_) * bus * bus;
}

COLIBRI_DEFINE_AUTODIFF_BLOCK(BatteryPack)

// ---- the kind ----------------------------------------------------------------------

namespace {

using colibri::AttributeSpec;
using colibri::BuildContext;
using colibri::Component;
using colibri::DescriptionContext;
using colibri::ElementReader;
using colibri::ElementSpec;
using colibri::ParamRule;

ElementSpec Spec() {
  ElementSpec s;
  s.element = "colibri:battery";
  s.doc = "a battery (open-circuit voltage linear in the state of charge, internal resistance) "
          "feeding the ESCs of the motors it lists";
  s.attributes = {
      {"name", true, "a block name", "the block's name: its states are <name>.soc, <name>.voltage"},
      {"loads", true, "propulsion block names, white-space separated",
       "the motors it feeds (esc_dc_motor blocks); each reads <motor>.supply_voltage from it"}};
  auto param = [](std::string n, Dimension d, bool required, double def, std::string doc) {
    ParamRule p;
    p.name = std::move(n);
    p.dimension = d;
    p.required = required;
    p.default_value = def;
    p.doc = std::move(doc);
    return p;
  };
  s.params = {
      param("capacity", Dimension::kCharge, true, 0.0, "capacity Q, > 0"),
      param("voltage_full", Dimension::kVoltage, true, 0.0, "open-circuit voltage at soc = 1"),
      param("voltage_empty", Dimension::kVoltage, true, 0.0,
            "open-circuit voltage at soc = 0, 0 <= voltage_empty < voltage_full"),
      param("internal_resistance", Dimension::kResistance, false, 0.0, "internal resistance, >= 0"),
      param("state_of_charge", Dimension::kNone, false, 1.0, "initial state of charge, in (0, 1]")};
  return s;
}

class BatteryComponent final : public Component {
 public:
  BatteryConfig config;  // loads filled in by Build (their signals come from the motors)
  std::vector<std::string> load_names;

  int build_stage() const override { return colibri::build_order::kElectrical; }  // after drives
  int block_rank() const override { return colibri::block_rank::kElectrical; }

  void Build(BuildContext& ctx) const override {
    BatteryConfig c = config;
    for (const std::string& m : load_names) {
      const colibri::Block* b = ctx.FindBlock(m);
      if (!b) {
        std::string motors;
        for (const colibri::Block* x : ctx.blocks())
          if (x->facts().drive) motors += (motors.empty() ? "" : ", ") + x->name();
        Fail("loads names '" + m + "', which is no block of this description (propulsion blocks: " +
             (motors.empty() ? "none" : motors) + ")");
      }
      const auto* load = dynamic_cast<const BatteryLoad*>(b);
      if (!load)
        Fail("loads names '" + m + "', a " + b->type_name() +
             ", which does not take its supply from a battery (a <colibri:battery> feeds motors "
             "that read <motor>.supply_voltage, such as esc_dc_motor)");
      c.loads.push_back({m, load->ThrottleSignal(), load->CurrentState(), load->SupplySignal()});
      ctx.Drive(load->SupplySignal());  // this block owns it: not an aircraft input
    }
    try {
      ctx.Add(colibri::BlockPtr(new BatteryPack(c)), block_rank());
    } catch (const ConfigError& e) {
      Fail(e.what());
    }
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw ConfigError(where.ToString() + ": " + what);
  }
};

class Kind final : public colibri::ComponentKind {
 public:
  const ElementSpec& spec() const override { return spec_; }
  std::unique_ptr<Component> Parse(const ElementReader& e, DescriptionContext& ctx) const override {
    auto c = std::make_unique<BatteryComponent>();
    BatteryConfig& b = c->config;
    b.name = e.Require("name");
    ctx.ClaimName(e, b.name);
    c->block_names = {b.name};
    c->load_names = e.Words("loads");
    if (c->load_names.empty()) e.FailAttribute("loads", "loads names no load (the motors it feeds)");
    std::set<std::string> once;
    for (const auto& m : c->load_names)
      if (!once.insert(m).second) e.FailAttribute("loads", "loads names '" + m + "' twice");
    b.capacity = e.Param("capacity");
    b.voltage_full = e.Param("voltage_full");
    b.voltage_empty = e.Param("voltage_empty");
    b.internal_resistance = e.Param("internal_resistance");
    b.state_of_charge = e.Param("state_of_charge");
    e.Check("capacity", b.capacity > 0.0, "must be > 0");
    e.Check("voltage_empty", b.voltage_empty >= 0.0, "must be >= 0 V");
    e.Check("voltage_full", b.voltage_full > b.voltage_empty, "must be > voltage_empty");
    e.Check("internal_resistance", b.internal_resistance >= 0.0, "must be >= 0 ohm");
    e.Check("state_of_charge", b.state_of_charge > 0.0 && b.state_of_charge <= 1.0,
            "must be in (0, 1]");
    return c;
  }

 private:
  ElementSpec spec_ = Spec();
};

}  // namespace

const colibri::ComponentKind* BatteryKind() {
  static const Kind kind;
  return &kind;
}

}  // namespace battery_example
