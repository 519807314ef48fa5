#include <catch2/catch.hpp>
#include <cmath>

#include "ssq/io/mesh_io.h"
#include "ssq/mesh/components.h"
#include "ssq/mesh/generate.h"
#include "ssq/mesh/prepare.h"
#include "ssq/mesh/signed_volume.h"

using namespace ssq;

namespace {

mesh::TriMesh reversed(const mesh::TriMesh& m) {
  mesh::Faces F = m.F();
  F.col(1).swap(F.col(2));
  return mesh::TriMesh(m.V(), F);
}

}  // namespace

TEST_CASE("the signed volume is the enclosed volume, negative for an inside-out surface", "[mesh]") {
  // An icosphere's inscribed polyhedron: below 4/3 π r³, approaching it as it is refined.
  const double ball = 4.0 / 3.0 * M_PI * 8.0;
  const mesh::TriMesh coarse = mesh::make_icosphere(2, 2.0), fine = mesh::make_icosphere(4, 2.0);
  const double v_coarse = mesh::component_signed_volumes(coarse).at(0), v_fine = mesh::component_signed_volumes(fine).at(0);
  CHECK(v_coarse > 0.95 * ball);
  CHECK(v_coarse < v_fine);
  CHECK(v_fine < ball);
  CHECK(v_fine > 0.995 * ball);
  CHECK(mesh::component_signed_volumes(reversed(fine)).at(0) == Approx(-v_fine));

  // A torus of radii R and r encloses 2π² R r²; far from the origin the value must not change.
  mesh::TriMesh torus = mesh::make_torus(96, 48, 1.0, 0.35);
  const double v_torus = mesh::component_signed_volumes(torus).at(0);
  CHECK(v_torus == Approx(2 * M_PI * M_PI * 0.35 * 0.35).epsilon(0.01));
  mesh::Vertices far = torus.V();
  far.col(0).array() += 1e6;
  CHECK(mesh::component_signed_volumes(mesh::TriMesh(far, torus.F())).at(0) == Approx(v_torus).epsilon(1e-9));
}

TEST_CASE("a component is inside out when its volume is negative and it bounds no cavity", "[mesh]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(2);
  CHECK(mesh::inside_out_components(sphere).empty());
  CHECK(mesh::inside_out_components(reversed(sphere)) == std::vector<int>{0});

  mesh::PreparePolicy policy;
  policy.allow_components = true;
  // A hollow ball: the inner shell's faces point into the void, its volume is negative, and that is right.
  const mesh::PolygonSoup outer = io::to_soup(sphere);
  const mesh::PolygonSoup cavity = io::to_soup(reversed(mesh::make_icosphere(2, 0.5)));
  const mesh::TriMesh hollow = mesh::prepare_mesh(mesh::concatenate({outer, cavity}), "hollow", policy);
  CHECK(mesh::component_signed_volumes(hollow)[1] < 0);
  CHECK(mesh::inside_out_components(hollow).empty());
  // The same ball turned inside out: its outer shell is found (negative, inside nothing); the
  // inner one, outward now, is not judged: a positive shell may be a part within another's cavity.
  const mesh::TriMesh everted = mesh::prepare_mesh(
      mesh::concatenate({io::to_soup(reversed(sphere)), io::to_soup(mesh::make_icosphere(2, 0.5))}), "everted", policy);
  CHECK(mesh::inside_out_components(everted) == std::vector<int>{0});
  // Beside an outward ball, an inside-out one is found.
  mesh::PolygonSoup beside = io::to_soup(reversed(mesh::make_icosphere(2, 0.5)));
  beside.V.col(0).array() += 3.0;
  const mesh::TriMesh pair = mesh::prepare_mesh(mesh::concatenate({outer, beside}), "pair", policy);
  CHECK(mesh::inside_out_components(pair) == std::vector<int>{1});
}

TEST_CASE("each component of an assembly has its own signed volume", "[mesh]") {
  mesh::PolygonSoup outward = io::to_soup(mesh::make_icosphere(2));
  mesh::PolygonSoup inward = io::to_soup(reversed(mesh::make_icosphere(2, 0.5)));
  inward.V.col(0).array() += 3.0;
  mesh::PreparePolicy policy;
  policy.allow_components = true;
  const mesh::TriMesh both = mesh::prepare_mesh(mesh::concatenate({outward, inward}), "assembly", policy);
  const std::vector<double> volumes = mesh::component_signed_volumes(both);
  REQUIRE(volumes.size() == 2);
  CHECK(volumes[0] > 0);
  CHECK(volumes[1] < 0);
  CHECK(volumes[1] == Approx(-volumes[0] / 8).epsilon(1e-9));
}
