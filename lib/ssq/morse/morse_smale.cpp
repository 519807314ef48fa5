#include "ssq/morse/morse_smale.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>

#include "ssq/mesh/fingerprint.h"
#include "ssq/morse/discrete_gradient.h"
#include "ssq/util/errors.h"
#include "ssq/util/log.h"

namespace ssq::morse {
namespace {

using complex::Complex;
using complex::NodeType;

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// ---------------------------------------------------------------------------
// Combinatorial simplification (§4.2) on the graph of saddles and extrema.

struct CriticalCells {
  std::vector<int> saddle_edge;
  std::vector<double> saddle_value;
  std::vector<std::array<int, 2>> down, up;  // extremum ids (mins first, then maxima)
  std::vector<int> extremum_cell;            // vertex of a min, face of a max
  std::vector<char> extremum_is_max;
  std::vector<double> extremum_value;
};

double face_value(const mesh::TriMesh& mesh, const std::vector<double>& f, int face) {
  return std::max({f[mesh.F()(face, 0)], f[mesh.F()(face, 1)], f[mesh.F()(face, 2)]});
}

CriticalCells critical_cells(const DiscreteGradient& g) {
  const mesh::TriMesh& mesh = g.mesh();
  const std::vector<double>& f = g.values();
  CriticalCells c;
  std::vector<int> min_id(mesh.num_vertices(), -1), max_id(mesh.num_faces(), -1);
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (g.is_critical_vertex(v)) {
      min_id[v] = static_cast<int>(c.extremum_cell.size());
      c.extremum_cell.push_back(v);
      c.extremum_is_max.push_back(0);
      c.extremum_value.push_back(f[v]);
    }
  for (int t = 0; t < mesh.num_faces(); ++t)
    if (g.is_critical_face(t)) {
      max_id[t] = static_cast<int>(c.extremum_cell.size());
      c.extremum_cell.push_back(t);
      c.extremum_is_max.push_back(1);
      c.extremum_value.push_back(face_value(mesh, f, t));
    }
  // Roots of every vertex / face, memoised along each path.
  std::vector<int> vertex_root(mesh.num_vertices(), -1), face_root(mesh.num_faces(), -1);
  std::vector<int> trail;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    int x = v;
    trail.clear();
    while (vertex_root[x] < 0 && !g.is_critical_vertex(x)) {
      trail.push_back(x);
      x = g.descend(x);
    }
    const int root = vertex_root[x] >= 0 ? vertex_root[x] : min_id[x];
    vertex_root[x] = root;
    for (int y : trail) vertex_root[y] = root;
  }
  for (int t = 0; t < mesh.num_faces(); ++t) {
    int x = t;
    trail.clear();
    while (face_root[x] < 0 && !g.is_critical_face(x)) {
      trail.push_back(x);
      x = g.ascend(x);
    }
    const int root = face_root[x] >= 0 ? face_root[x] : max_id[x];
    face_root[x] = root;
    for (int y : trail) face_root[y] = root;
  }
  for (int e = 0; e < mesh.num_edges(); ++e) {
    if (!g.is_critical_edge(e)) continue;
    const int h = mesh.edge_halfedge(e);
    c.saddle_edge.push_back(e);
    c.saddle_value.push_back(std::max(f[mesh.tail(h)], f[mesh.head(h)]));
    c.down.push_back({vertex_root[mesh.tail(h)], vertex_root[mesh.head(h)]});
    c.up.push_back({face_root[mesh::TriMesh::face(h)], face_root[mesh::TriMesh::face(mesh.twin(h))]});
  }
  return c;
}

struct Cancellation {
  int saddle, extremum;
  double persistence;
  int low_valence_after;  // extrema of valence ≤ 2 once this cancellation is done
};

// Greedy cancellation on the combinatorial complex: saddles with their two
// descending and two ascending endpoints, extrema merged by union-find.
class Simplifier {
 public:
  explicit Simplifier(const CriticalCells& c)
      : c_(c),
        parent_(c.extremum_cell.size()),
        valence_(c.extremum_cell.size(), 0),
        saddle_alive_(c.saddle_edge.size(), 1),
        extremum_alive_(c.extremum_cell.size(), 1),
        incident_(c.extremum_cell.size()) {
    std::iota(parent_.begin(), parent_.end(), 0);
    for (int s = 0; s < static_cast<int>(c.saddle_edge.size()); ++s)
      for (const auto* ends : {&c.down[s], &c.up[s]})
        for (int x : *ends) {
          ++valence_[x];
          incident_[x].push_back(s);
          push(s, x);
        }
    alive_saddles_ = static_cast<int>(c.saddle_edge.size());
    for (int v : valence_) low_ += v <= 2;
    low_initial_ = low_;
  }

  int low_valence_initial() const { return low_initial_; }

  // Cancels in order of increasing persistence while it is ≤ limit (absolute), at most max_steps times.
  std::vector<Cancellation> run(double limit, std::size_t max_steps) {
    std::vector<Cancellation> steps;
    while (!queue_.empty() && steps.size() < max_steps) {
      const auto [persistence, s, x] = queue_.top();
      if (persistence > limit) break;
      queue_.pop();
      if (cancellable(s, x)) steps.push_back(cancel(s, x, persistence));
    }
    return steps;
  }

  // An extremum of valence 1 hangs off a single saddle whose other arc of the
  // same kind goes elsewhere, so the pair can always be cancelled; such nodes
  // would make patches with a slit, so they are cancelled whatever their
  // persistence (keeping at least one saddle).
  std::vector<Cancellation> cancel_valence_one() {
    std::vector<Cancellation> steps;
    std::vector<int> work;
    for (int x = 0; x < static_cast<int>(valence_.size()); ++x) work.push_back(x);
    while (!work.empty() && alive_saddles_ > 1) {
      const int x = work.back();
      work.pop_back();
      if (!extremum_alive_[x] || valence_[x] != 1) continue;
      for (int s : incident_[x])
        if (saddle_alive_[s] && cancellable(s, x)) {
          const auto& other = c_.extremum_is_max[x] ? c_.down[s] : c_.up[s];
          steps.push_back(cancel(s, x, std::abs(c_.saddle_value[s] - c_.extremum_value[x])));
          for (int z : other) work.push_back(find_root(parent_, z));
          work.push_back(find_root(parent_, x));
          break;
        }
    }
    return steps;
  }

  // Extrema of valence 2 that anti-cancellation could not raise: two patches
  // sharing two sides, which no grid can sample without a straight or
  // inverted corner at the node. Each is cancelled with one of its saddles,
  // whatever the persistence (its two patches become one): the saddle that
  // leaves fewest other extrema below valence 3, then of lower persistence.
  // One left at 2 is for the next round to raise or cancel; one left at 1
  // (a valence-2 pair facing across both saddles: a small bump) is for
  // cancel_valence_one.
  std::vector<Cancellation> cancel_valence_two(const std::vector<int>& targets) {
    std::vector<Cancellation> steps;
    for (int x : targets) {
      if (alive_saddles_ <= 1 || !extremum_alive_[x] || valence_[x] != 2) continue;
      int best = -1;
      std::pair<int, double> best_key{3, 0};  // (extrema left below valence 3, persistence)
      for (int s : incident_[x]) {
        if (!cancellable(s, x)) continue;
        const auto& other = c_.extremum_is_max[x] ? c_.down[s] : c_.up[s];
        const int r0 = find_root(parent_, other[0]), r1 = find_root(parent_, other[1]);
        const int left_low = r0 == r1 ? valence_[r0] - 2 < 3 : (valence_[r0] - 1 < 3) + (valence_[r1] - 1 < 3);
        const std::pair<int, double> key{left_low, std::abs(c_.saddle_value[s] - c_.extremum_value[x])};
        if (key < best_key) best = s, best_key = key;
      }
      if (best >= 0) steps.push_back(cancel(best, x, best_key.second));
    }
    return steps;
  }

 private:
  void push(int s, int x) { queue_.push({std::abs(c_.saddle_value[s] - c_.extremum_value[x]), s, x}); }

  // Alive, joined, and by exactly one arc.
  bool cancellable(int s, int x) {
    if (!saddle_alive_[s] || !extremum_alive_[x]) return false;
    const auto& same = c_.extremum_is_max[x] ? c_.up[s] : c_.down[s];
    const int a = find_root(parent_, same[0]), b = find_root(parent_, same[1]);
    return (a == x || b == x) && a != b;
  }

  void set_valence(int x, int value) {
    low_ += (value <= 2) - (valence_[x] <= 2);
    valence_[x] = value;
  }

  Cancellation cancel(int s, int x, double persistence) {
    const auto& same = c_.extremum_is_max[x] ? c_.up[s] : c_.down[s];
    const auto& other = c_.extremum_is_max[x] ? c_.down[s] : c_.up[s];
    const int a = find_root(parent_, same[0]), b = find_root(parent_, same[1]);
    const int y = a == x ? b : a;
    // x's other arcs move to y, the arc s–y disappears, and so do s's other two arcs.
    set_valence(y, valence_[y] + valence_[x] - 2);
    set_valence(x, 3);  // dead: no longer counted
    for (int z : other) {
      const int r = find_root(parent_, z);
      set_valence(r, valence_[r] - 1);
    }
    saddle_alive_[s] = 0;
    extremum_alive_[x] = 0;
    --alive_saddles_;
    parent_[x] = y;
    for (int t : incident_[x])
      if (saddle_alive_[t]) {
        push(t, y);
        incident_[y].push_back(t);
      }
    std::vector<int>().swap(incident_[x]);
    return {s, x, persistence, low_};
  }

  using Entry = std::tuple<double, int, int>;  // persistence, saddle, extremum
  const CriticalCells& c_;
  std::vector<int> parent_, valence_;
  std::vector<char> saddle_alive_, extremum_alive_;
  std::vector<std::vector<int>> incident_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue_;
  int low_ = 0, low_initial_ = 0, alive_saddles_ = 0;
};

// ---------------------------------------------------------------------------
// From a discrete gradient to the complex: nodes, arcs, patches, ownership.

struct Tracer {
  const DiscreteGradient& g;
  const mesh::TriMesh& mesh;
  const std::vector<double>& f;
  std::vector<int> node_of_vertex;  // extremum node at a min vertex
  std::vector<int> node_of_face;    // extremum node at a max triangle
  std::vector<int> saddle_of_edge;  // saddle index of a critical edge
  std::vector<int> saddle_node;     // node index of saddle i
  std::vector<int> saddle_halfedge;
  std::vector<char> descending_edge, ascending_edge;  // edges covered by separatrices
  std::vector<std::vector<int>> arc_faces;           // the triangle strip of each ascending arc
  std::vector<char> node_vertex;                     // vertices hosting a node
  std::vector<int> max_vertex_of_face;               // vertex of the maximum at a max triangle
  std::vector<std::array<int, 4>> patch_darts;       // of the last build: the darts round each patch

  explicit Tracer(const DiscreteGradient& gradient) : g(gradient), mesh(gradient.mesh()), f(gradient.values()) {}

  int highest_vertex(int face) const {
    int best = mesh.F()(face, 0);
    for (int k = 1; k < 3; ++k)
      if (lower(f, best, mesh.F()(face, k))) best = mesh.F()(face, k);
    return best;
  }

  Complex build() {
    Complex c;
    const int nv = mesh.num_vertices();
    node_of_vertex.assign(nv, -1);
    node_of_face.assign(mesh.num_faces(), -1);
    saddle_of_edge.assign(mesh.num_edges(), -1);
    std::vector<int> extremum_at_vertex(nv, -1);
    for (int v = 0; v < nv; ++v)
      if (g.is_critical_vertex(v)) {
        node_of_vertex[v] = static_cast<int>(c.nodes.size());
        extremum_at_vertex[v] = node_of_vertex[v];
        c.nodes.push_back({v, NodeType::Min, 1});
      }
    // A maximum sits at the highest vertex of its triangle that no descending
    // separatrix passes through (an arc touches nodes only at its ends), else
    // at its highest vertex free of other extrema.
    // passed_through[v]: saddles whose descending paths pass through v after their start.
    std::vector<char> on_descending(nv, 0);
    std::vector<int> passed_through(nv, 0), stamp(nv, -1);
    for (int e = 0; e < mesh.num_edges(); ++e) {
      if (!g.is_critical_edge(e)) continue;
      const int h = mesh.edge_halfedge(e);
      for (int x : {mesh.tail(h), mesh.head(h)}) {
        on_descending[x] = 1;
        while (g.vertex_edge(x) >= 0) {
          x = g.descend(x);
          on_descending[x] = 1;
          if (stamp[x] != e) stamp[x] = e, ++passed_through[x];
        }
      }
    }
    max_vertex_of_face.assign(mesh.num_faces(), -1);
    for (int t = 0; t < mesh.num_faces(); ++t)
      if (g.is_critical_face(t)) {
        std::array<int, 3> corners = {mesh.F()(t, 0), mesh.F()(t, 1), mesh.F()(t, 2)};
        std::sort(corners.begin(), corners.end(), [&](int a, int b) { return lower(f, b, a); });
        int v = -1;
        for (int pass = 0; pass < 2 && v < 0; ++pass)
          for (int x : corners)
            if (v < 0 && extremum_at_vertex[x] < 0 && (pass == 1 || !on_descending[x])) v = x;
        if (v < 0) throw std::logic_error("two extrema at vertex " + std::to_string(corners[0]));
        max_vertex_of_face[t] = v;
        node_of_face[t] = static_cast<int>(c.nodes.size());
        extremum_at_vertex[v] = node_of_face[t];
        c.nodes.push_back({v, NodeType::Max, 1});
      }
    for (int e = 0; e < mesh.num_edges(); ++e) {
      if (!g.is_critical_edge(e)) continue;
      const int h = mesh.edge_halfedge(e);
      // The saddle sits at the higher end of its edge, else at the lower end,
      // else (both ends are extrema, after heavy cancellation) at a vertex
      // opposite the edge, from which its arcs step onto the edge; first
      // choice among them: one that no other saddle's descending path passes
      // through (an arc touches nodes only at its ends).
      int a = mesh.tail(h), b = mesh.head(h);
      if (lower(f, a, b)) std::swap(a, b);
      int place = -1;
      for (int pass = 0; pass < 2 && place < 0; ++pass)
        for (int candidate : {a, b, mesh.opposite(h), mesh.opposite(mesh.twin(h))})
          if (place < 0 && extremum_at_vertex[candidate] < 0 && (pass == 1 || passed_through[candidate] == 0))
            place = candidate;
      // All four taken (ties and cancellations on a coarse mesh): the nearest
      // vertex free of extrema, reached from the edge by a connecting path.
      if (place < 0) place = nearest_free_vertex(a, b, extremum_at_vertex);
      a = place;
      saddle_of_edge[e] = static_cast<int>(saddle_node.size());
      saddle_node.push_back(static_cast<int>(c.nodes.size()));
      saddle_halfedge.push_back(h);
      c.nodes.push_back({a, NodeType::Saddle, 1});
    }
    const int ns = static_cast<int>(saddle_node.size());
    node_vertex.assign(nv, 0);
    for (const auto& node : c.nodes) node_vertex[node.vertex] = 1;

    // Arcs 4i+k around saddle i, counter-clockwise: 0 descends through head(h),
    // 1 ascends into face(h), 2 descends through tail(h), 3 ascends into face(twin h).
    descending_edge.assign(mesh.num_edges(), 0);
    ascending_edge.assign(mesh.num_edges(), 0);
    c.arcs.resize(4 * ns);
    arc_faces.assign(4 * ns, {});
    for (int i = 0; i < ns; ++i) {
      const int h = saddle_halfedge[i];
      const int w = c.nodes[saddle_node[i]].vertex;
      descending_edge[mesh.edge(h)] = ascending_edge[mesh.edge(h)] = 1;
      c.arcs[4 * i + 0] = descending_arc(i, w, mesh.head(h));
      c.arcs[4 * i + 1] = ascending_arc(i, w, h, arc_faces[4 * i + 1]);
      c.arcs[4 * i + 2] = descending_arc(i, w, mesh.tail(h));
      c.arcs[4 * i + 3] = ascending_arc(i, w, mesh.twin(h), arc_faces[4 * i + 3]);
    }

    // Counter-clockwise order of the arcs arriving at every extremum.
    std::vector<std::vector<int>> ring(c.nodes.size());
    std::vector<int> position(4 * ns, -1);
    for (int v = 0; v < nv; ++v)
      if (node_of_vertex[v] >= 0) ring[node_of_vertex[v]] = arcs_around_minimum(v);
    for (int t = 0; t < mesh.num_faces(); ++t)
      if (node_of_face[t] >= 0) ring[node_of_face[t]] = arcs_around_maximum(t);
    for (const auto& list : ring)
      for (int k = 0; k < static_cast<int>(list.size()); ++k) {
        if (position[list[k]] >= 0) throw std::logic_error("arc reached twice in the arc orders");
        position[list[k]] = k;
      }
    for (int a = 0; a < 4 * ns; ++a)
      if (position[a] < 0) throw std::logic_error("arc " + std::to_string(a) + " missing from its extremum's order");

    // Faces of the arc graph: follow each dart, turning to the clockwise-next
    // arc at every node, so the face stays on the left (counter-clockwise).
    std::vector<char> used(8 * ns, 0);  // dart 2a: saddle→extremum, 2a+1: extremum→saddle
    auto next_dart = [&](int d) {
      const int a = d / 2;
      if (d % 2 == 0) {
        const auto& list = ring[c.arcs[a].nodes[1]];
        const int n = static_cast<int>(list.size());
        return 2 * list[(position[a] + n - 1) % n] + 1;
      }
      return 2 * (4 * (a / 4) + (a % 4 + 3) % 4);
    };
    patch_darts.clear();
    for (int d0 = 0; d0 < 8 * ns; d0 += 2) {
      if (used[d0]) continue;
      std::array<int, 4> darts{};
      int d = d0;
      for (int k = 0; k < 4; ++k) {
        if (used[d]) throw std::logic_error("a face of the complex is not a quadrilateral");
        used[d] = 1;
        darts[k] = d;
        d = next_dart(d);
      }
      if (d != d0) throw std::logic_error("a face of the complex is not a quadrilateral");
      // darts: s0→x0, x0→s1, s1→x1, x1→s0. Start the patch at its minimum.
      const int x0 = c.arcs[darts[0] / 2].nodes[1], x1 = c.arcs[darts[2] / 2].nodes[1];
      if (c.nodes[x0].type == c.nodes[x1].type) throw std::logic_error("a patch has two extrema of the same type");
      const int s0 = c.arcs[darts[0] / 2].nodes[0], s1 = c.arcs[darts[2] / 2].nodes[0];
      complex::Patch p;
      if (c.nodes[x0].type == NodeType::Min) {
        p.nodes = {x0, s1, x1, s0};
        p.arcs = {darts[1] / 2, darts[2] / 2, darts[3] / 2, darts[0] / 2};
      } else {
        p.nodes = {x1, s0, x0, s1};
        p.arcs = {darts[3] / 2, darts[0] / 2, darts[1] / 2, darts[2] / 2};
      }
      c.patches.push_back(p);
      patch_darts.push_back(darts);
    }
    return c;
  }

  // Breadth first from the ends of edge a-b to the nearest vertex that hosts no extremum.
  int nearest_free_vertex(int a, int b, const std::vector<int>& extremum_at_vertex) const {
    std::vector<char> seen(mesh.num_vertices(), 0);
    std::queue<int> queue;
    for (int v : {a, b}) seen[v] = 1, queue.push(v);
    while (!queue.empty()) {
      const int x = queue.front();
      queue.pop();
      if (extremum_at_vertex[x] < 0) return x;
      for (int h : mesh.outgoing_halfedges(x))
        if (!seen[mesh.head(h)]) seen[mesh.head(h)] = 1, queue.push(mesh.head(h));
    }
    throw std::logic_error("every vertex of the component of edge " + std::to_string(a) + "-" + std::to_string(b) +
                           " hosts an extremum");
  }

  // Whether a saddle vertex w lies off the two triangles of its edge h.
  bool off_its_edge(int w, int h) const {
    for (int v : {mesh.tail(h), mesh.head(h), mesh.opposite(h), mesh.opposite(mesh.twin(h))})
      if (v == w) return false;
    return true;
  }

  // Appends to `path` (which ends at `from`) a fewest-edge path to `to`,
  // through vertices hosting no node where there is one.
  void append_connection(std::vector<int>& path, int from, int to) const {
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<int> previous(mesh.num_vertices(), -1);
      std::queue<int> queue;
      previous[from] = from;
      queue.push(from);
      while (!queue.empty() && previous[to] < 0) {
        const int x = queue.front();
        queue.pop();
        for (int h : mesh.outgoing_halfedges(x)) {
          const int y = mesh.head(h);
          if (previous[y] >= 0 || (pass == 0 && y != to && node_vertex[y])) continue;
          previous[y] = x;
          queue.push(y);
        }
      }
      if (previous[to] < 0) continue;
      std::vector<int> steps;
      for (int x = to; x != from; x = previous[x]) steps.push_back(x);
      path.insert(path.end(), steps.rbegin(), steps.rend());
      return;
    }
    throw std::logic_error("no mesh path from vertex " + std::to_string(from) + " to " + std::to_string(to));
  }

  // A strip or a connection winding round a vertex can bring a path back to
  // where it was: cut such loops so that the path is simple.
  static void cut_loops(std::vector<int>& path) {
    std::vector<int> simple;
    for (int v : path) {
      const auto seen = std::find(simple.begin(), simple.end(), v);
      if (seen != simple.end()) simple.erase(seen + 1, simple.end());
      else simple.push_back(v);
    }
    path = std::move(simple);
  }

  complex::Arc descending_arc(int saddle, int w, int z) {
    complex::Arc arc;
    arc.path.push_back(w);
    if (off_its_edge(w, saddle_halfedge[saddle])) append_connection(arc.path, w, z);
    else if (z != w) arc.path.push_back(z);
    int x = z;
    for (int e; (e = g.vertex_edge(x)) >= 0;) {
      descending_edge[e] = 1;
      x = g.descend(x);
      arc.path.push_back(x);
    }
    cut_loops(arc.path);
    arc.nodes = {saddle_node[saddle], node_of_vertex[x]};
    return arc;
  }

  // The strip of triangles from face(h0) to a maximum, written as the chain of
  // its vertices on its left (seen going up), after a step from the saddle
  // vertex w onto that side if w is not on it. One side for every strip
  // makes ascending arcs that share triangles share edges, in the order of
  // their strips, instead of running on opposite sides and crossing. Where
  // the left vertex hosts another node the chain takes the right one: an arc
  // touches nodes only at its ends.
  complex::Arc ascending_arc(int saddle, int w, int h0, std::vector<int>& faces) {
    // The strip first, to know its end.
    std::vector<int> exits;
    int t = mesh::TriMesh::face(h0);
    faces.push_back(t);
    for (int e; (e = g.face_edge(t)) >= 0;) {
      ascending_edge[e] = 1;
      exits.push_back(g.halfedge_in_face(e, t));
      t = mesh::TriMesh::face(mesh.twin(exits.back()));
      faces.push_back(t);
    }
    const int top = max_vertex_of_face[t];
    auto other_node = [&](int v) { return node_vertex[v] && v != w && v != top; };
    complex::Arc arc;
    arc.path.push_back(w);
    if (off_its_edge(w, h0)) append_connection(arc.path, w, mesh.tail(h0));
    else if (w != mesh.tail(h0)) {
      const bool in_first_face = w == mesh.head(h0) || w == mesh.opposite(h0);
      if (!other_node(mesh.tail(h0))) arc.path.push_back(mesh.tail(h0));
      else if (!in_first_face) arc.path.push_back(mesh.head(h0));  // a saddle off its edge must step onto it
    }
    for (int out : exits) {
      const int side = other_node(mesh.head(out)) && !other_node(mesh.tail(out)) ? mesh.tail(out) : mesh.head(out);
      if (side != arc.path.back()) arc.path.push_back(side);
    }
    if (top != arc.path.back()) arc.path.push_back(top);
    cut_loops(arc.path);
    arc.nodes = {saddle_node[saddle], node_of_face[t]};
    return arc;
  }

  // Depth-first walk of the descending V-path tree of a minimum: visiting each
  // vertex's edges counter-clockwise after the edge to its parent lists the
  // arcs in counter-clockwise order as they arrive at the root.
  std::vector<int> arcs_around_minimum(int root) {
    std::vector<int> order;
    struct Frame {
      int h, stop;
    };
    std::vector<Frame> stack{{mesh.outgoing(root), mesh.outgoing(root)}};
    bool first = true;
    while (!stack.empty()) {
      Frame& frame = stack.back();
      if (frame.h < 0) {
        stack.pop_back();
        continue;
      }
      const int h = frame.h;
      const int next = mesh.rotate_ccw(h);
      frame.h = next == frame.stop ? -1 : next;
      if (first) first = false;
      const int e = mesh.edge(h), x = mesh.tail(h), y = mesh.head(h);
      if (saddle_of_edge[e] >= 0) {
        const int i = saddle_of_edge[e];
        order.push_back(4 * i + (x == mesh.head(saddle_halfedge[i]) ? 0 : 2));
      } else if (g.vertex_edge(y) == e) {
        const int back = mesh.twin(h);
        stack.push_back({mesh.rotate_ccw(back), back});
      }
    }
    return order;
  }

  std::vector<int> arcs_around_maximum(int root) {
    std::vector<int> order;
    struct Frame {
      int h, remaining;
    };
    std::vector<Frame> stack{{3 * root, 3}};
    while (!stack.empty()) {
      Frame& frame = stack.back();
      if (frame.remaining == 0) {
        stack.pop_back();
        continue;
      }
      const int h = frame.h;
      frame.h = mesh::TriMesh::next(h);
      --frame.remaining;
      const int e = mesh.edge(h);
      if (saddle_of_edge[e] >= 0) {
        const int i = saddle_of_edge[e];
        order.push_back(4 * i + (h == saddle_halfedge[i] ? 1 : 3));
      } else {
        const int back = mesh.twin(h);
        if (g.face_edge(mesh::TriMesh::face(back)) == e) stack.push_back({mesh::TriMesh::next(back), 2});
      }
    }
    return order;
  }

  // Patch of every corner (halfedge h = the corner at tail(h) in face(h)):
  // corners are joined across edges not on descending separatrices and along
  // edges not crossed by ascending ones; each region is then named by the
  // corners beside its saddles.
  // Apart from build() because anti-cancellation rebuilds the complex several
  // times and needs only its arcs and patches: only the complex kept gets its vertices.
  void assign_vertices(Complex& c) const {
    if (c.patches.empty()) {  // no saddle: no patch to own the vertices
      c.vertex_patch.assign(mesh.num_vertices(), -1);
      return;
    }
    const int nh = mesh.num_halfedges();
    std::vector<int> parent(nh);
    std::iota(parent.begin(), parent.end(), 0);
    auto unite = [&](int a, int b) { parent[find_root(parent, a)] = find_root(parent, b); };
    for (int h = 0; h < nh; ++h) {
      const int e = mesh.edge(h);
      if (!descending_edge[e]) unite(h, mesh::TriMesh::next(mesh.twin(h)));
      if (!ascending_edge[e]) unite(h, mesh::TriMesh::next(h));
    }
    std::vector<int> region_patch(nh, -1);
    for (int p = 0; p < static_cast<int>(patch_darts.size()); ++p)
      for (int d : patch_darts[p]) {
        const int a = d / 2, k = a % 4, h = saddle_halfedge[a / 4];
        const bool forward = d % 2 == 0;
        int corner;
        if (k == 0) corner = forward ? mesh::TriMesh::next(h) : mesh.twin(h);
        else if (k == 2) corner = forward ? mesh::TriMesh::next(mesh.twin(h)) : h;
        else {
          const int g0 = k == 1 ? h : mesh.twin(h);
          corner = forward ? g0 : mesh::TriMesh::next(g0);
        }
        int& owner = region_patch[find_root(parent, corner)];
        if (owner >= 0 && owner != p) throw std::logic_error("two patches claim the same region");
        owner = p;
      }
    c.vertex_patch.assign(mesh.num_vertices(), -1);
    std::vector<char> is_node(mesh.num_vertices(), 0);
    for (const auto& n : c.nodes) is_node[n.vertex] = 1;
    std::vector<std::pair<int, double>> share;
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      if (is_node[v]) continue;
      share.clear();
      for (int h : mesh.outgoing_halfedges(v)) {
        const int p = region_patch[find_root(parent, h)];
        if (p < 0) throw std::logic_error("a region of the surface belongs to no patch");
        const double angle = mesh.corner_angle(h);
        auto it = std::find_if(share.begin(), share.end(), [&](const auto& s) { return s.first == p; });
        if (it == share.end()) share.push_back({p, angle});
        else it->second += angle;
      }
      auto best = share.begin();
      for (auto it = share.begin(); it != share.end(); ++it)
        if (it->second > best->second || (it->second == best->second && it->first < best->first)) best = it;
      c.vertex_patch[v] = best->first;
    }
    // Where a written arc leaves its strip (round a node, or a cut loop), the
    // regions and the arcs can disagree about a few vertices: each set of
    // vertices connected without crossing an arc takes its majority patch.
    std::vector<char> on_arc(mesh.num_vertices(), 0);
    for (const auto& arc : c.arcs)
      for (int v : arc.path) on_arc[v] = 1;
    std::vector<int> component(mesh.num_vertices());
    std::iota(component.begin(), component.end(), 0);
    for (int h = 0; h < nh; ++h)
      if (!on_arc[mesh.tail(h)] && !on_arc[mesh.head(h)] && !is_node[mesh.tail(h)] && !is_node[mesh.head(h)])
        component[find_root(component, mesh.tail(h))] = find_root(component, mesh.head(h));
    // (component, patch) of every such vertex, sorted: each run is one patch's votes.
    std::vector<std::pair<int, int>> votes;
    for (int v = 0; v < mesh.num_vertices(); ++v)
      if (!on_arc[v] && !is_node[v]) votes.push_back({find_root(component, v), c.vertex_patch[v]});
    std::sort(votes.begin(), votes.end());
    std::vector<std::pair<int, int>> winner(mesh.num_vertices(), {0, -1});  // component → (vertices, patch)
    for (std::size_t i = 0, j = 0; i < votes.size(); i = j) {
      while (j < votes.size() && votes[j] == votes[i]) ++j;
      auto& w = winner[votes[i].first];
      const int count = static_cast<int>(j - i);
      if (count > w.first) w = {count, votes[i].second};  // ties: the lower patch
    }
    for (int v = 0; v < mesh.num_vertices(); ++v)
      if (!on_arc[v] && !is_node[v]) c.vertex_patch[v] = winner[find_root(component, v)].second;
  }
};

// ---------------------------------------------------------------------------
// Anti-cancellation (§4.2): raise the valence of extrema of valence ≤ 2.

// A complex needs a saddle to have patches: split the middle vertex of the
// descending path from the maximum to the minimum into a new minimum and saddle.
bool add_first_saddle(DiscreteGradient& g, const Tracer& tracer) {
  const mesh::TriMesh& mesh = g.mesh();
  int top = -1;
  for (int t = 0; t < mesh.num_faces() && top < 0; ++t)
    if (g.is_critical_face(t)) top = tracer.highest_vertex(t);
  if (top < 0) return false;
  std::vector<int> path{top};
  while (g.descend(path.back()) >= 0) path.push_back(g.descend(path.back()));
  // Candidates: v with v and its successor u both regular (u ≠ the minimum).
  std::vector<int> candidates;
  for (std::size_t k = 1; k + 2 < path.size(); ++k) candidates.push_back(path[k]);
  if (candidates.empty())
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      const int u = g.descend(v);
      if (v != top && u >= 0 && g.descend(u) >= 0 && u != top) candidates.push_back(v);
    }
  if (candidates.empty()) return false;
  g.split_vertex(candidates[candidates.size() / 2]);
  return true;
}

// Anti-cancellation of an extremum X of valence k ≥ 4 (§4.2): X is split in
// two along one of the two arcs that bound a patch with X at a corner, at a
// cell where between 2 and k−2 of X's arcs run together, so that the new
// saddle borders that patch (its opposite corner gains an arc) and neither
// part of X drops below valence 3. A minimum X is split at a vertex of its
// descending tree (the vertex becomes a minimum, its edge a saddle); a
// maximum X at a triangle of its ascending strips (the triangle becomes a
// maximum, its edge a saddle).
class Splitter {
 public:
  Splitter(DiscreteGradient& g, const Tracer& tracer, const Complex& c)
      : g_(g), tracer_(tracer), c_(c), mesh_(g.mesh()), is_node_(mesh_.num_vertices(), 0),
        is_extremum_(mesh_.num_vertices(), 0), count_vertex_(mesh_.num_vertices(), 0),
        count_face_(mesh_.num_faces(), 0) {
    for (const auto& n : c.nodes) {
      is_node_[n.vertex] = 1;
      is_extremum_[n.vertex] |= n.type != NodeType::Saddle;
    }
  }

  struct Split {
    int cell = -1;    // vertex (X a minimum) or triangle (X a maximum); -1: none
    int smaller = 0;  // valence of the smaller part of X
  };

  // The most balanced split of X (valence k) at patch p, leaving both parts
  // at valence `least` or more.
  Split best_split(int p, int x, int k, int least) {
    const bool split_min = c_.nodes[x].type == NodeType::Min;
    const complex::Patch& patch = c_.patches[p];
    // The two arcs of the patch that end at X: [m, s1, M, s2] has arcs m–s1, s1–M, M–s2, s2–m.
    const int side_arc[2] = {split_min ? patch.arcs[0] : patch.arcs[1], split_min ? patch.arcs[3] : patch.arcs[2]};
    Split best;
    const auto consider = [&](int cell, int group) {
      const int smaller = std::min(group + 1, k - group + 1);
      if (group >= least - 1 && k - group >= least - 1 && smaller > best.smaller)
        best = {cell, smaller};
    };
    if (split_min) {
      for (const auto& arc : c_.arcs)
        if (arc.nodes[1] == x)
          for (std::size_t i = 1; i + 1 < arc.path.size(); ++i) ++count_vertex_[arc.path[i]];
      for (int j = 0; j < 2; ++j) {
        const auto& path = c_.arcs[side_arc[j]].path;
        const auto& other = c_.arcs[side_arc[1 - j]].path;
        for (std::size_t i = 1; i + 2 < path.size(); ++i) {
          const int v = path[i], u = path[i + 1];
          if (is_node_[v] || is_extremum_[u] || g_.descend(v) != u) continue;
          if (std::find(other.begin(), other.end(), v) != other.end()) continue;  // past the merge
          consider(v, count_vertex_[v]);
        }
      }
      for (const auto& arc : c_.arcs)
        if (arc.nodes[1] == x)
          for (std::size_t i = 1; i + 1 < arc.path.size(); ++i) count_vertex_[arc.path[i]] = 0;
    } else {
      for (int a = 0; a < static_cast<int>(c_.arcs.size()); ++a)
        if (c_.arcs[a].nodes[1] == x)
          for (int t : tracer_.arc_faces[a]) ++count_face_[t];
      for (int j = 0; j < 2; ++j) {
        const auto& faces = tracer_.arc_faces[side_arc[j]];
        const auto& other = tracer_.arc_faces[side_arc[1 - j]];
        for (std::size_t i = 0; i + 1 < faces.size(); ++i) {
          const int t = faces[i], edge = g_.face_edge(t);
          if (edge < 0 || std::find(other.begin(), other.end(), t) != other.end()) continue;
          const int top = tracer_.highest_vertex(t);
          const int h = mesh_.edge_halfedge(edge);
          int a = mesh_.tail(h), b = mesh_.head(h);
          if (lower(g_.values(), a, b)) std::swap(a, b);
          if (a == top || is_extremum_[a]) std::swap(a, b);
          if (is_node_[top] || a == top || is_extremum_[a]) continue;
          consider(t, count_face_[t]);
        }
      }
      for (int a = 0; a < static_cast<int>(c_.arcs.size()); ++a)
        if (c_.arcs[a].nodes[1] == x)
          for (int t : tracer_.arc_faces[a]) count_face_[t] = 0;
    }
    return best;
  }

  void apply(int x, const Split& split) {
    if (c_.nodes[x].type == NodeType::Min) g_.split_vertex(split.cell);
    else g_.split_face(split.cell);
  }

 private:
  DiscreteGradient& g_;
  const Tracer& tracer_;
  const Complex& c_;
  const mesh::TriMesh& mesh_;
  std::vector<char> is_node_, is_extremum_;
  std::vector<int> count_vertex_, count_face_;
};

// The patches with extremum x at a corner, with the extremum at the opposite corner.
std::vector<std::pair<int, int>> patches_at(const Complex& c, int x) {
  const int corner = c.nodes[x].type == NodeType::Min ? 0 : 2;
  std::vector<std::pair<int, int>> out;
  for (int p = 0; p < static_cast<int>(c.patches.size()); ++p)
    if (c.patches[p].nodes[corner] == x) out.push_back({p, c.patches[p].nodes[2 - corner]});
  return out;
}

// One round of anti-cancellations. For every extremum E of valence ≤ 2 (with
// raise_low_valence), a
// neighbouring extremum X of the other kind (across a patch, highest valence
// first) of valence k ≥ 4 is split so that E gains an arc. Then every
// extremum X of valence ≥ `split_valence` (0: none) is split as evenly as
// possible into parts of valence 4 or more, at the patch whose opposite
// corner has the lowest valence: a node of high valence has sectors of
// 360°/k, and its arcs tend to leave it together (merged), which the
// relaxation cannot always part; a valence-6 node becomes two regular ones.
// Each node takes part in one split per round. Returns the number of splits.
int anticancel_round(DiscreteGradient& g, const Tracer& tracer, const Complex& c, bool raise_low_valence,
                     int split_valence) {
  const std::vector<int> valence = c.node_valences();
  const int nn = static_cast<int>(c.nodes.size());
  std::vector<char> busy(nn, 0);
  Splitter splitter(g, tracer, c);
  int splits = 0;
  const auto split = [&](int x, int p, const Splitter::Split& s) {
    splitter.apply(x, s);
    busy[x] = 1;
    for (int n : c.patches[p].nodes) busy[n] = 1;
    ++splits;
  };
  for (int e = 0; e < nn && raise_low_valence; ++e) {
    if (c.nodes[e].type == NodeType::Saddle || valence[e] > 2 || busy[e]) continue;
    std::vector<std::pair<int, int>> options = patches_at(c, e);  // (patch, neighbour X)
    std::stable_sort(options.begin(), options.end(),
                     [&](const auto& a, const auto& b) { return valence[a.second] > valence[b.second]; });
    for (auto [p, x] : options) {
      if (valence[x] < 4 || busy[x]) continue;
      const Splitter::Split s = splitter.best_split(p, x, valence[x], 3);
      if (s.cell < 0) continue;
      split(x, p, s);
      break;
    }
  }
  if (split_valence <= 0) return splits;
  for (int x = 0; x < nn; ++x) {
    if (c.nodes[x].type == NodeType::Saddle || valence[x] < split_valence || busy[x]) continue;
    std::pair<int, int> best{0, 0};  // (smaller part, −valence of the opposite corner); the first patch on a tie
    Splitter::Split best_split;
    int best_patch = -1;
    for (auto [p, e] : patches_at(c, x)) {
      if (busy[e]) continue;
      const Splitter::Split s = splitter.best_split(p, x, valence[x], 4);
      const std::pair<int, int> key{s.smaller, -valence[e]};
      if (s.cell >= 0 && (best_patch < 0 || key > best)) best = key, best_split = s, best_patch = p;
    }
    if (best_patch >= 0) split(x, best_patch, best_split);
  }
  return splits;
}

// A traced complex and what it took.
struct Build {
  Complex complex;
  std::vector<int> valence_two;  // its extrema of valence 2 that are critical cells of the input (ids of `cells`)
  int low_valence = 0;           // its extrema of valence ≤ 2
  int folded_patches = 0;        // its patches with a node at two corners
  int cancellations = 0, anticancellations = 0;
};

void apply(DiscreteGradient& g, const CriticalCells& cells, const Cancellation& step) {
  const int s = step.saddle, x = step.extremum;
  if (cells.extremum_is_max[x]) g.cancel_maximum(cells.saddle_edge[s], cells.extremum_cell[x]);
  else g.cancel_minimum(cells.saddle_edge[s], cells.extremum_cell[x]);
}

// The complex after the first `chosen` greedy cancellations (already applied
// to `prefix`, the gradient every build starts from), then (with
// fix_low_valence) those of valence-1 extrema and of the `forced` valence-2
// extrema, traced, then anti-cancelled (extrema of valence ≤ 2 raised with
// fix_low_valence, those of valence ≥ split_valence split).
Build build_complex(const DiscreteGradient& prefix, const CriticalCells& cells, std::size_t chosen,
                    const std::vector<int>& forced, bool fix_low_valence, int split_valence) {
  Build out;
  Simplifier simplifier(cells);
  std::vector<Cancellation> steps = simplifier.run(std::numeric_limits<double>::infinity(), chosen);
  const std::size_t applied = steps.size();
  if (fix_low_valence) {
    const auto append = [&](const std::vector<Cancellation>& extra) { steps.insert(steps.end(), extra.begin(), extra.end()); };
    append(simplifier.cancel_valence_one());
    append(simplifier.cancel_valence_two(forced));
    append(simplifier.cancel_valence_one());
  }
  DiscreteGradient g = prefix;
  for (std::size_t k = applied; k < steps.size(); ++k) apply(g, cells, steps[k]);
  out.cancellations = static_cast<int>(steps.size());

  auto tracer = std::make_unique<Tracer>(g);
  out.complex = tracer->build();
  if (out.complex.counts().saddle == 0) {
    if (!add_first_saddle(g, *tracer))
      throw NumericalError("the mesh is too coarse for a complex with a saddle (" +
                           std::to_string(g.mesh().num_vertices()) + " vertices)");
    ++out.anticancellations;
    tracer = std::make_unique<Tracer>(g);
    out.complex = tracer->build();
  }
  if (fix_low_valence || split_valence > 0) {
    constexpr int kRounds = 8;
    for (int round = 0; round < kRounds; ++round) {
      const int splits = anticancel_round(g, *tracer, out.complex, fix_low_valence, split_valence);
      if (splits == 0) break;
      out.anticancellations += splits;
      tracer = std::make_unique<Tracer>(g);
      out.complex = tracer->build();
    }
  }
  tracer->assign_vertices(out.complex);
  const std::vector<int> valence = out.complex.node_valences();
  for (std::size_t n = 0; n < out.complex.nodes.size(); ++n)
    out.low_valence += out.complex.nodes[n].type != NodeType::Saddle && valence[n] <= 2;
  for (const auto& patch : out.complex.patches)
    out.folded_patches += patch.nodes[0] == patch.nodes[2] || patch.nodes[1] == patch.nodes[3];
  for (std::size_t x = 0; x < cells.extremum_cell.size(); ++x) {
    const int cell = cells.extremum_cell[x];
    const int node = cells.extremum_is_max[x] ? tracer->node_of_face[cell] : tracer->node_of_vertex[cell];
    if (node >= 0 && valence[node] == 2) out.valence_two.push_back(static_cast<int>(x));
  }
  return out;
}

}  // namespace

Complex morse_smale_complex(const mesh::TriMesh& mesh, const std::vector<double>& f, const MorseSmaleOptions& options) {
  if (!mesh.is_closed()) throw InputError("the Morse-Smale complex needs a closed mesh (this one has a boundary)");
  if (mesh.num_components() != 1) throw InputError("the Morse-Smale complex needs a connected mesh");
  if (static_cast<int>(f.size()) != mesh.num_vertices())
    throw InputError("the scalar field has " + std::to_string(f.size()) + " values for " +
                     std::to_string(mesh.num_vertices()) + " vertices");
  for (std::size_t v = 0; v < f.size(); ++v)
    if (!std::isfinite(f[v])) throw InputError("the scalar field is not finite at vertex " + std::to_string(v));
  if (options.persistence && !(*options.persistence >= 0))
    throw UsageError("the persistence threshold must be a non-negative fraction of the range");
  if (options.split_valence != 0 && options.split_valence < 6)
    throw UsageError("the valence of extrema to split must be 0 (never) or at least 6 (two parts of valence 4)");

  DiscreteGradient initial(mesh, f);
  const CriticalCells cells = critical_cells(initial);
  const auto [lo_it, hi_it] = std::minmax_element(f.begin(), f.end());
  const double range = *hi_it - *lo_it;

  complex::Simplification info;
  for (std::size_t x = 0; x < cells.extremum_cell.size(); ++x) ++(cells.extremum_is_max[x] ? info.before.max : info.before.min);
  info.before.saddle = static_cast<int>(cells.saddle_edge.size());

  // Run the greedy cancellations once up to the largest admissible threshold;
  // each smaller threshold selects a prefix of the same sequence.
  const double largest = options.persistence ? *options.persistence : options.max_threshold;
  std::vector<Cancellation> steps;
  {
    Simplifier trial(cells);
    info.low_valence_before = trial.low_valence_initial();
    steps = trial.run(largest * range, steps.max_size());
  }
  std::size_t chosen = steps.size();
  info.threshold = largest;
  info.automatic = !options.persistence;
  if (!options.persistence) {
    // Prefix ends: the last step whose running maximum persistence is ≤ t.
    double running = 0;
    std::size_t base = 0;
    while (base < steps.size() && std::max(running, steps[base].persistence) <= options.min_threshold * range)
      running = std::max(running, steps[base++].persistence);
    chosen = base;
    int best_low = base == 0 ? info.low_valence_before : steps[base - 1].low_valence_after;
    info.threshold = options.min_threshold;
    for (std::size_t k = base; k < steps.size(); ++k) {
      running = std::max(running, steps[k].persistence);
      const bool run_ends = k + 1 == steps.size() || steps[k + 1].persistence > running;
      if (run_ends && steps[k].low_valence_after < best_low) {
        best_low = steps[k].low_valence_after;
        chosen = k + 1;
        info.threshold = running / range;
      }
    }
  }
  // Replay the chosen prefix once (the order is deterministic) into the
  // gradient every build starts from; each build removes valence-1
  // extrema, traces and anti-cancels. Extrema left at valence 2 are then
  // cancelled from the start and the complex rebuilt (those each rebuild
  // leaves at valence 2 added), the best kept: fewer extrema of valence ≤ 2
  // and no more patches with a node at two corners (on a sphere's
  // quadrupole, whose four extrema all have valence 2, a cancellation would
  // leave one saddle at two corners of both patches).
  constexpr int kValenceTwoRebuilds = 4;
  DiscreteGradient& prefix = initial;  // `cells` keeps what the initial gradient was needed for
  {
    Simplifier simplifier(cells);
    for (const Cancellation& step : simplifier.run(std::numeric_limits<double>::infinity(), chosen))
      apply(prefix, cells, step);
  }
  Build built = build_complex(prefix, cells, chosen, {}, options.fix_low_valence, options.split_valence);
  std::vector<int> forced = built.valence_two;  // extrema (ids of `cells`) of valence 2 to cancel
  for (int rebuild = 0; options.fix_low_valence && !forced.empty() && rebuild < kValenceTwoRebuilds; ++rebuild) {
    Build next = build_complex(prefix, cells, chosen, forced, true, options.split_valence);
    const std::size_t known = forced.size();
    // A cancellation can lower a neighbour to valence 2: the next rebuild cancels it too.
    for (int x : next.valence_two)
      if (std::find(forced.begin(), forced.end(), x) == forced.end()) forced.push_back(x);
    if (next.low_valence < built.low_valence && next.folded_patches <= built.folded_patches) built = std::move(next);
    if (forced.size() == known) break;
  }
  Complex c = std::move(built.complex);
  info.cancellations = built.cancellations;
  info.anticancellations = built.anticancellations;
  c.kind = complex::ComplexKind::Primal;
  c.mesh_fingerprint = mesh::fingerprint(mesh);
  c.mesh_vertices = mesh.num_vertices();
  info.after = c.counts();
  info.low_valence_after = built.low_valence;
  c.simplification = info;
  try {
    complex::validate_complex(mesh, c, "Morse-Smale complex");
  } catch (const InputError& e) {
    throw std::logic_error(std::string("internal error: ") + e.what());
  }
  return c;
}

}  // namespace ssq::morse
