#include <catch2/catch.hpp>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <unistd.h>

#include "ssq/io/file.h"
#include "ssq/laplacian/mass.h"
#include "ssq/laplacian/stiffness.h"
#include "ssq/mesh/generate.h"
#include "ssq/spectral/eigen_file.h"
#include "ssq/spectral/eigs.h"
#include "ssq/util/errors.h"

using namespace ssq;
using spectral::EigsOptions;
using spectral::SparseMatrix;

namespace {

struct Operators {
  SparseMatrix L, M;
};

Operators operators(const mesh::TriMesh& m) { return {laplacian::stiffness_matrix(m), laplacian::mass_matrix(m)}; }

spectral::EigsResult smallest(const Operators& ops, int k, bool generalized = true) {
  EigsOptions options;
  options.k = k;
  return spectral::solve_eigenpairs(ops.L, generalized ? &ops.M : nullptr, options);
}

void check_pairs(const Operators& ops, const spectral::EigsResult& r, bool generalized = true) {
  const int k = static_cast<int>(r.eigenvalues.size());
  for (int i = 0; i + 1 < k; ++i) CHECK(r.eigenvalues(i) <= r.eigenvalues(i + 1));
  const Eigen::MatrixXd gram = generalized ? Eigen::MatrixXd(r.vectors.transpose() * (ops.M * r.vectors))
                                           : Eigen::MatrixXd(r.vectors.transpose() * r.vectors);
  CHECK((gram - Eigen::MatrixXd::Identity(k, k)).cwiseAbs().maxCoeff() < 1e-9);
  for (int i = 0; i < k; ++i) {
    const Eigen::VectorXd e = r.vectors.col(i);
    const Eigen::VectorXd residual =
        generalized ? Eigen::VectorXd(ops.L * e - r.eigenvalues(i) * (ops.M * e)) : Eigen::VectorXd(ops.L * e - r.eigenvalues(i) * e);
    CHECK(r.residuals(i) == Approx(residual.norm() / e.norm()).margin(1e-300));
    // Relative to the scale of the operator applied to e.
    CHECK(residual.norm() <= 1e-8 * (ops.L * e).norm() + 1e-12 * e.norm());
  }
}

// Rigid motion and renumbering of vertices (and of faces and their corners).
mesh::TriMesh moved_and_renumbered(const mesh::TriMesh& m, double scale) {
  const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) * Eigen::AngleAxisd(-1.9, Eigen::Vector3d::UnitZ()))
          .toRotationMatrix();
  const Eigen::RowVector3d translation(3.5, -1.25, 0.5);
  std::vector<int> permutation(m.num_vertices());
  std::iota(permutation.begin(), permutation.end(), 0);
  std::mt19937 random(12345);
  std::shuffle(permutation.begin(), permutation.end(), random);  // old vertex i becomes permutation[i]
  mesh::Vertices V(m.num_vertices(), 3);
  for (int i = 0; i < m.num_vertices(); ++i)
    V.row(permutation[i]) = scale * m.V().row(i) * rotation.transpose() + translation;
  std::vector<int> face_order(m.num_faces());
  std::iota(face_order.begin(), face_order.end(), 0);
  std::shuffle(face_order.begin(), face_order.end(), random);
  mesh::Faces F(m.num_faces(), 3);
  for (int f = 0; f < m.num_faces(); ++f) {
    const int g = face_order[f], shift = f % 3;
    for (int c = 0; c < 3; ++c) F(f, c) = permutation[m.F()(g, (c + shift) % 3)];
  }
  return mesh::TriMesh(V, F);
}

// Eigenvalues of the Laplacian of a torus of revolution (radii R > r) by
// separation of variables: u = g(θ) cos(mφ) gives the periodic Sturm–Liouville
// problem −(ρ g′)′/(r² ρ) + m² g / ρ² = λ g with ρ = R + r cos θ, solved here
// by second-order finite differences on a fine grid. Modes with m > 0 come
// in pairs (cos mφ, sin mφ).
std::vector<double> torus_spectrum(double R, double r, int count) {
  const int N = 400;
  const double h = 2 * M_PI / N;
  std::vector<double> spectrum;
  for (int m = 0; m <= 12; ++m) {
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(N, N), B = Eigen::MatrixXd::Zero(N, N);
    for (int j = 0; j < N; ++j) {
      const double theta = j * h, rho = R + r * std::cos(theta), rho_half = R + r * std::cos(theta + h / 2);
      const int next = (j + 1) % N;
      const double w = rho_half / r / h;  // ∫ ρ g′² / r
      K(j, j) += w;
      K(next, next) += w;
      K(j, next) -= w;
      K(next, j) -= w;
      K(j, j) += m * m * r / rho * h;  // ∫ m² r g² / ρ
      B(j, j) = rho * r * h;           // ∫ g² ρ r
    }
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(K, B, Eigen::EigenvaluesOnly);
    for (int i = 0; i < count; ++i) {
      spectrum.push_back(solver.eigenvalues()(i));
      if (m > 0) spectrum.push_back(solver.eigenvalues()(i));
    }
  }
  std::sort(spectrum.begin(), spectrum.end());
  spectrum.resize(count);
  return spectrum;
}

std::string temporary_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("ssq-test-eigs-" + std::to_string(::getpid()) + "-" + name)).string();
}

}  // namespace

TEST_CASE("unit sphere: eigenvalues l(l+1) with multiplicity 2l+1", "[spectral]") {
  const auto sphere = mesh::make_icosphere(5);  // 10242 vertices
  const Operators ops = operators(sphere);
  const auto r = smallest(ops, 25);
  CHECK(std::abs(r.eigenvalues(0)) < 1e-8);
  for (int l = 1; l <= 4; ++l)
    for (int i = l * l; i < (l + 1) * (l + 1); ++i) {
      INFO("l = " << l << ", index " << i);
      CHECK(r.eigenvalues(i) == Approx(l * (l + 1)).epsilon(0.01));
    }
  check_pairs(ops, r);
}

TEST_CASE("flat grid: eigenvectors are the DCT modes of Fig. 2", "[spectral]") {
  const int n = 15;
  const auto grid = mesh::make_grid(n);  // Neumann boundary
  const Operators ops = operators(grid);
  const auto r = smallest(ops, 16);
  check_pairs(ops, r);
  std::vector<std::pair<int, int>> modes;
  for (int p = 0; p <= 3; ++p)
    for (int q = 0; q <= 3; ++q)
      if (p * p + q * q <= 10) modes.emplace_back(p, q);  // the first 13 eigenfunctions
  REQUIRE(modes.size() == 13);
  for (const auto& [p, q] : modes) {
    Eigen::VectorXd f(grid.num_vertices());
    for (int v = 0; v < grid.num_vertices(); ++v)
      f(v) = std::cos(p * M_PI * grid.V()(v, 0)) * std::cos(q * M_PI * grid.V()(v, 1));
    f /= std::sqrt(f.dot(ops.M * f));
    const Eigen::VectorXd coefficients = r.vectors.transpose() * (ops.M * f);
    Eigen::Index best = 0;
    coefficients.cwiseAbs().maxCoeff(&best);
    // The eigenspace of that eigenvalue: the mode is defined only up to a rotation within it.
    double captured = 0;
    for (int i = 0; i < r.eigenvalues.size(); ++i)
      if (std::abs(r.eigenvalues(i) - r.eigenvalues(best)) <= 1e-8 * r.eigenvalues(best) + 1e-10)
        captured += coefficients(i) * coefficients(i);
    INFO("mode (" << p << ", " << q << "), eigenvalue " << r.eigenvalues(best));
    CHECK(captured > 0.99);
    // Discrete eigenvalue of the 5-point stencil for this mode, h = 1/(n−1).
    const double h = 1.0 / (n - 1);
    const double stencil = 4 / (h * h) * (std::pow(std::sin(p * M_PI * h / 2), 2) + std::pow(std::sin(q * M_PI * h / 2), 2));
    CHECK(r.eigenvalues(best) == Approx(stencil).epsilon(0.02).margin(1e-8));
  }
}

TEST_CASE("torus: toroidal harmonics, simple or in pairs", "[spectral]") {
  const double R = 1.0, r = 0.35;
  const auto torus = mesh::make_torus(120, 40, R, r);
  const Operators ops = operators(torus);
  const int k = 24;
  const auto result = smallest(ops, k);
  check_pairs(ops, result);
  const std::vector<double> reference = torus_spectrum(R, r, k);
  for (int i = 1; i < 20; ++i) {
    INFO("index " << i);
    CHECK(result.eigenvalues(i) == Approx(reference[i]).epsilon(0.015));
  }
  // Multiplicity: every reference pair is an exactly repeated discrete eigenvalue
  // (the discrete torus keeps the rotations by 2π/120), every simple one is simple.
  for (int i = 1; i + 1 < 20; ++i) {
    const bool pair = std::abs(reference[i + 1] - reference[i]) < 1e-9 * reference[i];
    const double gap = (result.eigenvalues(i + 1) - result.eigenvalues(i)) / result.eigenvalues(i);
    INFO("index " << i << ", reference pair " << pair << ", relative gap " << gap);
    if (pair) CHECK(gap < 1e-8);
    else CHECK(gap > 1e-4);
  }
}

TEST_CASE("eigenvalues are invariant under rigid motion and renumbering, scale as 1/s^2", "[spectral]") {
  const auto surface = mesh::make_genus_surface(2, 5);
  const auto reference = smallest(operators(surface), 12);
  for (double scale : {1.0, 2.5}) {
    const auto moved = smallest(operators(moved_and_renumbered(surface, scale)), 12);
    for (int i = 1; i < 12; ++i) {
      INFO("scale " << scale << ", index " << i);
      CHECK(moved.eigenvalues(i) * scale * scale == Approx(reference.eigenvalues(i)).epsilon(1e-8));
    }
  }
}

TEST_CASE("eigenpairs agree with a dense solver, for every factorization", "[spectral]") {
  const auto sphere = mesh::make_icosphere(2);  // 162 vertices: dense is cheap
  const Operators ops = operators(sphere);
  const Eigen::MatrixXd L(ops.L), M(ops.M);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> generalized(L, M, Eigen::EigenvaluesOnly);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> standard(L, Eigen::EigenvaluesOnly);
  using spectral::Factorization;
  for (auto choice : {Factorization::Auto, Factorization::Ldlt, Factorization::Cholesky, Factorization::LU}) {
    for (bool use_mass : {true, false}) {
      EigsOptions options;
      options.k = 10;
      options.factorization = choice;
      const auto r = spectral::solve_eigenpairs(ops.L, use_mass ? &ops.M : nullptr, options);
      const Eigen::VectorXd& dense = use_mass ? generalized.eigenvalues() : standard.eigenvalues();
      for (int i = 0; i < 10; ++i) CHECK(r.eigenvalues(i) == Approx(dense(i)).margin(1e-9 * dense(9)));
      check_pairs(ops, r, use_mass);
    }
  }
}

TEST_CASE("nearest sigma returns the k eigenvalues closest to sigma", "[spectral]") {
  const auto surface = mesh::make_genus_surface(2, 5);
  const Operators ops = operators(surface);
  const auto all = smallest(ops, 30);
  const double sigma = 0.5 * (all.eigenvalues(14) + all.eigenvalues(15)) + 1e-3 * (all.eigenvalues(15) - all.eigenvalues(14));
  std::vector<double> expected(all.eigenvalues.data(), all.eigenvalues.data() + 30);
  std::sort(expected.begin(), expected.end(),
            [&](double a, double b) { return std::abs(a - sigma) < std::abs(b - sigma); });
  expected.resize(6);
  std::sort(expected.begin(), expected.end());
  using spectral::Factorization;
  for (auto choice : {Factorization::Auto, Factorization::LU}) {
    EigsOptions options;
    options.k = 6;
    options.sigma = sigma;
    options.factorization = choice;
    options.verify = spectral::Verification::Always;  // the inertia probes on both sides of sigma
    const auto near = spectral::solve_eigenpairs(ops.L, &ops.M, options);
    for (int i = 0; i < 6; ++i) CHECK(near.eigenvalues(i) == Approx(expected[i]).epsilon(1e-9));
    check_pairs(ops, near);
    CHECK(near.shift == sigma);
    if (choice == Factorization::Auto) {
      // Sylvester's inertia of L − σM: 15 eigenvalues lie below σ.
      CHECK(near.factorization == "cholmod-simplicial-ldlt");
      CHECK(near.eigenvalues_below_shift == 15);
    } else {
      CHECK(near.factorization == "umfpack-lu");
      CHECK(near.eigenvalues_below_shift == -1);
    }
  }
}

TEST_CASE("solver refuses what it cannot do", "[spectral]") {
  const auto sphere = mesh::make_icosphere(3);
  const Operators ops = operators(sphere);
  EigsOptions options;
  options.k = sphere.num_vertices();
  CHECK_THROWS_AS(spectral::solve_eigenpairs(ops.L, &ops.M, options), UsageError);
  options.k = 0;
  CHECK_THROWS_AS(spectral::solve_eigenpairs(ops.L, &ops.M, options), UsageError);

  options.k = 4;
  SparseMatrix small_mass = laplacian::mass_matrix(mesh::make_icosphere(2));
  CHECK_THROWS_AS(spectral::solve_eigenpairs(ops.L, &small_mass, options), InputError);

  // An indefinite "Laplacian" has no smallest eigenvalues to speak of.
  SparseMatrix indefinite = ops.L;
  indefinite.coeffRef(0, 0) = -1e3;
  CHECK_THROWS_AS(spectral::solve_eigenpairs(indefinite, &ops.M, options), NumericalError);
  options.factorization = spectral::Factorization::Cholesky;
  CHECK_THROWS_AS(spectral::solve_eigenpairs(indefinite, &ops.M, options), NumericalError);

  // No convergence: one restart of a minimal basis at machine precision.
  EigsOptions starved;
  starved.k = 20;
  starved.ncv = 21;
  starved.max_iterations = 1;
  starved.tolerance = 0;
  try {
    spectral::solve_eigenpairs(ops.L, &ops.M, starved);
    FAIL("no error for a solve that cannot converge");
  } catch (const NumericalError& e) {
    CHECK(std::string(e.what()).find("info = 1") != std::string::npos);
  }
}

TEST_CASE("the solve is deterministic", "[spectral]") {
  const Operators ops = operators(mesh::make_genus_surface(1, 5));
  const auto a = smallest(ops, 8), b = smallest(ops, 8);
  CHECK(a.eigenvalues == b.eigenvalues);
  CHECK(a.vectors == b.vectors);
}

TEST_CASE("eigen files round-trip exactly, as JSON and as binary", "[spectral]") {
  const auto sphere = mesh::make_icosphere(2);
  const Operators ops = operators(sphere);
  const auto r = smallest(ops, 6);
  spectral::EigenFile eigs;
  eigs.mesh_fingerprint = "fnv1a64:0123456789abcdef";
  eigs.problem = "generalized";
  eigs.which = "smallest";
  eigs.sigma = r.shift;
  eigs.eigenvalues = r.eigenvalues;
  eigs.vectors = r.vectors;
  eigs.residuals = r.residuals;
  eigs.generator = io::document_header("eigs", 1, "test", io::Json::object())["generator"];
  eigs.solver = {{"method", "test"}, {"factorization", r.factorization}, {"ncv", r.ncv}, {"tolerance", 1e-10},
                 {"iterations", r.iterations}, {"operator_applications", r.operator_applications}, {"converged", r.converged}};
  eigs.laplacian = {{"stiffness", {{"file", "L.mtx"}, {"metadata", {{"kind", "stiffness"}}}}}, {"mass", nullptr}};
  for (bool binary : {false, true}) {
    const std::string path = temporary_path(binary ? "e.bin" : "e.json");
    spectral::write_eigen_file(path, eigs);
    const auto back = spectral::read_eigen_file(path);
    std::filesystem::remove(path);
    CHECK(back.eigenvalues == eigs.eigenvalues);
    CHECK(back.vectors == eigs.vectors);
    CHECK(back.residuals == eigs.residuals);
    CHECK(back.sigma == eigs.sigma);
    CHECK(back.mesh_fingerprint == eigs.mesh_fingerprint);
    CHECK(back.laplacian == eigs.laplacian);
    CHECK(back.solver == eigs.solver);
    CHECK(spectral::eigenvector(back, 3, eigs.mesh_fingerprint, "e") == eigs.vectors.col(3));
    CHECK_THROWS_AS(spectral::eigenvector(back, 6, eigs.mesh_fingerprint, "e"), InputError);
    CHECK_THROWS_AS(spectral::eigenvector(back, 0, "fnv1a64:ffffffffffffffff", "e"), InputError);
  }

  const std::string binary = spectral::format_eigen_file(eigs, true);
  CHECK_THROWS_AS(spectral::parse_eigen_file(binary.substr(0, binary.size() - 8), "cut.bin"), InputError);
  CHECK_THROWS_AS(spectral::parse_eigen_file(binary + "x", "long.bin"), InputError);
  const std::string header = binary.substr(0, binary.find('\n'));
  CHECK_THROWS_AS(spectral::parse_eigen_file(header, "header-only.bin"), InputError);

  io::Json document = io::Json::parse(spectral::format_eigen_file(eigs, false));
  document["vectors"][2].erase(0);
  CHECK_THROWS_AS(spectral::parse_eigen_file(document.dump(), "short-vector.json"), InputError);
  document = io::Json::parse(spectral::format_eigen_file(eigs, false));
  document["eigenvalues"][0] = 100.0;
  CHECK_THROWS_AS(spectral::parse_eigen_file(document.dump(), "unsorted.json"), InputError);
  document = io::Json::parse(spectral::format_eigen_file(eigs, false));
  document["k"] = 7;
  CHECK_THROWS_AS(spectral::parse_eigen_file(document.dump(), "wrong-k.json"), InputError);
  document = io::Json::parse(spectral::format_eigen_file(eigs, false));
  document["problem"] = "quadratic";
  CHECK_THROWS_AS(spectral::parse_eigen_file(document.dump(), "bad-problem.json"), InputError);
}
