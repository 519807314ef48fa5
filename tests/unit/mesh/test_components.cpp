#include <catch2/catch.hpp>
#include <algorithm>

#include "ssq/io/mesh_io.h"
#include "ssq/mesh/components.h"
#include "ssq/mesh/generate.h"
#include "ssq/mesh/prepare.h"
#include "ssq/util/errors.h"

using namespace ssq;

namespace {

// A sphere, then a torus moved beside it, then a smaller sphere: one file, three parts.
mesh::PolygonSoup assembly() {
  mesh::PolygonSoup sphere = io::to_soup(mesh::make_icosphere(2));
  mesh::PolygonSoup torus = io::to_soup(mesh::make_torus(24, 12));
  torus.V.col(0).array() += 3.0;
  mesh::PolygonSoup small = io::to_soup(mesh::make_icosphere(1, 0.25));
  small.V.col(1).array() += 2.0;
  return mesh::concatenate({sphere, torus, small});
}

}  // namespace

TEST_CASE("an assembly splits into its closed parts and joins back to the same mesh", "[mesh]") {
  const mesh::PolygonSoup soup = assembly();
  mesh::PreparePolicy policy;
  policy.allow_components = true;
  const mesh::TriMesh whole = mesh::prepare_mesh(soup, "assembly", policy);
  REQUIRE(whole.num_components() == 3);
  CHECK_THROWS_AS(mesh::prepare_mesh(soup, "assembly"), InputError);  // one part at a time for the stages

  const std::vector<mesh::Component> parts = mesh::split_components(whole);
  REQUIRE(parts.size() == 3);
  const int genus[] = {0, 1, 0};
  double total = 0;
  std::vector<mesh::PolygonSoup> soups;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const mesh::TriMesh part = mesh::prepare_mesh(parts[i].soup, "part");  // closed, connected, manifold
    CHECK(part.num_components() == 1);
    CHECK(part.euler_characteristic() == 2 - 2 * genus[i]);
    CHECK(parts[i].area == Approx(part.surface_area()).epsilon(1e-12));
    total += parts[i].area;
    soups.push_back(parts[i].soup);
  }
  CHECK(total == Approx(whole.surface_area()).epsilon(1e-12));
  CHECK(parts[2].area < parts[0].area);  // the small sphere: 1/16 of the area

  // Written part after part, the split is the identity on joining.
  const mesh::PolygonSoup joined = mesh::concatenate(soups);
  CHECK(joined.V == soup.V);
  CHECK(joined.faces == soup.faces);
}

TEST_CASE("components are numbered by their lowest vertex, whatever the face order", "[mesh]") {
  const mesh::PolygonSoup original = assembly();
  mesh::PolygonSoup soup = original;
  std::reverse(soup.faces.begin(), soup.faces.end());
  mesh::PreparePolicy policy;
  policy.allow_components = true;
  const std::vector<mesh::Component> parts = mesh::split_components(mesh::prepare_mesh(soup, "reversed", policy));
  REQUIRE(parts.size() == 3);
  const int sphere_faces = mesh::make_icosphere(2).num_faces();
  CHECK(parts[0].soup.V.rows() == mesh::make_icosphere(2).num_vertices());
  CHECK(parts[1].soup.V.rows() == 24 * 12);
  CHECK(static_cast<int>(parts[0].soup.faces.size()) == sphere_faces);
  // Faces keep their relative order: the sphere's first face is now its last one of the file.
  CHECK(parts[0].soup.faces.front() == original.faces[sphere_faces - 1]);
}
