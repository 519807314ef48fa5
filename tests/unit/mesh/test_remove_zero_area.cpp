#include <catch2/catch.hpp>

#include "ssq/mesh/generate.h"
#include "ssq/mesh/prepare.h"
#include "ssq/mesh/remove_zero_area.h"
#include "ssq/util/errors.h"
#include "test_support.h"

using namespace ssq;

namespace {

// An icosphere's faces as a soup, with the edge (a, b) of face 0 and the face beyond it.
struct Sphere {
  mesh::PolygonSoup soup;
  int a, b, c, beyond;
};
Sphere sphere() {
  const mesh::TriMesh ico = mesh::make_icosphere(2);
  Sphere s;
  s.soup.V = ico.V();
  for (int f = 0; f < ico.num_faces(); ++f) s.soup.faces.push_back({ico.F()(f, 0), ico.F()(f, 1), ico.F()(f, 2)});
  s.a = s.soup.faces[0][0], s.b = s.soup.faces[0][1], s.c = s.soup.faces[0][2];
  for (std::size_t f = 1; f < s.soup.faces.size(); ++f)
    for (int k = 0; k < 3; ++k)
      if (s.soup.faces[f][k] == s.b && s.soup.faces[f][(k + 1) % 3] == s.a) s.beyond = static_cast<int>(f);
  return s;
}

int append_vertex(mesh::PolygonSoup& soup, const Eigen::Vector3d& p) {
  soup.V.conservativeResize(soup.V.rows() + 1, 3);
  soup.V.row(soup.V.rows() - 1) = p.transpose();
  return static_cast<int>(soup.V.rows()) - 1;
}

double area(const mesh::TriMesh& m) { return m.surface_area(); }

}  // namespace

TEST_CASE("a cap (a corner on the opposite side) is flipped away: same surface, same vertices", "[mesh]") {
  Sphere s = sphere();
  const mesh::TriMesh before = mesh::prepare_mesh(s.soup, "sphere");
  // Face 0 (a, b, c) split at the midpoint m of its side ab into (a, m, c) and
  // (m, b, c), closed by the zero-area cap (a, b, m) against the face beyond ab.
  const int m = append_vertex(s.soup, 0.5 * (s.soup.V.row(s.a) + s.soup.V.row(s.b)).transpose());
  s.soup.faces[0] = {s.a, m, s.c};
  s.soup.faces.push_back({m, s.b, s.c});
  s.soup.faces.push_back({s.a, s.b, m});
  const mesh::TriMesh repaired = mesh::prepare_mesh(s.soup, "capped");
  CHECK(repaired.num_vertices() == before.num_vertices() + 1);
  CHECK(repaired.num_faces() == before.num_faces() + 2);
  CHECK(repaired.is_closed());
  CHECK(repaired.genus() == 0);
  CHECK(area(repaired) == Approx(area(before)).epsilon(1e-12));
  for (int f = 0; f < repaired.num_faces(); ++f) {
    std::array<int, 3> t = {repaired.F()(f, 0), repaired.F()(f, 1), repaired.F()(f, 2)};
    CHECK_FALSE(mesh::is_zero_area(repaired.V(), t));
  }
  // The triangle beyond ab is now split at m.
  mesh::FaceList faces;
  for (const auto& f : s.soup.faces) faces.push_back({f[0], f[1], f[2]});
  const mesh::ZeroAreaRemoval removal = mesh::remove_zero_area_triangles(s.soup.V, faces);
  CHECK(removal.flips == 1);
  CHECK(removal.collapses == 0);
  CHECK(removal.remaining == -1);
}

TEST_CASE("a needle (two corners at one point) is collapsed: the mesh as it was", "[mesh]") {
  Sphere s = sphere();
  const mesh::TriMesh before = mesh::prepare_mesh(s.soup, "sphere");
  // Side ab split at a itself: (a, m, c) and (m, a, d) are needles.
  const int m = append_vertex(s.soup, s.soup.V.row(s.a).transpose());
  const std::vector<int> beyond = s.soup.faces[s.beyond];
  int d = -1;
  for (int v : beyond)
    if (v != s.a && v != s.b) d = v;
  s.soup.faces[0] = {s.a, m, s.c};
  s.soup.faces.push_back({m, s.b, s.c});
  s.soup.faces[s.beyond] = {s.b, m, d};
  s.soup.faces.push_back({m, s.a, d});
  mesh::FaceList faces;
  for (const auto& f : s.soup.faces) faces.push_back({f[0], f[1], f[2]});
  const mesh::ZeroAreaRemoval removal = mesh::remove_zero_area_triangles(s.soup.V, faces);
  CHECK(removal.collapses == 1);
  CHECK(removal.remaining == -1);
  const mesh::TriMesh repaired = mesh::prepare_mesh(s.soup, "needles");
  CHECK(repaired.num_vertices() == before.num_vertices());  // m merged into a
  CHECK(repaired.num_faces() == before.num_faces());
  CHECK(repaired.V() == before.V());
  CHECK(area(repaired) == Approx(area(before)).epsilon(1e-12));
}

TEST_CASE("zero-area triangles that no flip or collapse removes are refused", "[mesh]") {
  // A tetrahedron with three collinear corners: flipping the cap's long side
  // would repeat an edge, and its sides are not short enough to collapse.
  mesh::PolygonSoup flat;
  flat.V.resize(4, 3);
  flat.V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 0, 1;
  flat.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  try {
    mesh::prepare_mesh(flat, "flat.obj");
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("flat.obj: zero-area triangle 0 (vertices 0, 2, 1)"));
  }
  // Deterministic, and the input faces are not half-edited on refusal.
  mesh::FaceList faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const mesh::FaceList copy = faces;
  CHECK(mesh::remove_zero_area_triangles(flat.V, faces).remaining == 0);
  CHECK(faces == copy);
}

TEST_CASE("many caps along one side are all flipped away", "[mesh]") {
  // Side ab of face 0 split at 5 points, each a cap against the face beyond in turn.
  Sphere s = sphere();
  const mesh::TriMesh before = mesh::prepare_mesh(s.soup, "sphere");
  std::vector<int> chain = {s.a};
  for (int i = 1; i <= 5; ++i)
    chain.push_back(append_vertex(
        s.soup, ((1 - i / 6.0) * s.soup.V.row(s.a) + (i / 6.0) * s.soup.V.row(s.b)).transpose()));
  chain.push_back(s.b);
  s.soup.faces[0] = {chain[0], chain[1], s.c};
  for (std::size_t i = 1; i + 1 < chain.size(); ++i) s.soup.faces.push_back({chain[i], chain[i + 1], s.c});
  // Fan of caps closing the chain against side ab: (a, b, p5), (a, p5, p4), ...
  for (std::size_t i = chain.size() - 2; i >= 1; --i) s.soup.faces.push_back({s.a, chain[i + 1], chain[i]});
  const mesh::TriMesh repaired = mesh::prepare_mesh(s.soup, "caps");
  CHECK(repaired.is_closed());
  CHECK(repaired.num_vertices() == before.num_vertices() + 5);
  CHECK(area(repaired) == Approx(area(before)).epsilon(1e-12));
}
