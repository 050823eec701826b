#include "colibri/aero/airfoil.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "colibri/core/errors.hpp"
#include "../core/library_location.hpp"

namespace colibri {

namespace {

// Monotone Hermite slopes (Fritsch–Butland / Brodlie weighted harmonic mean of
// the neighbouring secants; zero at a local extremum), periodic at the ends.
std::vector<double> MonotoneSlopes(const std::vector<double>& x, const std::vector<double>& y) {
  const int n = static_cast<int>(x.size());
  std::vector<double> h(n - 1), d(n - 1), m(n, 0.0);
  for (int i = 0; i + 1 < n; ++i) {
    h[i] = x[i + 1] - x[i];
    d[i] = (y[i + 1] - y[i]) / h[i];
  }
  auto slope = [](double h0, double d0, double h1, double d1) {
    if (d0 * d1 <= 0.0) return 0.0;
    const double w1 = 2.0 * h1 + h0, w2 = h1 + 2.0 * h0;
    return (w1 + w2) / (w1 / d0 + w2 / d1);
  };
  for (int i = 1; i + 1 < n; ++i) m[i] = slope(h[i - 1], d[i - 1], h[i], d[i]);
  // Periodic: the point before α = −180° is the one before α = +180°.
  m[0] = slope(h[n - 2], d[n - 2], h[0], d[0]);
  m[n - 1] = m[0];
  return m;
}

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

}  // namespace

AirfoilTable::AirfoilTable(std::vector<AirfoilPolar> polars, const std::string& what)
    : polars_(std::move(polars)), source_(what) {
  if (polars_.empty()) throw ConfigError(what + ": the airfoil table holds no polar");
  const double tol = 1e-9;
  for (size_t k = 0; k < polars_.size(); ++k) {
    AirfoilPolar& p = polars_[k];
    const std::string tag = what + ": polar of thickness " + std::to_string(p.thickness);
    if (!(p.thickness > 0.0 && p.thickness < 1.0))
      throw ConfigError(tag + ": thickness must be in (0, 1) (a ratio t/c)");
    if (k > 0 && !(p.thickness > polars_[k - 1].thickness))
      throw ConfigError(tag + ": thicknesses must increase from one polar to the next");
    const size_t n = p.alpha.size();
    if (n < 5 || p.cl.size() != n || p.cd.size() != n)
      throw ConfigError(tag + ": needs at least 5 points with alpha, cl and cd each");
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(p.alpha[i]) || !std::isfinite(p.cl[i]) || !std::isfinite(p.cd[i]))
        throw ConfigError(tag + ": values must be finite");
      if (p.cd[i] < 0.0) throw ConfigError(tag + ": c_d must be >= 0");
      if (i > 0 && !(p.alpha[i] > p.alpha[i - 1]))
        throw ConfigError(tag + ": alpha must increase strictly");
    }
    if (std::abs(p.alpha.front() + M_PI) > tol || std::abs(p.alpha.back() - M_PI) > tol)
      throw ConfigError(tag + ": alpha must run from exactly -180 deg to exactly +180 deg");
    if (std::abs(p.cl.front() - p.cl.back()) > 1e-9 || std::abs(p.cd.front() - p.cd.back()) > 1e-9)
      throw ConfigError(tag + ": c_l and c_d must be the same at -180 and +180 deg (periodic)");
    p.alpha.front() = -M_PI;
    p.alpha.back() = M_PI;
    p.dcl = MonotoneSlopes(p.alpha, p.cl);
    p.dcd = MonotoneSlopes(p.alpha, p.cd);
  }
}

AirfoilTable AirfoilTable::Load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the airfoil table");
  std::vector<AirfoilPolar> polars;
  std::string line;
  int lineno = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(lineno) + ": ";
    std::vector<std::string> cells;
    std::stringstream ss(t);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(Trim(cell));
    if (!header) {
      if (cells != std::vector<std::string>{"thickness", "alpha_deg", "cl", "cd"})
        throw ConfigError(where + "the first line must be the header 'thickness,alpha_deg,cl,cd'");
      header = true;
      continue;
    }
    if (cells.size() != 4)
      throw ConfigError(where + "expected 4 comma-separated values (thickness, alpha_deg, cl, cd), got " +
                        std::to_string(cells.size()));
    double v[4];
    for (int i = 0; i < 4; ++i) {
      try {
        size_t used = 0;
        v[i] = std::stod(cells[i], &used);
        if (used != cells[i].size() || !std::isfinite(v[i])) throw std::invalid_argument(cells[i]);
      } catch (const std::exception&) {
        throw ConfigError(where + "'" + cells[i] + "' is not a finite number");
      }
    }
    if (polars.empty() || v[0] != polars.back().thickness) {
      if (!polars.empty() && v[0] < polars.back().thickness)
        throw ConfigError(where + "thickness " + cells[0] +
                          " is smaller than the previous block's: blocks must increase in thickness");
      for (const auto& p : polars)
        if (p.thickness == v[0])
          throw ConfigError(where + "thickness " + cells[0] + " appears in two separate blocks");
      polars.emplace_back();
      polars.back().thickness = v[0];
    }
    AirfoilPolar& p = polars.back();
    const double a = v[1] * M_PI / 180.0;
    if (!p.alpha.empty() && !(a > p.alpha.back()))
      throw ConfigError(where + "alpha " + cells[1] +
                        " deg is not greater than the previous row's: alpha must increase strictly");
    if (v[3] < 0.0) throw ConfigError(where + "c_d " + cells[3] + " is negative");
    p.alpha.push_back(a);
    p.cl.push_back(v[2]);
    p.cd.push_back(v[3]);
  }
  if (!header) throw ConfigError(path + ": no header line 'thickness,alpha_deg,cl,cd' (empty table)");
  return AirfoilTable(std::move(polars), path);
}

void AirfoilTable::Blend(double thickness, int* i0, double* w) const {
  const int n = num_polars();
  if (thickness <= polars_.front().thickness || n == 1) {
    *i0 = 0, *w = 0.0;
    return;
  }
  if (thickness >= polars_.back().thickness) {
    *i0 = n - 1, *w = 0.0;
    return;
  }
  int k = 0;
  while (polars_[k + 1].thickness < thickness) ++k;
  *i0 = k;
  *w = (thickness - polars_[k].thickness) / (polars_[k + 1].thickness - polars_[k].thickness);
}

std::string GenericAirfoilPath() {
  namespace fs = std::filesystem;
  const std::string file = "airfoils/generic_symmetric.csv";
  std::vector<std::string> tried;
  if (const char* env = std::getenv("COLIBRI_DATA_DIR")) tried.push_back(std::string(env) + "/" + file);
  // The data folder relative to the running libcolibri: <libdir>/<relative
  // path from the libdir to the datadir>/colibri, in an installed tree and in
  // a build tree alike (src/CMakeLists.txt). No path is fixed at configure time.
  const std::string lib = internal::LibraryDir();
  if (!lib.empty())
    tried.push_back((fs::path(lib) / COLIBRI_DATA_FROM_LIBDIR / "colibri" / file).lexically_normal().string());
  std::string list;
  for (const auto& p : tried) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p;
    list += (list.empty() ? "" : ", ") + p;
  }
  throw ConfigError("the generic airfoil table was not found (looked in: " +
                    (list.empty() ? std::string("nowhere: the library's folder is unknown") : list) +
                    "; set COLIBRI_DATA_DIR to the folder holding airfoils/)");
}

}  // namespace colibri
