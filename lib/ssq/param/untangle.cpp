#include "ssq/param/untangle.h"

#include <algorithm>
#include <limits>
#include <vector>

#include "ssq/util/inscribed_disc.h"

namespace ssq::param {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool flipped(const std::array<Eigen::Vector2d, 3>& q) { return cross(q[1] - q[0], q[2] - q[0]) <= 0; }

// The fan of regular vertex v in its chart: per incident face, the half-plane
// of positions of v at which that face keeps a positive area.
struct Fan {
  std::vector<util::HalfPlane> planes;
  Eigen::AlignedBox2d neighbours;
};

Fan fan_of(const Atlas& atlas, int v) {
  const mesh::TriMesh& mesh = atlas.mesh();
  Fan fan;
  for (int h : mesh.outgoing_halfedges(v)) {
    const int f = mesh::TriMesh::face(h), k = h % 3;
    const auto q = atlas.face_uv_in_vertex_chart(f, k);
    const Eigen::Vector2d &a = q[(k + 1) % 3], &b = q[(k + 2) % 3];
    fan.neighbours.extend(a);
    fan.neighbours.extend(b);
    // Area of (u, a, b) ∝ cross(a − u, b − u) = cross(a, b) + u·(a.y − b.y, b.x − a.x).
    if (const auto plane = util::half_plane(Eigen::Vector2d(a.y() - b.y(), b.x() - a.x()), cross(a, b)))
      fan.planes.push_back(*plane);
  }
  return fan;
}

// Flipped faces of the fan, and the smallest signed distance of u to their lines.
std::pair<int, double> fan_state(const Fan& fan, const Eigen::Vector2d& u) {
  int flips = 0;
  double margin = std::numeric_limits<double>::infinity();
  for (const util::HalfPlane& h : fan.planes) {
    const double d = h.normal.dot(u) + h.offset;
    flips += d <= 0;
    margin = std::min(margin, d);
  }
  return {flips, margin};
}

std::vector<int> flipped_faces(const Atlas& atlas) {
  std::vector<int> out;
  for (int f = 0; f < atlas.mesh().num_faces(); ++f)
    if (flipped(atlas.face_uv(f))) out.push_back(f);
  return out;
}

}  // namespace

UntangleResult untangle_charts(Atlas& atlas, int max_sweeps) {
  const mesh::TriMesh& mesh = atlas.mesh();
  UntangleResult result;
  std::vector<int> folds = flipped_faces(atlas);
  result.flipped_before = static_cast<int>(folds.size());
  for (; result.sweeps < max_sweeps && !folds.empty(); ++result.sweeps) {
    std::vector<int> visit;
    for (int f : folds)
      for (int k = 0; k < 3; ++k)
        if (!atlas.is_node_vertex(mesh.F()(f, k))) visit.push_back(mesh.F()(f, k));
    std::sort(visit.begin(), visit.end());
    visit.erase(std::unique(visit.begin(), visit.end()), visit.end());
    long moved = 0;
    for (int v : visit) {
      Fan fan = fan_of(atlas, v);
      const auto [flips, margin] = fan_state(fan, atlas.uv(v));
      if (flips == 0) continue;  // mended by a neighbour's move in this sweep
      const std::size_t own = fan.planes.size();
      const Eigen::Vector2d lo = fan.neighbours.min(), hi = fan.neighbours.max();
      fan.planes.push_back({Eigen::Vector2d(1, 0), -lo.x()});
      fan.planes.push_back({Eigen::Vector2d(-1, 0), hi.x()});
      fan.planes.push_back({Eigen::Vector2d(0, 1), -lo.y()});
      fan.planes.push_back({Eigen::Vector2d(0, -1), hi.y()});
      const auto disc = util::largest_inscribed_disc(fan.planes);
      if (!disc) continue;
      fan.planes.resize(own);
      const auto [flips_after, margin_after] = fan_state(fan, disc->centre);
      if (flips_after < flips || (flips_after == flips && margin_after > margin)) {
        atlas.set_uv(v, disc->centre);
        ++moved;
      }
    }
    result.moves += moved;
    folds = flipped_faces(atlas);
    if (moved == 0) break;
  }
  result.flipped_after = static_cast<int>(folds.size());
  return result;
}

}  // namespace ssq::param
