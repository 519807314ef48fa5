#include <catch2/catch.hpp>
#include <map>
#include <string>

#include "ssq/io/matrix_market.h"
#include "ssq/laplacian/mass.h"
#include "ssq/laplacian/stiffness.h"
#include "ssq/mesh/fingerprint.h"
#include "ssq/mesh/generate.h"
#include "ssq/spectral/laplacian_input.h"
#include "ssq/util/errors.h"

using namespace ssq;
using Catch::Matchers::Contains;

namespace {

struct Files {
  std::string stiffness, mass;
};

// An icosphere's L and M as ssq-laplace writes them.
Files sphere_files(const std::string& fingerprint) {
  const mesh::TriMesh sphere = mesh::make_icosphere(1);
  return {io::format_matrix_market(laplacian::stiffness_matrix(sphere), {{"kind", "stiffness"}, {"fingerprint", fingerprint}}),
          io::format_matrix_market(laplacian::mass_matrix(sphere), {{"kind", "mass"}, {"fingerprint", fingerprint}})};
}

}  // namespace

TEST_CASE("the matrices of ssq-laplace are read as one generalized problem, of one mesh") {
  const std::string fingerprint = mesh::fingerprint(mesh::make_icosphere(1));
  const Files files = sphere_files(fingerprint);
  const spectral::LaplacianInput input = spectral::parse_laplacian_input(files.stiffness, "L.mtx", files.mass, "M.mtx");
  CHECK(input.fingerprint == fingerprint);
  REQUIRE(input.mass);
  CHECK(input.mass->matrix.rows() == input.stiffness.matrix.rows());
  CHECK(input.stiffness.matrix.rows() == 42);
  CHECK_FALSE(spectral::parse_laplacian_input(files.stiffness, "L.mtx", std::nullopt, "").mass);
}

TEST_CASE("matrices that cannot be a Laplacian and its mass are refused, naming the file") {
  const Files files = sphere_files("fnv1a64:0123456789abcdef");
  SECTION("swapped") {
    CHECK_THROWS_WITH(spectral::parse_laplacian_input(files.mass, "M.mtx", files.stiffness, "L.mtx"),
                      Contains("M.mtx: is a mass matrix"));
    CHECK_THROWS_WITH(spectral::parse_laplacian_input(files.stiffness, "L.mtx", files.stiffness, "L2.mtx"),
                      Contains("L2.mtx: is a stiffness matrix"));
  }
  SECTION("of another mesh or size") {
    const Files other = sphere_files("fnv1a64:fedcba9876543210");
    CHECK_THROWS_WITH(spectral::parse_laplacian_input(files.stiffness, "L.mtx", other.mass, "M.mtx"),
                      Contains("M.mtx: made from another mesh than L.mtx"));
    const mesh::TriMesh finer = mesh::make_icosphere(2);
    const std::string mass = io::format_matrix_market(laplacian::mass_matrix(finer), {{"kind", "mass"}});
    CHECK_THROWS_WITH(spectral::parse_laplacian_input(files.stiffness, "L.mtx", mass, "M.mtx"),
                      Contains("M.mtx: mass matrix is 162 x 162 but L.mtx is 42 x 42"));
  }
  SECTION("not symmetric, as a general file states it") {
    io::SparseMatrix L = io::parse_matrix_market(files.stiffness, "L.mtx").matrix;
    L.coeffRef(0, 1) += 1e-3;
    const std::string general = io::format_matrix_market(L, {}, false);
    CHECK_THROWS_WITH(spectral::parse_laplacian_input(general, "A.mtx", std::nullopt, ""),
                      Contains("A.mtx: matrix is not symmetric"));
    // Asymmetry at rounding level is what a general file of a symmetric matrix has.
    io::SparseMatrix rounded = io::parse_matrix_market(files.stiffness, "L.mtx").matrix;
    rounded.coeffRef(0, 1) *= 1 + 1e-15;
    CHECK_NOTHROW(spectral::parse_laplacian_input(io::format_matrix_market(rounded, {}, false), "B.mtx", std::nullopt, ""));
  }
  SECTION("not square, too small, or a mass that is not positive") {
    io::SparseMatrix wide(3, 4);
    wide.insert(0, 0) = 1;
    CHECK_THROWS_WITH(spectral::parse_laplacian_input(io::format_matrix_market(wide, {}, false), "W.mtx", std::nullopt, ""),
                      Contains("W.mtx: matrix is 3 x 4, not square"));
    io::SparseMatrix one(1, 1);
    one.insert(0, 0) = 1;
    CHECK_THROWS_WITH(spectral::parse_laplacian_input(io::format_matrix_market(one, {}), "O.mtx", std::nullopt, ""),
                      Contains("a Laplacian needs at least 2 vertices"));
    io::SparseMatrix M = io::parse_matrix_market(files.mass, "M.mtx").matrix;
    M.coeffRef(5, 5) = 0;
    CHECK_THROWS_WITH(
        spectral::parse_laplacian_input(files.stiffness, "L.mtx", io::format_matrix_market(M, {{"kind", "mass"}}), "M.mtx"),
        Contains("M.mtx: mass matrix has a non-positive diagonal entry 0.000000 at row 6"));
  }
}
