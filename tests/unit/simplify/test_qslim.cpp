#include <catch2/catch.hpp>
#include <numeric>

#include "ssq/io/mesh_io.h"
#include "ssq/laplacian/mass.h"
#include "ssq/mesh/generate.h"
#include "ssq/mesh/prepare.h"
#include "ssq/simplify/qslim.h"
#include "test_support.h"

using namespace ssq;

namespace {

void check_simplified(const mesh::TriMesh& fine, int target) {
  simplify::SimplifyOptions options;
  options.target_vertices = target;
  const auto result = simplify::simplify_qslim(fine, options);
  const auto& coarse = result.mesh;
  CHECK(result.reached_target);
  CHECK(coarse.num_vertices() == target);
  CHECK(coarse.genus() == fine.genus());
  CHECK(coarse.num_components() == 1);
  CHECK(coarse.is_closed());
  // Passes the same checks as any input mesh (manifold, oriented, no zero-area face).
  CHECK_NOTHROW(mesh::prepare_mesh(io::to_soup(coarse), "coarse"));
  // Orientation is kept: the enclosed volume keeps its sign and roughly its size.
  auto volume = [](const mesh::TriMesh& m) {
    double v = 0;
    for (int f = 0; f < m.num_faces(); ++f)
      v += m.position(m.F()(f, 0)).dot(m.position(m.F()(f, 1)).cross(m.position(m.F()(f, 2)))) / 6;
    return v;
  };
  CHECK(volume(coarse) == Approx(volume(fine)).epsilon(0.1));
  // Mass carried over keeps the total.
  Eigen::VectorXd fine_mass = laplacian::mass_matrix(fine).diagonal();
  auto coarse_mass = simplify::transfer_mass(std::vector<double>(fine_mass.data(), fine_mass.data() + fine_mass.size()),
                                             result.fine_to_coarse, coarse.num_vertices());
  CHECK(std::accumulate(coarse_mass.begin(), coarse_mass.end(), 0.0) == Approx(fine_mass.sum()));
  for (double m : coarse_mass) CHECK(m > 0);
}

}  // namespace

TEST_CASE("QSlim keeps the topological type", "[simplify]") {
  check_simplified(mesh::make_icosphere(4), 300);
  check_simplified(mesh::make_torus(40, 20), 200);
  check_simplified(mesh::make_genus_surface(2, 5), 250);
  check_simplified(mesh::make_genus_surface(3, 4), 300);
}

TEST_CASE("QSlim keeps a sphere round", "[simplify]") {
  simplify::SimplifyOptions options;
  options.target_vertices = 200;
  const auto result = simplify::simplify_qslim(mesh::make_icosphere(5), options);
  for (int v = 0; v < result.mesh.num_vertices(); ++v) CHECK(result.mesh.position(v).norm() == Approx(1.0).epsilon(0.02));
}

TEST_CASE("QSlim on the shared meshes keeps genus at 1000 vertices", "[simplify][slow]") {
  for (const char* name : {"bob.obj", "eight.obj", "3holes.obj", "fertility.obj", "wheel.obj"}) {
    const std::string path = test::shared_mesh(name);
    if (path.empty()) continue;
    INFO(name);
    const auto fine = io::load_mesh(path);
    check_simplified(fine, std::min(1000, fine.num_vertices() / 2));
  }
}

TEST_CASE("QSlim works as well far from the origin", "[simplify]") {
  // Quadric errors are differences of squared plane offsets, which grow with
  // the distance from the origin: spot moved to map coordinates (5·10^6
  // units away) had every collapse cost rounded to 0, and simplified at random.
  const mesh::TriMesh spot = io::load_mesh(test::test_data("spot.obj"));
  const Eigen::RowVector3d offset(3e5, 5e6, 120);
  const mesh::TriMesh moved(mesh::Vertices(spot.V().rowwise() + offset), spot.F());
  simplify::SimplifyOptions options;
  options.target_vertices = 1000;
  const auto here = simplify::simplify_qslim(spot, options);
  const auto there = simplify::simplify_qslim(moved, options);
  REQUIRE(there.mesh.num_vertices() == here.mesh.num_vertices());
  // Ties of cost broken by rounding lead to other collapses, but as good ones.
  CHECK(there.max_quadric_error == Approx(here.max_quadric_error).epsilon(0.1));
}
