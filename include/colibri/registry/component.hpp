#pragma once
/// @file
/// The component registry: how a block kind reads its description element and
/// builds its block(s), in its own file (docs/architecture.md).
///
/// A *component kind* registers, in its own source file, the `colibri:`
/// element it reads — an `ElementSpec`: attributes, `<colibri:param>`
/// parameters with their dimension, default and rule, and child elements,
/// recursively — a parse function from that element to a `Component`, and a
/// documentation line. The description parser walks a file, looks each
/// `colibri:` element under `<robot>` up in the registry (by element name and,
/// for elements with models such as `<colibri:rotor model="...">`, by the
/// value of the `model` attribute) and hands it an `ElementReader` that
/// validates the element against the kind's spec and reports every error as
/// "file:line: <element>: what is wrong (accepted: ...)". It knows no kind by
/// name. The same specs are what `colibri elements` prints and what the test
/// of docs/aircraft-format.md checks the documentation against.
///
/// Building runs in two passes over the parsed components: `Declare` (document
/// order: names, pilot inputs), then `Build` in increasing `build_stage()`
/// (a drive after its rotor, a mixer after the blocks it commands, the body
/// after its load sources). Blocks are added to the aircraft in increasing
/// `block_rank()` (then document order), which fixes the layout of x, p and
/// the outputs independently of the build order. After the builds, every
/// command a block declares (CommandSpec) that no block drives becomes an
/// aircraft input if the block allows it, else an error at its element.
///
/// Plugins register kinds the same way (plugin/register_plugin.hpp).

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "colibri/core/aircraft.hpp"
#include "colibri/core/environment.hpp"
#include "colibri/core/units.hpp"
#include "colibri/core/flight_condition.hpp"

namespace tinyxml2 {
class XMLElement;
}

namespace colibri {

class PluginRegistry;

// ---- the syntax tables ------------------------------------------------------------

/// One attribute an element accepts.
struct AttributeSpec {
  std::string name;
  bool required = false;
  std::string accepted;  ///< what it takes, for messages and docs: "ccw, cw", "a link of the URDF"
  std::string doc;       ///< one line
};

/// One `<colibri:param name value unit/>` an element accepts.
struct ParamRule {
  std::string name;
  Dimension dimension = Dimension::kNone;
  bool required = false;
  double default_value = 0.0;  ///< SI; used when absent and not required
  bool integer = false;        ///< must be a whole number
  std::string doc;             ///< one line: meaning and rule, e.g. "blade count, >= 1"
};

/// An element's syntax: what the reader accepts and what the docs list.
struct ElementSpec {
  std::string element;  ///< e.g. "colibri:rotor"
  /// The value of the `model` attribute that selects this kind among the kinds
  /// of one element (e.g. "blades"); empty for elements without models.
  std::string model;
  /// This model is the one taken when the element has no `model` attribute.
  bool default_model = false;
  std::string doc;  ///< one line
  std::vector<AttributeSpec> attributes;
  std::vector<ParamRule> params;
  std::vector<ElementSpec> children;  ///< child elements other than <colibri:param>
  bool unique = false;     ///< at most one per parent
  bool required = false;   ///< at least one per parent
  /// The element may take `file="..."`: a component file holding the same
  /// element, whose attributes, parameters and children the instance
  /// overrides (a child element of the instance replaces the file's).
  bool component_file = false;

  /// The child spec named `element` (nullptr if none).
  const ElementSpec* Child(const std::string& element) const;
  const AttributeSpec* Attribute(const std::string& name) const;
  const ParamRule* Param(const std::string& name) const;
};

/// "file:line: <element name='x'>"
struct SourceLocation {
  std::string file;
  int line = 0;
  std::string element;  ///< e.g. "colibri:rotor name='rotor1'"
  std::string ToString() const;
};

// ---- reading an element --------------------------------------------------------

/// One element of a description as its kind sees it: validated against its
/// ElementSpec when made (unknown attributes, unknown or repeated children,
/// unknown parameters, units, whole numbers, required parameters), with the
/// component file merged in (ElementSpec::component_file). Every error is a
/// ConfigError "file:line: <element>: what (accepted: ...)".
class ElementReader {
 public:
  /// `file`: the path in messages; `dir`: the folder relative paths start from.
  ElementReader(const tinyxml2::XMLElement* element, const ElementSpec& spec, std::string file,
                std::string dir);
  ~ElementReader();
  ElementReader(ElementReader&&) noexcept;
  ElementReader(const ElementReader&) = delete;
  ElementReader& operator=(const ElementReader&) = delete;

  const ElementSpec& spec() const { return *spec_; }
  const std::string& file() const { return file_; }
  /// The folder of the file that gave `attribute` (the instance's, or the
  /// component file's if it came from there); the instance's by default.
  std::string Dir(const std::string& attribute = "") const;
  SourceLocation Where() const;
  int line() const;
  /// The instance's `name` attribute ("" if none).
  std::string name() const { return Attr("name"); }

  bool Has(const std::string& attribute) const;
  /// An attribute's value (instance first, then the component file), or `def`.
  std::string Attr(const std::string& attribute, const std::string& def = "") const;
  /// A required attribute (the message lists the spec's `accepted`).
  std::string Require(const std::string& attribute) const;
  bool Bool(const std::string& attribute, bool def) const;
  double Number(const std::string& attribute, double def) const;
  double RequireNumber(const std::string& attribute) const;
  std::vector<double> Numbers(const std::string& attribute) const;  ///< required, white-space separated
  std::vector<std::string> Words(const std::string& attribute) const;
  /// A choice among `accepted` (default `def` when absent).
  std::string Choice(const std::string& attribute, const std::vector<std::string>& accepted,
                     const std::string& def) const;

  /// A parameter's SI value, or its default.
  double Param(const std::string& name) const;
  int IntParam(const std::string& name) const { return static_cast<int>(Param(name)); }
  /// Whether the parameter was given (instance or component file).
  bool Given(const std::string& name) const;
  /// Every parameter given, by name, SI.
  std::map<std::string, double> GivenParams() const;
  /// ConfigError at the parameter's own line (the element's if not given):
  /// "parameter 'name' <rule>", unless `ok`.
  void Check(const std::string& param, bool ok, const std::string& rule) const;

  /// The child elements named `element` (the instance's; if it has none, the
  /// component file's), each validated against the spec's child spec.
  std::vector<ElementReader> Children(const std::string& element) const;
  /// The only such child, if any.
  std::unique_ptr<ElementReader> Child(const std::string& element) const;

  /// Throws ConfigError "<where>: what".
  [[noreturn]] void Fail(const std::string& what) const;
  /// Throws at the place `attribute` was written (instance or component file).
  [[noreturn]] void FailAttribute(const std::string& attribute, const std::string& what) const;

 private:
  struct Source;
  ElementReader(std::shared_ptr<Source> instance, std::shared_ptr<Source> component,
                const ElementSpec& spec);
  void Validate();
  std::shared_ptr<Source> instance_, component_;
  const ElementSpec* spec_;
  std::string file_;
  std::map<std::string, std::pair<double, int>> params_;  ///< SI value, line
  /// Where each given parameter was written: (in the component file, element).
  std::map<std::string, std::pair<bool, const tinyxml2::XMLElement*>> param_where_;
};

// ---- what the description gives every kind --------------------------------------

/// A link's frame, in body axes (FRD), relative to the base link's origin.
struct LinkFrame {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();  ///< R_BL
};

/// The description-wide facts a kind parses against: the file, the URDF
/// (links, lumped inertia, already in FRD), names in use, the environment and
/// the default flight condition (set by the airframe kind).
struct DescriptionContext {
  std::string file;  ///< the description file
  std::string dir;   ///< its folder
  std::string frame = "FRD";
  std::string base_link;
  std::map<std::string, LinkFrame> links;  ///< every link, FRD, base-link origin
  double mass = 0.0;                       ///< the links' lumped mass [kg]
  Eigen::Vector3d cg = Eigen::Vector3d::Zero();       ///< FRD, base-link origin [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the CG, FRD [kg m^2]
  bool clamped = false;  ///< the body is on a test stand (its states fixed)
  Environment environment;
  FlightCondition flight_condition;
  /// The plugins, found on first use (the search path for this file).
  std::function<PluginRegistry&()> plugins;

  /// A link's frame; a ConfigError at `at` listing the links if unknown.
  const LinkFrame& Link(const ElementReader& at, const std::string& attribute) const;
  /// Claims a block or signal name for `at`; "used twice" error if taken.
  void ClaimName(const ElementReader& at, const std::string& name);
  bool NameTaken(const std::string& name) const { return names_.count(name) != 0; }

 private:
  std::map<std::string, int> names_;
};

/// A command as every block that reads it declares it (BuildContext::Commands).
struct CommandRead {
  std::string signal;
  Dimension dimension = Dimension::kNone;
  double min = 0.0, max = 0.0;  ///< the intersection of the readers' ranges
  bool input_if_unmixed = false;
  std::string readers;   ///< "rotor 'rotor1', the propulsion model 'm' of 'motor2'"
  std::string declared;  ///< the readers' declarations joined by " and "
  std::string hint;      ///< the first reader's
  SourceLocation where;  ///< the element of the first reader
};

/// What a component's Build sees.
class BuildContext {
 public:
  virtual ~BuildContext() = default;
  virtual const DescriptionContext& description() const = 0;
  /// Adds a block at `rank` (Component::block_rank).
  virtual void Add(BlockPtr block, int rank) = 0;
  /// The blocks built so far, in build order.
  virtual std::vector<const Block*> blocks() const = 0;
  virtual const Block* FindBlock(const std::string& name) const = 0;
  /// Aircraft inputs: pilot inputs (Declare) and inputs made by Build.
  virtual void AddInput(const InputSpec& input) = 0;
  virtual const std::vector<InputSpec>& inputs() const = 0;
  /// Signal routing: a block that sits between a signal and its readers (a
  /// SAS between the pilot inputs and the mixer) routes `signal` to
  /// `replacement`; readers built later ask `Routed(signal)`.
  virtual void Route(const std::string& signal, const std::string& replacement) = 0;
  virtual std::string Routed(const std::string& signal) const = 0;
  /// Commands a block declares that this component drives (a mixer's
  /// effectors): they are then not aircraft inputs nor errors.
  virtual void Drive(const std::string& command) = 0;
  /// The commands the blocks built so far read, each signal once, in the
  /// order first declared. A signal read with two dimensions, or with ranges
  /// that do not overlap, is a ConfigError when the second block is added.
  virtual std::vector<CommandRead> Commands() const = 0;
};

/// A parsed element: the configuration of the block(s) it will build.
class Component {
 public:
  virtual ~Component() = default;
  SourceLocation where;  ///< set by the parser
  std::string kind;      ///< "colibri:rotor model='blades'" (set by the parser)
  /// The block name(s) it declares, for locating Finalize's errors.
  std::vector<std::string> block_names;

  /// After every element is parsed, document order: cross-element rules and
  /// settings within a family of kinds (a coaxial pair sets its two rotors'
  /// partners). `all` is every component of the description.
  virtual void Resolve(const std::vector<Component*>& all) { (void)all; }
  /// First pass of the build, document order: pilot inputs and the like.
  virtual void Declare(BuildContext&) const {}
  /// Order of Build calls (lower first); ties in document order.
  virtual int build_stage() const = 0;
  /// Position of this component's blocks in the aircraft (lower first).
  virtual int block_rank() const = 0;
  /// Builds the block(s): ConfigErrors are reported at `where`.
  virtual void Build(BuildContext& ctx) const = 0;
};

/// Stages and ranks of the built-in kinds, for a new kind to place itself.
namespace build_order {
inline constexpr int kRotor = 10, kDrive = 20, kElectrical = 30, kController = 40,
                     kMixer = 50, kBody = 60;
}  // namespace build_order
namespace block_rank {
inline constexpr int kBody = 0, kRotor = 10, kDrive = 20, kElectrical = 30, kMixer = 40,
                     kController = 50;
}  // namespace block_rank

/// A component kind: its element's syntax and its parse function.
class ComponentKind {
 public:
  virtual ~ComponentKind() = default;
  virtual const ElementSpec& spec() const = 0;
  /// Reads the element (validated against spec() by the reader).
  virtual std::unique_ptr<Component> Parse(const ElementReader& element,
                                           DescriptionContext& ctx) const = 0;
};

/// The kinds known to this process: the built-in ones (registered by their
/// source files) and those plugins add.
class ComponentRegistry {
 public:
  /// The process-wide registry of built-in kinds.
  static ComponentRegistry& BuiltIn();
  /// Registers a kind; a second kind for the same element and model is a
  /// ConfigError naming both.
  void Register(std::shared_ptr<const ComponentKind> kind, const std::string& origin = "built in");
  /// The kind for an element and `model` value ("" when the element has no
  /// `model` attribute: the default model, if any); nullptr if none.
  const ComponentKind* Find(const std::string& element, const std::string& model) const;
  /// Whether some kind reads `element`.
  bool KnowsElement(const std::string& element) const;
  /// The models registered for an element, in registration order.
  std::vector<std::string> Models(const std::string& element) const;
  /// Every element name, in registration order.
  std::vector<std::string> Elements() const;
  /// Every kind, in registration order.
  std::vector<const ComponentKind*> Kinds() const;

 private:
  struct Entry {
    std::shared_ptr<const ComponentKind> kind;
    std::string origin;
  };
  std::vector<Entry> entries_;
};

/// Registers a kind in the built-in registry at static initialization:
///     static const colibri::RegisterComponent kRegistered(std::make_shared<MyKind>());
struct RegisterComponent {
  explicit RegisterComponent(std::shared_ptr<const ComponentKind> kind);
};

/// A kind from a spec and a parse function (most kinds need no class of their own).
std::shared_ptr<const ComponentKind> MakeComponentKind(
    ElementSpec spec,
    std::function<std::unique_ptr<Component>(const ElementReader&, DescriptionContext&)> parse);

/// The registry's specs as Markdown (what `colibri elements` prints and
/// docs/aircraft-format.md is checked against).
std::string DescribeElements(const ComponentRegistry& registry);

}  // namespace colibri
