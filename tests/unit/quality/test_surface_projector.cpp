#include <catch2/catch.hpp>
#include <algorithm>
#include <vector>

#include "ssq/mesh/generate.h"
#include "ssq/quality/surface_projector.h"

using namespace ssq;

namespace {

// The quads of two triangles across each edge, ordered as the triangles are.
std::vector<std::vector<int>> quads_across_edges(const mesh::TriMesh& m) {
  std::vector<std::vector<int>> quads;
  for (int e = 0; e < m.num_edges(); ++e) {
    const int h = m.edge_halfedge(e), t = m.twin(h);
    quads.push_back({m.tail(h), m.opposite(t), m.head(h), m.opposite(h)});
  }
  return quads;
}

// How many of `quads` are judged flipped against the mesh they lie on.
int opposed(const mesh::TriMesh& m, const std::vector<std::vector<int>>& quads) {
  const quality::SurfaceProjector projector(m);
  int count = 0;
  for (const auto& q : quads) count += projector.opposes(m.V(), q);
  return count;
}

}  // namespace

TEST_CASE("a polygon's orientation is judged the same far from the origin", "[quality]") {
  const mesh::TriMesh sphere = mesh::make_icosphere(3);
  const auto quads = quads_across_edges(sphere);
  std::vector<std::vector<int>> reversed = quads;
  for (auto& q : reversed) std::reverse(q.begin(), q.end());
  // A millimetre-sized sphere at ten kilometres, as a georeferenced part in
  // metres might be: 10⁷ times its size from the origin.
  mesh::TriMesh moved = sphere;
  moved.set_positions((1e-3 * sphere.V()).rowwise() + Eigen::RowVector3d(1e4, -2e4, 3e4));
  const mesh::TriMesh& far = moved;
  for (const mesh::TriMesh* m : {&sphere, &far}) {
    CHECK(opposed(*m, quads) == 0);
    CHECK(opposed(*m, reversed) == static_cast<int>(reversed.size()));
  }
}
