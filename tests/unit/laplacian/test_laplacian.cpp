#include <catch2/catch.hpp>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "ssq/io/mesh_io.h"
#include "ssq/laplacian/feature_shift.h"
#include "ssq/laplacian/mass.h"
#include "ssq/laplacian/stiffness.h"
#include "ssq/mesh/generate.h"
#include "test_support.h"

using namespace ssq;

namespace {

void check_operator(const mesh::TriMesh& m, laplacian::Weights w) {
  auto L = laplacian::stiffness_matrix(m, w);
  Eigen::MatrixXd dense(L);
  CHECK((dense - dense.transpose()).norm() == 0.0);                                 // symmetric by construction
  CHECK((dense * Eigen::VectorXd::Ones(m.num_vertices())).cwiseAbs().maxCoeff() < 1e-12 * dense.diagonal().maxCoeff());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(dense, Eigen::EigenvaluesOnly);
  CHECK(solver.eigenvalues()(0) > -1e-10 * solver.eigenvalues().maxCoeff());  // positive semi-definite
  CHECK(solver.eigenvalues()(1) > 1e-8);  // connected: a one-dimensional kernel
}

}  // namespace

TEST_CASE("stiffness matrices are symmetric, PSD and annihilate constants", "[laplacian]") {
  for (const auto& m : {mesh::make_icosphere(2), mesh::make_torus(12, 8), mesh::make_genus_surface(2, 3)}) {
    check_operator(m, laplacian::Weights::Cotan);
    check_operator(m, laplacian::Weights::Graph);
  }
}

TEST_CASE("cotan Laplacian reproduces linear functions on a flat grid", "[laplacian]") {
  auto grid = mesh::make_grid(9);
  auto L = laplacian::stiffness_matrix(grid);
  Eigen::VectorXd f = 2.0 * grid.V().col(0) - 3.0 * grid.V().col(1);
  Eigen::VectorXd Lf = L * f;
  for (int v = 0; v < grid.num_vertices(); ++v)
    if (!grid.is_boundary_vertex(v)) CHECK(std::abs(Lf[v]) < 1e-12);
}

TEST_CASE("graph weights give the degree on the diagonal", "[laplacian]") {
  auto m = mesh::make_icosphere(1);
  auto L = laplacian::stiffness_matrix(m, laplacian::Weights::Graph);
  auto D = laplacian::mass_matrix(m, laplacian::MassKind::Degree);
  for (int v = 0; v < m.num_vertices(); ++v) {
    CHECK(L.coeff(v, v) == m.valence(v));
    CHECK(D.coeff(v, v) == m.valence(v));
  }
}

TEST_CASE("lumped masses are positive and sum to the area", "[laplacian]") {
  std::vector<mesh::TriMesh> meshes = {mesh::make_icosphere(3), mesh::make_torus(30, 10), mesh::make_genus_surface(3, 4)};
  const std::string bunny = test::shared_mesh("bunny_closed.obj");
  if (!bunny.empty()) meshes.push_back(io::load_mesh(bunny));  // has needle and obtuse triangles
  for (const auto& m : meshes) {
    for (auto kind : {laplacian::MassKind::VoronoiMixed, laplacian::MassKind::Barycentric}) {
      auto M = laplacian::mass_matrix(m, kind);
      Eigen::VectorXd d = M.diagonal();
      CHECK(d.minCoeff() > 0);
      CHECK(d.sum() == Approx(m.surface_area()).epsilon(1e-10));
    }
  }
}

TEST_CASE("rigid motions leave L unchanged and scaling scales M by s^2", "[laplacian]") {
  auto m = mesh::make_genus_surface(1, 4);
  Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  mesh::Vertices moved = (m.V() * R.transpose()).rowwise() + Eigen::RowVector3d(5, -2, 1);
  mesh::TriMesh m2 = m;
  m2.set_positions(moved);
  auto L1 = laplacian::stiffness_matrix(m), L2 = laplacian::stiffness_matrix(m2);
  CHECK((L1 - L2).norm() < 1e-10 * L1.norm());
  mesh::TriMesh m3 = m;
  m3.set_positions(3.0 * m.V());
  CHECK((laplacian::stiffness_matrix(m3) - L1).norm() < 1e-10 * L1.norm());  // cotangents are scale-free
  auto M1 = laplacian::mass_matrix(m), M3 = laplacian::mass_matrix(m3);
  CHECK((M3 - 9.0 * M1).norm() < 1e-10 * M3.norm());
}

TEST_CASE("feature detection by dihedral angle and the diagonal shift", "[laplacian]") {
  auto sphere = mesh::make_icosphere(1);  // dihedral angles of about 20 degrees
  CHECK(laplacian::feature_vertices_by_dihedral(sphere, 10).size() == static_cast<std::size_t>(sphere.num_vertices()));
  CHECK(laplacian::feature_vertices_by_dihedral(sphere, 40).empty());
  auto L = laplacian::stiffness_matrix(sphere);
  auto shifted = L;
  laplacian::apply_feature_shift(shifted, {3, 5}, 1.5);
  Eigen::SparseMatrix<double> difference = shifted - L;
  CHECK(difference.coeff(3, 3) == Approx(1.5));
  CHECK(difference.coeff(5, 5) == Approx(1.5));
  CHECK(std::abs(difference.sum() - 3.0) < 1e-12);
}
