#include <catch2/catch.hpp>
#include <cmath>

#include "ssq/io/mesh_io.h"
#include "ssq/mesh/generate.h"
#include "ssq/mesh/split_long_edges.h"
#include "ssq/quality/triangle_bvh.h"
#include "test_support.h"

using namespace ssq;

namespace {

double enclosed_volume(const mesh::TriMesh& m) {
  double six = 0;
  for (int f = 0; f < m.num_faces(); ++f)
    six += m.position(m.F()(f, 0)).dot(m.position(m.F()(f, 1)).cross(m.position(m.F()(f, 2))));
  return six / 6;
}

// The smallest corner angle of the mesh.
double smallest_angle(const mesh::TriMesh& m) {
  double smallest = 4;
  for (int h = 0; h < m.num_halfedges(); ++h) smallest = std::min(smallest, m.corner_angle(h));
  return smallest;
}

// Every property the bisection promises: no edge longer than `length`, the
// same surface point for point (old vertices where they were, new ones on
// it, the same area and enclosed volume, so the same orientation), the same
// topology, one vertex and a face per triangle beside the edge per split, and no angle below half the
// smallest one before (each triangle is cut across its longest edge:
// Rosenberg and Stenger 1975).
void check_split(const mesh::TriMesh& before, double length) {
  const mesh::SplitResult result = mesh::split_long_edges(before, length);
  const mesh::TriMesh& after = result.mesh;
  CHECK(mesh::longest_edge_length(after) <= length);
  CHECK(after.num_vertices() == before.num_vertices() + result.splits);
  // Two faces per split, one for a boundary edge (which adds a boundary edge).
  CHECK(after.num_faces() ==
        before.num_faces() + 2 * result.splits - (after.num_boundary_edges() - before.num_boundary_edges()));
  CHECK(after.euler_characteristic() == before.euler_characteristic());
  CHECK(after.genus() == before.genus());
  CHECK(after.num_components() == before.num_components());
  CHECK(after.is_closed() == before.is_closed());
  CHECK(after.V().topRows(before.num_vertices()) == before.V());
  const double diagonal = before.bounding_box_diagonal();
  CHECK(after.surface_area() == Approx(before.surface_area()).epsilon(1e-12));
  if (before.is_closed()) CHECK(enclosed_volume(after) == Approx(enclosed_volume(before)).epsilon(1e-12));
  std::vector<quality::Triangle> triangles;
  for (int f = 0; f < before.num_faces(); ++f) triangles.push_back({before.F()(f, 0), before.F()(f, 1), before.F()(f, 2)});
  const quality::TriangleBvh bvh(before.V(), triangles);
  double farthest = 0;
  for (int v = before.num_vertices(); v < after.num_vertices(); ++v)
    farthest = std::max(farthest, std::sqrt(bvh.closest_point(after.position(v)).squared_distance));
  CHECK(farthest <= 1e-12 * diagonal);
  CHECK(smallest_angle(after) >= 0.5 * smallest_angle(before) * (1 - 1e-9));
  // Deterministic.
  CHECK(mesh::split_long_edges(before, length).mesh.F() == after.F());
}

}  // namespace

TEST_CASE("longest-edge bisection cuts a torus of slivers until no edge is longer than the length", "[mesh]") {
  // 5 × 60 samples: edges about 1.1 long round the ring, 0.04 round the tube.
  const mesh::TriMesh slivers = mesh::make_torus(5, 60);
  const double length = 0.1;
  REQUIRE(mesh::longest_edge_length(slivers) > 10 * length);
  check_split(slivers, length);
  const mesh::SplitResult result = mesh::split_long_edges(slivers, length);
  CHECK(result.splits > 0);
}

TEST_CASE("longest-edge bisection leaves a mesh without long edges as it is", "[mesh]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(3);
  const mesh::SplitResult result = mesh::split_long_edges(sphere, 1.01 * mesh::longest_edge_length(sphere));
  CHECK(result.splits == 0);
  CHECK(result.mesh.V() == sphere.V());
  CHECK(result.mesh.F() == sphere.F());
}

TEST_CASE("longest-edge bisection keeps the surface and topology of a genus-3 surface, spot and a grid", "[mesh]") {
  const mesh::TriMesh genus3 = mesh::make_genus_surface(3, 4);
  check_split(genus3, 0.5 * mesh::longest_edge_length(genus3));
  const mesh::TriMesh spot = io::load_mesh(test::test_data("spot.obj"));
  check_split(spot, mesh::long_edge_length(spot, 200));
  // With boundary: its edges are split like the others, the boundary stays one loop.
  const mesh::TriMesh grid = mesh::make_grid(7);
  check_split(grid, 0.05);
  CHECK(mesh::split_long_edges(grid, 0.05).mesh.boundary_loops().size() == 1);
}

TEST_CASE("longest-edge bisection of real CAD tessellations", "[mesh][slow]") {
  // The driver's default targets: 0.6 × their vertices.
  for (const auto& [name, target] : {std::pair{"universal_joint.obj", 3179}, {"wheel.obj", 16755}}) {
    const std::string path = test::shared_mesh(name);
    if (path.empty()) continue;
    INFO(name);
    const mesh::TriMesh part = io::load_mesh(path);
    const double length = mesh::long_edge_length(part, target);
    check_split(part, length);
  }
}

TEST_CASE("the long-edge length is twice the edge of a target quad", "[mesh]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(4);
  CHECK(mesh::long_edge_length(sphere, 1000) == Approx(2 * std::sqrt(sphere.surface_area() / 1000)));
  CHECK(mesh::long_edge_length(sphere, 1000, 1.0) == Approx(std::sqrt(sphere.surface_area() / 1000)));
  CHECK_THROWS(mesh::long_edge_length(sphere, 0));
  CHECK_THROWS(mesh::split_long_edges(sphere, 0.0));
}
