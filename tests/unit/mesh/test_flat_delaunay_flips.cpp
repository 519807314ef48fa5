#include <catch2/catch.hpp>
#include <cmath>

#include "ssq/io/mesh_io.h"
#include "ssq/mesh/flat_delaunay_flips.h"
#include "ssq/mesh/generate.h"
#include "ssq/mesh/split_long_edges.h"
#include "test_support.h"

using namespace ssq;

namespace {

double smallest_angle(const mesh::TriMesh& m) {
  double smallest = 4;
  for (int h = 0; h < m.num_halfedges(); ++h) smallest = std::min(smallest, m.corner_angle(h));
  return smallest;
}

// The angle opposite half-edge h in its face.
double opposite_angle(const mesh::TriMesh& m, int h) { return m.corner_angle(m.prev(h)); }

}  // namespace

TEST_CASE("flat Delaunay flips turn a plane of needles into its Delaunay triangulation", "[mesh]") {
  // A 12 × 12 grid sheared by 4 cell widths per row, each way: its cells are
  // long parallelograms, and the grid's diagonals are the long ones in one of
  // the two.
  int total_flips = 0;
  for (double shear : {4.0, -4.0}) {
    mesh::TriMesh grid = mesh::make_grid(12);
    mesh::Vertices sheared = grid.V();
    sheared.col(0) += shear * sheared.col(1);
    grid.set_positions(sheared);
    const mesh::FlipResult result = mesh::flip_flat_edges_to_delaunay(grid);
    const mesh::TriMesh& flipped = result.mesh;
    total_flips += result.flips;
    CHECK(flipped.V() == grid.V());
    CHECK(flipped.num_faces() == grid.num_faces());
    CHECK(flipped.euler_characteristic() == grid.euler_characteristic());
    CHECK(flipped.surface_area() == Approx(grid.surface_area()).epsilon(1e-12));
    for (int f = 0; f < flipped.num_faces(); ++f) CHECK(flipped.face_normal(f).z() == Approx(1.0));  // orientation kept
    // Delaunay: every interior edge's opposite angles sum to at most π.
    for (int h = 0; h < flipped.num_halfedges(); ++h)
      if (flipped.twin(h) > h) CHECK(opposite_angle(flipped, h) + opposite_angle(flipped, flipped.twin(h)) <= M_PI + 1e-9);
    CHECK(smallest_angle(flipped) >= smallest_angle(grid));
  }
  CHECK(total_flips > 100);
}

TEST_CASE("flat Delaunay flips leave a curved surface as it is", "[mesh]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(3);
  const mesh::FlipResult result = mesh::flip_flat_edges_to_delaunay(sphere);
  CHECK(result.flips == 0);
  CHECK(result.mesh.F() == sphere.F());
}

TEST_CASE("bisection then flat flips on a torus of slivers: the same surface, better angles", "[mesh]") {
  // Each ring segment of the torus is flat across its two triangles' common
  // edge only where the segment's quad is planar, which a torus's is not:
  // the flips act inside the bisected triangles, which are exactly flat.
  const mesh::TriMesh slivers = mesh::make_torus(5, 60);
  const mesh::SplitResult split = mesh::split_long_edges(slivers, 0.1);
  const mesh::FlipResult result = mesh::flip_flat_edges_to_delaunay(split.mesh);
  CHECK(result.flips > 0);
  CHECK(result.mesh.genus() == 1);
  CHECK(result.mesh.surface_area() == Approx(slivers.surface_area()).epsilon(1e-9));
  CHECK(smallest_angle(result.mesh) > smallest_angle(split.mesh));
}
