#pragma once
/// @file
/// Nearest-name suggestions for error messages ("no state named 'rotor1.omgea';
/// nearest: rotor1.omega, ..."), by edit distance.
///
/// The distance is the optimal-string-alignment form of the Damerau–Levenshtein
/// distance: the fewest single-character insertions, deletions, substitutions
/// and transpositions of two adjacent characters that turn one string into the
/// other (no substring is edited twice). Names are compared case-sensitively,
/// as colibri's names are.

#include <string>
#include <vector>

namespace colibri {

/// Optimal-string-alignment distance between `a` and `b` (see above):
/// EditDistance("rotor1.omgea", "rotor1.omega") == 1 (one transposition).
/// "a, b, c": names joined for a message's "(accepted: ...)" list.
std::string JoinNames(const std::vector<std::string>& names);

int EditDistance(const std::string& a, const std::string& b);

/// How far a name typed by a user is from a candidate name: the edit distance
/// of the whole names, or, when `name` has no '.' and the candidate has one,
/// one more than the distance to the part after the candidate's first '.'
/// (so "omega" is 1 from "rotor1.omega", nearer than the 7 edits of the
/// whole name).
int NameDistance(const std::string& name, const std::string& candidate);

/// The candidates nearest to `name`, nearest first (equal distances in the
/// order given), at most `max_count` of them, and only those within
/// max(2, (|name| + 2) / 3) of it: a suggestion that needs more edits than
/// about a third of the name is noise.
std::vector<std::string> NearestNames(const std::string& name,
                                      const std::vector<std::string>& candidates,
                                      size_t max_count = 5);

/// The text an error message ends with: "; nearest: a, b, c" or, when no
/// candidate is close, "; none is close (<how_to_list>)". `how_to_list` tells
/// the user where the full list is, e.g. "'colibri info' lists them".
std::string SuggestNames(const std::string& name, const std::vector<std::string>& candidates,
                         const std::string& how_to_list, size_t max_count = 5);

}  // namespace colibri
