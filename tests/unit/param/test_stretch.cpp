#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "param/grid_complex.h"
#include "remesh/remesh_relaxed.h"
#include "ssq/mesh/generate.h"
#include "ssq/param/relax.h"
#include "ssq/param/stretch.h"

using namespace ssq;

namespace {

// Standard deviation over mean of the quads' areas (each split along a diagonal).
double area_spread(const mesh::PolygonSoup& quads) {
  std::vector<double> areas;
  for (const auto& f : quads.faces) {
    auto p = [&](int k) { return Eigen::Vector3d(quads.V.row(f[k]).transpose()); };
    areas.push_back(0.5 * ((p(1) - p(0)).cross(p(2) - p(0)).norm() + (p(2) - p(0)).cross(p(3) - p(0)).norm()));
  }
  double mean = 0, square = 0;
  for (double a : areas) mean += a / areas.size();
  for (double a : areas) square += (a - mean) * (a - mean) / areas.size();
  return std::sqrt(square) / mean;
}

}  // namespace

TEST_CASE("dividing by the stretch scales each weight by 1/stretch of its far end, rows summing to 1", "[param]") {
  const auto mesh = mesh::make_icosphere(2);
  const param::EdgeWeights harmonic = param::harmonic_weights(mesh);
  std::vector<double> stretch(mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v) stretch[v] = 1 + v % 3;
  const param::EdgeWeights divided = param::divide_by_stretch(mesh, harmonic, stretch);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const auto fan = mesh.outgoing_halfedges(v);
    double sum = 0;
    for (int h : fan) sum += divided.weight[h];
    CHECK(sum == Approx(1.0));
    const int first = *fan.begin();
    for (int h : fan)
      CHECK(divided.weight[h] / divided.weight[first] ==
            Approx((harmonic.weight[h] / stretch[mesh.head(h)]) / (harmonic.weight[first] / stretch[mesh.head(first)])));
  }
}

TEST_CASE("stretch rounds open a fat torus's charts towards its outer ring and even out the quads", "[param]") {
  // Minor radius 0.6: the outer ring is four times as long as the inner one,
  // and conformal charts sample it with quads four times as large.
  const auto mesh = mesh::make_torus(40, 40, 1.0, 0.6);
  const auto complex = test::torus_grid_complex(mesh, 40, 10);
  const auto harmonic = param::relax(mesh, complex);
  param::RelaxOptions options;
  options.stretch_rounds = 5;
  const auto stretched = param::relax(mesh, complex, options);
  CHECK(harmonic.stretch_rounds == 0);
  REQUIRE(stretched.stretch_rounds >= 1);
  CHECK(stretched.stretch_before == Approx(param::measure_stretch(*harmonic.atlas).mean));
  CHECK(stretched.stretch_after < 0.95 * stretched.stretch_before);
  CHECK(stretched.distortion.flipped == 0);  // after untangling, as the rounds were judged
  const double harmonic_spread = area_spread(test::remesh_relaxed(mesh, harmonic, 8).quads);
  const auto quads = test::remesh_relaxed(mesh, stretched, 8);
  CHECK(area_spread(quads.quads) < 0.8 * harmonic_spread);
  CHECK(quads.uncovered_samples == 0);
  // Still the torus's 16 × 8 × 8 grid, closed and every vertex of valence 4.
  std::map<std::pair<int, int>, int> directed;
  std::map<int, int> valence;
  for (const auto& f : quads.quads.faces)
    for (int k = 0; k < 4; ++k) {
      const int a = f[k], b = f[(k + 1) % 4];
      if (++directed[{a, b}] == 1 && !directed.count({b, a})) ++valence[a], ++valence[b];
    }
  CHECK(quads.quads.faces.size() == 16u * 64);
  for (const auto& [e, count] : directed) CHECK((count == 1 && directed.count({e.second, e.first}) == 1));
  for (const auto& [v, k] : valence) CHECK(k == 4);
}
