// The description format's documentation cannot drift from the registry
// (issue 11): docs/elements.md is the text the registry generates, and
// docs/aircraft-format.md names every element, attribute and parameter that a
// built-in kind accepts.

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "colibri/components/propulsion_model.hpp"
#include "colibri/description/aircraft_description.hpp"

namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kDocs = std::string(COLIBRI_SOURCE_DIR) + "/docs/";

TEST(ElementsReference, IsWhatTheRegistryGenerates) {
  // Regenerate with: build/bin/colibri elements > docs/elements.md
  const std::string doc = Slurp(kDocs + "elements.md");
  ASSERT_FALSE(doc.empty()) << "docs/elements.md is missing";
  EXPECT_EQ(doc, colibri::DescribeBuiltInElements())
      << "docs/elements.md differs from the registry: regenerate it with "
         "`colibri elements > docs/elements.md` and review the change";
}

// Every name an ElementSpec accepts, recursively, as "element", "element@attr",
// "element#param".
void Names(const colibri::ElementSpec& s, std::set<std::string>* out) {
  out->insert(s.element);
  for (const auto& a : s.attributes) out->insert(s.element + "@" + a.name);
  for (const auto& p : s.params) out->insert(s.element + "#" + p.name);
  for (const auto& c : s.children) Names(c, out);
}

// The checklist of docs/aircraft-format.md (between its checklist markers)
// lists exactly the names the registry's kinds accept: every built-in kind's
// ElementSpec, the attributes every <colibri:propulsion> shares (its
// parameters are each model's own) and <colibri:param>'s own attributes.
TEST(ElementsReference, FormatChecklistIsExactlyTheRegistrysNames) {
  const std::string guide = Slurp(kDocs + "aircraft-format.md");
  const size_t begin = guide.find("<!-- checklist:begin -->");
  const size_t end = guide.find("<!-- checklist:end -->");
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  std::set<std::string> documented;
  std::istringstream words(guide.substr(begin, end - begin));
  for (std::string w; words >> w;)
    if (w.rfind("colibri:", 0) == 0) documented.insert(w);

  std::set<std::string> accepted;
  for (const colibri::ComponentKind* k : colibri::ComponentRegistry::BuiltIn().Kinds())
    Names(k->spec(), &accepted);
  ASSERT_GE(accepted.size(), 10u);  // the built-in kinds registered themselves
  colibri::PropulsionModelDeclaration any;  // no parameters: the shared attributes only
  Names(colibri::PropulsionElementSpec(any), &accepted);
  for (const char* a : {"colibri:param", "colibri:param@name", "colibri:param@value",
                        "colibri:param@unit"})
    accepted.insert(a);
  for (const std::string& n : accepted)
    EXPECT_TRUE(documented.count(n)) << n << " is accepted but not in the checklist";
  for (const std::string& n : documented)
    EXPECT_TRUE(accepted.count(n)) << n << " is in the checklist but no kind accepts it";
}

TEST(ElementsReference, EveryBuiltInKindHasItsDocumentationLine) {
  for (const colibri::ComponentKind* k : colibri::ComponentRegistry::BuiltIn().Kinds()) {
    EXPECT_FALSE(k->spec().doc.empty()) << k->spec().element << " " << k->spec().model;
    for (const auto& p : k->spec().params)
      EXPECT_FALSE(p.doc.empty()) << k->spec().element << " parameter " << p.name;
    for (const auto& a : k->spec().attributes)
      EXPECT_FALSE(a.doc.empty()) << k->spec().element << " attribute " << a.name;
  }
}

}  // namespace
