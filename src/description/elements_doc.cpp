// The generated reference of the description elements (docs/elements.md).

#include "colibri/components/propulsion_model.hpp"
#include "colibri/description/aircraft_description.hpp"

namespace colibri {

std::string DescribeBuiltInElements() {
  std::string out =
      "# Description elements\n\n"
      "Generated from the component registry by `colibri elements` (every built-in kind's "
      "ElementSpec; the test `ElementsReference.IsWhatTheRegistryGenerates` keeps this file equal to "
      "it). docs/aircraft-format.md explains the format; this page lists every element, "
      "attribute and parameter the built-in kinds accept, with SI units and defaults. A "
      "parameter may be written in any unit of its dimension (docs/aircraft-format.md, Units).\n\n";
  out += DescribeElements(ComponentRegistry::BuiltIn());
  PropulsionModelDeclaration any;
  any.name = "<model>";
  any.description = "A propulsion model from a plugin: its parameters are the model's own "
                    "(`colibri plugins` lists them)";
  any.input_name = "<input>";
  ComponentRegistry propulsion;
  propulsion.Register(MakePropulsionKind(any, nullptr), "plugins");
  out += DescribeElements(propulsion);
  return out;
}

}  // namespace colibri
