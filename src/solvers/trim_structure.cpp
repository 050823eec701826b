#include "internal/trim_structure.hpp"

#include <algorithm>
#include <functional>
#include <sstream>

namespace colibri::internal {
namespace {

constexpr size_t kListed = 10;  // names listed per group before "... and N more"

const char* KindName(char kind) {
  return kind == 'i' ? "input" : kind == 'p' ? "parameter" : kind == 'd' ? "free derivative" : "state";
}

// By priority; equal priorities in the order given.
void ByPriority(const std::vector<StructureColumn>& cols, std::vector<int>* ids) {
  std::stable_sort(ids->begin(), ids->end(),
                   [&](int a, int b) { return cols[a].priority < cols[b].priority; });
}

void List(std::ostringstream& os, const std::vector<std::string>& items, const char* indent) {
  for (size_t k = 0; k < items.size() && k < kListed; ++k) os << indent << items[k] << '\n';
  if (items.size() > kListed) os << indent << "... and " << items.size() - kListed << " more\n";
}

// A suggestion padded so that the kinds line up.
std::string Padded(const std::string& s) { return s.size() >= 32 ? s : s + std::string(32 - s.size(), ' '); }

std::string Plural(size_t n, const char* one, const char* many) {
  return std::to_string(n) + ' ' + (n == 1 ? one : many);
}

}  // namespace

std::string ExplainTrimStructure(const std::vector<StructureRow>& rows,
                                 const std::vector<StructureColumn>& columns,
                                 const std::vector<std::vector<int>>& pattern,
                                 const std::vector<std::string>& outputs,
                                 const std::vector<std::vector<int>>& output_pattern) {
  const int nr = static_cast<int>(rows.size());
  const int nc = static_cast<int>(columns.size());
  // Equation → unknown edges, and unknown → equation.
  std::vector<std::vector<int>> adj(nr), radj(nc);
  int nu = 0;
  for (int k = 0; k < nc; ++k) nu += columns[k].unknown ? 1 : 0;
  for (int i = 0; i < nr; ++i)
    for (int k : pattern[i])
      if (columns[k].unknown) {
        adj[i].push_back(k);
        radj[k].push_back(i);
      }
  // Maximum matching by augmenting paths (Kuhn): sizes are a few hundred.
  std::vector<int> col_of(nr, -1), row_of(nc, -1);
  std::vector<char> seen;
  std::function<bool(int)> augment = [&](int i) {
    for (int k : adj[i]) {
      if (seen[k]) continue;
      seen[k] = 1;
      if (row_of[k] < 0 || augment(row_of[k])) {
        row_of[k] = i;
        col_of[i] = k;
        return true;
      }
    }
    return false;
  };
  int matched = 0;
  for (int i = 0; i < nr; ++i) {
    seen.assign(nc, 0);
    matched += augment(i) ? 1 : 0;
  }
  if (nu == nr && matched == nr) return "";

  const bool square = nu == nr;
  std::ostringstream os;
  if (square)
    os << "the problem is square but structurally singular: at the initial guess only "
       << matched << " of its " << nr << " equations can be matched to distinct unknowns.\n";

  // Too many unknowns: the unknowns reachable from an unmatched unknown along
  // alternating paths (unknown → an equation it enters → that equation's
  // matched unknown) can each be left without an equation.
  std::vector<int> surplus_set;
  int surplus = 0;
  {
    std::vector<char> in(nc, 0);
    std::vector<int> stack;
    for (int k = 0; k < nc; ++k)
      if (columns[k].unknown && row_of[k] < 0) {
        ++surplus;
        in[k] = 1;
        stack.push_back(k);
      }
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      for (int i : radj[k]) {
        const int m = col_of[i];
        if (m >= 0 && !in[m]) {
          in[m] = 1;
          stack.push_back(m);
        }
      }
    }
    for (int k = 0; k < nc; ++k)
      if (in[k]) surplus_set.push_back(k);
  }
  if (surplus > 0) {
    ByPriority(columns, &surplus_set);
    if (static_cast<int>(surplus_set.size()) == surplus)
      os << "No equation is left to determine "
         << (surplus == 1 ? std::string("this unknown") : "these " + std::to_string(surplus) + " unknowns");
    else
      os << "No equation is left to determine " << surplus << " of these "
         << Plural(surplus_set.size(), "unknown", "unknowns") << " (any of them can be the one)";
    const std::string which = surplus_set.size() == 1 ? "it"
                              : surplus == 1          ? "one of them"
                                                      : std::to_string(surplus) + " of them";
    os << (square ? "; remove " : "; to make the problem square, remove ") << which
       << (square ? " and give the equations below an unknown" : "")
       << " (a fixed state or input keeps its initial value: choose it with --set NAME=VALUE)\n";
    std::vector<std::string> lines;
    for (int k : surplus_set)
      lines.push_back(Padded(columns[k].toggle.empty() ? columns[k].name : columns[k].toggle) +
                      " (" + KindName(columns[k].kind) + ")");
    List(os, lines, "    ");
    // Targets that add an equation on the set: the outputs that depend on one
    // of its unknowns, then its states.
    std::vector<char> in(nc, 0);
    for (int k : surplus_set) in[k] = 1;
    std::vector<std::string> targets;
    for (size_t o = 0; o < outputs.size(); ++o)
      for (int k : output_pattern[o])
        if (in[k]) {
          targets.push_back(outputs[o]);
          break;
        }
    for (int k : surplus_set)
      if (columns[k].kind == 's' &&
          std::find(targets.begin(), targets.end(), columns[k].name) == targets.end())
        targets.push_back(columns[k].name);
    if (!targets.empty()) {
      os << "  or add " << Plural(surplus, "equation", "equations")
         << ": --target NAME=VALUE on an output or state they set:\n    ";
      for (size_t k = 0; k < targets.size() && k < 2 * kListed; ++k) os << (k ? " " : "") << targets[k];
      if (targets.size() > 2 * kListed) os << " ... and " << targets.size() - 2 * kListed << " more";
      os << '\n';
    }
  }

  // Too many equations: the equations reachable from an unmatched equation
  // along alternating paths (equation → an unknown in it → that unknown's
  // matched equation) can each be the one without an unknown.
  std::vector<int> excess_set;
  int excess = 0;
  {
    std::vector<char> in(nr, 0);
    std::vector<int> stack;
    for (int i = 0; i < nr; ++i)
      if (col_of[i] < 0) {
        ++excess;
        in[i] = 1;
        stack.push_back(i);
      }
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      for (int k : adj[i]) {
        const int r = row_of[k];
        if (r >= 0 && !in[r]) {
          in[r] = 1;
          stack.push_back(r);
        }
      }
    }
    for (int i = 0; i < nr; ++i)
      if (in[i]) excess_set.push_back(i);
  }
  if (excess > 0) {
    if (static_cast<int>(excess_set.size()) == excess)
      os << "No unknown is left for "
         << (excess == 1 ? std::string("this equation") : "these " + std::to_string(excess) + " equations")
         << ":\n    ";
    else
      os << "No unknown is left for " << excess << " of these "
         << Plural(excess_set.size(), "equation", "equations") << " (any of them can be the one):\n    ";
    std::vector<std::string> adds;
    for (size_t k = 0; k < excess_set.size(); ++k) {
      const StructureRow& r = rows[excess_set[k]];
      if (k < 2 * kListed) os << (k ? " " : "") << r.name;
      if (!r.remove.empty()) adds.push_back(r.remove);
    }
    if (excess_set.size() > 2 * kListed) os << " ... and " << excess_set.size() - 2 * kListed << " more";
    os << '\n';
    // Candidates that enter one of these equations.
    std::vector<char> enter(nc, 0);
    for (int i : excess_set)
      for (int k : pattern[i])
        if (!columns[k].unknown && !columns[k].toggle.empty()) enter[k] = 1;
    std::vector<int> candidates;
    for (int k = 0; k < nc; ++k)
      if (enter[k]) candidates.push_back(k);
    ByPriority(columns, &candidates);
    for (int k : candidates)
      adds.push_back(Padded(columns[k].toggle) + " (" + KindName(columns[k].kind) + " in them)");
    if (adds.empty()) {
      os << "  no state, input or parameter outside the problem enters them, and none of them is "
            "a target that could be dropped\n";
    } else {
      os << (square ? "  give them an unknown with " : "  to make the problem square, ")
         << (excess == 1 ? std::string("one") : std::to_string(excess)) << " of:\n";
      List(os, adds, "    ");
    }
  }
  return os.str();
}

}  // namespace colibri::internal
