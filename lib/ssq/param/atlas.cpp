#include "ssq/param/atlas.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <unordered_map>

#include "ssq/util/errors.h"
#include "ssq/util/log.h"

namespace ssq::param {
namespace {

using mesh::TriMesh;

// An arc passing along a mesh edge: which arc, which step of its path, and
// whether it runs along the edge's canonical half-edge.
struct ArcOnEdge {
  int arc = -1;
  int step = -1;  // the edge is (path[step], path[step+1])
  bool along = true;
};

// Position of `to` counter-clockwise around v, counted from `from`.
int ccw_offset(const TriMesh& mesh, int v, int from, int to) {
  const std::vector<int> ring = mesh.one_ring(v);
  const int n = static_cast<int>(ring.size());
  int i_from = -1, i_to = -1;
  for (int i = 0; i < n; ++i) {
    if (ring[i] == from) i_from = i;
    if (ring[i] == to) i_to = i;
  }
  return ((i_to - i_from) % n + n) % n;
}

// Builds the lateral order of merged arcs and everything that follows from it.
class Builder {
 public:
  Builder(const TriMesh& mesh, const complex::Complex& c, const std::string& source)
      : mesh_(mesh), c_(c), source_(source) {}

  std::string where(int v) const { return source_ + ": at mesh vertex " + std::to_string(v) + ": "; }

  void index_arcs() {
    edge_arcs.assign(mesh_.num_edges(), {});
    for (int a = 0; a < static_cast<int>(c_.arcs.size()); ++a) {
      const auto& path = c_.arcs[a].path;
      for (int i = 0; i + 1 < static_cast<int>(path.size()); ++i) {
        const int h = mesh_.halfedge(path[i], path[i + 1]);
        if (h < 0) throw InputError(source_ + ": arc " + std::to_string(a) + " is not a chain of mesh edges");
        const int e = mesh_.edge(h);
        for (const ArcOnEdge& other : edge_arcs[e])
          if (other.arc == a) throw InputError(source_ + ": arc " + std::to_string(a) + " uses a mesh edge twice");
        edge_arcs[e].push_back({a, i, mesh_.edge_halfedge(e) == h});
      }
    }
  }

  // Which patch sides use each arc: left = the side running along the arc (its
  // patch lies left of the path), right = the side running against it.
  void glue_sides(std::vector<PatchSide>& sides) {
    const int num_arcs = static_cast<int>(c_.arcs.size());
    left.assign(num_arcs, {-1, -1});
    right.assign(num_arcs, {-1, -1});
    sides.assign(4 * c_.patches.size(), {});
    for (int p = 0; p < static_cast<int>(c_.patches.size()); ++p)
      for (int k = 0; k < 4; ++k) {
        const auto& patch = c_.patches[p];
        const int a = patch.arcs[k];
        if (a < 0 || a >= num_arcs) throw InputError(source_ + ": patch " + std::to_string(p) + " names a missing arc");
        const auto& arc = c_.arcs[a];
        const bool fits_forward = patch.nodes[k] == arc.nodes[0] && patch.nodes[(k + 1) % 4] == arc.nodes[1];
        const bool fits_backward = patch.nodes[k] == arc.nodes[1] && patch.nodes[(k + 1) % 4] == arc.nodes[0];
        bool forward;
        if (fits_forward && fits_backward) forward = left[a].first < 0;
        else if (fits_forward || fits_backward) forward = fits_forward;
        else throw InputError(source_ + ": side " + std::to_string(k) + " of patch " + std::to_string(p) +
                              " does not join the nodes of its arc");
        auto& slot = forward ? left[a] : right[a];
        if (slot.first >= 0)
          throw InputError(source_ + ": arc " + std::to_string(a) + " is used twice in the same direction");
        slot = {p, k};
        sides[4 * p + k].forward = forward;
      }
    for (int a = 0; a < num_arcs; ++a) {
      if (left[a].first < 0 || right[a].first < 0)
        throw InputError(source_ + ": arc " + std::to_string(a) + " is not a side of two patches");
      PatchSide& l = sides[4 * left[a].first + left[a].second];
      PatchSide& r = sides[4 * right[a].first + right[a].second];
      l.neighbour = right[a].first;
      l.neighbour_side = right[a].second;
      l.to_this = side_transition(left[a].second, right[a].second);
      r.neighbour = left[a].first;
      r.neighbour_side = left[a].second;
      r.to_this = l.to_this.inverse();
    }
  }

  // Arc-ends around node vertices in counter-clockwise order, from the
  // patches: at corner k of a patch, the end of side k comes right before
  // (clockwise of) the end of side k−1. End id = 2·arc + (0 start, 1 end).
  void order_arc_ends(const std::vector<PatchSide>& sides) {
    for (int p = 0; p < static_cast<int>(c_.patches.size()); ++p)
      for (int k = 0; k < 4; ++k) {
        const int out_arc = c_.patches[p].arcs[k], in_arc = c_.patches[p].arcs[(k + 3) % 4];
        const int out_end = 2 * out_arc + (sides[4 * p + k].forward ? 0 : 1);
        const int in_end = 2 * in_arc + (sides[4 * p + (k + 3) % 4].forward ? 1 : 0);
        succ[out_end] = in_end;
        pred[in_end] = out_end;
      }
  }

  int end_edge(int end) const {
    const auto& path = c_.arcs[end / 2].path;
    const int n = static_cast<int>(path.size());
    const int a = end % 2 == 0 ? path[0] : path[n - 1], b = end % 2 == 0 ? path[1] : path[n - 2];
    return mesh_.edge(mesh_.halfedge(a, b));
  }

  // Whether arc-end x comes before y counter-clockwise within the block of ends
  // leaving their node along the same edge.
  bool end_before(int x, int y) const {
    const int edge = end_edge(x);
    auto in_block = [&](int e) { return end_edge(e) == edge; };
    int start = x;
    for (int guard = 0; guard < 4 * static_cast<int>(c_.arcs.size()) + 4; ++guard) {
      auto it = pred.find(start);
      if (it == pred.end() || !in_block(it->second)) break;
      if (it->second == x) {  // the whole cycle leaves along one edge: start anywhere fixed
        start = x;
        for (int e = succ.at(x); e != x; e = succ.at(e)) start = std::min(start, e);
        break;
      }
      start = it->second;
    }
    int e = start;
    for (int guard = 0; guard < 4 * static_cast<int>(c_.arcs.size()) + 4; ++guard) {
      if (e == x) return true;
      if (e == y) return false;
      auto it = succ.find(e);
      if (it == succ.end()) break;
      e = it->second;
    }
    return x < y;
  }

  // +1: A is right of B looking along (u → v), −1: left, 0: cannot tell
  // walking this way. pa/pb: index of v in each path, da/db: step direction.
  // Where the decision fell is reported through `stop` (if given): the
  // positions of v in both paths and whether the node order decided.
  struct Stop {
    int pa = -1, pb = -1;
    bool by_node = false;
  };
  int decide(int a, int b, int u, int v, int pa, int da, int pb, int db, Stop* stop = nullptr) const {
    const auto& A = c_.arcs[a].path;
    const auto& B = c_.arcs[b].path;
    const int na = static_cast<int>(A.size()), nb = static_cast<int>(B.size());
    for (int guard = 0; guard < na + nb; ++guard) {
      const int xa = pa + da >= 0 && pa + da < na ? A[pa + da] : -1;
      const int xb = pb + db >= 0 && pb + db < nb ? B[pb + db] : -1;
      if (stop) *stop = {pa, pb, false};
      if (xa >= 0 && xb >= 0 && xa != xb)
        return ccw_offset(mesh_, v, u, xa) < ccw_offset(mesh_, v, u, xb) ? +1 : -1;
      if (xa < 0 && xb < 0) {
        if (stop) stop->by_node = true;
        // Both end at this node vertex: the patches' cyclic order decides.
        // Counter-clockwise around v the left one (seen walking in) comes first.
        const int end_a = 2 * a + (da > 0 ? 1 : 0), end_b = 2 * b + (db > 0 ? 1 : 0);
        return end_before(end_a, end_b) ? -1 : +1;
      }
      if (xa < 0 || xb < 0) return 0;
      u = v;
      v = xa;
      pa += da;
      pb += db;
    }
    return 0;
  }

  bool right_of(const ArcOnEdge& A, const ArcOnEdge& B, int h) const {
    const int t = mesh_.tail(h), hd = mesh_.head(h);
    // Forward (towards head(h)).
    int r = decide(A.arc, B.arc, t, hd, A.along ? A.step + 1 : A.step, A.along ? 1 : -1,
                   B.along ? B.step + 1 : B.step, B.along ? 1 : -1);
    if (r != 0) return r > 0;
    // Backward (towards tail(h)): right and left swap.
    r = decide(A.arc, B.arc, hd, t, A.along ? A.step : A.step + 1, A.along ? -1 : 1, B.along ? B.step : B.step + 1,
               B.along ? -1 : 1);
    if (r != 0) return r < 0;
    return A.arc < B.arc;
  }

  // Arcs that cross where a merged stretch ends (the order at one end of the
  // stretch contradicts the other) are untangled by exchanging their tails
  // beyond the crossing vertex, which is possible when they lead to the same
  // node. Returns true when it changed an arc (indexing must then be redone).
  bool uncross(complex::Complex& c) {
    for (int e = 0; e < mesh_.num_edges(); ++e) {
      const auto& list = edge_arcs[e];
      const int h = mesh_.edge_halfedge(e), t = mesh_.tail(h), hd = mesh_.head(h);
      for (std::size_t i = 0; i < list.size(); ++i)
        for (std::size_t j = i + 1; j < list.size(); ++j) {
          const ArcOnEdge &A = list[i], &B = list[j];
          if (A.along != B.along) continue;
          const int d = A.along ? 1 : -1;
          Stop fwd, bwd;
          const int rf = decide(A.arc, B.arc, t, hd, A.along ? A.step + 1 : A.step, d, B.along ? B.step + 1 : B.step,
                                d, &fwd);
          const int rb = decide(A.arc, B.arc, hd, t, A.along ? A.step : A.step + 1, -d, B.along ? B.step : B.step + 1,
                                -d, &bwd);
          if (rf == 0 || rb == 0 || rf != rb) continue;  // consistent (rb counts from the other side)
          // Exchange the tails at a divergence end whose side leads to a common node.
          auto& pa = c.arcs[A.arc].path;
          auto& pb = c.arcs[B.arc].path;
          for (int which = 0; which < 2; ++which) {
            const Stop& s = which == 0 ? fwd : bwd;
            const int dir = which == 0 ? d : -d;  // direction along the paths towards that end
            if (s.by_node) continue;
            const int end = dir > 0 ? 1 : 0;
            if (c.arcs[A.arc].nodes[end] != c.arcs[B.arc].nodes[end]) continue;
            std::vector<int> na, nb;
            if (dir > 0) {
              na.assign(pa.begin(), pa.begin() + s.pa + 1), na.insert(na.end(), pb.begin() + s.pb + 1, pb.end());
              nb.assign(pb.begin(), pb.begin() + s.pb + 1), nb.insert(nb.end(), pa.begin() + s.pa + 1, pa.end());
            } else {
              na.assign(pb.begin(), pb.begin() + s.pb), na.insert(na.end(), pa.begin() + s.pa, pa.end());
              nb.assign(pa.begin(), pa.begin() + s.pa), nb.insert(nb.end(), pb.begin() + s.pb, pb.end());
            }
            pa = std::move(na);
            pb = std::move(nb);
            return true;
          }
        }
    }
    return false;
  }

  void sort_edges() {
    for (int e = 0; e < mesh_.num_edges(); ++e) {
      auto& list = edge_arcs[e];
      if (list.size() < 2) continue;
      const int h = mesh_.edge_halfedge(e);
      std::sort(list.begin(), list.end(), [&](const ArcOnEdge& x, const ArcOnEdge& y) {
        return x.arc != y.arc && right_of(x, y, h);
      });
    }
  }

  // Patch on the left / right of arc entry x relative to the canonical half-edge.
  std::pair<int, int> left_of(const ArcOnEdge& x) const { return x.along ? left[x.arc] : right[x.arc]; }
  std::pair<int, int> right_of_entry(const ArcOnEdge& x) const { return x.along ? right[x.arc] : left[x.arc]; }

  const TriMesh& mesh_;
  const complex::Complex& c_;
  const std::string& source_;
  std::vector<std::vector<ArcOnEdge>> edge_arcs;
  std::vector<std::pair<int, int>> left, right;  // (patch, side) per arc
  std::unordered_map<int, int> succ, pred;
};

}  // namespace

Atlas::Atlas(const mesh::TriMesh& mesh, const complex::Complex& complex, const std::string& source, bool warn)
    : mesh_(&mesh), complex_(complex) {
  if (!mesh.is_closed()) throw InputError(source + ": the parameterization needs a closed mesh");
  if (complex.patches.empty()) throw InputError(source + ": the complex has no patches");
  // Arc chains that contradict the patches (e.g. a chain drawn on the wrong
  // side of a triangle strip near a node) cannot cut the faces; the complex's
  // vertex ownership still tells which patch each face is in. The charting
  // with fewer vertices around which the charts do not close is kept.
  int arc_defects = -1;
  try {
    build_from_arcs(source);
    arc_defects = build_gauges();
  } catch (const InputError& e) {
    if (warn) log::warning(std::string(e.what()) + "; charting the patches from the complex's vertex ownership instead");
  }
  if (arc_defects != 0) {
    complex_ = complex;
    build_from_ownership(source);
    const int ownership_defects = build_gauges();
    if (arc_defects >= 0 && arc_defects <= ownership_defects) {
      complex_ = complex;
      build_from_arcs(source);
      build_gauges();
    }
  }
  if (warn && defects_ > 0)
    log::warning(source + ": the charts do not close around " + std::to_string(defects_) +
                 " regular vertices (arcs and patches disagree there); the parameterization is not bijective near them");
}

void Atlas::reset_vertex_data() {
  corner_defects_ = 0;
  const int nv = mesh_->num_vertices(), nh = mesh_->num_halfedges();
  vertex_patch_.assign(nv, 0);
  for (const auto& node : complex_.nodes) vertex_patch_[node.vertex] = -1;
  gauge_.assign(nh, Transition{});
  corner_point_.assign(nh, Eigen::Vector2d::Zero());
  corner_node_.assign(nh, -1);
}

void Atlas::build_from_arcs(const std::string& source) {
  const mesh::TriMesh& mesh = *mesh_;
  const int nf = mesh.num_faces(), nh = mesh.num_halfedges();
  reset_vertex_data();
  Builder b(mesh, complex_, source);
  b.glue_sides(sides_);
  b.order_arc_ends(sides_);
  b.index_arcs();
  for (int untangled = 0; b.uncross(complex_); ++untangled) {
    if (untangled > 4 * static_cast<int>(complex_.arcs.size()))
      throw InputError(source + ": arcs cross and cannot be untangled");
    b.index_arcs();
  }
  b.sort_edges();

  // Face frames from the arcs, then flood fill across arc-free edges.
  face_patch_.assign(nf, -1);
  edge_transition_.assign(nh, Transition{});
  merged_chain_.assign(mesh.num_edges(), {});
  auto label = [&](int f, int p, int e) {
    if (face_patch_[f] >= 0 && face_patch_[f] != p)
      throw InputError(b.where(mesh.tail(mesh.edge_halfedge(e))) + "arcs and patches disagree about face " +
                       std::to_string(f));
    face_patch_[f] = p;
  };
  for (int e = 0; e < mesh.num_edges(); ++e) {
    const auto& list = b.edge_arcs[e];
    if (list.empty()) continue;
    const int h = mesh.edge_halfedge(e), t = mesh.twin(h);
    Transition across;  // face(t) frame → current
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (i + 1 < list.size() && b.left_of(list[i]).first != b.right_of_entry(list[i + 1]).first)
        throw InputError(b.where(mesh.tail(h)) + "merged arcs " + std::to_string(list[i].arc) + " and " +
                         std::to_string(list[i + 1].arc) + " do not bound a common patch");
      const auto [lp, ls] = b.left[list[i].arc];
      const Transition cross = sides_[4 * lp + ls].to_this;  // right of arc → left of arc
      across = (list[i].along ? cross : cross.inverse()) * across;
      if (i + 1 < list.size()) merged_chain_[e].push_back({b.left_of(list[i]).first, across});
    }
    label(TriMesh::face(t), b.right_of_entry(list.front()).first, e);
    label(TriMesh::face(h), b.left_of(list.back()).first, e);
    edge_transition_[h] = across;
    edge_transition_[t] = across.inverse();
  }
  {
    std::vector<int> queue;
    for (int f = 0; f < nf; ++f)
      if (face_patch_[f] >= 0) queue.push_back(f);
    for (std::size_t qi = 0; qi < queue.size(); ++qi) {
      const int f = queue[qi];
      for (int k = 0; k < 3; ++k) {
        const int h = 3 * f + k;
        if (!b.edge_arcs[mesh.edge(h)].empty()) continue;
        const int g = TriMesh::face(mesh.twin(h));
        if (face_patch_[g] < 0) {
          face_patch_[g] = face_patch_[f];
          queue.push_back(g);
        } else if (face_patch_[g] != face_patch_[f]) {
          throw InputError(b.where(mesh.tail(h)) + "patches " + std::to_string(face_patch_[f]) + " and " +
                           std::to_string(face_patch_[g]) + " touch without an arc between them");
        }
      }
    }
    for (int f = 0; f < nf; ++f)
      if (face_patch_[f] < 0) throw InputError(source + ": face " + std::to_string(f) + " lies in no patch");
  }

  // Node vertices and their corner points.
  for (int c = 0; c < nh; ++c) {
    const int n = mesh.tail(c);
    if (vertex_patch_[n] >= 0) continue;
    // Rotate clockwise from this face to the first edge carrying an arc that
    // ends at n; the leftmost such arc (seen from n) bounds this face's corner.
    Transition to_face;  // frame of face(x) → frame of face(c)
    int x = c, found_arc = -1;
    for (int guard = 0; guard < mesh.valence(n) && found_arc < 0; ++guard) {
      const auto& list = b.edge_arcs[mesh.edge(x)];
      const bool canonical = mesh.edge_halfedge(mesh.edge(x)) == x;
      const int m = static_cast<int>(list.size());
      for (int i = 0; i < m && found_arc < 0; ++i) {
        const ArcOnEdge& entry = list[canonical ? m - 1 - i : i];  // leftmost first, seen along x
        const auto& path = complex_.arcs[entry.arc].path;
        const bool starts = path.front() == n && path[1] == mesh.head(x);
        const bool ends = path.back() == n && path[path.size() - 2] == mesh.head(x);
        if (starts || ends) {
          found_arc = entry.arc;
          const auto [p, k] = starts ? b.left[entry.arc] : b.right[entry.arc];
          if (face_patch_[TriMesh::face(x)] != p)
            throw InputError(b.where(n) + "the patches around this node do not match its arcs");
          corner_point_[c] = to_face.apply(square_corner(k));
          corner_node_[c] = complex_.arcs[entry.arc].nodes[starts ? 0 : 1];
        }
      }
      if (found_arc >= 0) break;
      const int t = mesh.twin(x);
      // Crossing from face(x) into face(t): frame face(t) → face(x) is edge_transition_[x].
      to_face = to_face * edge_transition_[x];
      x = TriMesh::next(t);
    }
    if (found_arc < 0) throw InputError(b.where(n) + "a node vertex without arcs");
  }

}

void Atlas::build_from_ownership(const std::string& source) {
  const mesh::TriMesh& mesh = *mesh_;
  const int nv = mesh.num_vertices(), nf = mesh.num_faces(), nh = mesh.num_halfedges();
  reset_vertex_data();
  Builder b(mesh, complex_, source);
  b.glue_sides(sides_);
  const auto& owner = complex_.vertex_patch;
  const int num_patches = static_cast<int>(complex_.patches.size());
  if (static_cast<int>(owner.size()) != nv) throw InputError(source + ": vertex_patch has the wrong size");
  merged_chain_.assign(mesh.num_edges(), {});
  edge_transition_.assign(nh, Transition{});
  // Face label: the patch owning most of its regular vertices.
  face_patch_.assign(nf, -1);
  for (int f = 0; f < nf; ++f) {
    int votes[3] = {-1, -1, -1};
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.F()(f, k);
      if (vertex_patch_[v] >= 0 && owner[v] >= 0 && owner[v] < num_patches) votes[k] = owner[v];
    }
    for (int k = 0; k < 3 && face_patch_[f] < 0; ++k)
      if (votes[k] >= 0 && (votes[k] == votes[(k + 1) % 3] || votes[k] == votes[(k + 2) % 3])) face_patch_[f] = votes[k];
    for (int k = 0; k < 3 && face_patch_[f] < 0; ++k) face_patch_[f] = votes[k];
  }
  for (bool changed = true; changed;) {  // faces of node vertices only: from a neighbour
    changed = false;
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3 && face_patch_[f] < 0; ++k) {
        const int g = TriMesh::face(mesh.twin(3 * f + k));
        if (face_patch_[g] >= 0) face_patch_[f] = face_patch_[g], changed = true;
      }
  }
  for (int f = 0; f < nf; ++f)
    if (face_patch_[f] < 0) throw InputError(source + ": face " + std::to_string(f) + " lies in no patch");
  // Arcs through each vertex, to tell apart several sides shared by the same two patches.
  std::vector<std::vector<int>> arcs_at(nv);
  for (int a = 0; a < static_cast<int>(complex_.arcs.size()); ++a)
    for (int v : complex_.arcs[a].path) arcs_at[v].push_back(a);
  auto nearest_arc = [&](int h, const std::vector<int>& candidates) {
    std::vector<int> frontier{mesh.tail(h), mesh.head(h)};
    std::vector<char> seen(nv, 0);
    for (int v : frontier) seen[v] = 1;
    for (int radius = 0; radius < 8 && !frontier.empty(); ++radius) {
      for (int v : frontier)
        for (int a : arcs_at[v])
          for (std::size_t i = 0; i < candidates.size(); ++i)
            if (candidates[i] == a) return static_cast<int>(i);
      std::vector<int> next;
      for (int v : frontier)
        for (int w : mesh.one_ring(v))
          if (!seen[w]) seen[w] = 1, next.push_back(w);
      frontier.swap(next);
    }
    return 0;
  };
  for (int e = 0; e < mesh.num_edges(); ++e) {
    const int h = mesh.edge_halfedge(e), t = mesh.twin(h);
    const int alpha = face_patch_[TriMesh::face(h)], beta = face_patch_[TriMesh::face(t)];
    if (alpha == beta) continue;
    std::vector<Transition> options;
    std::vector<int> option_arcs;
    for (int k = 0; k < 4; ++k)
      if (sides_[4 * alpha + k].neighbour == beta) {
        options.push_back(sides_[4 * alpha + k].to_this);
        option_arcs.push_back(complex_.patches[alpha].arcs[k]);
      }
    if (options.empty()) {
      // Not glued directly (degenerate patches in between, or ownership that
      // strays across a node): the shortest composition along the dual graph.
      std::vector<int> reached(num_patches, 0);
      std::vector<std::pair<int, Transition>> queue{{alpha, Transition{}}};
      reached[alpha] = 1;
      for (std::size_t qi = 0; qi < queue.size() && options.empty(); ++qi) {
        const auto [gamma, T] = queue[qi];
        for (int k = 0; k < 4; ++k) {
          const PatchSide& side = sides_[4 * gamma + k];
          if (reached[side.neighbour]) continue;
          reached[side.neighbour] = 1;
          const Transition to_alpha = T * side.to_this;
          if (side.neighbour == beta) {
            options.push_back(to_alpha);
            option_arcs.push_back(complex_.patches[gamma].arcs[k]);
            break;
          }
          queue.push_back({side.neighbour, to_alpha});
        }
      }
    }
    if (options.empty()) options.push_back(Transition{}), option_arcs.push_back(-1);  // another component
    edge_transition_[h] = options[options.size() == 1 ? 0 : nearest_arc(h, option_arcs)];
    edge_transition_[t] = edge_transition_[h].inverse();
  }
  for (int c = 0; c < nh; ++c) {
    const int n = mesh.tail(c);
    if (vertex_patch_[n] >= 0) continue;
    // The corner of this face's patch at n; if the ownership strays so that
    // this patch has no corner here, the nearest face clockwise whose patch has.
    Transition to_face;
    int x = c, corner = -1;
    for (int guard = 0; guard < mesh.valence(n) && corner < 0; ++guard) {
      const int p = face_patch_[TriMesh::face(x)];
      for (int k = 0; k < 4 && corner < 0; ++k)
        if (complex_.nodes[complex_.patches[p].nodes[k]].vertex == n) {
          corner = k;
          corner_point_[c] = to_face.apply(square_corner(k));
          corner_node_[c] = complex_.patches[p].nodes[k];
        }
      to_face = to_face * edge_transition_[x];
      x = TriMesh::next(mesh.twin(x));
    }
    if (corner < 0) {
      ++corner_defects_;
      corner_node_[c] = complex_.patches[face_patch_[TriMesh::face(c)]].nodes[0];
    }
  }
}

int Atlas::build_gauges() {
  const mesh::TriMesh& mesh = *mesh_;
  const int nv = mesh.num_vertices();
  defects_ = corner_defects_;
  // Regular vertices: own chart = the frame of the face of the patch with the
  // largest angle share (the complex's ownership rule), gauges around the fan.
  uv_.assign(nv, Eigen::Vector2d::Zero());
  for (int v = 0; v < nv; ++v) {
    if (vertex_patch_[v] < 0) continue;
    const mesh::HalfedgeFan fan = mesh.outgoing_halfedges(v);
    std::map<int, double> share;
    for (int h : fan) share[face_patch_[TriMesh::face(h)]] += mesh.corner_angle(h);
    int best_patch = -1;
    double best_share = -1;
    for (const auto& [p, s] : share)
      if (s > best_share + 1e-12) best_patch = p, best_share = s;
    int start = 0;
    double best_angle = -1;
    for (int i = 0; i < static_cast<int>(fan.size()); ++i)
      if (face_patch_[TriMesh::face(fan[i])] == best_patch && mesh.corner_angle(fan[i]) > best_angle)
        start = i, best_angle = mesh.corner_angle(fan[i]);
    vertex_patch_[v] = best_patch;
    const int d = static_cast<int>(fan.size());
    gauge_[fan[start]] = Transition{};
    for (int i = 1; i <= d; ++i) {
      const int h = fan[(start + i) % d], prev_h = fan[(start + i - 1) % d];
      const Transition g = edge_transition_[h] * gauge_[prev_h];
      if (i == d) {
        if (!g.same_as(gauge_[h])) ++defects_;
      } else {
        gauge_[h] = g;
      }
    }
  }
  return defects_;
}

Transition Atlas::transition(int h) const {
  return gauge_[h].inverse() * gauge_[TriMesh::next(h)];
}

Eigen::Vector2d Atlas::node_point(int h) const {
  return gauge_[h].inverse().apply(corner_point_[TriMesh::next(h)]);
}

std::array<Eigen::Vector2d, 3> Atlas::face_uv(int f) const {
  std::array<Eigen::Vector2d, 3> q;
  for (int k = 0; k < 3; ++k) {
    const int c = 3 * f + k, v = mesh_->tail(c);
    q[k] = vertex_patch_[v] < 0 ? corner_point_[c] : gauge_[c].apply(uv_[v]);
  }
  return q;
}

std::array<Eigen::Vector2d, 3> Atlas::face_uv_in_vertex_chart(int f, int k) const {
  auto q = face_uv(f);
  const Transition to_vertex = gauge_[3 * f + k].inverse();
  for (auto& x : q) x = to_vertex.apply(x);
  return q;
}

void Atlas::change_chart(int v, int patch, const Transition& S) {
  uv_[v] = S.apply(uv_[v]);
  const Transition S_inv = S.inverse();
  for (int h : mesh_->outgoing_halfedges(v)) gauge_[h] = gauge_[h] * S_inv;
  vertex_patch_[v] = patch;
}

std::vector<std::pair<int, Transition>> Atlas::candidate_charts(int v) const {
  std::vector<std::pair<int, Transition>> out;
  for (int h : mesh_->outgoing_halfedges(v)) {
    const int j = mesh_->head(h);
    if (vertex_patch_[j] >= 0) out.push_back({vertex_patch_[j], transition(h).inverse()});
    out.push_back({face_patch_[TriMesh::face(h)], gauge_[h]});
    const int e = mesh_->edge(h);
    if (merged_chain_[e].empty()) continue;
    // The chain is relative to the face right of the canonical half-edge.
    const int canonical = mesh_->edge_halfedge(e), right_face_h = mesh_->twin(canonical);
    const int corner = mesh_->tail(right_face_h) == v ? right_face_h : TriMesh::next(right_face_h);
    for (const auto& [p, X] : merged_chain_[e]) out.push_back({p, X * gauge_[corner]});
  }
  return out;
}

int Atlas::swap_out_of_range() {
  int swaps = 0;
  bool changed = true;
  while (changed) {
    changed = false;
    for (int v = 0; v < mesh_->num_vertices(); ++v) {
      if (vertex_patch_[v] < 0 || in_unit_square(uv_[v], 1e-9)) continue;
      // Among the charts where v is in range, the one where it is deepest inside.
      double best_depth = -1;
      int best_patch = -1;
      Transition best;
      for (const auto& [p, S] : candidate_charts(v)) {
        const Eigen::Vector2d x = S.apply(uv_[v]);
        if (!in_unit_square(x)) continue;
        const double depth = std::min({x.x(), x.y(), 1 - x.x(), 1 - x.y()});
        if (depth > best_depth) best_depth = depth, best_patch = p, best = S;
      }
      if (best_patch < 0) continue;
      change_chart(v, best_patch, best);
      ++swaps;
      changed = true;
    }
  }
  return swaps;
}

int Atlas::regrow_patches() {
  // Sources: at least this far inside their own square, where no other chart reaches.
  constexpr double kInterior = 0.1;
  const int nv = mesh_->num_vertices();
  std::vector<int> claim(nv, -1);
  std::vector<Transition> to_claim(nv);  // the vertex's chart → the claiming patch's chart
  std::vector<int> frontier;
  for (int v = 0; v < nv; ++v) {
    if (vertex_patch_[v] < 0) continue;
    const Eigen::Vector2d& x = uv_[v];
    if (std::min({x.x(), x.y(), 1 - x.x(), 1 - x.y()}) < kInterior) continue;
    claim[v] = vertex_patch_[v];
    frontier.push_back(v);
  }
  while (!frontier.empty()) {
    std::vector<int> next;
    for (int v : frontier)
      for (int h : mesh_->outgoing_halfedges(v)) {
        const int w = mesh_->head(h);
        if (vertex_patch_[w] < 0 || claim[w] >= 0) continue;
        const Transition T = to_claim[v] * transition(h);
        if (!in_unit_square(T.apply(uv_[w]), 1e-9)) continue;
        claim[w] = claim[v];
        to_claim[w] = T;
        next.push_back(w);
      }
    frontier.swap(next);
  }
  int changes = 0;
  for (int v = 0; v < nv; ++v)
    if (claim[v] >= 0 && claim[v] != vertex_patch_[v]) {
      change_chart(v, claim[v], to_claim[v]);
      ++changes;
    }
  return changes;
}

Eigen::Vector2d Atlas::node_point_from(int v, int n) const {
  const int h = mesh_->halfedge(v, n);
  return node_point(h);
}

bool Atlas::move_node(int from, int to) {
  if (vertex_patch_[from] >= 0 || vertex_patch_[to] < 0) return false;
  const int h_from_to = mesh_->halfedge(from, to);
  if (h_from_to < 0) return false;
  const mesh::HalfedgeFan fan = mesh_->outgoing_halfedges(from);
  int node = -1;
  for (int h : fan) {
    if (node >= 0 && corner_node_[h] != node) return false;  // several nodes share this vertex
    node = corner_node_[h];
    if (mesh_->head(h) != to && vertex_patch_[mesh_->head(h)] < 0) return false;
  }
  // The node's corner in `to`'s chart becomes its point in every face around `to`.
  const Eigen::Vector2d corner = node_point_from(to, from);
  const Eigen::Vector2d from_position = corner_point_[h_from_to];
  for (int h : mesh_->outgoing_halfedges(to)) {
    corner_point_[h] = gauge_[h].apply(corner);
    corner_node_[h] = node;
  }
  vertex_patch_[to] = -1;
  // `from` takes the frame of the face it shares with `to` across h_from_to and
  // is re-gauged counter-clockwise around its fan, through its regular neighbours.
  const int d = static_cast<int>(fan.size());
  int start = 0;
  while (fan[start] != h_from_to) ++start;
  gauge_[h_from_to] = Transition{};
  for (int i = 1; i < d; ++i) {
    const int h = fan[(start + i) % d], prev_h = fan[(start + i - 1) % d];
    // Neighbour k = head(h) is shared with the previous face through corner prev(prev_h).
    gauge_[h] = gauge_[TriMesh::next(h)] * gauge_[TriMesh::prev(prev_h)].inverse() * gauge_[prev_h];
  }
  for (int h : fan) corner_node_[h] = -1;
  vertex_patch_[from] = face_patch_[TriMesh::face(h_from_to)];
  uv_[from] = from_position;
  complex_.nodes[node].vertex = to;
  return true;
}

ChartJacobian chart_jacobian(const Atlas& atlas, int f) {
  const TriMesh& mesh = atlas.mesh();
  const auto q = atlas.face_uv(f);
  const Eigen::Vector3d p0 = mesh.position(mesh.F()(f, 0)), e1 = mesh.position(mesh.F()(f, 1)) - p0,
                        e2 = mesh.position(mesh.F()(f, 2)) - p0;
  ChartJacobian out;
  out.area = 0.5 * e1.cross(e2).norm();
  const double l1 = e1.norm();
  if (!(out.area > 1e-300 && l1 > 0)) return out;
  // The triangle in its own plane (P) and in the chart (Q): J = Q·P⁻¹.
  const Eigen::Vector3d x = e1 / l1;
  const Eigen::Vector3d y = (e2 - e2.dot(x) * x).normalized();
  Eigen::Matrix2d P, Q;
  P << l1, e2.dot(x), 0, e2.dot(y);
  Q.col(0) = q[1] - q[0];
  Q.col(1) = q[2] - q[0];
  out.J = Q * P.inverse();
  return out;
}

}  // namespace ssq::param
