#include <catch2/catch.hpp>
#include <cmath>

#include "quality/quad_fixtures.h"
#include "ssq/mesh/generate.h"
#include "ssq/quality/quad_quality.h"
#include "ssq/remesh/offset_fit.h"

using namespace ssq;

namespace {
quality::QualityReport measured(const mesh::TriMesh& surface, const mesh::PolygonSoup& quads) {
  return quality::measure_quality(surface, quads);
}
}  // namespace

TEST_CASE("the offset splits a sphere's sagitta between the quads' corners and middles", "[remesh]") {
  // A cube sphere of 6 × 12 × 12 quads on a finely tessellated unit sphere:
  // every vertex on the sphere, every quad's middle inside it by its sagitta.
  const mesh::TriMesh sphere = mesh::make_icosphere(5);
  mesh::PolygonSoup quads = test::quad_cube(12, 1.0);
  const auto before = measured(sphere, quads);
  const remesh::OffsetResult result = remesh::offset_fit(sphere, quads, 3, 2);
  REQUIRE(result.kept);
  const auto after = measured(sphere, quads);
  CHECK(after.valid());
  CHECK(after.defective_faces.empty());
  // The least-squares solution puts the corners outside, by a fraction of
  // the sagitta: the two-sided distance and its RMS drop by about half.
  double least_radius = 2;
  for (int v = 0; v < quads.V.rows(); ++v) least_radius = std::min(least_radius, quads.V.row(v).norm());
  CHECK(least_radius > 1.0);
  CHECK(after.hausdorff < 0.7 * before.hausdorff);
  CHECK(after.rms < 0.6 * before.rms);
  CHECK(result.hausdorff_after == Approx(after.hausdorff));
  CHECK(result.rms_after == Approx(after.rms));
  // The same on any thread count.
  mesh::PolygonSoup serial = test::quad_cube(12, 1.0);
  remesh::offset_fit(sphere, serial, 3, 1);
  CHECK(serial.V == quads.V);
}

TEST_CASE("the offset leaves quads that already lie on a flat input, and 0 sweeps, alone", "[remesh]") {
  // The plain cube against its own triangulation: no sagitta to split.
  const mesh::PolygonSoup cube = test::quad_cube(4);
  mesh::Faces F(2 * static_cast<int>(cube.faces.size()), 3);
  for (std::size_t f = 0; f < cube.faces.size(); ++f) {
    const auto& q = cube.faces[f];
    F.row(2 * f) << q[0], q[1], q[2];
    F.row(2 * f + 1) << q[0], q[2], q[3];
  }
  const mesh::TriMesh surface(cube.V, F);
  mesh::PolygonSoup quads = cube;
  const remesh::OffsetResult result = remesh::offset_fit(surface, quads, 3, 2);
  CHECK_FALSE(result.kept);
  CHECK(quads.V == cube.V);
  mesh::PolygonSoup sphere_quads = test::quad_cube(12, 1.0);
  const mesh::PolygonSoup untouched = sphere_quads;
  CHECK_FALSE(remesh::offset_fit(mesh::make_icosphere(4), sphere_quads, 0, 2).kept);
  CHECK(sphere_quads.V == untouched.V);
}
