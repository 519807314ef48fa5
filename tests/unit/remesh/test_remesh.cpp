#include <catch2/catch.hpp>
#include <algorithm>
#include <map>

#include "param/grid_complex.h"
#include "remesh/remesh_relaxed.h"
#include "ssq/mesh/generate.h"
#include "ssq/morse/morse_smale.h"
#include "ssq/param/relax.h"
#include "ssq/remesh/remesh.h"
#include "ssq/util/errors.h"

using namespace ssq;

namespace {

remesh::RemeshResult remesh_grid(bool merge, int N) {
  static const auto mesh = mesh::make_torus(40, 40);
  const auto complex = test::torus_grid_complex(mesh, 40, 10, merge);
  return test::remesh_relaxed(mesh, param::relax(mesh, complex), N);
}

}  // namespace

TEST_CASE("remeshing a torus grid complex gives a closed all-valence-4 quad mesh", "[remesh]") {
  for (bool merge : {false, true}) {
    const int N = 8;
    const auto result = remesh_grid(merge, N);
    const auto& quads = result.quads;
    // 16 nodes, 32 arcs, 16 patches.
    CHECK(quads.V.rows() == 16 + 32 * (N - 1) + 16 * (N - 1) * (N - 1));
    CHECK(quads.faces.size() == 16u * N * N);
    std::map<std::pair<int, int>, int> directed;
    std::map<int, int> valence;
    for (const auto& f : quads.faces) {
      REQUIRE(f.size() == 4);
      for (int k = 0; k < 4; ++k) {
        const int a = f[k], b = f[(k + 1) % 4];
        if (++directed[{a, b}] == 1 && !directed.count({b, a})) ++valence[a], ++valence[b];
      }
    }
    for (const auto& [e, count] : directed) {
      CHECK(count == 1);
      CHECK(directed.count({e.second, e.first}) == 1);  // watertight and consistently oriented
    }
    for (const auto& [v, k] : valence) CHECK(k == 4);
    CHECK(result.uncovered_samples == 0);  // the relaxed charts cover every square
    // Euler characteristic of the torus.
    CHECK(quads.V.rows() - static_cast<long>(directed.size() / 2) + static_cast<long>(quads.faces.size()) == 0);
  }
}

TEST_CASE("the density for a target face count", "[remesh]") {
  CHECK(remesh::density_for_faces(1280, 20) == 8);
  CHECK(remesh::density_for_faces(1, 20) == 1);
}

TEST_CASE("a patch with one arc on two sides (a node of valence 1) is refused, not remeshed into a folded grid",
          "[remesh]") {
  // f = 1 − x² + 0.3 y on the sphere: minima near (±1, 0, 0), a maximum near
  // (0, 1, 0) and a saddle near (0, −1, 0), whose descending lines end one at
  // each minimum: two patches, each with a slit to its minimum.
  const mesh::TriMesh sphere = mesh::make_icosphere(3);
  std::vector<double> f(sphere.num_vertices());
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    const Eigen::Vector3d p = sphere.position(v);
    f[v] = 1 - p.x() * p.x() + 0.3 * p.y();
  }
  const complex::Complex c = morse::morse_smale_complex(sphere, f);
  const std::vector<int> valence = c.node_valences();
  REQUIRE(std::count(valence.begin(), valence.end(), 1) == 2);
  const param::RelaxResult relaxed = param::relax(sphere, c);
  REQUIRE_THROWS_AS(test::remesh_relaxed(sphere, relaxed, 4), InputError);
}
