#include <catch2/catch.hpp>

#include "quality/quad_fixtures.h"
#include "ssq/quality/polygon_topology.h"
#include "ssq/quality/soup_fingerprint.h"
#include "ssq/util/errors.h"

using namespace ssq;

TEST_CASE("a quad torus is a closed, oriented, manifold genus-1 surface of valence 4", "[quality]") {
  const auto torus = test::quad_torus(12, 8);
  const auto t = quality::analyse_topology(torus);
  CHECK(t.vertices == 96);
  CHECK(t.faces == 96);
  CHECK(t.quads == 96);
  CHECK(t.edges == 192);
  CHECK(t.boundary_edges == 0);
  CHECK(t.nonmanifold_edges == 0);
  CHECK(t.nonmanifold_vertices == 0);
  CHECK(t.inconsistent_edges == 0);
  CHECK(t.components == 1);
  CHECK(t.euler_characteristic == 0);
  REQUIRE(t.genus);
  CHECK(*t.genus == 1);
  for (int v = 0; v < t.vertices; ++v) CHECK(t.valence[v] == 4);
}

TEST_CASE("the cube has 8 valence-3 vertices and χ = 2", "[quality]") {
  const auto t = quality::analyse_topology(test::quad_cube(1));
  CHECK(t.vertices == 8);
  CHECK(t.edges == 12);
  CHECK(t.euler_characteristic == 2);
  CHECK(*t.genus == 0);
  for (int v = 0; v < 8; ++v) CHECK(t.valence[v] == 3);
}

TEST_CASE("defects are counted, not refused", "[quality]") {
  SECTION("a hole") {
    auto cube = test::quad_cube(3);
    cube.faces.erase(cube.faces.begin() + 4);
    const auto t = quality::analyse_topology(cube);
    CHECK(t.boundary_edges == 4);
    CHECK(t.boundary_loops == 1);
    CHECK(t.euler_characteristic == 1);
    CHECK(*t.genus == 0);
    CHECK(t.oriented());
    CHECK(t.manifold());
  }
  SECTION("a reversed face") {
    auto cube = test::quad_cube(3);
    std::reverse(cube.faces[7].begin(), cube.faces[7].end());
    const auto t = quality::analyse_topology(cube);
    CHECK(t.inconsistent_edges == 4);
    CHECK_FALSE(t.genus);
    CHECK(t.manifold());
  }
  SECTION("three faces on one edge") {
    auto cube = test::quad_cube(1);
    const int extra = static_cast<int>(cube.V.rows());
    cube.V.conservativeResize(extra + 2, 3);
    cube.V.row(extra) << 3, 0, 0;
    cube.V.row(extra + 1) << 3, 0, 1;
    const int a = cube.faces[0][0], b = cube.faces[0][1];
    cube.faces.push_back({a, b, extra + 1, extra});
    const auto t = quality::analyse_topology(cube);
    CHECK(t.nonmanifold_edges == 1);
    CHECK_FALSE(t.manifold());
  }
  SECTION("two cubes touching at a corner") {
    auto first = test::quad_cube(1), second = test::quad_cube(1);
    mesh::PolygonSoup both;
    both.V.resize(16, 3);
    both.V << first.V, (second.V.rowwise() + Eigen::RowVector3d(2, 2, 2));
    both.faces = first.faces;
    // Glue the second cube's (-1,-1,-1) corner onto the first's (1,1,1) corner.
    int far_corner = -1, near_corner = -1;
    for (int v = 0; v < 8; ++v) {
      if (first.V.row(v).isApprox(Eigen::RowVector3d(1, 1, 1))) far_corner = v;
      if (second.V.row(v).isApprox(Eigen::RowVector3d(-1, -1, -1))) near_corner = v;
    }
    for (auto face : second.faces) {
      for (int& v : face) v = v == near_corner ? far_corner : v + 8;
      both.faces.push_back(face);
    }
    const auto t = quality::analyse_topology(both);
    CHECK(t.nonmanifold_vertices == 1);
    CHECK(t.nonmanifold_edges == 0);
    CHECK(t.components == 1);
    CHECK(t.unreferenced_vertices == 1);
    CHECK_FALSE(t.genus);
  }
  SECTION("mixed polygons") {
    mesh::PolygonSoup soup;
    soup.V.resize(6, 3);
    soup.V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 2, 1, 0, 1, 1, 0, 0, 1, 0;
    soup.faces = {{0, 1, 4, 5}, {1, 2, 3}, {1, 3, 4}};
    const auto t = quality::analyse_topology(soup);
    CHECK(t.quads == 1);
    CHECK(t.triangles == 2);
    CHECK(t.boundary_edges == 6);
    CHECK(t.boundary_loops == 1);
    CHECK(t.euler_characteristic == 1);
  }
}

TEST_CASE("polygon soups that cannot be measured are refused", "[quality]") {
  auto cube = test::quad_cube(1);
  CHECK_NOTHROW(quality::check_polygon_soup(cube, "cube.obj"));
  auto bad = cube;
  bad.faces[2][1] = 8;
  CHECK_THROWS_WITH(quality::check_polygon_soup(bad, "cube.obj"),
                    "cube.obj: face 2 refers to vertex 8 but there are 8 vertices");
  bad = cube;
  bad.faces[3][2] = bad.faces[3][0];
  CHECK_THROWS_AS(quality::check_polygon_soup(bad, "cube.obj"), InputError);
  bad = cube;
  bad.faces[1].resize(2);
  CHECK_THROWS_AS(quality::check_polygon_soup(bad, "cube.obj"), InputError);
  bad = cube;
  bad.V(5, 1) = std::nan("");
  CHECK_THROWS_WITH(quality::check_polygon_soup(bad, "cube.obj"), "cube.obj: vertex 5 has a non-finite coordinate");
  bad = cube;
  bad.faces.clear();
  CHECK_THROWS_AS(quality::check_polygon_soup(bad, "cube.obj"), InputError);
}

TEST_CASE("the soup fingerprint depends on positions and polygons", "[quality]") {
  const auto cube = test::quad_cube(2);
  const std::string print = quality::soup_fingerprint(cube);
  CHECK(print.rfind("fnv1a64:", 0) == 0);
  CHECK(print.size() == 24);
  CHECK(quality::soup_fingerprint(cube) == print);
  auto moved = cube;
  moved.V(3, 2) += 1e-12;
  CHECK(quality::soup_fingerprint(moved) != print);
  auto renumbered = cube;
  std::rotate(renumbered.faces[0].begin(), renumbered.faces[0].begin() + 1, renumbered.faces[0].end());
  CHECK(quality::soup_fingerprint(renumbered) != print);
  auto signed_zero = cube;
  for (Eigen::Index v = 0; v < signed_zero.V.rows(); ++v)
    for (int c = 0; c < 3; ++c)
      if (signed_zero.V(v, c) == 0) signed_zero.V(v, c) = -0.0;
  CHECK(quality::soup_fingerprint(signed_zero) == print);
}
