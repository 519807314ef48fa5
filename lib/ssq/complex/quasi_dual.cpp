#include "ssq/complex/quasi_dual.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <deque>
#include <limits>
#include <queue>
#include <stdexcept>

#include "ssq/mesh/shortest_path.h"
#include "ssq/util/errors.h"

namespace ssq::complex {
namespace {

// The dual patches are the regions of the surface cut along the diagonals.
// Corners (halfedge h = the corner at tail(h) in face(h)) are joined inside
// their face and across every edge that is on no diagonal; a region holding
// all the corners of one saddle's vertex is that saddle's patch, any other
// region takes the patch most of its vertices got from the flood above. Each
// vertex then goes to the patch covering most of the angle around it, so two
// neighbours on no diagonal always share a patch.
void own_by_regions(const mesh::TriMesh& mesh, const Complex& primal, const std::vector<int>& saddle_patch,
                    Complex& dual) {
  const int nh = mesh.num_halfedges(), nv = mesh.num_vertices();
  std::vector<char> diagonal_edge(mesh.num_edges(), 0);
  std::vector<char> on_diagonal(nv, 0);
  for (const Arc& a : dual.arcs)
    for (std::size_t i = 0; i + 1 < a.path.size(); ++i) {
      on_diagonal[a.path[i]] = on_diagonal[a.path[i + 1]] = 1;
      for (int h : mesh.outgoing_halfedges(a.path[i]))
        if (mesh.head(h) == a.path[i + 1]) diagonal_edge[mesh.edge(h)] = 1;
    }
  std::vector<int> parent(nh);
  for (int h = 0; h < nh; ++h) parent[h] = h;
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto unite = [&](int a, int b) { parent[find(a)] = find(b); };
  for (int h = 0; h < nh; ++h) {
    unite(h, mesh::TriMesh::next(h));
    if (!diagonal_edge[mesh.edge(h)]) unite(h, mesh::TriMesh::next(mesh.twin(h)));
  }
  std::vector<int> region_patch(nh, -1);
  std::vector<char> contested(nh, 0);
  for (std::size_t n = 0; n < primal.nodes.size(); ++n) {
    const int v = primal.nodes[n].vertex;
    if (saddle_patch[n] < 0 || on_diagonal[v]) continue;
    const int r = find(mesh.outgoing(v));
    if (region_patch[r] >= 0 && region_patch[r] != saddle_patch[n]) contested[r] = 1;
    region_patch[r] = saddle_patch[n];
  }
  // Regions without exactly one saddle: majority of the flood labels of their vertices.
  std::map<int, std::map<int, int>> votes;
  for (int h = 0; h < nh; ++h) {
    const int r = find(h);
    if (region_patch[r] >= 0 && !contested[r]) continue;
    const int p = dual.vertex_patch[mesh.tail(h)];
    if (p >= 0) ++votes[r][p];
  }
  for (const auto& [r, tally] : votes) {
    int best = -1, count = 0;
    for (auto [p, c] : tally)
      if (c > count) best = p, count = c;
    region_patch[r] = best;
  }
  std::vector<std::pair<int, double>> share;
  for (int v = 0; v < nv; ++v) {
    if (dual.vertex_patch[v] < 0) continue;  // a node of the dual
    share.clear();
    for (int h : mesh.outgoing_halfedges(v)) {
      const int p = region_patch[find(h)];
      if (p < 0) continue;
      const double angle = mesh.corner_angle(h);
      auto it = std::find_if(share.begin(), share.end(), [&](const auto& x) { return x.first == p; });
      if (it == share.end()) share.push_back({p, angle});
      else it->second += angle;
    }
    if (share.empty()) continue;  // keep the flood label
    auto best = share.begin();
    for (auto it = share.begin(); it != share.end(); ++it)
      if (it->second > best->second || (it->second == best->second && it->first < best->first)) best = it;
    dual.vertex_patch[v] = best->first;
  }
}

}  // namespace

Complex quasi_dual_complex(const mesh::TriMesh& mesh, const Complex& primal) {
  if (primal.kind != ComplexKind::Primal) throw InputError("the quasi-dual is made from a primal complex");
  validate_complex(mesh, primal, "primal complex");
  const int nv = mesh.num_vertices();
  const int np = static_cast<int>(primal.patches.size());

  Complex dual;
  dual.kind = ComplexKind::Dual;
  dual.mesh_fingerprint = primal.mesh_fingerprint;
  dual.mesh_vertices = primal.mesh_vertices;
  dual.source = primal.source;
  dual.simplification = primal.simplification;
  std::vector<int> dual_node(primal.nodes.size(), -1);
  std::vector<int> saddle_patch(primal.nodes.size(), -1);
  int saddles = 0;
  for (std::size_t n = 0; n < primal.nodes.size(); ++n) {
    if (primal.nodes[n].type == NodeType::Saddle) {
      saddle_patch[n] = saddles++;
      continue;
    }
    dual_node[n] = static_cast<int>(dual.nodes.size());
    dual.nodes.push_back(primal.nodes[n]);
  }

  // Patches around each saddle, counter-clockwise: corner k of a primal patch
  // spans from its leaving arc arcs[k] to its arriving arc arcs[k-1]; the next
  // patch counter-clockwise leaves along that arriving arc.
  std::vector<Patch> rotated(np);
  for (int p = 0; p < np; ++p) rotated[p] = starting_at_min(primal, primal.patches[p]);
  struct Corner {
    int patch, leaving, arriving;
  };
  std::vector<std::vector<Corner>> corners(primal.nodes.size());
  for (int p = 0; p < np; ++p)
    for (int k : {1, 3}) corners[rotated[p].nodes[k]].push_back({p, rotated[p].arcs[k], rotated[p].arcs[k - 1]});
  dual.patches.assign(saddles, Patch{});
  for (std::size_t s = 0; s < primal.nodes.size(); ++s) {
    if (saddle_patch[s] < 0) continue;
    const auto& list = corners[s];
    if (list.size() != 4) throw InputError("primal complex: saddle " + std::to_string(s) + " is not a simple saddle");
    Patch& q = dual.patches[saddle_patch[s]];
    int at = 0;
    for (int i = 0; i < 4; ++i) {
      const Corner& corner = list[at];
      const Arc& leaving = primal.arcs[corner.leaving];
      const int extremum = leaving.nodes[0] == static_cast<int>(s) ? leaving.nodes[1] : leaving.nodes[0];
      q.nodes[i] = dual_node[extremum];
      q.arcs[i] = corner.patch;  // the diagonal of that primal patch
      at = static_cast<int>(std::find_if(list.begin(), list.end(), [&](const Corner& c) { return c.leaving == corner.arriving; }) -
                            list.begin());
      if (at == 4) throw InputError("primal complex: the patches around saddle " + std::to_string(s) + " do not close up");
    }
  }

  // Diagonals and the split of every primal patch between its two saddles.
  std::vector<std::vector<int>> owned(np);
  for (int v = 0; v < nv; ++v)
    if (primal.vertex_patch[v] >= 0) owned[primal.vertex_patch[v]].push_back(v);
  mesh::ShortestPaths paths(mesh);
  std::vector<int> label(nv, -1);
  std::vector<char> allowed(nv, 0), on_diagonal(nv, 0);
  dual.arcs.resize(np);
  dual.vertex_patch.assign(nv, -1);
  for (int p = 0; p < np; ++p) {
    const Patch& r = rotated[p];
    const int from = primal.nodes[r.nodes[0]].vertex, to = primal.nodes[r.nodes[2]].vertex;
    for (int v : owned[p]) allowed[v] = 1;
    allowed[from] = allowed[to] = 1;
    std::vector<int> path = paths.find({from}, to, allowed);
    if (path.empty()) {
      for (int a : r.arcs)
        for (int v : primal.arcs[a].path) allowed[v] = 1;
      path = paths.find({from}, to, allowed);
      for (int a : r.arcs)
        for (int v : primal.arcs[a].path) allowed[v] = 0;
      for (int v : owned[p]) allowed[v] = 1;
      allowed[from] = allowed[to] = 1;
    }
    if (path.empty()) throw std::logic_error("no diagonal in primal patch " + std::to_string(p));
    dual.arcs[p].nodes = {dual_node[r.nodes[0]], dual_node[r.nodes[2]]};
    dual.arcs[p].path = path;

    // Flood the owned vertices from the two saddle sides, blocked by the diagonal.
    const int side[2] = {saddle_patch[r.nodes[1]], saddle_patch[r.nodes[3]]};
    for (int v : path) on_diagonal[v] = 1;
    std::deque<int> queue;
    for (int k = 0; k < 2; ++k)
      for (int a : {r.arcs[2 * k], r.arcs[2 * k + 1]}) {
        const auto& arc_path = primal.arcs[a].path;
        for (std::size_t i = 0; i < arc_path.size(); ++i) {
          const int v = arc_path[i];
          if (v == from || v == to) continue;
          auto seed = [&](int u) {
            if (allowed[u] && !on_diagonal[u] && u != from && u != to && label[u] < 0) {
              label[u] = side[k];
              queue.push_back(u);
            }
          };
          seed(v);
          for (int h : mesh.outgoing_halfedges(v)) seed(mesh.head(h));
        }
      }
    while (!queue.empty()) {
      const int v = queue.front();
      queue.pop_front();
      for (int h : mesh.outgoing_halfedges(v)) {
        const int u = mesh.head(h);
        if (allowed[u] && !on_diagonal[u] && u != from && u != to && label[u] < 0) {
          label[u] = label[v];
          queue.push_back(u);
        }
      }
    }
    for (int v : owned[p]) dual.vertex_patch[v] = label[v] >= 0 ? label[v] : side[0];
    for (int v : owned[p]) label[v] = -1;
    for (int v : path) on_diagonal[v] = 0;
    for (int v : owned[p]) allowed[v] = 0;
    allowed[from] = allowed[to] = 0;
  }
  for (std::size_t n = 0; n < primal.nodes.size(); ++n) {
    const int v = primal.nodes[n].vertex;
    if (primal.nodes[n].type == NodeType::Saddle && dual.vertex_patch[v] < 0) dual.vertex_patch[v] = saddle_patch[n];
  }
  for (std::size_t n = 0; n < primal.nodes.size(); ++n)
    if (primal.nodes[n].type != NodeType::Saddle) dual.vertex_patch[primal.nodes[n].vertex] = -1;
  own_by_regions(mesh, primal, saddle_patch, dual);
  try {
    validate_complex(mesh, dual, "quasi-dual complex");
  } catch (const InputError& e) {
    throw std::logic_error(std::string("internal error: ") + e.what());
  }
  return dual;
}

}  // namespace ssq::complex
