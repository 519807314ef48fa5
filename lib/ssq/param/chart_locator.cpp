#include "ssq/param/chart_locator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ssq::param {
namespace {

// The chart region kept around each unit square: triangles overlapping it.
constexpr double kMargin = 0.25;
// A point of the square lies in the patch or just across its sides: a triangle
// brought in from further round the dual graph that covers it is an overlap
// of the map (a fold far away), not the place the point belongs to.
constexpr int kMaxDepth = 3;

Eigen::Vector3d barycentric(const std::array<Eigen::Vector2d, 3>& q, const Eigen::Vector2d& x) {
  const Eigen::Vector2d a = q[1] - q[0], b = q[2] - q[0], p = x - q[0];
  const double det = a.x() * b.y() - a.y() * b.x();
  if (std::abs(det) < 1e-300) return {-1, -1, -1};
  const double l1 = (p.x() * b.y() - p.y() * b.x()) / det, l2 = (a.x() * p.y() - a.y() * p.x()) / det;
  return {1 - l1 - l2, l1, l2};
}

Eigen::Vector2d closest_on_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& x) {
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((x - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return a + t * d;
}

}  // namespace

Transition face_transition(const mesh::TriMesh& mesh, const FaceCharts& charts, int h) {
  const int f = mesh::TriMesh::face(h), t = mesh.twin(h), g = mesh::TriMesh::face(t);
  // In f: tail(h) at corner h%3, head at (h+1)%3; in g the same vertices are head(t), tail(t).
  const Eigen::Vector2d af = charts.face_uv[f][h % 3], bf = charts.face_uv[f][(h + 1) % 3];
  const Eigen::Vector2d ag = charts.face_uv[g][(t + 1) % 3], bg = charts.face_uv[g][t % 3];
  Transition best;
  double best_error = std::numeric_limits<double>::infinity();
  for (int r = 0; r < 4; ++r) {
    const double error = (rotate(bg - ag, r) - (bf - af)).norm();
    if (error < best_error) best_error = error, best.rotation = r;
  }
  const Eigen::Vector2d t_raw = af - rotate(ag, best.rotation);
  best.translation = {std::round(t_raw.x()), std::round(t_raw.y())};
  return best;
}

ChartLocator::ChartLocator(const mesh::TriMesh& mesh, const FaceCharts& charts, const std::vector<SideGluing>& sides)
    : mesh_(&mesh), charts_(&charts) {
  const int num_patches = static_cast<int>(sides.size() / 4);
  entries_.assign(num_patches, {});
  buckets_.assign(num_patches, {});
  large_.assign(num_patches, {});
  faces_of_patch_.assign(num_patches, {});
  tried_.assign(mesh.num_faces(), {});
  for (int f = 0; f < mesh.num_faces(); ++f) faces_of_patch_[charts.face_patch[f]].push_back(f);
  resolution_.assign(num_patches, 1);
  // Every patch's growth crosses the edges near it, most edges for several
  // patches: each edge's transition is found once.
  across_.resize(mesh.num_halfedges());
  for (int h = 0; h < mesh.num_halfedges(); ++h) across_[h] = face_transition(mesh, charts, h);
  for (int p = 0; p < num_patches; ++p) build(p, sides);
  tried_ = {};
  across_ = {};
}

void ChartLocator::build(int patch, const std::vector<SideGluing>& sides) {
  const mesh::TriMesh& mesh = *mesh_;
  auto overlaps = [](const std::array<Eigen::Vector2d, 3>& q) {
    const double lo = -kMargin, hi = 1 + kMargin;
    double min_s = q[0].x(), max_s = q[0].x(), min_t = q[0].y(), max_t = q[0].y();
    for (const auto& x : q) {
      min_s = std::min(min_s, x.x()), max_s = std::max(max_s, x.x());
      min_t = std::min(min_t, x.y()), max_t = std::max(max_t, x.y());
    }
    return max_s >= lo && min_s <= hi && max_t >= lo && min_t <= hi;
  };
  // Seeds (own faces, and every neighbour's across each of the sides it is
  // glued along) may repeat a face under different transitions; the breadth
  // first growth then adds only faces not reached yet, so every face comes in
  // along the shortest way through the dual graph ("the shorter way round" a
  // node of valence k ≠ 4) and never wraps around a node back onto the square.
  std::vector<int> touched;
  struct Queued {
    int face;
    Transition to_chart;
    int depth;
  };
  std::vector<Queued> queue;
  bool seeding = true;
  auto offer = [&](int f, const Transition& X, int depth) {
    auto& tried = tried_[f];
    if (!seeding && !tried.empty()) return;
    for (const Transition& Y : tried)
      if (X.same_as(Y)) return;
    if (tried.empty()) touched.push_back(f);
    tried.push_back(X);
    std::array<Eigen::Vector2d, 3> q;
    for (int k = 0; k < 3; ++k) q[k] = X.apply(charts_->face_uv[f][k]);
    if (!overlaps(q)) return;
    entries_[patch].push_back({f, q, depth});
    queue.push_back({f, X, depth});
  };
  // Seeds: the patch's own triangles, and its neighbours' brought in across each side.
  for (int f : faces_of_patch_[patch]) offer(f, Transition{}, 0);
  for (int k = 0; k < 4; ++k)
    for (int f : faces_of_patch_[sides[4 * patch + k].neighbour]) offer(f, sides[4 * patch + k].to_this, 1);
  seeding = false;
  for (std::size_t qi = 0; qi < queue.size(); ++qi) {
    const auto [f, X, depth] = queue[qi];
    if (depth == kMaxDepth) continue;  // further out a covering triangle is an overlap, never the answer
    for (int k = 0; k < 3; ++k) {
      const int h = 3 * f + k;
      offer(mesh::TriMesh::face(mesh.twin(h)), X * across_[h], depth + 1);
    }
  }
  for (int f : touched) tried_[f].clear();
  // Bucket grid over the chart region.
  const int n = std::clamp(static_cast<int>(std::sqrt(entries_[patch].size() / 2.0)), 1, 512);
  resolution_[patch] = n;
  // Cells in compressed rows: counted, then filled in entry order.
  Buckets& grid = buckets_[patch];
  grid.start.assign(static_cast<std::size_t>(n) * n + 1, 0);
  const double lo = -kMargin, span = 1 + 2 * kMargin;
  auto cell = [&](double x) { return std::clamp(static_cast<int>((x - lo) / span * n), 0, n - 1); };
  std::vector<std::array<int, 4>> ranges(entries_[patch].size());  // s0, s1, t0, t1; s0 = -1 for a large one
  for (int i = 0; i < static_cast<int>(entries_[patch].size()); ++i) {
    const auto& q = entries_[patch][i].uv;
    const int s0 = cell(std::min({q[0].x(), q[1].x(), q[2].x()})), s1 = cell(std::max({q[0].x(), q[1].x(), q[2].x()}));
    const int t0 = cell(std::min({q[0].y(), q[1].y(), q[2].y()})), t1 = cell(std::max({q[0].y(), q[1].y(), q[2].y()}));
    // A triangle stretched over much of the chart (a fold) is checked for every query instead.
    if ((s1 - s0 + 1) * (t1 - t0 + 1) > 64) {
      large_[patch].push_back(i);
      ranges[i] = {-1, -1, -1, -1};
      continue;
    }
    ranges[i] = {s0, s1, t0, t1};
    for (int a = s0; a <= s1; ++a)
      for (int b = t0; b <= t1; ++b) ++grid.start[static_cast<std::size_t>(b) * n + a + 1];
  }
  for (std::size_t c = 1; c < grid.start.size(); ++c) grid.start[c] += grid.start[c - 1];
  grid.entries.resize(grid.start.back());
  std::vector<int> fill(grid.start.begin(), grid.start.end() - 1);
  for (int i = 0; i < static_cast<int>(ranges.size()); ++i) {
    const auto [s0, s1, t0, t1] = ranges[i];
    if (s0 < 0) continue;
    for (int a = s0; a <= s1; ++a)
      for (int b = t0; b <= t1; ++b) grid.entries[fill[static_cast<std::size_t>(b) * n + a]++] = i;
  }
}

ChartLocator::Hit ChartLocator::locate(int patch, const Eigen::Vector2d& st) const {
  Hit hit;
  const auto& entries = entries_[patch];
  if (entries.empty()) return hit;
  const int n = resolution_[patch];
  const double lo = -kMargin, span = 1 + 2 * kMargin;
  const int a = std::clamp(static_cast<int>((st.x() - lo) / span * n), 0, n - 1);
  const int b = std::clamp(static_cast<int>((st.y() - lo) / span * n), 0, n - 1);
  // Several triangles can cover the point where the map folds or where
  // faces brought in from far round the dual graph overlap the square: the
  // one nearest the patch in the dual graph wins, then the most interior.
  double best = -std::numeric_limits<double>::infinity();
  int best_depth = std::numeric_limits<int>::max();
  const Buckets& grid = buckets_[patch];
  const std::size_t here = static_cast<std::size_t>(b) * n + a;
  const int* bucket = grid.entries.data();
  const std::array<std::pair<const int*, const int*>, 2> lists = {
      {{bucket + grid.start[here], bucket + grid.start[here + 1]},
       {large_[patch].data(), large_[patch].data() + large_[patch].size()}}};
  for (const auto& [first, last] : lists)
    for (const int* it = first; it != last; ++it) {
      const int i = *it;
      const Eigen::Vector3d l = barycentric(entries[i].uv, st);
      const double m = l.minCoeff();
      const int depth = m >= -1e-9 ? entries[i].depth : std::numeric_limits<int>::max();
      if (depth < best_depth || (depth == best_depth && m > best))
        best = m, best_depth = depth, hit.face = entries[i].face, hit.barycentric = l;
    }
  if (best >= -1e-9) {
    hit.inside = true;
    hit.barycentric = hit.barycentric.cwiseMax(0.0);
    hit.barycentric /= hit.barycentric.sum();
    return hit;
  }
  // Not covered (a fold or a hole in the chart): the nearest triangle among
  // those bucketed in the first ring of cells around the point that has any.
  std::vector<int> candidates(large_[patch]);
  for (int r = 0; r < n && candidates.size() == large_[patch].size(); ++r)
    for (int j = std::max(0, b - r); j <= std::min(n - 1, b + r); ++j)
      for (int i = std::max(0, a - r); i <= std::min(n - 1, a + r); ++i)
        if (std::max(std::abs(i - a), std::abs(j - b)) == r) {
          const std::size_t c = static_cast<std::size_t>(j) * n + i;
          candidates.insert(candidates.end(), bucket + grid.start[c], bucket + grid.start[c + 1]);
        }
  double best_distance = std::numeric_limits<double>::infinity();
  for (int index : candidates) {
    const Entry& e = entries[index];
    Eigen::Vector2d nearest = e.uv[0];
    const Eigen::Vector3d l = barycentric(e.uv, st);
    if (l.minCoeff() >= 0) nearest = st;
    else
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector2d c = closest_on_segment(e.uv[k], e.uv[(k + 1) % 3], st);
        if ((c - st).norm() < (nearest - st).norm()) nearest = c;
      }
    const double d = (nearest - st).norm();
    if (d < best_distance) {
      best_distance = d;
      hit.face = e.face;
      Eigen::Vector3d w = barycentric(e.uv, nearest);
      if (!w.allFinite() || w.minCoeff() < -1e-6) w = Eigen::Vector3d::Constant(1.0 / 3);
      w = w.cwiseMax(0.0);
      hit.barycentric = w / w.sum();
    }
  }
  hit.inside = false;
  return hit;
}

Eigen::Vector3d ChartLocator::position(const Hit& hit) const {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) p += hit.barycentric[k] * mesh_->position(mesh_->F()(hit.face, k));
  return p;
}

}  // namespace ssq::param
