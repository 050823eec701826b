#pragma once
// A BuildContext without a description parser behind it, for building a
// component kind's component in a test (battery_test.cpp, manifest_test.cpp):
// it holds the blocks added (with their rank), records the commands driven and
// the inputs added, routes nothing and lists no commands.

#include <string>
#include <tinyxml2.h>
#include <utility>
#include <vector>

#include "colibri/registry/component.hpp"

namespace plugin_test {

class FakeBuildContext final : public colibri::BuildContext {
 public:
  colibri::DescriptionContext desc;
  std::vector<std::pair<colibri::BlockPtr, int>> added;
  std::vector<std::string> driven;
  std::vector<colibri::InputSpec> added_inputs;

  const colibri::DescriptionContext& description() const override { return desc; }
  void Add(colibri::BlockPtr block, int rank) override { added.emplace_back(std::move(block), rank); }
  std::vector<const colibri::Block*> blocks() const override {
    std::vector<const colibri::Block*> out;
    for (const auto& [b, rank] : added) out.push_back(b.get());
    return out;
  }
  const colibri::Block* FindBlock(const std::string& name) const override {
    for (const auto& [b, rank] : added)
      if (b->name() == name) return b.get();
    return nullptr;
  }
  void AddInput(const colibri::InputSpec& input) override { added_inputs.push_back(input); }
  const std::vector<colibri::InputSpec>& inputs() const override { return added_inputs; }
  void Route(const std::string&, const std::string&) override {}
  std::string Routed(const std::string& signal) const override { return signal; }
  void Drive(const std::string& command) override { driven.push_back(command); }
  std::vector<colibri::CommandRead> Commands() const override { return {}; }
};

/// One element parsed from XML text, kept with its document.
struct XmlElement {
  explicit XmlElement(const std::string& text) {
    doc.Parse(text.c_str());
    element = doc.RootElement();
  }
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLElement* element = nullptr;
};

}  // namespace plugin_test
