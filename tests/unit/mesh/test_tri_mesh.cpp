#include <catch2/catch.hpp>
#include <set>

#include "ssq/io/mesh_io.h"
#include "ssq/mesh/fingerprint.h"
#include "ssq/mesh/generate.h"
#include "ssq/mesh/prepare.h"
#include "ssq/util/errors.h"
#include "test_support.h"

using namespace ssq;

namespace {

// Every outgoing half-edge appears once, one_ring is counter-clockwise: the
// signed volume of (v, ring[i], ring[i+1]) against the vertex normal is positive on convex surfaces.
void check_adjacency(const mesh::TriMesh& m) {
  for (int h = 0; h < m.num_halfedges(); ++h) {
    if (m.twin(h) >= 0) {
      REQUIRE(m.twin(m.twin(h)) == h);
      REQUIRE(m.tail(m.twin(h)) == m.head(h));
      REQUIRE(m.edge(h) == m.edge(m.twin(h)));
    }
    REQUIRE(m.next(m.next(m.next(h))) == h);
  }
  int total = 0;
  for (int v = 0; v < m.num_vertices(); ++v) {
    auto ring = m.one_ring(v);
    REQUIRE(static_cast<int>(ring.size()) == m.valence(v));
    REQUIRE(std::set<int>(ring.begin(), ring.end()).size() == ring.size());
    for (int h : m.outgoing_halfedges(v)) REQUIRE(m.tail(h) == v);
    total += static_cast<int>(m.outgoing_halfedges(v).size());
  }
  REQUIRE(total == m.num_halfedges());
}

}  // namespace

TEST_CASE("generated surfaces have the expected topology", "[mesh]") {
  auto sphere = mesh::make_icosphere(3);
  CHECK(sphere.num_vertices() == 10 * 64 + 2);
  CHECK(sphere.euler_characteristic() == 2);
  CHECK(sphere.genus() == 0);
  CHECK(sphere.is_closed());
  check_adjacency(sphere);

  auto torus = mesh::make_torus(20, 12);
  CHECK(torus.euler_characteristic() == 0);
  CHECK(torus.genus() == 1);
  for (int v = 0; v < torus.num_vertices(); ++v) CHECK(torus.valence(v) == 6);
  check_adjacency(torus);

  for (int g = 0; g <= 4; ++g) {
    auto surface = mesh::make_genus_surface(g, 4);
    INFO("genus " << g);
    CHECK(surface.genus() == g);
    CHECK(surface.num_components() == 1);
    CHECK(surface.is_closed());
    check_adjacency(surface);
  }
}

TEST_CASE("one-ring is ordered counter-clockwise about the outward normal", "[mesh]") {
  auto sphere = mesh::make_icosphere(2);
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    auto ring = sphere.one_ring(v);
    Eigen::Vector3d p = sphere.position(v);
    for (std::size_t i = 0; i < ring.size(); ++i) {
      Eigen::Vector3d a = sphere.position(ring[i]) - p, b = sphere.position(ring[(i + 1) % ring.size()]) - p;
      CHECK(a.cross(b).dot(p) > 0);  // p is the outward normal of the unit sphere
    }
  }
}

TEST_CASE("grid boundary loop and boundary one-rings", "[mesh]") {
  auto grid = mesh::make_grid(5);
  REQUIRE(grid.boundary_loops().size() == 1);
  CHECK(grid.boundary_loops()[0].size() == 16);
  CHECK(grid.num_boundary_edges() == 16);
  CHECK(grid.genus() == 0);
  check_adjacency(grid);
  CHECK(grid.one_ring(0).size() == 3);  // corner (0,0) touches two triangles: neighbours 1, 6, 5
}

TEST_CASE("fingerprint identifies positions and connectivity", "[mesh]") {
  auto a = mesh::make_icosphere(2);
  auto b = mesh::make_icosphere(2);
  CHECK(mesh::fingerprint(a) == mesh::fingerprint(b));
  auto V = a.V();
  V(7, 1) = std::nextafter(V(7, 1), 2.0);  // one ulp
  b.set_positions(V);
  CHECK(mesh::fingerprint(a) != mesh::fingerprint(b));
  CHECK(mesh::fingerprint(a).rfind("fnv1a64:", 0) == 0);
  CHECK_THROWS_AS(mesh::require_same_mesh(mesh::fingerprint(a), mesh::fingerprint(b), "x.json"), InputError);
}

TEST_CASE("prepare_mesh names each defect", "[mesh]") {
  auto expect_refusal = [](const mesh::PolygonSoup& soup, const std::string& words,
                           const mesh::PreparePolicy& policy = {}) {
    try {
      mesh::prepare_mesh(soup, "in.obj", policy);
      FAIL("accepted a mesh that should be refused for: " << words);
    } catch (const InputError& e) {
      std::string what = e.what();
      INFO(what);
      CHECK(what.rfind("in.obj: ", 0) == 0);
      CHECK(what.find(words) != std::string::npos);
    }
  };
  auto tet = test::tetrahedron_soup();
  CHECK_NOTHROW(mesh::prepare_mesh(tet, "in.obj"));

  auto flipped = tet;
  std::swap(flipped.faces[0][0], flipped.faces[0][1]);
  expect_refusal(flipped, "inconsistent orientation");

  auto fin = tet;  // a third face on edge (0, 1)
  fin.V.conservativeResize(5, 3);
  fin.V.row(4) << 3, 0, 0;
  fin.faces.push_back({1, 0, 4});
  expect_refusal(fin, "non-manifold edge (0, 1)");

  // Two tetrahedra sharing vertex 0: a pinched vertex.
  auto bowtie = tet;
  bowtie.V.conservativeResize(7, 3);
  bowtie.V.row(4) << 3, 3, 1;
  bowtie.V.row(5) << 3, 1, 3;
  bowtie.V.row(6) << 1, 3, 3;
  for (std::vector<int> f : {std::vector<int>{0, 4, 5}, {0, 5, 6}, {0, 6, 4}, {4, 6, 5}}) bowtie.faces.push_back(f);
  expect_refusal(bowtie, "non-manifold vertex 0");

  auto nan = tet;
  nan.V(2, 1) = std::numeric_limits<double>::quiet_NaN();
  expect_refusal(nan, "vertex 2 has a non-finite coordinate");

  auto out_of_range = tet;
  out_of_range.faces[1][2] = 9;
  expect_refusal(out_of_range, "references vertex 9");

  auto repeated = tet;
  repeated.faces[1] = {0, 0, 1};
  expect_refusal(repeated, "repeats vertex 0");

  auto flat = tet;
  flat.V.row(3) = 0.5 * (flat.V.row(0) + flat.V.row(1));
  flat.faces = {{0, 3, 1}};  // collinear
  expect_refusal(flat, "zero-area triangle 0");

  auto two = tet;
  auto second = test::tetrahedron_soup(10);
  two.V.conservativeResize(8, 3);
  two.V.bottomRows(4) = second.V;
  for (auto f : second.faces) {
    for (auto& v : f) v += 4;
    two.faces.push_back(f);
  }
  expect_refusal(two, "2 connected components");
  mesh::PreparePolicy many;
  many.allow_components = true;
  CHECK(mesh::prepare_mesh(two, "in.obj", many).num_components() == 2);

  auto open = tet;
  open.faces.pop_back();
  expect_refusal(open, "3 boundary edges in 1 loops");
  CHECK_THROWS_WITH(mesh::prepare_mesh(open, "in.obj"), !Catch::Contains("weld"));

  // Unwelded: every face with its own three corners, as an STL export is.
  mesh::PolygonSoup unwelded;
  unwelded.V.resize(3 * static_cast<int>(tet.faces.size()), 3);
  for (std::size_t f = 0; f < tet.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      unwelded.V.row(3 * f + k) = tet.V.row(tet.faces[f][k]);
      unwelded.faces.resize(f + 1);
      unwelded.faces[f].push_back(static_cast<int>(3 * f + k));
    }
  // Welded, it is the tetrahedron: accepted, with a warning.
  const mesh::TriMesh welded = mesh::prepare_mesh(unwelded, "in.obj");
  CHECK(welded.num_vertices() == 4);
  CHECK(welded.is_closed());
  CHECK(welded.surface_area() == Approx(mesh::prepare_mesh(tet, "in.obj").surface_area()));
  mesh::PreparePolicy as_is;
  as_is.weld_if_open = false;
  expect_refusal(unwelded, "12 boundary edges", as_is);
  // Open even when welded: refused, saying so.
  mesh::PolygonSoup unwelded_open = unwelded;
  unwelded_open.faces.pop_back();
  expect_refusal(unwelded_open, "vertices repeat another's position, and welding them does not close it");

  auto extra = tet;
  extra.V.conservativeResize(6, 3);
  extra.V.row(4) << 9, 9, 9;
  extra.V.row(5) << 8, 8, 8;
  auto cleaned = mesh::prepare_mesh(extra, "in.obj");
  CHECK(cleaned.num_vertices() == 4);

  mesh::PolygonSoup empty;
  expect_refusal(empty, "no faces");
}

TEST_CASE("the bundled and shared meshes load with their documented topology", "[mesh][io]") {
  auto spot = io::load_mesh(test::test_data("spot.obj"));
  CHECK(spot.num_vertices() == 2930);
  CHECK(spot.num_faces() == 5856);
  CHECK(spot.genus() == 0);
  struct Expected {
    const char* name;
    int vertices, genus;
  };
  for (Expected e : {Expected{"bob.obj", 5344, 1}, {"eight.obj", 766, 2}, {"3holes.obj", 3596, 3},
                     {"fertility.obj", 4494, 4}, {"wheel.obj", 27925, 11}}) {
    const std::string path = test::shared_mesh(e.name);
    if (path.empty()) continue;
    auto m = io::load_mesh(path);
    CHECK(m.num_vertices() == e.vertices);
    CHECK(m.genus() == e.genus);
  }
}

TEST_CASE("corner angles sum to pi in every face and to 2 pi round a flat vertex, and follow new positions", "[mesh]") {
  auto mesh = mesh::make_torus(12, 8);
  auto check_faces = [](const mesh::TriMesh& m) {
    for (int f = 0; f < m.num_faces(); ++f)
      CHECK(m.corner_angle(3 * f) + m.corner_angle(3 * f + 1) + m.corner_angle(3 * f + 2) == Approx(M_PI));
  };
  check_faces(mesh);
  // The angles round an inner vertex of a planar grid sum to 2π.
  const mesh::TriMesh flat = mesh::make_grid(5);
  int centre = -1;
  for (int v = 0; v < flat.num_vertices() && centre < 0; ++v)
    if (!flat.is_boundary_vertex(v)) centre = v;
  REQUIRE(centre >= 0);
  double sum = 0;
  for (int h : flat.outgoing_halfedges(centre)) sum += flat.corner_angle(h);
  CHECK(sum == Approx(2 * M_PI));
  // Stretching x by 3 changes the angles; the mesh reports the new ones.
  auto V = mesh.V();
  V.col(0) *= 3;
  const double before = mesh.corner_angle(0);
  mesh.set_positions(V);
  check_faces(mesh);
  const Eigen::Vector3d p = V.row(mesh.tail(0)), a = V.row(mesh.head(0)), b = V.row(mesh.opposite(0));
  CHECK(mesh.corner_angle(0) == Approx(std::acos((a - p).normalized().dot((b - p).normalized()))));
  CHECK(mesh.corner_angle(0) != Approx(before));
}
