#include <catch2/catch.hpp>

#include "quality/quad_fixtures.h"
#include "ssq/mesh/generate.h"
#include "ssq/remesh/smooth_on_surface.h"

using namespace ssq;

namespace {

// Corners whose scaled Jacobian against the sphere's exact normal is ≤ 0.
int inverted_on_sphere(const mesh::PolygonSoup& quads) {
  int count = 0;
  for (const auto& f : quads.faces)
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d p = quads.V.row(f[k]);
      const Eigen::Vector3d e1 = Eigen::Vector3d(quads.V.row(f[(k + 1) % 4])) - p;
      const Eigen::Vector3d e2 = Eigen::Vector3d(quads.V.row(f[(k + 3) % 4])) - p;
      count += e1.cross(e2).dot(p.normalized()) <= 0;
    }
  return count;
}

}  // namespace

TEST_CASE("smoothing on the surface repairs inverted corners and keeps vertices on it", "[remesh]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(5);
  mesh::PolygonSoup quads = test::quad_cube(8, 1.0);
  const auto faces = quads.faces;
  // Fold one grid vertex over its neighbour: the quads around it get reflex and inverted corners.
  const int v = quads.faces[27][0], w = quads.faces[27][1];
  const Eigen::Vector3d folded = Eigen::Vector3d(quads.V.row(w)) * 1.6 - Eigen::Vector3d(quads.V.row(v)) * 0.6;
  quads.V.row(v) = folded.normalized().transpose();
  REQUIRE(inverted_on_sphere(quads) > 0);

  const remesh::SmoothingResult result = remesh::smooth_on_surface(sphere, quads, 10);
  CHECK(result.defects_before > 0);
  CHECK(result.defects_after == 0);
  CHECK(inverted_on_sphere(quads) == 0);
  CHECK(quads.faces == faces);  // connectivity untouched
  for (int i = 0; i < quads.V.rows(); ++i) {
    // On the icosphere's triangles: between its inscribed radius and 1.
    CHECK(quads.V.row(i).norm() <= 1.0 + 1e-9);
    CHECK(quads.V.row(i).norm() >= 0.995);
  }
}

TEST_CASE("smoothing leaves a quad mesh without inverted corners as it is", "[remesh]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(4);
  mesh::PolygonSoup quads = test::quad_cube(6, 1.0);
  const mesh::Vertices before = quads.V;
  const remesh::SmoothingResult result = remesh::smooth_on_surface(sphere, quads, 10);
  CHECK(result.defects_before == 0);
  CHECK(result.moves == 0);
  CHECK(quads.V == before);
}
