#include <catch2/catch.hpp>
#include <Eigen/Core>
#include <cmath>
#include <random>

#include "ssq/io/mesh_io.h"
#include "ssq/laplacian/intrinsic_delaunay.h"
#include "ssq/laplacian/stiffness.h"
#include "ssq/mesh/generate.h"
#include "test_support.h"

using namespace ssq;
using laplacian::IntrinsicTriangulation;

namespace {

// A flat grid whose vertices are moved at random within their cells: many of
// its fixed diagonals then face two angles that sum to more than π.
mesh::TriMesh jittered_grid(int n, unsigned seed) {
  mesh::TriMesh grid = mesh::make_grid(n);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> offset(-0.4 / (n - 1), 0.4 / (n - 1));
  mesh::Vertices V = grid.V();
  for (int v = 0; v < grid.num_vertices(); ++v)
    if (!grid.is_boundary_vertex(v)) V.row(v) += Eigen::RowVector3d(offset(random), offset(random), 0);
  grid.set_positions(V);
  return grid;
}

double triangulation_area(const IntrinsicTriangulation& t) {
  double area = 0;
  for (int h = 0; h < t.num_halfedges(); h += 3) {
    const double a = t.length[h], b = t.length[h + 1], c = t.length[h + 2], s = (a + b + c) / 2;
    area += std::sqrt(std::max(0.0, s * (s - a) * (s - b) * (s - c)));
  }
  return area;
}

int negative_off_diagonals(const laplacian::SparseMatrix& L, double tolerance) {
  int count = 0;
  for (int k = 0; k < L.outerSize(); ++k)
    for (laplacian::SparseMatrix::InnerIterator it(L, k); it; ++it)
      if (it.row() != it.col() && it.value() > tolerance) ++count;  // L_ij = −w_ij
  return count;
}

// The flips change the edges but not the surface: same faces, same area, and
// every interior edge Delaunay; the stiffness matrix is a Laplacian with no
// negative weight.
void check_intrinsic_delaunay(const mesh::TriMesh& m) {
  const IntrinsicTriangulation t = laplacian::intrinsic_delaunay(m);
  REQUIRE(t.num_halfedges() == m.num_halfedges());
  CHECK(triangulation_area(t) == Approx(m.surface_area()).epsilon(1e-9));
  // Counted, then checked once: the wheel has 167,670 half-edges.
  int bad_twins = 0, not_delaunay = 0;
  for (int h = 0; h < t.num_halfedges(); ++h) {
    const int twin = t.twin[h];
    if (twin < 0) continue;
    bad_twins += twin == h || t.twin[twin] != h || t.length[twin] != t.length[h] || t.tail[twin] != t.head(h);
    not_delaunay += laplacian::cotangent_opposite(t, h) + laplacian::cotangent_opposite(t, twin) < -1e-10;
  }
  CHECK(bad_twins == 0);
  CHECK(not_delaunay == 0);
  const auto L = laplacian::stiffness_matrix(m, laplacian::Weights::IntrinsicDelaunay);
  CHECK(negative_off_diagonals(L, 1e-12 * L.diagonal().maxCoeff()) == 0);
  const Eigen::VectorXd row_sums = L * Eigen::VectorXd::Ones(m.num_vertices());
  CHECK(row_sums.cwiseAbs().maxCoeff() < 1e-12 * L.diagonal().maxCoeff());
  const laplacian::SparseMatrix asymmetry = L - laplacian::SparseMatrix(L.transpose());
  CHECK(asymmetry.norm() == 0.0);
}

}  // namespace

TEST_CASE("intrinsic Delaunay: a Delaunay mesh is left as it is", "[laplacian]") {
  const auto sphere = mesh::make_icosphere(3);  // acute triangles only
  CHECK(laplacian::intrinsic_delaunay(sphere).flips == 0);
  const auto cotan = laplacian::stiffness_matrix(sphere, laplacian::Weights::Cotan);
  const auto intrinsic = laplacian::stiffness_matrix(sphere, laplacian::Weights::IntrinsicDelaunay);
  CHECK((cotan - intrinsic).norm() < 1e-12 * cotan.norm());
}

TEST_CASE("intrinsic Delaunay keeps the surface and makes every weight non-negative", "[laplacian]") {
  const auto grid = jittered_grid(14, 7);
  REQUIRE(negative_off_diagonals(laplacian::stiffness_matrix(grid), 1e-9) > 0);  // the mesh's own weights are not
  CHECK(laplacian::intrinsic_delaunay(grid).flips > 0);
  check_intrinsic_delaunay(grid);
  check_intrinsic_delaunay(mesh::make_torus(60, 6));
  check_intrinsic_delaunay(mesh::make_genus_surface(2, 4));
  // CAD slivers (the wheel: 1,392 triangles with an angle below 1°) and a scan's needles.
  for (const char* name : {"wheel.obj", "universal_joint.obj", "bunny_closed.obj"}) {
    const std::string path = test::shared_mesh(name);
    if (path.empty()) continue;
    INFO(name);
    const auto m = io::load_mesh(path);
    CHECK(negative_off_diagonals(laplacian::stiffness_matrix(m), 1e-9) > 0);
    check_intrinsic_delaunay(m);
  }
}

TEST_CASE("intrinsic Delaunay Laplacian on a flat mesh: linear precision", "[laplacian]") {
  const auto grid = jittered_grid(14, 11);
  const int n = grid.num_vertices();
  // Flat, so the intrinsic triangulation is the plane's Delaunay triangulation
  // and linear functions stay harmonic at interior vertices.
  const auto L = laplacian::stiffness_matrix(grid, laplacian::Weights::IntrinsicDelaunay);
  const Eigen::VectorXd linear = 2.0 * grid.V().col(0) - 3.0 * grid.V().col(1);
  const Eigen::VectorXd L_linear = L * linear;
  for (int v = 0; v < n; ++v)
    if (!grid.is_boundary_vertex(v)) CHECK(std::abs(L_linear[v]) < 1e-10);
}

TEST_CASE("intrinsic Delaunay Laplacian: the maximum principle where cotangent weights break it", "[laplacian]") {
  // One interior vertex v = 0 with a fan of six boundary vertices; the edge to
  // (2, 0) faces two angles of 169°, so its cotangent weight is −4.95. With 0
  // at that vertex and 1 at the others, the harmonic value at v is an average
  // of its neighbours' only when no weight is negative.
  mesh::Vertices V(7, 3);
  V << 0, 0, 0, 2, 0, 0, 1, 0.1, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0, 1, -0.1, 0;
  mesh::Faces F(6, 3);
  for (int k = 0; k < 6; ++k) F.row(k) << 0, 1 + k, 1 + (k + 1) % 6;
  const mesh::TriMesh fan(V, F);
  auto harmonic_value_at_centre = [&fan](laplacian::Weights weights) {
    const auto L = laplacian::stiffness_matrix(fan, weights);
    double numerator = 0;
    for (int j = 2; j <= 6; ++j) numerator -= L.coeff(0, j);  // boundary value 1 at every vertex but 1
    return numerator / L.coeff(0, 0);
  };
  CHECK(harmonic_value_at_centre(laplacian::Weights::Cotan) == Approx(1.5587).epsilon(1e-4));
  CHECK(laplacian::intrinsic_delaunay(fan).flips == 1);
  CHECK(harmonic_value_at_centre(laplacian::Weights::IntrinsicDelaunay) == Approx(1.0).epsilon(1e-12));
}
