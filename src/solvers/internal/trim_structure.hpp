#pragma once
// Private: what makes a trim problem square. Given which unknowns each
// equation depends on (its structural pattern), a maximum matching of
// equations to unknowns finds the unknowns that no equation is left to
// determine (too many unknowns) and the equations that no unknown is left to
// satisfy (too many equations); the alternating paths from those (the
// Dulmage–Mendelsohn decomposition's under- and over-determined parts) give
// every unknown whose removal, and every candidate whose addition, makes the
// problem square. src/solvers/trim.cpp computes the patterns; this file only
// reasons about them and writes the explanation.

#include <string>
#include <vector>

namespace colibri::internal {

/// A column of the pattern: an unknown of the problem or a candidate that
/// could become one.
struct StructureColumn {
  std::string name;
  char kind = 's';     ///< 's' state, 'i' input, 'p' parameter, 'd' free derivative
  bool unknown = false;///< an unknown of the problem as posed
  /// The command-line change that toggles it: for an unknown, what removes
  /// it ("--fix NAME", "drop --free NAME"); for a candidate, what adds it
  /// ("--free NAME", "drop --fix NAME"); empty when nothing can.
  std::string toggle;
  /// Order of the suggestions, lowest first (trim.cpp: undoing a change the
  /// user made, then inputs, parameters, differential and algebraic states,
  /// blade harmonics).
  int priority = 0;
};

/// An equation of the problem.
struct StructureRow {
  std::string name;    ///< "F(body.u)", "target rotor1.rpm"
  std::string remove;  ///< what removes it ("drop --target NAME"), or empty
};

/// Explains which unknowns or equations are surplus and which changes make
/// the problem square (the caller states the counts); for a square problem
/// whose pattern has no perfect matching (structurally singular), says so
/// first; empty when it is square and the pattern has a perfect matching. `pattern[i]` lists the columns equation i depends on;
/// `outputs[o]` names a derived output and `output_pattern[o]` the columns it
/// depends on (for the targets that would add a useful equation).
std::string ExplainTrimStructure(const std::vector<StructureRow>& rows,
                                 const std::vector<StructureColumn>& columns,
                                 const std::vector<std::vector<int>>& pattern,
                                 const std::vector<std::string>& outputs,
                                 const std::vector<std::vector<int>>& output_pattern);

}  // namespace colibri::internal
