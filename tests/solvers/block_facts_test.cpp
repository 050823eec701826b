// What the trim, the linearization and the result writers ask of a block
// (BlockFacts, StateSpec::effector; core/block.hpp) — checked with blocks
// defined here, of no built-in type, so that the built-in treatment provably
// follows the declarations and not the concrete classes:
//
//   (a) a feedback block declaring an engage switch and a trim reference:
//       the trim solves with the feedback off, restores it and stores the
//       reference; a bare-airframe linear model switches it off;
//   (b) a block declaring effector states: a linearization with effector
//       inputs promotes them to inputs, trim.json lists them;
//   (c) rotor-like blocks declaring RotorFacts, an airframe and a drive:
//       trim.json's "rotors", "coaxial_pairs", "motors", "mass", and the
//       states a trim file must have.
//
// The toy blocks are linear (or closed forms) with exact Jacobians (Jets), so
// every expected value below is a hand calculation, compared to round-off.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "colibri/core/aircraft.hpp"
#include "colibri/core/block.hpp"
#include "colibri/core/errors.hpp"
#include "colibri/io/results.hpp"
#include "colibri/solvers/linearize.hpp"
#include "colibri/solvers/trim.hpp"

namespace colibri {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

fs::path Scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("colibri_block_facts_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

json Load(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

// ---------------------------------------------------------------------------
// (a) A plant and a feedback loop around it.
// ---------------------------------------------------------------------------

// plant.x, differential: ẋ + a x − b u = 0, with u = "loop.u".
class ToyPlant final : public Block {
 public:
  ToyPlant(double a, double b) : Block("plant"), a_(a), b_(b) {
    StateSpec s;
    s.name = "plant.x";
    s.unit = "-";
    s.initial = 0.0;
    DeclareState(s);
    DeclareRef("loop.u");
  }
  std::string type_name() const override { return "ToyPlant"; }

  template <typename T>
  void Residual(const EvalContext&, const LocalView<T>& in, T* r) const {
    r[0] = in.xdot(0) + a_ * in.x(0) - b_ * in.ref(0);
  }
  template <typename T>
  void Outputs(const EvalContext&, const LocalView<T>&, T*) const {}

  COLIBRI_AUTODIFF_BLOCK()
  double a_, b_;
};
COLIBRI_DEFINE_AUTODIFF_BLOCK(ToyPlant)

// loop.u, algebraic: u − (c − e K (x − x_ref)) = 0, with e = "loop.engage"
// and x_ref = "loop.ref.plant.x" its own parameters. It declares e as its
// feedback switch and (plant.x, loop.ref.plant.x) as a trim reference — what
// a SAS declares, under names of its own choosing.
class ToyLoop final : public Block {
 public:
  ToyLoop(double c, double k) : Block("loop"), c_(c), k_(k) {
    StateSpec s;
    s.name = "loop.u";
    s.unit = "-";
    s.kind = StateKind::kAlgebraic;
    DeclareState(s);
    DeclareParam({"loop.engage", "-", 1.0, "feedback on (1) or off (0)"});
    DeclareParam({"loop.ref.plant.x", "-", 0.0, "reference of plant.x"});
    DeclareRef("plant.x");
    BlockFacts& f = mutable_facts();
    f.engage_param = "loop.engage";
    f.trim_references = {{"plant.x", "loop.ref.plant.x"}};
  }
  std::string type_name() const override { return "ToyLoop"; }

  template <typename T>
  void Residual(const EvalContext&, const LocalView<T>& in, T* r) const {
    r[0] = in.x(0) - (c_ - in.p(0) * k_ * (in.ref(0) - in.p(1)));
  }
  template <typename T>
  void Outputs(const EvalContext&, const LocalView<T>&, T*) const {}

  COLIBRI_AUTODIFF_BLOCK()
  double c_, k_;
};
COLIBRI_DEFINE_AUTODIFF_BLOCK(ToyLoop)

// a = 2, b = 1, c = 3, K = 5 (chosen so that engaged and disengaged differ).
constexpr double kA = 2.0, kB = 1.0, kC = 3.0, kK = 5.0;

std::unique_ptr<Aircraft> LoopAircraft() {
  auto ac = std::make_unique<Aircraft>();
  ac->Add(std::make_unique<ToyPlant>(kA, kB));
  ac->Add(std::make_unique<ToyLoop>(kC, kK));
  ac->Finalize();
  return ac;
}

TEST(BlockFactsTrim, SolvesWithTheDeclaredFeedbackOffAndStoresTheReference) {
  auto ac = LoopAircraft();
  TrimSpec spec;
  spec.tolerance = 1e-13;  // a linear problem: Ceres reaches round-off
  const TrimResult t = Trim(*ac, spec);
  ASSERT_TRUE(t.converged) << t.message;
  const OperatingPoint& op = t.op;
  // With the feedback off (e = 0): u = c = 3 and a x = b u, x = b c / a = 1.5.
  // Had the trim kept it on (e = 1, x_ref = 0), u = c − K x and
  // x = b c / (a + b K) = 3/7 instead. A linear solve to 1e-13 leaves errors
  // of that order: 1e-12 is round-off, far below the 1.07 that separates them.
  EXPECT_NEAR(op.x[ac->StateIndex("plant.x")], kB * kC / kA, 1e-12);
  EXPECT_NEAR(op.x[ac->StateIndex("loop.u")], kC, 1e-12);
  // The switch is restored to its value before the trim (1, declared above),
  // and the reference holds the trimmed state (the same double: a copy).
  EXPECT_EQ(op.p[ac->ParamIndex("loop.engage")], 1.0);
  EXPECT_EQ(op.p[ac->ParamIndex("loop.ref.plant.x")], op.x[ac->StateIndex("plant.x")]);
  // So the engaged system is in equilibrium at the trim point (x − x_ref = 0):
  // every row of F is the trim's own residual, below its tolerance.
  const Eigen::VectorXd f = ac->Residual(op);
  EXPECT_LT(f.lpNorm<Eigen::Infinity>(), 1e-12);
}

TEST(BlockFactsTrim, StoreSasReferencesStoresEveryDeclaredReference) {
  auto ac = LoopAircraft();
  OperatingPoint op = ac->DefaultOperatingPoint();
  op.x[ac->StateIndex("plant.x")] = 0.625;  // any value: it is copied
  StoreSasReferences(*ac, &op);
  EXPECT_EQ(op.p[ac->ParamIndex("loop.ref.plant.x")], 0.625);
}

TEST(BlockFactsLinearize, BareAirframeSwitchesTheDeclaredFeedbackOff) {
  auto ac = LoopAircraft();
  const OperatingPoint op = ac->DefaultOperatingPoint();  // linear: any point
  // Eliminating the algebraic u = c − e K (x − x_ref): ẋ = −a x + b u gives
  // A = −a − e b K: −7 with the feedback on (e = 1), −a = −2 without. Exact
  // Jacobians of linear rows: equal to round-off (1e-12).
  LinearizeOptions with;
  const LinearModel on = Linearize(*ac, op, with);
  ASSERT_EQ(on.A.rows(), 1);
  EXPECT_NEAR(on.A(0, 0), -kA - kB * kK, 1e-12);
  LinearizeOptions bare;
  bare.bare_airframe = true;
  const LinearModel off = Linearize(*ac, op, bare);
  ASSERT_EQ(off.A.rows(), 1);
  EXPECT_EQ(off.states, std::vector<std::string>{"plant.x"});
  EXPECT_NEAR(off.A(0, 0), -kA, 1e-12);
  // The returned point is the one linearized about: the switch is 0 there.
  EXPECT_EQ(off.op.p[ac->ParamIndex("loop.engage")], 0.0);
}

TEST(BlockFactsLinearize, EffectorInputsNeedABlockThatDeclaresEffectors) {
  auto ac = LoopAircraft();
  LinearizeOptions eff;
  eff.inputs = LinearizeOptions::Inputs::kEffectors;
  try {
    Linearize(*ac, ac->DefaultOperatingPoint(), eff);
    FAIL() << "no block declares effector states";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no block declares effector states"), std::string::npos)
        << e.what();
  }
}

TEST(BlockFactsTrimJson, TrimReferencesAreNotReportedAsChangedParameters) {
  auto ac = LoopAircraft();
  const TrimResult t = Trim(*ac, TrimSpec{});
  ASSERT_TRUE(t.converged) << t.message;
  const fs::path p = Scratch("references") / "trim.json";
  WriteTrimJson(*ac, t, p.string());
  const TrimFile f = ReadTrimJson(*ac, p.string());
  // loop.ref.plant.x = 1.5 differs from its default 0, by design.
  EXPECT_NE(f.op.p[ac->ParamIndex("loop.ref.plant.x")], 0.0);
  EXPECT_TRUE(f.changed_parameters.empty()) << f.changed_parameters.front();
}

// ---------------------------------------------------------------------------
// (b) A block declaring effector states.
// ---------------------------------------------------------------------------

// servo.a, servo.b, algebraic effectors: a − g1 δ = 0, b − g2 δ = 0 (δ = the
// pilot input "stick").
class ToyServo final : public Block {
 public:
  ToyServo(double g1, double g2) : Block("servo"), g1_(g1), g2_(g2) {
    for (const char* n : {"servo.a", "servo.b"}) {
      StateSpec s;
      s.name = n;
      s.unit = "rad";
      s.kind = StateKind::kAlgebraic;
      s.effector = true;
      DeclareState(s);
    }
    DeclareRef("stick");
  }
  std::string type_name() const override { return "ToyServo"; }

  template <typename T>
  void Residual(const EvalContext&, const LocalView<T>& in, T* r) const {
    r[0] = in.x(0) - g1_ * in.ref(0);
    r[1] = in.x(1) - g2_ * in.ref(0);
  }
  template <typename T>
  void Outputs(const EvalContext&, const LocalView<T>&, T*) const {}

  COLIBRI_AUTODIFF_BLOCK()
  double g1_, g2_;
};
COLIBRI_DEFINE_AUTODIFF_BLOCK(ToyServo)

// vehicle.x1, x2: ẋ1 = −x1 + 2 a, ẋ2 = −3 x2 + a + 4 b.
class ToyVehicle final : public Block {
 public:
  ToyVehicle() : Block("vehicle") {
    for (const char* n : {"vehicle.x1", "vehicle.x2"}) {
      StateSpec s;
      s.name = n;
      s.unit = "-";
      DeclareState(s);
    }
    DeclareRef("servo.a");
    DeclareRef("servo.b");
  }
  std::string type_name() const override { return "ToyVehicle"; }

  template <typename T>
  void Residual(const EvalContext&, const LocalView<T>& in, T* r) const {
    r[0] = in.xdot(0) - (-in.x(0) + 2.0 * in.ref(0));
    r[1] = in.xdot(1) - (-3.0 * in.x(1) + in.ref(0) + 4.0 * in.ref(1));
  }
  template <typename T>
  void Outputs(const EvalContext&, const LocalView<T>&, T*) const {}

  COLIBRI_AUTODIFF_BLOCK()
};
COLIBRI_DEFINE_AUTODIFF_BLOCK(ToyVehicle)

constexpr double kG1 = 0.5, kG2 = 0.25;

std::unique_ptr<Aircraft> ServoAircraft() {
  auto ac = std::make_unique<Aircraft>();
  ac->AddInput({"stick", "-", 0.0, "pilot input"});
  ac->Add(std::make_unique<ToyVehicle>());
  ac->Add(std::make_unique<ToyServo>(kG1, kG2));
  ac->Finalize();
  return ac;
}

TEST(BlockFactsLinearize, DeclaredEffectorStatesArePromotedToInputs) {
  auto ac = ServoAircraft();
  const OperatingPoint op = ac->DefaultOperatingPoint();  // linear: any point
  LinearizeOptions eff;
  eff.inputs = LinearizeOptions::Inputs::kEffectors;
  const LinearModel lm = Linearize(*ac, op, eff);
  EXPECT_EQ(lm.states, (std::vector<std::string>{"vehicle.x1", "vehicle.x2"}));
  EXPECT_EQ(lm.inputs, (std::vector<std::string>{"servo.a", "servo.b"}));
  // From the rows of ToyVehicle: A = diag(−1, −3), B = ∂ẋ/∂(a, b) = [2 0; 1 4].
  // Exact Jacobians of linear rows: round-off (1e-12).
  Eigen::Matrix2d a, b;
  a << -1.0, 0.0, 0.0, -3.0;
  b << 2.0, 0.0, 1.0, 4.0;
  ASSERT_EQ(lm.A.rows(), 2);
  ASSERT_EQ(lm.B.cols(), 2);
  EXPECT_LT((lm.A - a).cwiseAbs().maxCoeff(), 1e-12) << lm.A;
  EXPECT_LT((lm.B - b).cwiseAbs().maxCoeff(), 1e-12) << lm.B;
  // Through the servo rows instead (pilot input δ): B = [2 g1; g1 + 4 g2] = [1; 1.5].
  const LinearModel pilot = Linearize(*ac, op, LinearizeOptions{});
  EXPECT_EQ(pilot.inputs, std::vector<std::string>{"stick"});
  ASSERT_EQ(pilot.B.rows(), 2);
  ASSERT_EQ(pilot.B.cols(), 1);
  EXPECT_NEAR(pilot.B(0, 0), 2.0 * kG1, 1e-12);
  EXPECT_NEAR(pilot.B(1, 0), kG1 + 4.0 * kG2, 1e-12);
}

TEST(BlockFactsTrimJson, ListsTheDeclaredEffectors) {
  auto ac = ServoAircraft();
  TrimResult t;
  t.op = ac->DefaultOperatingPoint();
  t.op.x[ac->StateIndex("servo.a")] = 0.125;
  t.op.x[ac->StateIndex("servo.b")] = -0.5;
  const fs::path p = Scratch("effectors") / "trim.json";
  WriteTrimJson(*ac, t, p.string());
  const json j = Load(p);
  // Exactly the two declared effector states, with the point's values (copies).
  EXPECT_EQ(j.at("effectors").size(), 2u) << j.at("effectors").dump();
  EXPECT_EQ(j.at("effectors").at("servo.a").get<double>(), 0.125);
  EXPECT_EQ(j.at("effectors").at("servo.b").get<double>(), -0.5);
}

// ---------------------------------------------------------------------------
// (c) Rotor-like blocks, an airframe and a drive.
// ---------------------------------------------------------------------------

// frame.z, algebraic: z − z0 = 0. Declares itself the airframe, carrying 2 kg.
class ToyFrame final : public Block {
 public:
  explicit ToyFrame(double z0) : Block("frame") {
    StateSpec s;
    s.name = "frame.z";
    s.unit = "m";
    s.kind = StateKind::kAlgebraic;
    s.initial = z0;
    DeclareState(s);
    DeclareParam({"frame.z0", "m", z0, "where the frame is held"});
    BlockFacts& f = mutable_facts();
    f.airframe = true;
    f.carried_mass = 2.0;
  }
  std::string type_name() const override { return "ToyFrame"; }

  template <typename T>
  void Residual(const EvalContext&, const LocalView<T>& in, T* r) const {
    r[0] = in.x(0) - in.p(0);
  }
  template <typename T>
  void Outputs(const EvalContext&, const LocalView<T>&, T*) const {}

  COLIBRI_AUTODIFF_BLOCK()
};
COLIBRI_DEFINE_AUTODIFF_BLOCK(ToyFrame)

// <name>.lift, <name>.drag (thrust T and torque Q, algebraic: T − T0 = 0,
// Q − Q0 = 0), at the constant speed <name>.speed = Ω, with the outputs the
// result writers read: omega, rpm, power = Q Ω, ct, cp, ct_over_sigma (at the
// density of frame.z). It declares RotorFacts — radius, body, its thrust and
// torque states (named unlike a built-in rotor's), a coaxial partner — and
// carries 0.25 kg of blades.
class ToyRotor final : public Block {
 public:
  struct Config {
    std::string name;
    double radius, thrust, torque, omega;
    std::string partner;
    bool upper;
  };
  explicit ToyRotor(const Config& c) : Block(c.name), radius_(c.radius) {
    const std::string& n = name();
    for (const char* s : {".lift", ".drag"}) {
      StateSpec st;
      st.name = n + s;
      st.unit = s == std::string(".lift") ? "N" : "N m";
      st.kind = StateKind::kAlgebraic;
      DeclareState(st);
    }
    DeclareParam({n + ".T0", "N", c.thrust, ""});
    DeclareParam({n + ".Q0", "N m", c.torque, ""});
    DeclareParam({n + ".speed", "rad/s", c.omega, ""});
    DeclareRef("frame.z");
    for (const char* o : {"omega", "rpm", "power", "ct", "cp", "ct_over_sigma"})
      DeclareOutput({n + "." + o, "", ""});
    RotorFacts r;
    r.radius = c.radius;
    r.num_blades = 2;
    r.solidity = kSolidity;
    r.body = "frame";
    r.thrust_state = n + ".lift";
    r.torque_state = n + ".drag";
    r.load_torque_state = r.torque_state;
    r.speed_mode = "constant";
    r.omega_nominal = c.omega;
    r.coaxial_partner = c.partner;
    r.coaxial_upper = c.upper;
    BlockFacts& f = mutable_facts();
    f.rotor = r;
    f.loads_body = "frame";
    f.carried_mass = 0.25;
    f.carried_mass_note = "blades";
  }
  std::string type_name() const override { return "ToyRotor"; }

  template <typename T>
  void Residual(const EvalContext&, const LocalView<T>& in, T* r) const {
    r[0] = in.x(0) - in.p(0);
    r[1] = in.x(1) - in.p(1);
  }
  template <typename T>
  void Outputs(const EvalContext& ctx, const LocalView<T>& in, T* y) const {
    const T& omega = in.p(2);
    const T rho = ctx.env->Density(in.ref(0));
    const T tip = omega * radius_;
    const T q = rho * (kPi * radius_ * radius_) * tip * tip;  // ρ A (Ω R)²
    y[0] = omega;
    y[1] = omega * (30.0 / kPi);
    y[2] = in.x(1) * omega;
    y[3] = in.x(0) / q;
    y[4] = in.x(1) / (q * radius_);
    y[5] = y[3] / kSolidity;
  }

  COLIBRI_AUTODIFF_BLOCK()
  static constexpr double kSolidity = 0.1;
  double radius_;
};
COLIBRI_DEFINE_AUTODIFF_BLOCK(ToyRotor)

// drive.omega (algebraic: ω − Ω = 0), turning "top"; outputs
// drive.electrical_power = Q Ω / η (η = 0.8) and drive.efficiency. Declares
// DriveFacts.
class ToyDrive final : public Block {
 public:
  ToyDrive() : Block("drive") {
    StateSpec s;
    s.name = "drive.omega";
    s.unit = "rad/s";
    s.kind = StateKind::kAlgebraic;
    s.initial = 100.0;
    DeclareState(s);
    DeclareRef("top.speed");
    DeclareRef("top.drag");
    DeclareOutput({"drive.electrical_power", "W", ""});
    DeclareOutput({"drive.efficiency", "-", ""});
    mutable_facts().drive = DriveFacts{"top", "drive.omega"};
  }
  std::string type_name() const override { return "ToyDrive"; }

  template <typename T>
  void Residual(const EvalContext&, const LocalView<T>& in, T* r) const {
    r[0] = in.x(0) - in.ref(0);
  }
  template <typename T>
  void Outputs(const EvalContext&, const LocalView<T>& in, T* y) const {
    y[0] = in.ref(1) * in.x(0) / kEfficiency;
    y[1] = T(kEfficiency);
  }

  COLIBRI_AUTODIFF_BLOCK()
  static constexpr double kEfficiency = 0.8;
};
COLIBRI_DEFINE_AUTODIFF_BLOCK(ToyDrive)

// The frame at z_d = −1000 m (altitude 1000 m above a sea-level datum); a
// coaxial pair of rotors of radius 0.5 m at Ω = 100 rad/s: "top" (upper)
// 40 N, 2 N m; "bottom" 30 N, 1.5 N m.
std::unique_ptr<Aircraft> RotorAircraft() {
  auto ac = std::make_unique<Aircraft>();
  ac->Add(std::make_unique<ToyFrame>(-1000.0));
  ac->Add(std::make_unique<ToyRotor>(ToyRotor::Config{"top", 0.5, 40.0, 2.0, 100.0, "bottom", true}));
  ac->Add(
      std::make_unique<ToyRotor>(ToyRotor::Config{"bottom", 0.5, 30.0, 1.5, 100.0, "top", false}));
  ac->Add(std::make_unique<ToyDrive>());
  ac->Finalize();
  return ac;
}

// Trimmed (every row linear in its own state): the states are the parameters.
TrimResult RotorTrim(const Aircraft& ac) {
  TrimSpec spec;
  spec.tolerance = 1e-13;
  return Trim(ac, spec);
}

TEST(BlockFactsTrimJson, DeclaredRotorsAirframeAndDriveGetTheBuiltInTreatment) {
  auto ac = RotorAircraft();
  const TrimResult t = RotorTrim(*ac);
  ASSERT_TRUE(t.converged) << t.message;
  const fs::path p = Scratch("rotors") / "trim.json";
  WriteTrimJson(*ac, t, p.string());
  const json j = Load(p);

  // ISA (ICAO Doc 7488) at h = 1000 m, by hand: T = T0 − L h = 281.65 K,
  // p = p0 (T/T0)^(g/(R L)), ρ = p/(R T) ≈ 1.1117 kg/m³ (the ISA table's
  // value). The writer evaluates the same closed form, so they agree to a few
  // ulps of pow: 1e-12 relative.
  const double temp = 288.15 - 0.0065 * 1000.0;
  const double pressure = 101325.0 * std::pow(temp / 288.15, 9.80665 / (287.05287 * 0.0065));
  const double rho = pressure / (287.05287 * temp);
  ASSERT_NEAR(rho, 1.1117, 1e-4);  // the tabulated value, to its 5 digits
  const double area = kPi * 0.5 * 0.5;  // π R², R = 0.5 m
  // FM = T^1.5 / (sqrt(2 ρ A) P) with P = Q Ω: 200 W and 150 W.
  auto fm = [&](double thrust, double power) {
    return std::pow(thrust, 1.5) / (std::sqrt(2.0 * rho * area) * power);
  };

  const json& rotors = j.at("rotors");
  ASSERT_EQ(rotors.size(), 2u) << rotors.dump(2);
  const double thrust[2] = {40.0, 30.0}, torque[2] = {2.0, 1.5};
  for (int k = 0; k < 2; ++k) {
    const json& r = rotors.at(k);
    SCOPED_TRACE(r.dump(2));
    EXPECT_EQ(r.at("name").get<std::string>(), k == 0 ? "top" : "bottom");
    // The declared thrust and torque states (a linear trim to 1e-13 of a unit
    // residual scale: 1e-12 absolute), the mean thrust of a non-periodic state
    // being its value.
    EXPECT_NEAR(r.at("thrust").get<double>(), thrust[k], 1e-12);
    EXPECT_NEAR(r.at("torque").get<double>(), torque[k], 1e-12);
    EXPECT_NEAR(r.at("mean_thrust").get<double>(), thrust[k], 1e-12);
    EXPECT_NEAR(r.at("power").get<double>(), torque[k] * 100.0, 1e-10);
    EXPECT_NEAR(r.at("density").get<double>(), rho, 1e-12 * rho);
    EXPECT_NEAR(r.at("disk_area").get<double>(), area, 1e-15);
    // FM from the hand values above; T and P carry the trim's 1e-12 relative.
    const double want = fm(thrust[k], torque[k] * 100.0);
    EXPECT_NEAR(r.at("figure_of_merit").get<double>(), want, 1e-11 * want);
  }
  // The declared pair, upper first: (T1 + T2)^1.5 / (sqrt(2 ρ A) (P1 + P2))
  // on one disk's area (Leishman & Ananthan 2008).
  const json& pairs = j.at("coaxial_pairs");
  ASSERT_EQ(pairs.size(), 1u) << pairs.dump(2);
  EXPECT_EQ(pairs.at(0).at("upper").get<std::string>(), "top");
  EXPECT_EQ(pairs.at(0).at("lower").get<std::string>(), "bottom");
  const double pair_fm = fm(70.0, 350.0);
  EXPECT_NEAR(pairs.at(0).at("figure_of_merit").get<double>(), pair_fm, 1e-11 * pair_fm);

  // The declared drive: name, model (type_name), rotor, speed state, outputs
  // by their names less the block's prefix. Electrical power Q Ω / η =
  // 2 · 100 / 0.8 = 250 W (the trim's 1e-12 relative on Q and Ω).
  const json& motors = j.at("motors");
  ASSERT_EQ(motors.size(), 1u) << motors.dump(2);
  const json& m = motors.at(0);
  EXPECT_EQ(m.at("name").get<std::string>(), "drive");
  EXPECT_EQ(m.at("model").get<std::string>(), "ToyDrive");
  EXPECT_EQ(m.at("rotor").get<std::string>(), "top");
  EXPECT_NEAR(m.at("omega").get<double>(), 100.0, 1e-10);
  EXPECT_NEAR(m.at("electrical_power").get<double>(), 250.0, 1e-9);
  EXPECT_EQ(m.at("efficiency").get<double>(), 0.8);
  const json& totals = j.at("totals");
  EXPECT_NEAR(totals.at("shaft_power").get<double>(), 350.0, 1e-9);  // 200 + 150 W
  EXPECT_NEAR(totals.at("electrical_power").get<double>(), 250.0, 1e-9);
  EXPECT_EQ(totals.at("electrical_power_of"), json::array({"drive"}));

  // Mass: the frame's 2 kg and 0.25 kg of blades on each rotor = 2.5 kg
  // (sums of exact binary fractions: exact); weight m g, g = 9.80665 m/s²
  // (the environment's standard gravity), to one rounding.
  EXPECT_EQ(j.at("mass").get<double>(), 2.5);
  EXPECT_NEAR(j.at("weight").get<double>(), 2.5 * 9.80665, 1e-12);
  // No block declares effector states.
  EXPECT_TRUE(j.at("effectors").empty());
}

TEST(BlockFactsTrimJson, AFileMustHaveTheDeclaredAirframeAndRotorStates) {
  auto ac = RotorAircraft();
  const TrimResult t = RotorTrim(*ac);
  ASSERT_TRUE(t.converged) << t.message;
  const fs::path dir = Scratch("required");
  const fs::path full = dir / "trim.json";
  WriteTrimJson(*ac, t, full.string());
  // The error of reading the file without `state` (and its derivative).
  auto error_without = [&](const std::string& state) {
    json j = Load(full);
    j["states"].erase(state);
    j["state_derivatives"].erase(state);
    const fs::path p = dir / ("without_" + state + ".json");
    std::ofstream(p) << j.dump(2);
    TrimReadOptions opt;
    opt.allow_missing = {state};  // even when the caller allows it
    try {
      ReadTrimJson(*ac, p.string(), opt);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // The airframe's and a rotor's states are always required ...
  for (const char* s : {"frame.z", "top.lift", "bottom.drag"}) {
    const std::string e = error_without(s);
    EXPECT_NE(e.find(std::string("/states/") + s + ": missing; a state of the rigid body or of a "
                                                    "rotor is always required"),
              std::string::npos)
        << s << ": " << e;
  }
  // ... another block's state may be left out when the caller allows it.
  EXPECT_EQ(error_without("drive.omega"), "");
}

}  // namespace
}  // namespace colibri
