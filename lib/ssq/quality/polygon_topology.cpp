#include "ssq/quality/polygon_topology.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "ssq/util/errors.h"

namespace ssq::quality {
namespace {

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<int> parent_;
};

// One side of an undirected edge: face f runs it from corner k to corner k+1.
struct EdgeSide {
  std::uint64_t key;  // smaller vertex << 32 | larger vertex
  int face, corner;
  bool forward;  // runs from the smaller to the larger vertex
};

}  // namespace

void check_polygon_soup(const mesh::PolygonSoup& soup, const std::string& source) {
  if (soup.faces.empty()) throw InputError(source + ": has no faces");
  for (Eigen::Index v = 0; v < soup.V.rows(); ++v)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(soup.V(v, c)))
        throw InputError(source + ": vertex " + std::to_string(v) + " has a non-finite coordinate");
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const auto& face = soup.faces[f];
    const std::string name = "face " + std::to_string(f);
    if (face.size() < 3) throw InputError(source + ": " + name + " has " + std::to_string(face.size()) + " vertices");
    for (int v : face)
      if (v < 0 || v >= soup.V.rows())
        throw InputError(source + ": " + name + " refers to vertex " + std::to_string(v) + " but there are " +
                         std::to_string(soup.V.rows()) + " vertices");
    std::vector<int> sorted = face;
    std::sort(sorted.begin(), sorted.end());
    auto repeated = std::adjacent_find(sorted.begin(), sorted.end());
    if (repeated != sorted.end())
      throw InputError(source + ": " + name + " repeats vertex " + std::to_string(*repeated));
  }
}

PolygonTopology analyse_topology(const mesh::PolygonSoup& soup) {
  PolygonTopology t;
  const int nv = static_cast<int>(soup.V.rows());
  t.faces = static_cast<int>(soup.faces.size());
  t.referenced.assign(nv, 0);
  t.valence.assign(nv, 0);
  t.on_boundary.assign(nv, 0);

  std::vector<int> corner_offset(t.faces + 1, 0);
  for (int f = 0; f < t.faces; ++f) {
    const std::size_t n = soup.faces[f].size();
    if (n == 3) ++t.triangles;
    else if (n == 4) ++t.quads;
    else ++t.other_polygons;
    corner_offset[f + 1] = corner_offset[f] + static_cast<int>(n);
    for (int v : soup.faces[f]) t.referenced[v] = 1;
  }
  for (int v = 0; v < nv; ++v) (t.referenced[v] ? t.vertices : t.unreferenced_vertices)++;

  std::vector<EdgeSide> sides;
  sides.reserve(corner_offset[t.faces]);
  for (int f = 0; f < t.faces; ++f) {
    const auto& face = soup.faces[f];
    const int n = static_cast<int>(face.size());
    for (int k = 0; k < n; ++k) {
      const int a = face[k], b = face[(k + 1) % n];
      const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
      sides.push_back({lo << 32 | hi, f, k, a < b});
    }
  }
  std::sort(sides.begin(), sides.end(), [](const EdgeSide& x, const EdgeSide& y) {
    return x.key < y.key || (x.key == y.key && (x.face < y.face || (x.face == y.face && x.corner < y.corner)));
  });

  // Corners at a vertex are joined across every two-sided edge; more than one
  // resulting group at a vertex is more than one fan.
  DisjointSets corners(corner_offset[t.faces]);
  DisjointSets vertex_sets(nv), boundary_sets(nv);
  auto corner_at = [&](const EdgeSide& s, bool at_smaller) {
    const int n = static_cast<int>(soup.faces[s.face].size());
    const bool at_tail = s.forward == at_smaller;  // the tail is the smaller vertex when forward
    return corner_offset[s.face] + (at_tail ? s.corner : (s.corner + 1) % n);
  };
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    const std::size_t count = j - i;
    const int lo = static_cast<int>(sides[i].key >> 32), hi = static_cast<int>(sides[i].key & 0xffffffffu);
    ++t.edges;
    t.edge_list.push_back({lo, hi});
    ++t.valence[lo];
    ++t.valence[hi];
    vertex_sets.unite(lo, hi);
    if (count == 1) {
      ++t.boundary_edges;
      t.on_boundary[lo] = t.on_boundary[hi] = 1;
      boundary_sets.unite(lo, hi);
    } else if (count == 2) {
      if (sides[i].forward == sides[i + 1].forward) ++t.inconsistent_edges;
      corners.unite(corner_at(sides[i], true), corner_at(sides[i + 1], true));
      corners.unite(corner_at(sides[i], false), corner_at(sides[i + 1], false));
    } else {
      ++t.nonmanifold_edges;
    }
    i = j;
  }

  std::vector<std::pair<int, int>> fan_of_vertex;  // (vertex, corner group)
  fan_of_vertex.reserve(corner_offset[t.faces]);
  for (int f = 0; f < t.faces; ++f)
    for (std::size_t k = 0; k < soup.faces[f].size(); ++k)
      fan_of_vertex.emplace_back(soup.faces[f][k], corners.find(corner_offset[f] + static_cast<int>(k)));
  std::sort(fan_of_vertex.begin(), fan_of_vertex.end());
  fan_of_vertex.erase(std::unique(fan_of_vertex.begin(), fan_of_vertex.end()), fan_of_vertex.end());
  for (std::size_t i = 1; i < fan_of_vertex.size(); ++i)
    if (fan_of_vertex[i].first == fan_of_vertex[i - 1].first &&
        (i < 2 || fan_of_vertex[i - 2].first != fan_of_vertex[i].first))
      ++t.nonmanifold_vertices;

  for (int v = 0; v < nv; ++v) {
    if (t.referenced[v] && vertex_sets.find(v) == v) ++t.components;
    if (t.on_boundary[v] && boundary_sets.find(v) == v) ++t.boundary_loops;
  }
  t.euler_characteristic = static_cast<long>(t.vertices) - t.edges + t.faces;
  if (t.manifold() && t.oriented()) {
    const long twice_genus = 2L * t.components - t.euler_characteristic - t.boundary_loops;
    if (twice_genus >= 0 && twice_genus % 2 == 0) t.genus = twice_genus / 2;
  }
  return t;
}

}  // namespace ssq::quality
