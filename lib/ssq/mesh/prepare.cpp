#include "ssq/mesh/prepare.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>
#include <utility>

#include "ssq/mesh/manifold_repair.h"
#include "ssq/mesh/remove_zero_area.h"
#include "ssq/util/errors.h"
#include "ssq/util/log.h"

namespace ssq::mesh {

bool is_triangle_soup(const PolygonSoup& soup) {
  for (const auto& f : soup.faces)
    if (f.size() != 3) return false;
  return true;
}

namespace {

std::string face_text(const std::vector<int>& face) {
  std::string s;
  for (std::size_t i = 0; i < face.size(); ++i) s += (i ? ", " : "") + std::to_string(face[i]);
  return s;
}

// Every vertex at the position of a lower-numbered one replaced by that one,
// the others renumbered in order.
PolygonSoup weld_repeated_positions(const PolygonSoup& soup) {
  std::map<std::array<double, 3>, int> first;
  std::vector<int> index(static_cast<std::size_t>(soup.V.rows()));
  PolygonSoup welded;
  std::vector<int> kept;
  for (Eigen::Index v = 0; v < soup.V.rows(); ++v) {
    const auto [it, added] =
        first.try_emplace({soup.V(v, 0), soup.V(v, 1), soup.V(v, 2)}, static_cast<int>(kept.size()));
    if (added) kept.push_back(static_cast<int>(v));
    index[v] = it->second;
  }
  welded.V.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t i = 0; i < kept.size(); ++i) welded.V.row(static_cast<Eigen::Index>(i)) = soup.V.row(kept[i]);
  welded.faces = soup.faces;
  for (auto& face : welded.faces)
    for (int& v : face) v = index[v];
  return welded;
}

}  // namespace

TriMesh prepare_mesh(const PolygonSoup& soup, const std::string& source, const PreparePolicy& policy) {
  auto fail = [&](const std::string& what) { throw InputError(source + ": " + what); };
  const int nv = static_cast<int>(soup.V.rows());
  if (soup.faces.empty()) fail("no faces");
  if (nv > policy.max_vertices)
    fail(std::to_string(nv) + " vertices, more than the limit of " + std::to_string(policy.max_vertices) +
         " (raise it with --max-vertices)");
  for (int v = 0; v < nv; ++v)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(soup.V(v, c))) fail("vertex " + std::to_string(v) + " has a non-finite coordinate");

  FaceList triangles;
  triangles.reserve(soup.faces.size());
  int polygons = 0;
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const auto& face = soup.faces[f];
    const std::string name = "face " + std::to_string(f) + " (" + face_text(face) + ")";
    if (face.size() < 3) fail(name + " has fewer than 3 vertices");
    for (int v : face)
      if (v < 0 || v >= nv) fail(name + " references vertex " + std::to_string(v) + " outside [0, " +
                                 std::to_string(nv) + ")");
    for (std::size_t i = 0; i < face.size(); ++i)
      for (std::size_t j = i + 1; j < face.size(); ++j)
        if (face[i] == face[j]) fail(name + " repeats vertex " + std::to_string(face[i]));
    if (face.size() > 3) {
      if (!policy.triangulate_polygons) fail(name + " is not a triangle");
      ++polygons;
    }
    for (std::size_t i = 1; i + 1 < face.size(); ++i) triangles.push_back({face[0], face[i], face[i + 1]});
  }
  if (polygons > 0)
    log::warning(source + ": " + std::to_string(polygons) + " polygons with more than 3 sides were fan-triangulated");

  // An unwelded export (every face with its own corners, as OBJ and PLY
  // files from some exporters have them) is open along every edge, or
  // non-manifold where some corners are shared: welded, it may be the closed
  // surface it shows.
  const auto welded = [&]() -> std::optional<TriMesh> {
    if (!policy.weld_if_open || policy.allow_boundary) return std::nullopt;
    const PolygonSoup one_per_position = weld_repeated_positions(soup);
    const auto repeated = soup.V.rows() - one_per_position.V.rows();
    if (repeated == 0) return std::nullopt;
    PreparePolicy once = policy;
    once.weld_if_open = false;
    try {
      TriMesh closed = prepare_mesh(one_per_position, source, once);
      log::warning(source + ": the surface is closed once its " + std::to_string(repeated) +
                   " vertices at another's position are welded to it (an unwelded export): welded");
      return closed;
    } catch (const InputError&) {
      return std::nullopt;
    }
  };

  int zero_area = 0;
  for (const auto& t : triangles) zero_area += is_zero_area(soup.V, t);
  int collapsed = 0;
  if (zero_area > 0) {
    const FaceList original = triangles;
    const ZeroAreaRemoval removal = remove_zero_area_triangles(soup.V, triangles);
    if (removal.remaining >= 0) {
      if (auto closed = welded()) return std::move(*closed);  // a cap in an unwelded export has no neighbour
      const auto& t = original[removal.remaining];
      fail("zero-area triangle " + std::to_string(removal.remaining) + " (vertices " + std::to_string(t[0]) + ", " +
           std::to_string(t[1]) + ", " + std::to_string(t[2]) +
           "): no edge flip or collapse of coincident corners removes it");
    }
    triangles.erase(std::remove_if(triangles.begin(), triangles.end(), [](const auto& t) { return t[0] < 0; }),
                    triangles.end());
    collapsed = removal.collapses;
    log::warning(source + ": " + std::to_string(zero_area) +
                 (zero_area == 1 ? " zero-area triangle" : " zero-area triangles") + " removed (" +
                 std::to_string(removal.flips) + " edge flips, " + std::to_string(removal.collapses) +
                 " collapses of coincident corners); the surface is unchanged");
  }

  // Unreferenced vertices dropped (the others keep their order), then the adjacency built.
  const auto build = [](const Vertices& points, const FaceList& faces) {
    const auto total = static_cast<int>(points.rows());
    std::vector<int> new_index(total, -1);
    for (const auto& t : faces)
      for (int v : t) new_index[v] = 0;
    int kept = 0;
    for (int v = 0; v < total; ++v)
      if (new_index[v] == 0) new_index[v] = kept++;
    Vertices V(kept, 3);
    for (int v = 0; v < total; ++v)
      if (new_index[v] >= 0) V.row(new_index[v]) = points.row(v);
    Faces F(static_cast<int>(faces.size()), 3);
    for (std::size_t t = 0; t < faces.size(); ++t)
      for (int k = 0; k < 3; ++k) F(static_cast<int>(t), k) = new_index[faces[t][k]];
    return std::make_pair(TriMesh(std::move(V), std::move(F)), total - kept);
  };
  TriMesh mesh;
  int dropped = 0;
  try {
    std::tie(mesh, dropped) = build(soup.V, triangles);
  } catch (const InputError& e) {
    // Faces that are not manifold as they are may be so once a face written
    // twice is written once (manifold_repair.h).
    FaceList faces = triangles;
    const int duplicates = remove_duplicate_faces(faces);
    std::optional<std::pair<TriMesh, int>> repaired;
    if (duplicates > 0) try {
        repaired = build(soup.V, faces);
      } catch (const InputError&) {
      }
    if (!repaired) {
      if (auto closed = welded()) return std::move(*closed);
      fail(e.what());
    }
    std::tie(mesh, dropped) = std::move(*repaired);
    log::warning(source + ": dropped " + std::to_string(duplicates) +
                 " faces on the same three vertices as another (a face written twice, or a two-sided pair)");
  }
  if (dropped > collapsed)
    log::warning(source + ": dropped " + std::to_string(dropped - collapsed) + " unreferenced vertices");
  if (!policy.allow_boundary && !mesh.is_closed()) {
    if (auto closed = welded()) return std::move(*closed);
    const auto repeated = soup.V.rows() - weld_repeated_positions(soup).V.rows();
    fail("surface is not closed: " + std::to_string(mesh.num_boundary_edges()) + " boundary edges in " +
         std::to_string(mesh.boundary_loops().size()) + " loops (this stage needs a closed surface)" +
         (repeated ? "; " + std::to_string(repeated) +
                         " vertices repeat another's position, and welding them does not close it"
                   : ""));
  }
  if (!policy.allow_components && mesh.num_components() > 1)
    fail("mesh has " + std::to_string(mesh.num_components()) +
         " connected components (expected one; ssq-quadrangulate remeshes them one by one)");
  return mesh;
}

}  // namespace ssq::mesh
