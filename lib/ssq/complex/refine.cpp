#include "ssq/complex/refine.h"

#include <algorithm>
#include <cstdlib>
#include <limits>

#include "ssq/mesh/shortest_path.h"

namespace ssq::complex {
namespace {

using mesh::TriMesh;

// One-ring neighbours of v strictly counter-clockwise after `from` and before
// `to`: walking in from `from` and out to `to`, the vertices on the right.
std::vector<int> ring_between(const TriMesh& mesh, int v, int from, int to) {
  const std::vector<int> ring = mesh.one_ring(v);
  const int n = static_cast<int>(ring.size());
  const auto at = std::find(ring.begin(), ring.end(), from);
  if (at == ring.end() || from == to) return {};
  std::vector<int> out;
  for (int i = 1; i < n; ++i) {
    const int u = ring[(at - ring.begin() + i) % n];
    if (u == to) return out;
    out.push_back(u);
  }
  return {};
}

// The patch of every face: the faces beside an edge that carries a single
// arc are its left and right patches; the labels flood across arc-free
// edges. Faces reached only across merged edges (degenerate spots) keep -1.
std::vector<int> face_patches(const TriMesh& mesh, const Complex& c, const std::vector<int>& arcs_on_edge) {
  std::vector<int> label(mesh.num_faces(), -1), queue;
  const auto sides = arc_patches(c);
  for (std::size_t a = 0; a < c.arcs.size(); ++a) {
    const auto& path = c.arcs[a].path;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const int h = mesh.halfedge(path[i], path[i + 1]);
      if (arcs_on_edge[mesh.edge(h)] != 1) continue;
      for (const auto& [f, p] : {std::pair{TriMesh::face(h), sides[a][0]}, std::pair{TriMesh::face(mesh.twin(h)), sides[a][1]}})
        if (label[f] < 0) label[f] = p, queue.push_back(f);
    }
  }
  for (std::size_t i = 0; i < queue.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const int h = 3 * queue[i] + k;
      const int g = TriMesh::face(mesh.twin(h));
      if (arcs_on_edge[mesh.edge(h)] == 0 && label[g] < 0) label[g] = label[queue[i]], queue.push_back(g);
    }
  return label;
}

// An arc between nodes a and b whose path runs from a's vertex to b's, stored
// in the direction the complex's kind prescribes (primal: saddle → extremum,
// dual: min → max).
Arc make_arc(const Complex& c, int a, int b, std::vector<int> path) {
  const NodeType first = c.kind == ComplexKind::Primal ? NodeType::Saddle : NodeType::Min;
  if (c.nodes[a].type != first) {
    std::swap(a, b);
    std::reverse(path.begin(), path.end());
  }
  return Arc{{{a, b}}, std::move(path)};
}

Patch make_patch(const Complex& c, std::array<int, 4> nodes, std::array<int, 4> arcs) {
  const Patch p{nodes, arcs};
  return c.kind == ComplexKind::Primal ? starting_at_min(c, p) : p;  // primal patches start at their minimum
}

}  // namespace

std::vector<MergedStretch> merged_stretches(const Complex& c, const std::vector<std::vector<int>>& paths) {
  // The paths at each node, oriented away from it.
  std::vector<std::vector<std::vector<int>>> leaving(c.nodes.size());
  for (std::size_t a = 0; a < c.arcs.size(); ++a) {
    const auto& path = paths[a];
    if (path.size() < 2) continue;
    leaving[c.arcs[a].nodes[0]].push_back(path);
    leaving[c.arcs[a].nodes[1]].push_back(std::vector<int>(path.rbegin(), path.rend()));
  }
  std::vector<MergedStretch> out;
  for (std::size_t node = 0; node < c.nodes.size(); ++node) {
    const auto& from = leaving[node];
    std::vector<std::vector<int>> shared;
    for (std::size_t i = 0; i < from.size(); ++i)
      for (std::size_t j = i + 1; j < from.size(); ++j) {
        std::size_t m = 1;
        while (m < from[i].size() && m < from[j].size() && from[i][m] == from[j][m]) ++m;
        if (m > 1) shared.emplace_back(from[i].begin(), from[i].begin() + m);
      }
    std::sort(shared.begin(), shared.end(),
              [](const auto& a, const auto& b) { return a.size() != b.size() ? a.size() > b.size() : a < b; });
    shared.erase(std::unique(shared.begin(), shared.end()), shared.end());
    for (auto& path : shared) out.push_back({static_cast<int>(node), std::move(path)});
  }
  return out;
}

std::optional<Complex> split_at_branch(const TriMesh& mesh, const Complex& c, const MergedStretch& stretch) {
  const int x = stretch.node;
  const std::vector<int>& along = stretch.path;
  const int m = static_cast<int>(along.size()) - 1;
  if (x < 0 || x >= static_cast<int>(c.nodes.size()) || m < 2 || along[0] != c.nodes[x].vertex) return std::nullopt;
  const int branch = along[m];

  // The arcs leaving X counter-clockwise, each path oriented away from X.
  const std::vector<Corner> corners = corners_around_nodes(c)[x];
  const int k = static_cast<int>(corners.size());
  std::vector<int> leaving(k);
  std::vector<std::vector<int>> away(k);
  std::vector<char> bundled(k, 0);
  for (int i = 0; i < k; ++i) {
    leaving[i] = c.patches[corners[i].patch].arcs[corners[i].k];
    const Arc& arc = c.arcs[leaving[i]];
    if (arc.nodes[0] == arc.nodes[1]) return std::nullopt;
    away[i] = arc.path;
    if (arc.nodes[1] == x) std::reverse(away[i].begin(), away[i].end());
    bundled[i] = static_cast<int>(away[i].size()) > m + 1 && std::equal(along.begin(), along.end(), away[i].begin());
    for (int j = 0; j < i; ++j)
      if (corners[j].patch == corners[i].patch) return std::nullopt;
  }
  const int r = static_cast<int>(std::count(bundled.begin(), bundled.end(), 1));
  if (r < 2 || r > k - 2) return std::nullopt;
  int first = 0;
  while (!(bundled[first] && !bundled[(first + k - 1) % k])) ++first;
  for (int i = 0; i < r; ++i)
    if (!bundled[(first + i) % k]) return std::nullopt;
  const auto around = [&](int i) { return ((first + i) % k + k) % k; };  // i-th arc of the bundle

  // The stretch must be free of nodes and, where new nodes go, of other arcs.
  const int nv = mesh.num_vertices();
  std::vector<int> arcs_through(nv, 0), arcs_on_edge(mesh.num_edges(), 0);
  for (const Arc& arc : c.arcs) {
    for (int v : arc.path) ++arcs_through[v];
    for (std::size_t i = 0; i + 1 < arc.path.size(); ++i) ++arcs_on_edge[mesh.edge(mesh.halfedge(arc.path[i], arc.path[i + 1]))];
  }
  std::vector<char> blocked(nv, 0);  // node vertices and the stretch: no new arc passes there
  for (const Node& node : c.nodes) blocked[node.vertex] = 1;
  for (int j = 1; j <= m; ++j)
    if (blocked[along[j]]) return std::nullopt;
  for (int v : along) blocked[v] = 1;
  for (int i = 0; i < r; ++i) {
    const auto& path = away[around(i)];
    if (std::count(path.begin(), path.end(), branch) != 1) return std::nullopt;
  }
  if (arcs_through[branch] != r) return std::nullopt;

  const Corner right = corners[around(-1)], left = corners[around(r - 1)];  // patches P and Q
  const Patch& P = c.patches[right.patch];
  const Patch& Q = c.patches[left.patch];
  const std::vector<int> face_patch = face_patches(mesh, c, arcs_on_edge);
  mesh::ShortestPaths paths(mesh);
  // A new arc from `start` into the sector between `in` and `out` (on the
  // right walking in → start → out), which lies in `patch`, to the vertex of
  // node `target`: along edges beside a face of that patch, avoiding nodes
  // and the stretch, and along existing arcs (merging with the patch's
  // sides) only at three times the cost.
  const auto route = [&](int start, int in, int out, int target, int patch) -> std::vector<int> {
    const int to = c.nodes[target].vertex;
    std::vector<int> sources;
    for (int v : ring_between(mesh, start, in, out))
      if (!blocked[v]) sources.push_back(v);
    if (sources.empty()) return {};
    std::vector<int> path = paths.find(sources, to, [&](int h) {
      const int w = mesh.head(h);
      if ((blocked[w] && w != to) ||
          (face_patch[TriMesh::face(h)] != patch && face_patch[TriMesh::face(mesh.twin(h))] != patch))
        return std::numeric_limits<double>::infinity();
      return (mesh.position(w) - mesh.position(mesh.tail(h))).norm() * (arcs_on_edge[mesh.edge(h)] > 0 ? 3 : 1);
    });
    if (!path.empty()) path.insert(path.begin(), start);
    return path;
  };

  Complex out = c;
  const int e = static_cast<int>(out.nodes.size());
  out.nodes.push_back({branch, c.nodes[x].type, 1});
  for (int i = 0; i < r; ++i) {
    Arc& arc = out.arcs[leaving[around(i)]];
    std::vector<int> path(away[around(i)].begin() + m, away[around(i)].end());
    if (arc.nodes[0] == x) {
      arc.nodes[0] = e;
    } else {
      arc.nodes[1] = e;
      std::reverse(path.begin(), path.end());
    }
    arc.path = std::move(path);
  }
  for (int i = 0; i + 1 < r; ++i) {
    const Corner& corner = corners[around(i)];
    out.patches[corner.patch].nodes[corner.k] = e;
  }
  // P = [X, ·, ·, ·] from its corner at X, Q likewise.
  std::array<int, 4> pn, pa, qn, qa;
  for (int i = 0; i < 4; ++i) {
    pn[i] = P.nodes[(right.k + i) % 4];
    pa[i] = P.arcs[(right.k + i) % 4];
    qn[i] = Q.nodes[(left.k + i) % 4];
    qa[i] = Q.arcs[(left.k + i) % 4];
  }
  const int new_arc = static_cast<int>(out.arcs.size());
  std::vector<int> new_vertices{branch};

  if (c.kind == ComplexKind::Primal) {
    // The saddle on the stretch, as central as the other arcs and the routes allow.
    std::vector<int> spots;
    for (int t = 1; t < m; ++t)
      if (arcs_through[along[t]] == r) spots.push_back(t);
    std::stable_sort(spots.begin(), spots.end(),
                     [&](int a, int b) { return std::abs(2 * a - m) < std::abs(2 * b - m); });
    // P = [X, s0, mP, s1], Q = [X, sr, mQ, sr+1]; the new arcs run to mP and mQ.
    int j = -1;
    std::vector<int> to_p, to_q;
    for (int t : spots) {
      to_p = route(along[t], along[t - 1], along[t + 1], pn[2], right.patch);
      to_q = to_p.empty() ? to_p : route(along[t], along[t + 1], along[t - 1], qn[2], left.patch);
      if (!to_q.empty()) {
        j = t;
        break;
      }
    }
    if (j < 0) return std::nullopt;
    const int s = along[j];
    const int saddle = e + 1;
    out.nodes.push_back({s, NodeType::Saddle, 1});
    new_vertices.push_back(s);
    const int to_x = new_arc, to_e = new_arc + 1, sp = new_arc + 2, sq = new_arc + 3;
    out.arcs.push_back(make_arc(out, saddle, x, std::vector<int>(along.rend() - j - 1, along.rend())));
    out.arcs.push_back(make_arc(out, saddle, e, std::vector<int>(along.begin() + j, along.end())));
    out.arcs.push_back(make_arc(out, saddle, pn[2], to_p));
    out.arcs.push_back(make_arc(out, saddle, qn[2], to_q));
    out.patches[right.patch] = make_patch(out, {x, pn[1], pn[2], saddle}, {pa[0], pa[1], sp, to_x});
    out.patches[left.patch] = make_patch(out, {x, saddle, qn[2], qn[3]}, {to_x, sq, qa[2], qa[3]});
    out.patches.push_back(make_patch(out, {e, saddle, pn[2], pn[3]}, {to_e, sp, pa[2], pa[3]}));
    out.patches.push_back(make_patch(out, {saddle, e, qn[1], qn[2]}, {to_e, qa[0], qa[1], sq}));
  } else {
    // P = [X, y0, zP, y1], Q = [X, yr, zQ, yr+1]. Either E joins y0 through P
    // and X joins yr through Q, or, mirrored, E joins yr+1 through Q and X
    // joins y1 through P; whichever has room (where another arc leaves X
    // along the stretch, the patch beside it has no angle at X).
    const int after_first = away[around(0)][m + 1], after_last = away[around(r - 1)][m + 1];
    const int before = away[around(-1)][1], next = away[around(r)][1];
    const int ey = new_arc, xy = new_arc + 1;
    std::vector<int> from_e, from_x;
    if (next != along[1]) {
      from_e = route(branch, along[m - 1], after_first, pn[1], right.patch);
      if (!from_e.empty()) from_x = route(along[0], along[1], next, qn[1], left.patch);
    }
    if (!from_x.empty()) {
      out.arcs.push_back(make_arc(out, e, pn[1], from_e));
      out.arcs.push_back(make_arc(out, x, qn[1], from_x));
      out.patches[right.patch] = make_patch(out, {e, pn[1], pn[2], pn[3]}, {ey, pa[1], pa[2], pa[3]});
      out.patches[left.patch] = make_patch(out, {x, qn[1], qn[2], qn[3]}, {xy, qa[1], qa[2], qa[3]});
      out.patches.push_back(make_patch(out, {x, pn[1], e, qn[1]}, {pa[0], ey, qa[0], xy}));
    } else {
      if (before == along[1]) return std::nullopt;
      from_e = route(branch, after_last, along[m - 1], qn[3], left.patch);
      if (!from_e.empty()) from_x = route(along[0], before, along[1], pn[3], right.patch);
      if (from_x.empty()) return std::nullopt;
      out.arcs.push_back(make_arc(out, e, qn[3], from_e));
      out.arcs.push_back(make_arc(out, x, pn[3], from_x));
      out.patches[right.patch] = make_patch(out, {x, pn[1], pn[2], pn[3]}, {pa[0], pa[1], pa[2], xy});
      out.patches[left.patch] = make_patch(out, {e, qn[1], qn[2], qn[3]}, {qa[0], qa[1], qa[2], ey});
      out.patches.push_back(make_patch(out, {x, pn[3], e, qn[3]}, {xy, pa[3], ey, qa[3]}));
    }
  }
  for (int v : new_vertices) out.vertex_patch[v] = -1;
  return out;
}

}  // namespace ssq::complex
