#include "ssq/mesh/remove_zero_area.h"

#include <unordered_map>

namespace ssq::mesh {
namespace {

// A side this much shorter than its triangle's longest is two corners at one point.
constexpr double kCoincidentSide = 1e-6;
// Passes over the zero-area triangles left: a pass edits each triangle at most once.
constexpr int kMaxPasses = 64;

Eigen::Vector3d corner(const Vertices& V, int v) { return V.row(v).transpose(); }

Eigen::Vector3d normal_of(const Vertices& V, const std::array<int, 3>& t) {
  return (corner(V, t[1]) - corner(V, t[0])).cross(corner(V, t[2]) - corner(V, t[0]));
}

// A triangle that replaces `before` keeps the surface's side: not zero-area, not turned over.
bool keeps_side(const Vertices& V, const std::array<int, 3>& after, const Eigen::Vector3d& before) {
  return !is_zero_area(V, after) && normal_of(V, after).dot(before) > 0;
}

std::uint64_t directed(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

int third(const std::array<int, 3>& t, int a, int b) {
  for (int v : t)
    if (v != a && v != b) return v;
  return -1;
}

class Editor {
 public:
  Editor(const Vertices& V, FaceList& faces) : V_(V), faces_(faces), locked_(faces.size(), 0) {
    around_.resize(static_cast<std::size_t>(V.rows()));
    for (std::size_t f = 0; f < faces.size(); ++f) {
      if (faces[f][0] < 0) continue;
      for (int k = 0; k < 3; ++k) {
        half_edges_.emplace(directed(faces[f][k], faces[f][(k + 1) % 3]), static_cast<int>(f));
        around_[faces[f][k]].push_back(static_cast<int>(f));
      }
    }
  }

  enum class Outcome { Done, Deferred, Impossible };

  // The longest side (a, b) of cap t flipped: t and the triangle beyond become two halves of that one.
  Outcome flip(int t, ZeroAreaRemoval& removal) {
    const auto& tri = faces_[t];
    const int k = longest_side(tri);
    const int a = tri[k], b = tri[(k + 1) % 3], m = tri[(k + 2) % 3];
    const auto across = half_edges_.find(directed(b, a));
    if (across == half_edges_.end()) return Outcome::Impossible;
    const int n = across->second;
    if (locked_[t] || locked_[n]) return Outcome::Deferred;
    const int d = third(faces_[n], a, b);
    if (d < 0 || d == m || adjacent(m, d)) return Outcome::Impossible;
    const Eigen::Vector3d side = normal_of(V_, faces_[n]);
    const std::array<int, 3> first = {a, d, m}, second = {d, b, m};
    if (!keeps_side(V_, first, side) || !keeps_side(V_, second, side)) return Outcome::Impossible;
    faces_[t] = first;
    faces_[n] = second;
    locked_[t] = locked_[n] = 1;
    ++removal.flips;
    return Outcome::Done;
  }

  // The shortest side (a, b) of needle t collapsed into its lower-numbered corner.
  Outcome collapse(int t, ZeroAreaRemoval& removal) {
    const auto& tri = faces_[t];
    const int k = shortest_side(tri);
    const int a = tri[k], b = tri[(k + 1) % 3];
    if (side_length(tri, k) > kCoincidentSide * side_length(tri, longest_side(tri))) return Outcome::Impossible;
    const auto across = half_edges_.find(directed(b, a));
    if (across == half_edges_.end()) return Outcome::Impossible;
    const int n = across->second;
    for (int v : {a, b})
      for (int f : around_[v])
        if (locked_[f]) return Outcome::Deferred;
    // Link condition: a and b share no neighbour but the two opposite corners.
    const int c = third(tri, a, b), d = third(faces_[n], a, b);
    if (c == d) return Outcome::Impossible;
    for (int f : around_[a])
      for (int v : faces_[f])
        if (v != a && v != b && v != c && v != d && adjacent(v, b)) return Outcome::Impossible;
    const int keep = std::min(a, b), gone = std::max(a, b);
    std::vector<std::pair<int, std::array<int, 3>>> edited;
    for (int f : around_[gone]) {
      if (f == t || f == n) continue;
      std::array<int, 3> after = faces_[f];
      for (int& v : after) {
        if (v == keep) return Outcome::Impossible;  // a third face on the side (not manifold)
        if (v == gone) v = keep;
      }
      const Eigen::Vector3d before = normal_of(V_, faces_[f]);
      if (!is_zero_area(V_, faces_[f]) && !keeps_side(V_, after, before)) return Outcome::Impossible;
      edited.emplace_back(f, after);
    }
    for (int v : {a, b})
      for (int f : around_[v]) locked_[f] = 1;
    for (const auto& [f, after] : edited) faces_[f] = after;
    faces_[t] = faces_[n] = {-1, -1, -1};
    ++removal.collapses;
    return Outcome::Done;
  }

 private:
  // Side k runs from corner k to corner k + 1.
  double side_length(const std::array<int, 3>& t, int k) const {
    return (corner(V_, t[k]) - corner(V_, t[(k + 1) % 3])).norm();
  }
  int longest_side(const std::array<int, 3>& t) const { return extreme_side(t, true); }
  int shortest_side(const std::array<int, 3>& t) const { return extreme_side(t, false); }
  int extreme_side(const std::array<int, 3>& t, bool longest) const {
    int best = 0;
    for (int k = 1; k < 3; ++k)
      if (longest ? side_length(t, k) > side_length(t, best) : side_length(t, k) < side_length(t, best)) best = k;
    return best;
  }
  bool adjacent(int u, int v) const {
    for (int f : around_[u])
      for (int w : faces_[f])
        if (w == v) return true;
    return false;
  }

  const Vertices& V_;
  FaceList& faces_;
  std::vector<char> locked_;  // edited in this pass: its neighbourhood is stale until the next
  std::unordered_multimap<std::uint64_t, int> half_edges_;
  std::vector<std::vector<int>> around_;
};

}  // namespace

bool is_zero_area(const Vertices& V, const std::array<int, 3>& t) {
  const Eigen::Vector3d a = corner(V, t[0]), b = corner(V, t[1]), c = corner(V, t[2]);
  const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return !((b - a).cross(c - a).norm() > 1e-12 * longest);
}

ZeroAreaRemoval remove_zero_area_triangles(const Vertices& V, FaceList& faces) {
  ZeroAreaRemoval removal;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    std::vector<int> zero_area;
    for (std::size_t f = 0; f < faces.size(); ++f)
      if (faces[f][0] >= 0 && is_zero_area(V, faces[f])) zero_area.push_back(static_cast<int>(f));
    if (zero_area.empty()) return removal;
    Editor editor(V, faces);
    bool progress = false;
    int impossible = -1;
    for (int t : zero_area) {
      if (faces[t][0] < 0 || !is_zero_area(V, faces[t])) continue;  // removed or mended earlier in the pass
      Editor::Outcome outcome = editor.flip(t, removal);
      if (outcome == Editor::Outcome::Impossible) outcome = editor.collapse(t, removal);
      if (outcome == Editor::Outcome::Done) progress = true;
      if (outcome == Editor::Outcome::Impossible && impossible < 0) impossible = t;
    }
    // Only an edit defers another (its neighbourhood is locked until the next pass).
    if (!progress) {
      removal.remaining = impossible;
      return removal;
    }
  }
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (faces[f][0] >= 0 && is_zero_area(V, faces[f])) {
      removal.remaining = static_cast<int>(f);
      break;
    }
  return removal;
}

}  // namespace ssq::mesh
