#include "colibri/core/names.hpp"

#include <algorithm>
#include <numeric>

namespace colibri {

int EditDistance(const std::string& a, const std::string& b) {
  const size_t n = a.size(), m = b.size();
  // d[i][j]: distance between the first i characters of a and the first j of b.
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (size_t i = 1; i <= n; ++i)
    for (size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

int NameDistance(const std::string& name, const std::string& candidate) {
  int dist = EditDistance(name, candidate);
  const size_t dot = candidate.find('.');
  if (name.find('.') == std::string::npos && dot != std::string::npos)
    dist = std::min(dist, 1 + EditDistance(name, candidate.substr(dot + 1)));
  return dist;
}

std::vector<std::string> NearestNames(const std::string& name,
                                      const std::vector<std::string>& candidates,
                                      size_t max_count) {
  const int limit = std::max(2, static_cast<int>(name.size() + 2) / 3);
  std::vector<int> dist(candidates.size());
  for (size_t k = 0; k < candidates.size(); ++k) dist[k] = NameDistance(name, candidates[k]);
  std::vector<size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t x, size_t y) { return dist[x] < dist[y]; });
  std::vector<std::string> out;
  for (size_t k : order) {
    if (out.size() >= max_count || dist[k] > limit) break;
    if (std::find(out.begin(), out.end(), candidates[k]) == out.end())
      out.push_back(candidates[k]);
  }
  return out;
}

std::string SuggestNames(const std::string& name, const std::vector<std::string>& candidates,
                         const std::string& how_to_list, size_t max_count) {
  const std::vector<std::string> near = NearestNames(name, candidates, max_count);
  if (near.empty()) return "; none is close (" + how_to_list + ")";
  std::string out = "; nearest: ";
  for (size_t k = 0; k < near.size(); ++k) out += (k ? ", " : "") + near[k];
  return out;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& x : names) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace colibri
