#include "ssq/remesh/smooth_on_surface.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>
#include <utility>
#include <vector>

#include "ssq/quality/quad_quality.h"
#include "ssq/remesh/offset_fit.h"
#include "ssq/quality/surface_projector.h"
#include "ssq/util/log.h"
#include "ssq/util/parallel.h"

namespace ssq::remesh {
namespace {

// A move may lower the worst corner of the quads around a vertex to this
// scaled Jacobian (corner angles between 30° and 150°), not further.
constexpr double kAcceptableJacobian = 0.5;
// Vertices this many edges from a defective quad are moved by the repair.
constexpr int kRadius = 2;
// Where that leaves defects: radii of the regions moved together around
// them, the smoothing steps they take, and how often it is tried.
constexpr int kRegionRadii[] = {2, 4, 8};
constexpr int kRegionIterations = 10;
constexpr int kRegionRounds = 3;
// A harmonic chart maps the 360°/k of surface that each of a valence-k
// node's patches has there onto a right angle, like z ↦ z^(k/4): at valence 8 the
// grid's first ring lands sqrt(1/N) of the way along the arcs instead of
// 1/N, and its quads reach across the surface (3holes at eigenvector 32,
// primal: the node's edges 7 times the median edge, its quads 4.5 % of the
// diagonal off the input; smoothed, 1.7 %). Spokes this many times the
// edges one ring out are shortened (1.25 and 2 gave the same in issue 4's
// sweep), by smoothing the vertices within these radii of the node (also
// 6 and 8 made eight's primal complex at eigenvector 32 valid, 5.6 -> 0.5 %,
// but the driver's bunny 0.38 -> 0.81 % and its wheel 0.44 -> 1.9 %: a
// smoothed region that wide slides off features).
constexpr double kLongSpokes = 1.5;
constexpr int kSpokeRadii[] = {2, 3, 4};
constexpr double kRightAngle = 1.5707963267948966;
constexpr double kDegrees = 57.29577951308232;
// Fairing may bring a quad or an input point this far from the other surface,
// as a fraction of the mean length of the edges at the vertex it moves (but
// never further than the furthest one was before fairing).
constexpr double kFairingTolerance = 0.2;
// A fairing move must lower the angle energy by this much per corner around
// the vertex (radians², about (0.18°)²): Newton steps would otherwise go on
// making ever smaller gains, each paid for with closest-point queries
// (10⁻⁶ took the bunny's fairing from 17.7 to 19.7 s for 0.01° less σ).
constexpr double kLeastEnergyDrop = 1e-5;
// Fitting moves the vertices of quads that are, or leave an input point,
// further than this fraction of their mean edge length from the other
// surface: not the sagitta of sampling a curved surface (e²/8R, a few per
// cent of e where the quads follow it) but a feature the grid steps over.
constexpr double kStrayFraction = 0.2;
// The corners a fitting move may leave: a vertex pulled onto a feature
// stands steeply over its neighbours, whose corners, seen along their own
// normals, narrow (0.2: projected angles between 11.5° and 168.5°).
constexpr double kFittingJacobian = 0.2;
// ... and in a second pass, at the moved vertex itself: on the tip of a horn
// narrower than a quad, the vertex's own corners, seen along the tip's
// normal, are that narrow (0.02: projected angles above about 1°), still
// valid, and the horn is no longer cut off. Only a second pass: allowed
// from the start, such moves take the place of better ones (fandisk's
// Hausdorff distance 1.2 -> 1.6 % instead of 0.7 %).
constexpr double kTipJacobian = 0.02;
// Side ratio (shortest over longest side of a quad) that a move may leave,
// unless the quad was already below it (and then no lower): corner angles
// and scaled Jacobians do not see a side collapsing, and the angle energy
// drops by collapsing one (unbounded, fairing left 218 of spot's 2,560 quads
// at eigenfunction 40 below 0.001; the raw grid's lowest there is 0.12).
// Repair: down to degenerate, not below (0.1 here left a flipped face or
// inverted corners in 4 runs of issue 4's sweep that are valid without it).
// Fitting: a vertex pulled onto a horn tip stands on long thin quads (0.1
// here cut spot's horn at eigenfunction 32: Hausdorff 1.1 -> 3.3 %).
// Fairing: right angles are also had by stretching quads into thin
// rectangles where the charts shear (spot at eigenfunction 40: with 0.1,
// 323 quads of 2,560 between 0.10 and 0.15, from 3 before fairing; angle σ
// 9.01° against 9.20° at 0.25).
constexpr double kRepairSideRatio = quality::kDegenerateSideRatio;
constexpr double kFittingSideRatio = 0.02;
constexpr double kFairingSideRatio = 0.25;
// Vertices of a block, in which fitting and fairing move vertices one after
// the other while other threads move those of other blocks: small enough
// for many blocks to share out, large enough that a sweep still carries a
// move's effect far (a shear spread over a whole patch is undone only when
// neighbour after neighbour moves on what the previous one did).
constexpr std::size_t kBlockVertices = 512;
// Levels of blocks; the last one is visited by one thread.
constexpr int kLevels = 4;
// Closest-point queries handed to a thread at a time.
constexpr long kQueryChunk = 1024;

// What a vertex move changes in the quads around it.
struct LocalShape {
  int defects = 0;  // inverted corners + flipped faces + degenerate quads
  // Smallest corner scaled Jacobian of the corners at shape_of()'s `centre`, and of the others.
  double worst_at_centre = std::numeric_limits<double>::infinity();
  double worst_elsewhere = std::numeric_limits<double>::infinity();
  double angle_energy = 0;  // Σ (corner angle − 90°)², radians²
  int corners = 0;
  double shortest_side_ratio = 1;  // smallest quality::side_ratio of the faces
  double worst() const { return std::min(worst_at_centre, worst_elsewhere); }  // of all corners
  // Whether `after`, in place of this, leaves every quad's side ratio at `least` or more, or no lower than before.
  bool keeps_sides(const LocalShape& after, double least) const {
    return after.shortest_side_ratio >= std::min(shortest_side_ratio, least);
  }
};

// A quad mesh lying on a triangle surface, its vertices movable on it.
class QuadsOnSurface {
 public:
  QuadsOnSurface(const mesh::TriMesh& surface, mesh::PolygonSoup& quads, int threads)
      : quads_(quads), projector_(surface), threads_(threads), neighbours_(quads.V.rows()), incident_(quads.V.rows()) {
    const int nv = static_cast<int>(quads.V.rows());
    for (int f = 0; f < static_cast<int>(quads.faces.size()); ++f) {
      const auto& face = quads.faces[f];
      for (std::size_t k = 0; k < face.size(); ++k) {
        incident_[face[k]].push_back(f);
        const int a = face[k], b = face[(k + 1) % face.size()];
        neighbours_[a].push_back(b);
        neighbours_[b].push_back(a);
      }
    }
    for (auto& list : neighbours_) {
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
    normal_.assign(nv, Eigen::Vector3d::Zero());
    measured_.resize(quads.faces.size());
    util::parallel_for(
        nv, threads_,
        [&](long v) {
          if (!incident_[v].empty()) normal_[v] = projector_.normal_at(projector_.closest_point(position(v)));
        },
        kQueryChunk);
  }

  // visit(v) for every v of `active`, level by level, the blocks of a level
  // in parallel and the vertices of a block in index order. A visit reads
  // and moves only v and the quads around it, which no vertex of another
  // block of its level has, so the outcome does not depend on the thread
  // count. Returns what each visit returned, in the order of `active`.
  template <class Visit>
  auto visit_independently(const std::vector<int>& active, const Visit& visit) {
    if (blocks_.empty()) build_blocks();  // only fitting and fairing need them
    std::vector<decltype(visit(0))> outcomes(active.size());
    std::vector<std::vector<std::vector<std::size_t>>> members(blocks_.size());
    for (std::size_t level = 0; level < blocks_.size(); ++level) members[level].resize(blocks_[level]);
    for (std::size_t i = 0; i < active.size(); ++i) members[level_[active[i]]][block_[active[i]]].push_back(i);
    for (const auto& level : members)
      util::parallel_for(static_cast<long>(level.size()), threads_, [&](long b) {
        for (std::size_t i : level[b]) outcomes[i] = visit(active[i]);
      });
    return outcomes;
  }

  int vertices() const { return static_cast<int>(quads_.V.rows()); }
  const std::vector<int>& neighbours(int v) const { return neighbours_[v]; }
  const std::vector<int>& incident(int v) const { return incident_[v]; }
  Eigen::Vector3d position(int v) const { return quads_.V.row(v).transpose(); }

  // \pre v has neighbours.
  Eigen::Vector3d neighbour_mean(int v) const {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int w : neighbours_[v]) mean += position(w);
    return mean / static_cast<double>(neighbours_[v].size());
  }

  // The tangential part of the step from v to its neighbours' mean.
  Eigen::Vector3d step_to_mean(int v) const {
    const Eigen::Vector3d d = neighbour_mean(v) - position(v), n = normal_[v];
    return d - d.dot(n) * n;
  }

  // Candidate moves of v within its tangent plane: the smoothing step towards
  // the mean of its neighbours, shorter and longer ones, and half way towards
  // each neighbour (which can untangle a fold or straighten a corner the mean cannot).
  std::vector<Eigen::Vector3d> candidate_moves(int v, double step, bool parallelogram) const {
    const Eigen::Vector3d p = position(v);
    const Eigen::Vector3d n = normal_[v];
    auto tangential = [&](const Eigen::Vector3d& d) { return Eigen::Vector3d(d - d.dot(n) * n); };
    const Eigen::Vector3d d = step_to_mean(v);
    std::vector<Eigen::Vector3d> moves = {step * d, d, 0.25 * d};
    for (int w : neighbours_[v]) moves.push_back(0.5 * tangential(position(w) - p));
    if (parallelogram) {
      // And towards (and half way to) the mean of the points that would make
      // each quad around v a parallelogram: on a regular grid, the orthogonal one.
      Eigen::Vector3d target_point = Eigen::Vector3d::Zero();
      int count = 0;
      for (int f : incident_[v]) {
        const auto& face = quads_.faces[f];
        if (face.size() != 4) continue;
        const int k = static_cast<int>(std::find(face.begin(), face.end(), v) - face.begin());
        target_point += position(face[(k + 1) % 4]) + position(face[(k + 3) % 4]) - position(face[(k + 2) % 4]);
        ++count;
      }
      if (count > 0) {
        const Eigen::Vector3d to_parallelogram = tangential(target_point / count - p);
        moves.push_back(to_parallelogram);
        moves.push_back(0.5 * to_parallelogram);
      }
    }
    return moves;
  }

  // The Newton step of the corner-angle energy of the quads around v over its
  // tangent-plane displacement (gradient and Hessian by central differences,
  // v held off the surface meanwhile), and half of it; a gradient step where
  // the Hessian is not positive definite. At most half the mean edge length.
  std::vector<Eigen::Vector3d> newton_moves(int v) {
    const Eigen::Vector3d p = position(v), n = normal_[v];
    const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    const double reach = 0.5 * mean_edge(v), h = 1e-3 * reach;
    if (!(h > 0)) return {};
    auto energy = [&](double x, double y) {
      quads_.V.row(v) = (p + x * t1 + y * t2).transpose();
      return shape_of(incident_[v], false).angle_energy;
    };
    const double here = energy(0, 0), right = energy(h, 0), left = energy(-h, 0), up = energy(0, h), down = energy(0, -h);
    const double mixed = (energy(h, h) - energy(h, -h) - energy(-h, h) + energy(-h, -h)) / (4 * h * h);
    quads_.V.row(v) = p.transpose();
    const Eigen::Vector2d gradient((right - left) / (2 * h), (up - down) / (2 * h));
    Eigen::Matrix2d hessian;
    hessian << (right - 2 * here + left) / (h * h), mixed, mixed, (up - 2 * here + down) / (h * h);
    if (!(gradient.norm() > 0) || !gradient.allFinite() || !hessian.allFinite()) return {};
    Eigen::Vector2d step;
    const Eigen::LLT<Eigen::Matrix2d> llt(hessian);
    if (llt.info() == Eigen::Success) step = -llt.solve(gradient);
    else step = -reach * gradient.normalized();
    if (step.norm() > reach) step *= reach / step.norm();
    const Eigen::Vector3d move = step.x() * t1 + step.y() * t2;
    return {move, 0.5 * move};
  }

  // Puts v at the surface point nearest p + move.
  void move(int v, const Eigen::Vector3d& p, const Eigen::Vector3d& move) {
    const quality::ClosestPoint moved = projector_.closest_point(p + move);
    quads_.V.row(v) = moved.point.transpose();
    normal_[v] = projector_.normal_at(moved);
  }
  void place(int v, const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
    quads_.V.row(v) = point.transpose();
    normal_[v] = normal;
  }
  const Eigen::Vector3d& normal(int v) const { return normal_[v]; }

  double mean_edge(int v) const {
    double sum = 0;
    for (int w : neighbours_[v]) sum += (position(w) - position(v)).norm();
    return neighbours_[v].empty() ? 0.0 : sum / static_cast<double>(neighbours_[v].size());
  }

  // Lists every vertex and triangle centroid of the input (its points) under
  // the quad nearest to it, the quad that answers for it in closeness(), and
  // caches every quad's chord_of() for remember().
  void assign_surface_points(const mesh::TriMesh& surface) {
    const quality::Triangulation split = quality::split_faces(quads_);
    const quality::TriangleBvh bvh(quads_.V, split.triangles);
    const int nv = surface.num_vertices();
    std::vector<Eigen::Vector3d> points(nv + surface.num_faces());
    points.reserve(points.size() + surface.num_halfedges() / 2);  // and the edge midpoints below
    for (int i = 0; i < nv; ++i) points[i] = surface.position(i);
    for (int f = 0; f < surface.num_faces(); ++f)
      points[nv + f] = (surface.position(surface.F()(f, 0)) + surface.position(surface.F()(f, 1)) +
                        surface.position(surface.F()(f, 2))) / 3.0;
    // Edge midpoints too: on a crease (a CAD part's sharp edge) the input's
    // farthest points lie along its edges, between vertices and away from
    // every centroid (fandisk: 9 % further after fairing without them).
    for (int h = 0; h < surface.num_halfedges(); ++h)
      if (surface.tail(h) < surface.head(h))
        points.push_back(0.5 * (surface.position(surface.tail(h)) + surface.position(surface.head(h))));
    std::vector<int> nearest(points.size());
    util::parallel_for(
        static_cast<long>(points.size()), threads_,
        [&](long i) { nearest[i] = split.face_of_triangle[bvh.closest_point(points[i]).triangle]; }, kQueryChunk);
    assigned_.assign(quads_.faces.size(), {});
    for (std::size_t i = 0; i < points.size(); ++i) assigned_[nearest[i]].push_back(points[i]);
    chord_.resize(quads_.faces.size());
    util::parallel_for(
        static_cast<long>(quads_.faces.size()), threads_, [&](long f) { chord_[f] = chord_of(static_cast<int>(f)); },
        kQueryChunk);
  }

  // The largest distance closeness() measures anywhere on the mesh.
  double largest_deviation() const {
    double largest = 0;
    for (int f = 0; f < static_cast<int>(quads_.faces.size()); ++f) {
      largest = std::max(largest, chord_[f]);
      for (const Eigen::Vector3d& q : assigned_[f]) largest = std::max(largest, distance_to_quad(q, f));
    }
    return largest;
  }

  // How close the quads around v are to the surface, both ways: per incident
  // quad its chord_of(); per input point assigned to one of them its
  // distance to the nearest of them (and which that is).
  struct Closeness {
    std::vector<double> chord;
    std::vector<double> input;
    std::vector<int> nearest;  // index into incident(v)
    double largest() const {
      double d = 0;
      for (double x : chord) d = std::max(d, x);
      for (double x : input) d = std::max(d, x);
      return d;
    }
  };
  Closeness closeness(int v) const {
    Closeness c = input_closeness(v);
    for (int f : incident_[v]) c.chord.push_back(chord_of(f));
    return c;
  }
  // closeness(v).largest() where v stands now, from the cached chords (exact:
  // every kept move updates those of its quads through reassign()), without
  // the closest-point queries that recomputing them takes.
  double largest_around(int v) const {
    Closeness c = input_closeness(v);
    for (int f : incident_[v]) c.chord.push_back(chord_[f]);
    return c.largest();
  }
  // The input half of closeness(v).
  Closeness input_closeness(int v) const {
    Closeness c;
    const std::vector<int>& faces = incident_[v];
    // Each quad split once for all the points, with its bounding box: a quad
    // whose box is no nearer than the nearest so far cannot replace it.
    std::vector<std::vector<quality::Triangle>> pieces(faces.size());
    std::vector<Eigen::AlignedBox3d> boxes(faces.size());
    for (std::size_t i = 0; i < faces.size(); ++i) {
      pieces[i] = quality::split_face(quads_.V, quads_.faces[faces[i]]);
      for (int w : quads_.faces[faces[i]]) boxes[i].extend(position(w));
    }
    for (int f : faces)
      for (const Eigen::Vector3d& q : assigned_[f]) {
        double nearest = std::numeric_limits<double>::infinity();
        int which = 0;
        for (std::size_t i = 0; i < faces.size(); ++i) {
          if (std::sqrt(boxes[i].squaredExteriorDistance(q)) >= nearest) continue;
          const double d = distance_to_triangles(q, pieces[i]);
          if (d < nearest) nearest = d, which = static_cast<int>(i);
        }
        c.input.push_back(nearest);
        c.nearest.push_back(which);
      }
    return c;
  }
  // The input point assigned to a quad around v that lies furthest from it, and that distance.
  std::pair<Eigen::Vector3d, double> farthest_point(int v) const {
    std::pair<Eigen::Vector3d, double> farthest{position(v), 0.0};
    for (int f : incident_[v])
      for (const Eigen::Vector3d& q : assigned_[f]) {
        const double d = distance_to_quad(q, f);
        if (d > farthest.second) farthest = {q, d};
      }
    return farthest;
  }
  // Whether quad f or an input point assigned to it is further than
  // `fraction` of f's mean edge length from the other surface.
  bool strays(int f, double fraction) const {
    const auto& face = quads_.faces[f];
    double perimeter = 0;
    for (std::size_t k = 0; k < face.size(); ++k) perimeter += (position(face[(k + 1) % face.size()]) - position(face[k])).norm();
    const double limit = fraction * perimeter / static_cast<double>(face.size());
    if (chord_[f] > limit) return true;
    for (const Eigen::Vector3d& q : assigned_[f])
      if (distance_to_quad(q, f) > limit) return true;
    return false;
  }

  // Whether no quad and no input point is further from the other surface
  // than before, or than `tolerance`. An input point's distance before is to
  // the quad it is assigned to: it bounds its distance to the whole quad
  // mesh, and no move can raise that bound above `tolerance` unnoticed.
  bool no_further(int v, const Closeness& before, const Closeness& after, double tolerance) const {
    const std::vector<int>& faces = incident_[v];
    for (std::size_t i = 0; i < faces.size(); ++i)
      if (after.chord[i] > std::max(before.chord[i], tolerance)) return false;
    for (std::size_t j = 0; j < after.input.size(); ++j)
      if (after.input[j] > std::max(before.input[j], tolerance)) return false;
    return true;
  }
  // The state around v that a move will be judged against: the cached
  // chords, and each input point's distance to the quad it is assigned to.
  Closeness remember(int v) const {
    Closeness c;
    for (int f : incident_[v]) c.chord.push_back(chord_[f]);
    for (int f : incident_[v])
      for (const Eigen::Vector3d& q : assigned_[f]) c.input.push_back(distance_to_quad(q, f));
    return c;
  }
  // After a kept move: every input point around v answers to its nearest quad.
  void reassign(int v, const Closeness& kept) {
    const std::vector<int>& faces = incident_[v];
    std::vector<std::vector<Eigen::Vector3d>> moved(faces.size());
    std::size_t j = 0;
    for (int f : faces)
      for (const Eigen::Vector3d& q : assigned_[f]) moved[kept.nearest[j++]].push_back(q);
    for (std::size_t i = 0; i < faces.size(); ++i) {
      assigned_[faces[i]] = std::move(moved[i]);
      chord_[faces[i]] = kept.chord[i];
    }
  }

  // Inverted corners (scaled Jacobian against the surface normal ≤ 0),
  // flipped faces and degenerate quads (as ssq-quality decides them) among
  // `faces`, their worst corner, side ratio and angle energy; without flips,
  // no closest-point query.
  LocalShape shape_of(const std::vector<int>& faces, bool with_flips = true, int centre = -1) const {
    LocalShape s;
    for (int f : faces) {
      const auto& face = quads_.faces[f];
      const std::size_t n = face.size();
      for (std::size_t k = 0; k < n; ++k) {
        const Eigen::Vector3d p = position(face[k]);
        const Eigen::Vector3d e1 = position(face[(k + 1) % n]) - p, e2 = position(face[(k + n - 1) % n]) - p;
        const Eigen::Vector3d cross = e1.cross(e2);
        const double lengths = e1.norm() * e2.norm();
        const double jacobian = lengths > 0 ? cross.dot(normal_[face[k]]) / lengths : 0.0;
        s.defects += jacobian <= 0;
        double& worst_here = face[k] == centre ? s.worst_at_centre : s.worst_elsewhere;
        worst_here = std::min(worst_here, jacobian);
        const double deviation = std::atan2(cross.norm(), e1.dot(e2)) - kRightAngle;
        s.angle_energy += deviation * deviation;
        ++s.corners;
      }
      const double ratio = quality::side_ratio(quads_.V, face);
      s.shortest_side_ratio = std::min(s.shortest_side_ratio, ratio);
      s.defects += n == 4 && ratio < quality::kDegenerateSideRatio;
      if (with_flips) s.defects += projector_.opposes(quads_.V, face);
    }
    return s;
  }

 private:
  // The levels and blocks of visit_independently().
  void build_blocks() {
    const int nv = vertices();
    // Level by level, blocks of about kBlockVertices of the vertices no
    // earlier level took, grown breadth first along their edges from the
    // lowest one not in a block yet; a level takes the vertices whose quads
    // have no such vertex in another block. The last level takes the rest,
    // as one block.
    level_.assign(nv, 0);
    block_.assign(nv, 0);
    std::vector<char> open(nv, 1);
    std::vector<int> grown(nv, -1), queue;
    for (int level = 0, left = nv; left > 0; ++level) {
      if (level == kLevels - 1) {
        for (int v = 0; v < nv; ++v)
          if (open[v]) level_[v] = level, block_[v] = 0;
        blocks_.push_back(1);
        break;
      }
      int blocks = 0;
      for (int seed = 0; seed < nv; ++seed) {
        if (!open[seed] || grown[seed] >= 0) continue;
        queue.assign(1, seed);
        grown[seed] = blocks;
        for (std::size_t i = 0; i < queue.size() && queue.size() < kBlockVertices; ++i)
          for (int w : neighbours_[queue[i]])
            if (open[w] && grown[w] < 0 && queue.size() < kBlockVertices) {
              grown[w] = blocks;
              queue.push_back(w);
            }
        ++blocks;
      }
      std::vector<int> taken;
      for (int v = 0; v < nv; ++v) {
        if (!open[v]) continue;
        bool inner = true;
        for (int f : incident_[v])
          for (int w : quads_.faces[f]) inner = inner && (!open[w] || grown[w] == grown[v]);
        if (inner) taken.push_back(v);
      }
      for (int v : taken) open[v] = 0, level_[v] = level, block_[v] = grown[v];
      for (int v = 0; v < nv; ++v) grown[v] = -1;
      left -= static_cast<int>(taken.size());
      blocks_.push_back(blocks);
    }
  }

  double distance_to_surface(const Eigen::Vector3d& p) const { return (projector_.closest_point(p).point - p).norm(); }
  // The largest distance from the surface of quad f's edge midpoints and of
  // the midpoints and centroids of the triangles ssq-quality cuts it into.
  // Points measured again at the same place (the sides and the piece of a
  // quad away from the vertex a move tries) take their distance from
  // f's entries in measured_ instead of a closest-point query; the entries
  // are then those of this call. Only the quads around one vertex are asked
  // for at a time by a visit, and no other visit's, so the cache is safe
  // under visit_independently().
  double chord_of(int f) const {
    const auto& face = quads_.faces[f];
    std::vector<std::pair<Eigen::Vector3d, double>>& known = measured_[f];
    std::vector<std::pair<Eigen::Vector3d, double>> now;
    double chord = 0;
    auto measure = [&](const Eigen::Vector3d& p) {
      const auto same = std::find_if(known.begin(), known.end(), [&](const auto& entry) { return entry.first == p; });
      now.emplace_back(p, same != known.end() ? same->second : distance_to_surface(p));
      chord = std::max(chord, now.back().second);
    };
    for (std::size_t k = 0; k < face.size(); ++k) measure(0.5 * (position(face[k]) + position(face[(k + 1) % face.size()])));
    const std::vector<quality::Triangle> pieces = quality::split_face(quads_.V, face);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const auto& t = pieces[i];
      measure((position(t[0]) + position(t[1]) + position(t[2])) / 3.0);
      // The split diagonals; the last piece's t0–t2 is a side of the face, measured above.
      if (i + 1 < pieces.size()) measure(0.5 * (position(t[0]) + position(t[2])));
    }
    known = std::move(now);
    return chord;
  }
  double distance_to_quad(const Eigen::Vector3d& q, int f) const {
    return distance_to_triangles(q, quality::split_face(quads_.V, quads_.faces[f]));
  }
  double distance_to_triangles(const Eigen::Vector3d& q, const std::vector<quality::Triangle>& triangles) const {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& t : triangles)
      nearest = std::min(nearest,
                         quality::closest_point_on_triangle(q, position(t[0]), position(t[1]), position(t[2])).squared_distance);
    return std::sqrt(nearest);
  }

  mesh::PolygonSoup& quads_;
  const quality::SurfaceProjector projector_;
  const int threads_;
  std::vector<std::vector<int>> neighbours_, incident_;
  std::vector<Eigen::Vector3d> normal_;
  std::vector<std::vector<Eigen::Vector3d>> assigned_;  // per quad, see assign_surface_points()
  std::vector<double> chord_;                            // per quad, see assign_surface_points()
  mutable std::vector<std::vector<std::pair<Eigen::Vector3d, double>>> measured_;  // per quad, see chord_of()
  std::vector<int> level_, block_;                       // per vertex, see visit_independently()
  std::vector<int> blocks_;                              // per level
};

}  // namespace

SmoothingResult smooth_on_surface(const mesh::TriMesh& surface, mesh::PolygonSoup& quads, int sweeps, int threads,
                                  double step) {
  SmoothingResult result;
  QuadsOnSurface on(surface, quads, threads);
  const int nv = on.vertices();
  // Defects per face, kept up to date as vertices move (a move changes only the faces around it).
  std::vector<int> face_defects(quads.faces.size());
  util::parallel_for(
      static_cast<long>(face_defects.size()), threads,
      [&](long f) { face_defects[f] = on.shape_of({static_cast<int>(f)}).defects; }, kQueryChunk);
  auto total_defects = [&] {
    long total = 0;
    for (int d : face_defects) total += d;
    return total;
  };

  // The vertices within `radius` edges of the vertices of `faces`, ascending.
  // `distance` is all −1 between calls: the region step calls this per
  // cluster of defects, and a fresh array per call would cost the whole mesh each time.
  std::vector<int> distance(nv, -1);
  auto vertices_near = [&](const std::vector<int>& faces, int radius) {
    std::vector<int> found;
    for (int f : faces)
      for (int v : quads.faces[f])
        if (distance[v] < 0) {
          distance[v] = 0;
          found.push_back(v);
        }
    for (std::size_t i = 0; i < found.size(); ++i)
      if (distance[found[i]] < radius)
        for (int w : on.neighbours(found[i]))
          if (distance[w] < 0) {
            distance[w] = distance[found[i]] + 1;
            found.push_back(w);
          }
    for (int v : found) distance[v] = -1;
    std::sort(found.begin(), found.end());
    return found;
  };
  // The vertices within kRadius edges of a flipped quad or one with an inverted corner.
  auto near_defects = [&] {
    std::vector<int> defective;
    for (std::size_t f = 0; f < face_defects.size(); ++f)
      if (face_defects[f] > 0) defective.push_back(static_cast<int>(f));
    return vertices_near(defective, kRadius);
  };

  // One vertex at a time, near every defect, until none is left or no vertex
  // moves (moves that keep the defects wander, and sometimes find a way out
  // only after tens of sweeps).
  auto vertex_sweeps = [&] {
    for (int sweep = 0; sweep < sweeps; ++sweep) {
      const std::vector<int> region = near_defects();
      if (region.empty()) break;
      long kept = 0;
      for (int v : region) {
        if (on.neighbours(v).empty()) continue;
        const Eigen::Vector3d p = on.position(v), old_normal = on.normal(v);
        const LocalShape before = on.shape_of(on.incident(v));
        LocalShape best = before;
        Eigen::Vector3d best_point = p, best_normal = old_normal;
        bool found = false;
        std::vector<Eigen::Vector3d> moves = on.candidate_moves(v, step, false);
        // And to the mean itself: on a spine narrower than a quad the tangent
        // plane at the tip meets the surface only near the tip, so tangential
        // steps barely move vertices collapsed onto it.
        moves.push_back(on.neighbour_mean(v) - p);
        for (const Eigen::Vector3d& move : moves) {
          on.move(v, p, move);
          const LocalShape after = on.shape_of(on.incident(v));
          const bool acceptable = before.keeps_sides(after, kRepairSideRatio) &&
                                  (after.defects < before.defects ||
                                   (after.defects == before.defects &&
                                    after.worst() >= std::min(before.worst(), kAcceptableJacobian)));
          // The first acceptable move (the plain smoothing step when it is), unless a later one leaves fewer defects.
          if (acceptable && (!found || after.defects < best.defects)) {
            best = after;
            best_point = on.position(v);
            best_normal = on.normal(v);
            found = true;
          }
          if (found && best.defects == 0) break;
        }
        on.place(v, best_point, best_normal);
        kept += found;
        if (found)
          for (int f : on.incident(v)) face_defects[f] = on.shape_of({f}).defects;
      }
      result.moves += kept;
      if (kept == 0) break;  // the next sweep would see the same and do the same
    }
  };

  // The vertices of `region` (and no other) take kRegionIterations
  // Gauss–Seidel steps towards their neighbours' mean in the tangent plane,
  // projected onto the surface; kept when accept(defects before, after) of
  // the quads around them says so, undone otherwise.
  auto smooth_region = [&](const std::vector<int>& region, const auto& accept) {
    std::vector<int> faces;
    for (int v : region) faces.insert(faces.end(), on.incident(v).begin(), on.incident(v).end());
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    long before = 0;
    for (int f : faces) before += face_defects[f];
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> saved;
    for (int v : region) saved.emplace_back(on.position(v), on.normal(v));
    // Tangential steps: steps to the mean itself let a whole region slide
    // off a horn and cut it off (spot, eigenfunction 32: Hausdorff 1.0 -> 7.3 %).
    for (int iteration = 0; iteration < kRegionIterations; ++iteration)
      for (int v : region)
        if (!on.neighbours(v).empty()) on.move(v, on.position(v), on.step_to_mean(v));
    std::vector<int> after_defects(faces.size());
    long after = 0;
    for (std::size_t i = 0; i < faces.size(); ++i) after += after_defects[i] = on.shape_of({faces[i]}).defects;
    if (accept(before, after)) {
      for (std::size_t i = 0; i < faces.size(); ++i) face_defects[faces[i]] = after_defects[i];
      result.moves += static_cast<long>(region.size());
      return true;
    }
    for (std::size_t i = 0; i < region.size(); ++i) on.place(region[i], saved[i].first, saved[i].second);
    return false;
  };

  // Where single moves are stuck (each would make a defect worse before the
  // next could mend it: a quad stretched over a tip, a collapsed edge), the
  // vertices within r edges of a cluster of defects are smoothed together,
  // the rest fixed; kept when the quads around them have fewer defects, for
  // the smallest r of kRegionRadii that does it.
  auto region_moves = [&] {
    long mended = 0;
    std::vector<char> done(face_defects.size(), 0);
    for (std::size_t seed = 0; seed < face_defects.size(); ++seed) {
      if (face_defects[seed] == 0 || done[seed]) continue;
      // The cluster: defective quads reached from `seed` through shared vertices.
      std::vector<int> cluster = {static_cast<int>(seed)};
      done[seed] = 1;
      for (std::size_t i = 0; i < cluster.size(); ++i)
        for (int v : quads.faces[cluster[i]])
          for (int f : on.incident(v))
            if (face_defects[f] > 0 && !done[f]) {
              done[f] = 1;
              cluster.push_back(f);
            }
      for (int radius : kRegionRadii)
        if (smooth_region(vertices_near(cluster, radius), [](long before, long after) { return after < before; })) {
          ++mended;
          break;
        }
    }
    return mended;
  };

  // Spokes: at an irregular vertex (a node of the complex, the only ones
  // the grid has) whose edges are over kLongSpokes times as long as the
  // edges one ring out, the vertices within r edges of it, not itself, are
  // smoothed together; kept when its edges shorten and no quad around them
  // gains a defect, for the smallest r of kSpokeRadii that does it.
  auto mean_edge_away_from = [&](int v, int node) {
    double sum = 0;
    int count = 0;
    for (int w : on.neighbours(v))
      if (w != node) {
        sum += (on.position(w) - on.position(v)).norm();
        ++count;
      }
    return count ? sum / count : 0.0;
  };
  auto shorten_spokes = [&] {
    for (int node = 0; node < nv; ++node) {
      if (on.incident(node).size() == 4 || on.incident(node).empty()) continue;
      const double spokes = on.mean_edge(node);
      double outer = 0;
      for (int w : on.neighbours(node)) outer += mean_edge_away_from(w, node);
      outer /= static_cast<double>(on.neighbours(node).size());
      if (!(spokes > kLongSpokes * outer)) continue;
      for (int radius : kSpokeRadii) {
        std::vector<int> region = vertices_near(on.incident(node), radius);
        region.erase(std::remove(region.begin(), region.end(), node), region.end());
        if (smooth_region(region, [&](long before, long after) {
              return after <= before && on.mean_edge(node) < spokes;
            }))
          break;
      }
    }
  };

  result.defects_before = total_defects();
  shorten_spokes();
  vertex_sweeps();
  for (int round = 0; round < kRegionRounds && total_defects() > 0 && region_moves() > 0; ++round) vertex_sweeps();
  result.defects_after = total_defects();
  return result;
}

FittingResult fit_to_surface(const mesh::TriMesh& surface, mesh::PolygonSoup& quads, int sweeps, int threads) {
  FittingResult result;
  QuadsOnSurface on(surface, quads, threads);
  on.assign_surface_points(surface);
  result.largest_before = on.largest_deviation();
  // The vertices of the stray quads among `faces`, in index order.
  auto stray_vertices = [&](const std::vector<int>& faces) {
    std::vector<int> vertices;
    for (int f : faces)
      if (on.strays(f, kStrayFraction)) vertices.insert(vertices.end(), quads.faces[f].begin(), quads.faces[f].end());
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    return vertices;
  };
  // Moves v as fitting does, its own corners down to centre_limit; whether it moved.
  auto fit = [&](int v, double centre_limit) -> char {
    if (on.neighbours(v).empty()) return false;
    const auto [target, distance] = on.farthest_point(v);
    if (distance <= kStrayFraction * on.mean_edge(v)) return false;
    const Eigen::Vector3d p = on.position(v), old_normal = on.normal(v);
    const LocalShape before = on.shape_of(on.incident(v), true, v);
    double best = on.largest_around(v);
    Eigen::Vector3d best_point = p, best_normal = old_normal;
    QuadsOnSurface::Closeness kept;
    // Onto the stray point itself, or the surface half or a quarter of the way there.
    for (double fraction : {1.0, 0.5, 0.25}) {
      on.move(v, p, fraction * (target - p));
      const LocalShape after = on.shape_of(on.incident(v), true, v);
      if (after.defects > before.defects || !before.keeps_sides(after, kFittingSideRatio) ||
          after.worst_elsewhere < std::min(before.worst(), kFittingJacobian) ||
          after.worst_at_centre < std::min(before.worst(), centre_limit)) continue;
      QuadsOnSurface::Closeness close = on.closeness(v);
      if (close.largest() < best) {
        best = close.largest();
        best_point = on.position(v);
        best_normal = on.normal(v);
        kept = std::move(close);
      }
    }
    on.place(v, best_point, best_normal);
    if (kept.chord.empty()) return false;
    on.reassign(v, kept);
    return true;
  };
  std::vector<int> all_faces(quads.faces.size());
  std::iota(all_faces.begin(), all_faces.end(), 0);
  // The first sweep of a pass visits every stray quad; later ones only those around a moved vertex.
  for (double centre_limit : {kFittingJacobian, kTipJacobian}) {
    std::vector<int> active = stray_vertices(all_faces);
    for (int sweep = 0; sweep < sweeps && !active.empty(); ++sweep) {
      ++result.sweeps;
      const std::vector<char> moved =
          on.visit_independently(active, [&](int v) { return fit(v, centre_limit); });
      std::vector<int> touched;
      for (std::size_t i = 0; i < active.size(); ++i)
        if (moved[i]) {
          ++result.moves;
          touched.insert(touched.end(), on.incident(active[i]).begin(), on.incident(active[i]).end());
        }
      std::sort(touched.begin(), touched.end());
      touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
      active = stray_vertices(touched);
    }
  }
  result.largest_after = on.largest_deviation();
  return result;
}

int default_fairing_sweeps(long quads) {
  constexpr long kVisits = 200000, kMost = 40, kLeast = 10;
  return static_cast<int>(std::clamp(quads > 0 ? kVisits / quads : kMost, kLeast, kMost));
}

FairingResult fair_on_surface(const mesh::TriMesh& surface, mesh::PolygonSoup& quads, int sweeps, int threads) {
  constexpr double kOverRelaxation = 1.8;
  FairingResult result;
  QuadsOnSurface on(surface, quads, threads);
  on.assign_surface_points(surface);
  const int nv = on.vertices();
  long corners = 0;
  double energy = 0;
  for (const auto& face : quads.faces) corners += static_cast<long>(face.size());
  auto rms_degrees = [&](double e) { return corners > 0 ? std::sqrt(e / static_cast<double>(corners)) * kDegrees : 0.0; };
  for (int f = 0; f < static_cast<int>(quads.faces.size()); ++f) energy += on.shape_of({f}, false).angle_energy;
  result.angle_rms_before = rms_degrees(energy);

  const double largest = on.largest_deviation();
  // Moves v as fairing does; the change of the angle energy if it moved.
  auto fair = [&](int v) -> std::optional<double> {
    if (on.neighbours(v).empty()) return std::nullopt;
    const Eigen::Vector3d p = on.position(v), old_normal = on.normal(v);
    const LocalShape before = on.shape_of(on.incident(v));
    const LocalShape corners_before = on.shape_of(on.incident(v), false);
    // The moves that lower the angle energy without a new inverted corner
    // or a worse corner, lowest energy first; the first of them that makes
    // no flipped face and keeps the quads close to the surface is made
    // (both cost closest-point queries, so they are asked last and of as
    // few as possible).
    std::vector<std::pair<double, Eigen::Vector3d>> improving;
    std::vector<Eigen::Vector3d> moves = on.candidate_moves(v, 0.5, true);
    for (const Eigen::Vector3d& move : on.newton_moves(v)) moves.push_back(move);
    // The angle energy after `move`, if it lowers it without a new inverted corner or a worse corner.
    auto improves = [&](const Eigen::Vector3d& move) -> std::optional<double> {
      on.move(v, p, move);
      const LocalShape after = on.shape_of(on.incident(v), false);
      on.place(v, p, old_normal);
      if (after.defects <= corners_before.defects && after.worst() >= std::min(before.worst(), kAcceptableJacobian) &&
          before.keeps_sides(after, kFairingSideRatio) &&
          after.angle_energy < before.angle_energy - kLeastEnergyDrop * before.corners)
        return after.angle_energy;
      return std::nullopt;
    };
    for (const Eigen::Vector3d& move : moves)
      if (const auto e = improves(move)) improving.emplace_back(*e, move);
    if (improving.empty()) return std::nullopt;
    std::stable_sort(improving.begin(), improving.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    // Over-relaxation: the best move stretched, tried first. A greedy descent
    // vertex by vertex is a Gauss–Seidel iteration, which removes smooth
    // errors (a shear spread over many quads) slowly; overshooting each
    // vertex's own optimum, as successive over-relaxation does, takes the
    // bunny from angle σ 5.80° to 4.89° in the same 10 sweeps.
    const Eigen::Vector3d over = kOverRelaxation * improving.front().second;
    if (const auto e = improves(over)) improving.insert(improving.begin(), {*e, over});
    const QuadsOnSurface::Closeness close_before = on.remember(v);
    const double tolerance = std::min(kFairingTolerance * on.mean_edge(v), largest);
    for (const auto& [energy_after, move] : improving) {
      on.move(v, p, move);
      if (on.shape_of(on.incident(v)).defects > before.defects) continue;
      QuadsOnSurface::Closeness close = on.closeness(v);
      if (on.no_further(v, close_before, close, tolerance)) {
        on.reassign(v, close);
        return energy_after - before.angle_energy;
      }
    }
    on.place(v, p, old_normal);
    return std::nullopt;
  };
  std::vector<int> active(nv);
  std::iota(active.begin(), active.end(), 0);
  std::vector<char> queued(nv, 0);
  for (; result.sweeps < sweeps && !active.empty(); ++result.sweeps) {
    const std::vector<std::optional<double>> change = on.visit_independently(active, fair);
    std::vector<int> next;
    for (std::size_t i = 0; i < active.size(); ++i) {
      if (!change[i]) continue;
      energy += *change[i];
      ++result.moves;
      for (int f : on.incident(active[i]))
        for (int w : quads.faces[f])
          if (!queued[w]) {
            queued[w] = 1;
            next.push_back(w);
          }
    }
    std::sort(next.begin(), next.end());
    for (int w : next) queued[w] = 0;
    active = std::move(next);
  }
  result.angle_rms_after = rms_degrees(energy);
  return result;
}

void finish_on_surface(const mesh::TriMesh& surface, mesh::PolygonSoup& quads, const FinishingOptions& options) {
  const int threads = util::thread_count(options.threads);
  char line[160];
  if (options.smooth_sweeps > 0) {
    const SmoothingResult s = smooth_on_surface(surface, quads, options.smooth_sweeps, threads);
    if (s.defects_before > 0) {
      std::snprintf(line, sizeof line, "smoothing near inverted corners and flipped faces: %ld -> %ld (%ld vertex moves)",
                    s.defects_before, s.defects_after, s.moves);
      log::info(line);
    }
  }
  if (options.fit_sweeps > 0) {
    const FittingResult f = fit_to_surface(surface, quads, options.fit_sweeps, threads);
    std::snprintf(line, sizeof line, "fitting: largest distance to the input %g -> %g, %ld vertex moves in %d sweeps",
                  f.largest_before, f.largest_after, f.moves, f.sweeps);
    log::info(line);
  }
  const int fairing = options.fair_sweeps ? *options.fair_sweeps
                                          : default_fairing_sweeps(static_cast<long>(quads.faces.size()));
  if (fairing > 0) {
    const FairingResult f = fair_on_surface(surface, quads, fairing, threads);
    std::snprintf(line, sizeof line,
                  "fairing: corner angles %.2f -> %.2f degrees from 90 (root mean square), %ld vertex moves in %d sweeps",
                  f.angle_rms_before, f.angle_rms_after, f.moves, f.sweeps);
    log::info(line);
  }
  if (options.offset_sweeps > 0) {
    const OffsetResult o = offset_fit(surface, quads, options.offset_sweeps, threads);
    std::snprintf(line, sizeof line, "least-squares offset: two-sided distance %g -> %g, rms %g -> %g%s", o.hausdorff_before,
                  o.hausdorff_after, o.rms_before, o.rms_after, o.kept ? "" : " (undone)");
    log::info(line);
  }
}

}  // namespace ssq::remesh
