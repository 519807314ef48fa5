#include "ssq/select/band.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "ssq/mesh/fingerprint.h"
#include "ssq/util/errors.h"
#include "ssq/util/parallel.h"

namespace ssq::select {

BandTable band_table(const mesh::TriMesh& mesh, const spectral::EigenFile& eigs, const std::string& eigs_source,
                     double vertex_fraction, int first_index, const morse::MorseSmaleOptions& options,
                     int threads) {
  BandTable table;
  table.problem = eigs.problem;
  table.vertex_fraction = vertex_fraction;
  const std::string fingerprint = mesh::fingerprint(mesh);
  const int count = std::max(0, static_cast<int>(eigs.eigenvalues.size()) - first_index);
  table.rows.resize(count);
  // One complex per eigenvector, each row written by its own index.
  util::parallel_for(count, threads, [&](long k) {
    const int i = first_index + static_cast<int>(k);
    const Eigen::VectorXd f = spectral::eigenvector(eigs, i, fingerprint, eigs_source);
    const complex::Complex c = morse::morse_smale_complex(mesh, std::vector<double>(f.data(), f.data() + f.size()), options);
    BandRow row;
    row.index = i;
    row.eigenvalue = eigs.eigenvalues[i];
    row.mass_adjusted_eigenvalue = eigs.problem == "standard" ? row.eigenvalue * vertex_fraction : row.eigenvalue;
    row.counts = c.counts();
    row.critical_points = row.counts.min + row.counts.max + row.counts.saddle;
    row.dual_patches = row.counts.saddle;
    row.primal_patches = 2 * row.counts.saddle;
    row.threshold = c.simplification.threshold;
    table.rows[k] = row;
  });
  return table;
}

int target_patches(int faces, int density, int euler_characteristic, bool dual) {
  constexpr int kBalancedSaddlesPerUnitChi = 9;  // S ≥ −9χ: mean extremum valence ≤ 4.5
  constexpr int kSmallestDensity = 5;
  int target = std::max(4, static_cast<int>(std::lround(double(faces) / (double(density) * density))));
  if (euler_characteristic < 0) {
    const int balanced = (dual ? 1 : 2) * kBalancedSaddlesPerUnitChi * -euler_characteristic;
    const int affordable = faces / (kSmallestDensity * kSmallestDensity);
    target = std::max(target, std::min(balanced, affordable));
  }
  return target;
}

const BandRow& choose_band(const BandTable& table, int target_patches, bool dual) {
  if (table.rows.empty()) throw InputError("band table is empty: no eigenvector to choose from");
  const BandRow* best = &table.rows.front();
  auto miss = [&](const BandRow& r) { return std::abs((dual ? r.dual_patches : r.primal_patches) - target_patches); };
  for (const auto& row : table.rows)
    if (miss(row) < miss(*best)) best = &row;
  return *best;
}

io::Json to_json(const BandTable& table) {
  io::Json rows = io::Json::array();
  for (const auto& r : table.rows)
    rows.push_back({{"index", r.index},
                    {"eigenvalue", r.eigenvalue},
                    {"mass_adjusted_eigenvalue", r.mass_adjusted_eigenvalue},
                    {"min", r.counts.min},
                    {"max", r.counts.max},
                    {"saddle", r.counts.saddle},
                    {"critical_points", r.critical_points},
                    {"primal_patches", r.primal_patches},
                    {"dual_patches", r.dual_patches},
                    {"threshold", r.threshold}});
  return {{"problem", table.problem}, {"vertex_fraction", table.vertex_fraction}, {"rows", rows}};
}

std::string to_csv(const BandTable& table) {
  std::string out = "index,eigenvalue,mass_adjusted_eigenvalue,critical_points,min,max,saddle,primal_patches,dual_patches\n";
  char line[256];
  for (const auto& r : table.rows) {
    std::snprintf(line, sizeof line, "%d,%.17g,%.17g,%d,%d,%d,%d,%d,%d\n", r.index, r.eigenvalue,
                  r.mass_adjusted_eigenvalue, r.critical_points, r.counts.min, r.counts.max, r.counts.saddle,
                  r.primal_patches, r.dual_patches);
    out += line;
  }
  return out;
}

}  // namespace ssq::select
