// Nearest-name suggestions (core/names.hpp): the edit distance against hand
// counts of the edits, the ranking and cut-off of NearestNames, and the text
// the look-up errors end with.

#include <gtest/gtest.h>

#include "colibri/core/names.hpp"

namespace {

using colibri::EditDistance;
using colibri::NameDistance;
using colibri::NearestNames;
using colibri::SuggestNames;

TEST(Names, EditDistanceCountsInsertionsDeletionsSubstitutionsAndTranspositions) {
  EXPECT_EQ(EditDistance("", ""), 0);
  EXPECT_EQ(EditDistance("", "abc"), 3);                       // three insertions
  EXPECT_EQ(EditDistance("rotor1.omega", "rotor1.omega"), 0);
  EXPECT_EQ(EditDistance("rotor1.omgea", "rotor1.omega"), 1);  // "ge" ↔ "eg"
  EXPECT_EQ(EditDistance("rotor5.omega", "rotor1.omega"), 1);  // one substitution
  // kitten → sitten → sittin → sitting: two substitutions and an insertion.
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
  // The optimal-string-alignment form edits no substring twice: "ca" → "abc"
  // takes 3 (delete c, insert b, insert c), not the 2 of "ca" → "ac" → "abc".
  EXPECT_EQ(EditDistance("ca", "abc"), 3);
  EXPECT_EQ(EditDistance("abc", "ca"), 3);  // symmetric
}

TEST(Names, ANameWithoutPrefixIsComparedWithTheCandidatesTail) {
  // "omega" against "rotor1.omega": 1 + distance to "omega" = 1, not the 7
  // insertions of "rotor1.".
  EXPECT_EQ(NameDistance("omega", "rotor1.omega"), 1);
  EXPECT_EQ(EditDistance("omega", "rotor1.omega"), 7);
  // A dotted name is compared whole.
  EXPECT_EQ(NameDistance("body.omega", "rotor1.omega"), EditDistance("body.omega", "rotor1.omega"));
}

TEST(Names, NearestNamesAreRankedCappedAndCutOff) {
  const std::vector<std::string> names = {"body.u", "rotor1.omega", "rotor2.omega", "rotor3.omega",
                                          "rotor4.omega", "rotor1.rpm", "lat", "lon", "col", "ped"};
  // rotor1.omega at 1, rotor2..4.omega at 2 (transposition + digit), in the order given.
  EXPECT_EQ(NearestNames("rotor1.omgea", names),
            (std::vector<std::string>{"rotor1.omega", "rotor2.omega", "rotor3.omega",
                                      "rotor4.omega"}));
  EXPECT_EQ(NearestNames("rotor1.omgea", names, 2),
            (std::vector<std::string>{"rotor1.omega", "rotor2.omega"}));
  // "coll": col (1), then lat/lon/ped are 3 away, beyond max(2, 6/3) = 2.
  EXPECT_EQ(NearestNames("coll", names), (std::vector<std::string>{"col"}));
  // Nothing within the cut-off: no suggestion at all.
  EXPECT_TRUE(NearestNames("zzzzzz", names).empty());
  // Duplicates in the candidates are suggested once.
  EXPECT_EQ(NearestNames("lat", {"lat2", "lat2"}), (std::vector<std::string>{"lat2"}));
}

TEST(Names, SuggestNamesEndsAnErrorMessage) {
  EXPECT_EQ(SuggestNames("lon", {"lon1", "lat", "body.u"}, "info lists them"),
            "; nearest: lon1, lat");
  EXPECT_EQ(SuggestNames("zzzzzz", {"lon", "lat"}, "info lists them"),
            "; none is close (info lists them)");
}

}  // namespace
