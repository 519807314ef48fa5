#include "ssq/param/trace_arcs.h"

#include <algorithm>
#include <map>
#include <unordered_map>

namespace ssq::param {

using mesh::TriMesh;

namespace {

// Shortest chain of mesh edges from a to b (breadth first), at most
// max_hops edges long; empty when b is further.
std::vector<int> shortest_path(const TriMesh& mesh, int a, int b, int max_hops) {
  std::unordered_map<int, int> parent{{a, a}};
  std::vector<int> frontier{a};
  for (int hop = 0; hop < max_hops && !parent.count(b) && !frontier.empty(); ++hop) {
    std::vector<int> next;
    for (int v : frontier)
      for (int h : mesh.outgoing_halfedges(v)) {
        const int w = mesh.head(h);
        if (parent.emplace(w, v).second) next.push_back(w);
      }
    frontier.swap(next);
  }
  if (!parent.count(b)) return {};
  std::vector<int> path;
  for (int v = b; v != a; v = parent.at(v)) path.push_back(v);
  path.push_back(a);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

// Arcs sharing a first vertex u are ordered by how they leave u
// (counter-clockwise around u from the node); the assignment of distinct
// neighbours is order-preserving and moves arcs the least total ring distance.
void separate_at_nodes(const Atlas& atlas, std::vector<std::vector<int>>& paths) {
  const TriMesh& mesh = atlas.mesh();
  for (const auto& node : atlas.complex().nodes) {
    const int n = node.vertex;
    const std::vector<int> ring = mesh.one_ring(n);
    const int m = static_cast<int>(ring.size());
    struct Leaving {
      int arc;
      bool reversed;
      int slot;     // ring index of the first step
      int lateral;  // order among arcs with the same first step
      std::vector<int> path;  // oriented away from n
    };
    std::vector<Leaving> leaving;
    for (int a = 0; a < static_cast<int>(paths.size()); ++a)
      for (bool reversed : {false, true}) {
        std::vector<int> path = paths[a];
        if (reversed) std::reverse(path.begin(), path.end());
        if (path.size() < 3 || path.front() != n || path.back() == n) continue;  // loops keep their ends
        const int slot = static_cast<int>(std::find(ring.begin(), ring.end(), path[1]) - ring.begin());
        const std::vector<int> around = mesh.one_ring(path[1]);
        const int k = static_cast<int>(around.size());
        const int from = static_cast<int>(std::find(around.begin(), around.end(), n) - around.begin());
        const int to = static_cast<int>(std::find(around.begin(), around.end(), path[2]) - around.begin());
        leaving.push_back({a, reversed, slot, (to - from + k) % k, path});
      }
    const int k = static_cast<int>(leaving.size());
    std::vector<int> uses(m, 0);
    for (const auto& e : leaving) ++uses[e.slot];
    if (k > m || std::all_of(uses.begin(), uses.end(), [](int u) { return u <= 1; })) continue;
    std::sort(leaving.begin(), leaving.end(),
              [](const Leaving& x, const Leaving& y) { return std::tie(x.slot, x.lateral) < std::tie(y.slot, y.lateral); });
    // Order-preserving assignment of distinct slots, least total ring distance
    // moved, over every slot for the first arc (dynamic programming).
    constexpr int kInfinity = 1 << 28;
    auto cost = [&](int r, int j) {
      if (j == leaving[r].slot) return 0;
      if (atlas.is_node_vertex(ring[j])) return kInfinity;
      const int d = std::abs(j - leaving[r].slot);
      return std::min(d, m - d);
    };
    int best_total = kInfinity;
    std::vector<int> best_slots;
    for (int s0 = 0; s0 < m; ++s0) {
      // total[r][d]: best cost of arcs 0..r with arc r at offset d from s0.
      std::vector<std::vector<int>> total(k, std::vector<int>(m, kInfinity)), from(k, std::vector<int>(m, -1));
      total[0][0] = cost(0, s0);
      for (int r = 1; r < k; ++r)
        for (int d = r; d < m; ++d) {
          const int here = cost(r, (s0 + d) % m);
          if (here >= kInfinity) continue;
          for (int q = r - 1; q < d; ++q)
            if (total[r - 1][q] < kInfinity && total[r - 1][q] + here < total[r][d])
              total[r][d] = total[r - 1][q] + here, from[r][d] = q;
        }
      int end = -1;
      for (int d = k - 1; d < m; ++d)
        if (total[k - 1][d] < kInfinity && (end < 0 || total[k - 1][d] < total[k - 1][end])) end = d;
      if (end < 0 || total[k - 1][end] >= best_total) continue;
      best_total = total[k - 1][end];
      best_slots.assign(k, 0);
      for (int r = k - 1, d = end; r >= 0; d = from[r][d], --r) best_slots[r] = (s0 + d) % m;
    }
    if (best_slots.empty()) continue;
    for (int r = 0; r < k; ++r) {
      const Leaving& e = leaving[r];
      const int j = best_slots[r];
      if (j == e.slot) continue;
      // n → ring[j], then round the ring towards the old first vertex until a
      // vertex of the old path is adjacent, and on along the old path.
      const int step = ((e.slot - j + m) % m) <= m / 2 ? 1 : m - 1;
      std::vector<int> rerouted{n};
      for (int x = j;; x = (x + step) % m) {
        rerouted.push_back(ring[x]);
        int join = -1;
        for (int q = std::min<int>(static_cast<int>(e.path.size()) - 1, 6); q >= 1 && join < 0; --q)
          if (e.path[q] == ring[x] || mesh.halfedge(ring[x], e.path[q]) >= 0) join = q;
        if (join >= 0) {
          rerouted.insert(rerouted.end(), e.path.begin() + join + (e.path[join] == ring[x] ? 1 : 0), e.path.end());
          break;
        }
      }
      if (e.reversed) std::reverse(rerouted.begin(), rerouted.end());
      paths[e.arc] = rerouted;
    }
  }
}

std::vector<std::vector<int>> trace_arcs(const Atlas& atlas, const ChartLocator& locator) {
  const TriMesh& mesh = atlas.mesh();
  const auto& c = atlas.complex();
  std::vector<std::vector<int>> out(c.arcs.size());
  // The left side of each arc: the patch side running along it.
  std::vector<std::pair<int, int>> left(c.arcs.size(), {-1, -1});
  for (int p = 0; p < atlas.num_patches(); ++p)
    for (int k = 0; k < 4; ++k)
      if (atlas.side(p, k).forward) left[c.patches[p].arcs[k]] = {p, k};
  for (int a = 0; a < static_cast<int>(c.arcs.size()); ++a) {
    const auto [p, k] = left[a];
    const int from = c.nodes[c.arcs[a].nodes[0]].vertex, to = c.nodes[c.arcs[a].nodes[1]].vertex;
    const int samples = std::max(32, 3 * static_cast<int>(c.arcs[a].path.size()));
    std::vector<int> chain{from};
    for (int i = 1; i < samples; ++i) {
      const double s = static_cast<double>(i) / samples;
      const Eigen::Vector2d x = (1 - s) * square_corner(k) + s * square_corner(k + 1);
      const auto hit = locator.locate(p, x);
      if (hit.face < 0) continue;
      int corner;
      hit.barycentric.maxCoeff(&corner);
      const int v = mesh.F()(hit.face, corner);
      if (v != chain.back()) chain.push_back(v);
    }
    chain.push_back(to);
    // Connect consecutive vertices by edges, then cut loops.
    // Samples that jump far (a fold) are skipped; the last step always connects.
    std::vector<int> path{chain.front()};
    for (std::size_t i = 1; i < chain.size(); ++i) {
      if (chain[i] == path.back()) continue;
      const bool last = i + 1 == chain.size();
      const auto piece = shortest_path(mesh, path.back(), chain[i], last ? mesh.num_vertices() : 8);
      if (!piece.empty()) path.insert(path.end(), piece.begin() + 1, piece.end());
    }
    std::vector<int> simple;
    std::map<int, std::size_t> position;
    for (int v : path) {
      auto it = position.find(v);
      if (it != position.end()) {
        for (std::size_t j = it->second + 1; j < simple.size(); ++j) position.erase(simple[j]);
        simple.resize(it->second + 1);
        continue;
      }
      position[v] = simple.size();
      simple.push_back(v);
    }
    if (from == to && simple.size() == 1) simple = path;  // a loop arc keeps its cycle
    out[a] = simple;
  }
  return out;
}

int count_merged_edges(const mesh::TriMesh& mesh, const std::vector<std::vector<int>>& paths) {
  std::vector<int> uses(mesh.num_edges(), 0);
  for (const auto& path : paths) {
    std::vector<int> edges;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const int h = mesh.halfedge(path[i], path[i + 1]);
      if (h >= 0) edges.push_back(mesh.edge(h));
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    for (int e : edges) ++uses[e];
  }
  return static_cast<int>(std::count_if(uses.begin(), uses.end(), [](int u) { return u > 1; }));
}

}  // namespace ssq::param
