#include <catch2/catch.hpp>

#include "ssq/mesh/manifold_repair.h"
#include "ssq/mesh/prepare.h"
#include "test_support.h"

using namespace ssq;

namespace {

mesh::FaceList faces_of(const mesh::PolygonSoup& soup) {
  mesh::FaceList faces;
  for (const auto& f : soup.faces) faces.push_back({f[0], f[1], f[2]});
  return faces;
}

}  // namespace

TEST_CASE("duplicate faces are reduced to their net orientation", "[mesh]") {
  const mesh::PolygonSoup tet = test::tetrahedron_soup();
  const mesh::FaceList original = faces_of(tet);

  // A face written twice (rotated): one is kept, the first.
  mesh::FaceList twice = original;
  twice.push_back({original[2][1], original[2][2], original[2][0]});
  CHECK(mesh::remove_duplicate_faces(twice) == 1);
  CHECK(twice == original);

  // A two-sided pair on its own triangle: both go.
  mesh::FaceList pair = original;
  pair.push_back({0, 1, 4});
  pair.push_back({1, 0, 4});
  CHECK(mesh::remove_duplicate_faces(pair) == 2);
  CHECK(pair == original);

  // Two copies one way and one the other: one of the two is kept.
  mesh::FaceList three = original;
  three.push_back({original[0][2], original[0][1], original[0][0]});
  three.push_back(original[0]);
  CHECK(mesh::remove_duplicate_faces(three) == 2);
  CHECK(three == original);

  mesh::FaceList clean = original;
  CHECK(mesh::remove_duplicate_faces(clean) == 0);
  CHECK(clean == original);

  // Through prepare_mesh: the tetrahedron, closed, with the sliver's vertex dropped.
  mesh::PolygonSoup soup = tet;
  soup.V.conservativeResize(5, 3);
  soup.V.row(4) << 2, 2, 2;
  soup.faces.push_back({0, 1, 4});
  soup.faces.push_back({1, 0, 4});
  soup.faces.push_back(tet.faces[3]);
  const mesh::TriMesh m = mesh::prepare_mesh(soup, "in.obj");
  CHECK(m.num_vertices() == 4);
  CHECK(m.num_faces() == 4);
  CHECK(m.is_closed());
}
