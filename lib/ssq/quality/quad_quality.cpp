#include "ssq/quality/quad_quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "ssq/mesh/fingerprint.h"
#include "ssq/quality/soup_fingerprint.h"
#include "ssq/quality/surface_projector.h"
#include "ssq/quality/surface_samples.h"
#include "ssq/quality/triangle_bvh.h"
#include "ssq/util/log.h"
#include "ssq/util/parallel.h"

namespace ssq::quality {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;
constexpr int kAngleBins = 36;  // 5° each
// Closest-point queries handed to a thread at a time.
constexpr long kQueryChunk = 2048;

struct Moments {
  long count = 0;
  double sum = 0, sum_squares = 0, min = 0, max = 0;
  void add(double x) {
    if (count == 0) min = max = x;
    min = std::min(min, x);
    max = std::max(max, x);
    sum += x;
    sum_squares += x * x;
    ++count;
  }
  double mean() const { return count ? sum / count : 0.0; }
  double sigma() const {
    if (count == 0) return 0.0;
    const double m = mean();
    return std::sqrt(std::max(0.0, sum_squares / count - m * m));
  }
};

Eigen::Vector3d row(const mesh::Vertices& V, int v) { return V.row(v).transpose(); }

Eigen::Vector3d unit_normal(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double length = n.norm();
  return length > 0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

// Reduces per-sample squared distances to one direction's figures.
// vertex_point(i) and face_point(i): where the i-th vertex and face sample lie.
template <class VertexPoint, class FacePoint>
OneSidedDistance summarise(const std::vector<double>& vertex_d2, const std::vector<double>& face_d2,
                           const VertexPoint& vertex_point, const FacePoint& face_point) {
  OneSidedDistance d;
  d.vertex_samples = static_cast<long>(vertex_d2.size());
  d.face_samples = static_cast<long>(face_d2.size());
  double largest = 0, sum = 0, sum_squares = 0;
  for (std::size_t i = 0; i < vertex_d2.size(); ++i)
    if (vertex_d2[i] > largest) largest = vertex_d2[i], d.farthest = vertex_point(i);
  for (std::size_t i = 0; i < face_d2.size(); ++i) {
    const double x = face_d2[i];
    if (x > largest) largest = x, d.farthest = face_point(i);
    sum += std::sqrt(x);
    sum_squares += x;
  }
  d.max = std::sqrt(largest);
  if (!face_d2.empty()) {
    d.mean = sum / static_cast<double>(face_d2.size());
    d.rms = std::sqrt(sum_squares / static_cast<double>(face_d2.size()));
  }
  return d;
}

// Corner k of a quad: its angle in degrees and its scaled Jacobian against
// the unit normal given (e₁ to the next corner, e₂ to the previous).
struct Corner {
  double angle, jacobian;
};
Corner quad_corner(const mesh::Vertices& Q, const std::vector<int>& face, int k, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d p = row(Q, face[k]);
  const Eigen::Vector3d e1 = row(Q, face[(k + 1) % 4]) - p, e2 = row(Q, face[(k + 3) % 4]) - p;
  const Eigen::Vector3d cross = e1.cross(e2);
  const double lengths = e1.norm() * e2.norm();
  return {std::atan2(cross.norm(), e1.dot(e2)) * kDegrees, lengths > 0 ? cross.dot(normal) / lengths : 0.0};
}

// A face's shape against the input's normals at its vertices: the corners
// and side ratio of a quad (other faces have none measured), and the one rule
// of what makes a face defective, which the report and defective_faces share:
// flipped, a corner's scaled Jacobian <= 0, or a side below kDegenerateSideRatio.
struct FaceShape {
  std::array<Corner, 4> corners{};
  int num_corners = 0;
  int inverted_corners = 0;
  double side_ratio = 0;  // quads only
  bool degenerate = false;
  bool defective = false;
};
FaceShape face_shape(const mesh::Vertices& Q, const std::vector<int>& face, bool flipped,
                     const std::vector<Eigen::Vector3d>& vertex_normal) {
  FaceShape shape;
  shape.defective = flipped;
  if (face.size() != 4) return shape;
  shape.num_corners = 4;
  for (int k = 0; k < 4; ++k) {
    shape.corners[k] = quad_corner(Q, face, k, vertex_normal[face[k]]);
    shape.inverted_corners += shape.corners[k].jacobian <= 0;
  }
  shape.side_ratio = side_ratio(Q, face);
  shape.degenerate = shape.side_ratio < kDegenerateSideRatio;
  shape.defective = shape.defective || shape.inverted_corners > 0 || shape.degenerate;
  return shape;
}

double efficiency(double error, int vertices) {
  if (!(error > 0) || vertices <= 1) return std::nan("");
  return -std::log(error) / std::log(static_cast<double>(vertices));
}

}  // namespace

bool QualityReport::valid() const { return failures().empty(); }

std::vector<std::string> QualityReport::failures() const {
  std::vector<std::string> out;
  auto count = [](long n, const std::string& what) { return std::to_string(n) + " " + what; };
  if (!checks.all_quads) out.push_back(count(quad.faces - quad.quads, "faces are not quads"));
  if (!checks.watertight) {
    out.push_back(input.boundary_loops == 0 ? count(quad.boundary_edges, "boundary edges")
                                            : count(quad.boundary_loops, "boundary loops where the input has " +
                                                                             std::to_string(input.boundary_loops)));
  }
  if (!checks.manifold)
    out.push_back(count(quad.nonmanifold_edges, "non-manifold edges") + ", " +
                  count(quad.nonmanifold_vertices, "non-manifold vertices"));
  if (!checks.oriented) out.push_back(count(quad.inconsistent_edges, "inconsistently oriented edges"));
  if (!checks.topology_preserved)
    out.push_back("topology changed (χ " + std::to_string(quad.euler_characteristic) + " vs " +
                  std::to_string(input.euler_characteristic) + ", components " + std::to_string(quad.components) +
                  " vs " + std::to_string(input.components) + ", boundary loops " +
                  std::to_string(quad.boundary_loops) + " vs " + std::to_string(input.boundary_loops) + ")");
  if (!checks.flip_free)
    out.push_back(count(flipped_faces, "flipped faces") + ", " + count(inverted_corners, "inverted corners"));
  if (!checks.non_degenerate) out.push_back(count(degenerate_quads, "degenerate quads (a side collapsed)"));
  return out;
}

std::vector<std::array<int, 3>> split_face(const mesh::Vertices& V, const std::vector<int>& face) {
  if (face.size() == 4) {
    const double d02 = (row(V, face[0]) - row(V, face[2])).squaredNorm();
    const double d13 = (row(V, face[1]) - row(V, face[3])).squaredNorm();
    if (d02 <= d13) return {{face[0], face[1], face[2]}, {face[0], face[2], face[3]}};
    return {{face[1], face[2], face[3]}, {face[1], face[3], face[0]}};
  }
  std::vector<std::array<int, 3>> triangles;
  for (std::size_t k = 1; k + 1 < face.size(); ++k) triangles.push_back({face[0], face[k], face[k + 1]});
  return triangles;
}

double side_ratio(const mesh::Vertices& V, const std::vector<int>& face) {
  double shortest = std::numeric_limits<double>::infinity(), longest = 0;
  for (std::size_t k = 0; k < face.size(); ++k) {
    const double length = (row(V, face[k]) - row(V, face[(k + 1) % face.size()])).norm();
    shortest = std::min(shortest, length);
    longest = std::max(longest, length);
  }
  return longest > 0 ? shortest / longest : 0.0;
}

Triangulation split_faces(const mesh::PolygonSoup& soup) {
  Triangulation t;
  t.triangles.reserve(2 * soup.faces.size());
  t.face_of_triangle.reserve(2 * soup.faces.size());
  for (std::size_t f = 0; f < soup.faces.size(); ++f)
    for (const auto& triangle : split_face(soup.V, soup.faces[f])) {
      t.triangles.push_back(triangle);
      t.face_of_triangle.push_back(static_cast<int>(f));
    }
  return t;
}

QualityReport measure_quality(const mesh::TriMesh& input, const mesh::PolygonSoup& quad,
                              const QualityOptions& options) {
  QualityReport r;
  const int threads = util::thread_count(options.threads, 8);
  log::Progress progress("quality");

  InputSummary& in = r.input;
  in.fingerprint = mesh::fingerprint(input);
  in.vertices = input.num_vertices();
  in.faces = input.num_faces();
  in.edges = input.num_edges();
  in.boundary_edges = input.num_boundary_edges();
  in.boundary_loops = static_cast<int>(input.boundary_loops().size());
  in.components = input.num_components();
  in.euler_characteristic = input.euler_characteristic();
  in.genus = input.genus();
  in.bbox_diagonal = input.bounding_box_diagonal();
  in.area = input.surface_area();

  r.quad_fingerprint = soup_fingerprint(quad);
  r.quad = analyse_topology(quad);
  const PolygonTopology& topo = r.quad;
  const mesh::Vertices& Q = quad.V;

  // ---- valences
  for (std::size_t v = 0; v < topo.valence.size(); ++v) {
    if (!topo.referenced[v]) continue;
    const int valence = topo.valence[v];
    r.max_valence = std::max(r.max_valence, valence);
    if (topo.on_boundary[v]) ++r.boundary_vertices;
    if (valence != (topo.on_boundary[v] ? 3 : 4)) ++r.extraordinary_vertices;
  }
  r.valence_histogram.assign(r.max_valence + 1, 0);
  for (std::size_t v = 0; v < topo.valence.size(); ++v)
    if (topo.referenced[v]) ++r.valence_histogram[topo.valence[v]];

  // ---- edge lengths
  Moments edges;
  for (const auto& e : topo.edge_list) edges.add((row(Q, e[0]) - row(Q, e[1])).norm());
  r.edge_mean = edges.mean();
  r.edge_sigma = edges.sigma();
  r.edge_min = edges.min;
  r.edge_max = edges.max;

  // ---- closest points of the quad's vertices and face centroids on the input
  const std::vector<Triangle> input_triangles = triangles_of(input);
  const SurfaceProjector input_surface(input);

  std::vector<int> quad_vertices;
  for (std::size_t v = 0; v < topo.referenced.size(); ++v)
    if (topo.referenced[v]) quad_vertices.push_back(static_cast<int>(v));
  std::vector<ClosestPoint> vertex_on_input(Q.rows());
  util::parallel_for(static_cast<long>(quad_vertices.size()), threads, [&](long i) {
    const int v = quad_vertices[i];
    vertex_on_input[v] = input_surface.closest_point(row(Q, v));
  }, kQueryChunk);
  std::vector<double> quad_vertex_d2(quad_vertices.size());
  for (std::size_t i = 0; i < quad_vertices.size(); ++i)
    quad_vertex_d2[i] = vertex_on_input[quad_vertices[i]].squared_distance;

  std::vector<char> face_flipped(quad.faces.size(), 0);
  util::parallel_for(static_cast<long>(quad.faces.size()), threads,
               [&](long f) { face_flipped[f] = input_surface.opposes(Q, quad.faces[f]); }, kQueryChunk);
  for (char flipped : face_flipped) r.flipped_faces += flipped;

  // ---- corner angles and scaled Jacobians of the quads
  Moments angles, jacobians;
  r.angle_histogram.assign(kAngleBins, 0);
  r.side_ratio_min = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector3d> vertex_normal(Q.rows(), Eigen::Vector3d::Zero());
  for (int v : quad_vertices) vertex_normal[v] = input_surface.normal_at(vertex_on_input[v]);
  for (std::size_t f = 0; f < quad.faces.size(); ++f) {
    const FaceShape shape = face_shape(Q, quad.faces[f], face_flipped[f], vertex_normal);
    for (int k = 0; k < shape.num_corners; ++k) {
      const Corner& corner = shape.corners[k];
      angles.add(corner.angle);
      ++r.angle_histogram[std::min(kAngleBins - 1, static_cast<int>(corner.angle / 5.0))];
      jacobians.add(corner.jacobian);
    }
    r.inverted_corners += shape.inverted_corners;
    if (shape.num_corners > 0) r.side_ratio_min = std::min(r.side_ratio_min, shape.side_ratio);
    r.degenerate_quads += shape.degenerate;
    if (shape.defective) r.defective_faces.push_back(static_cast<int>(f));
  }
  r.angle_corners = angles.count;
  r.angle_mean = angles.mean();
  r.angle_sigma = angles.sigma();
  r.angle_min = angles.min;
  r.angle_max = angles.max;
  r.jacobian_min = jacobians.min;
  r.jacobian_mean = jacobians.mean();
  progress.update("shape measured");

  // ---- Metro-style distances, both ways, and the L2,1 normal error
  const Triangulation split = split_faces(quad);
  r.quad_area = total_area(Q, split.triangles);
  const TriangleBvh quad_bvh(Q, split.triangles);
  long samples = options.samples;
  if (samples <= 0) {
    const long larger = static_cast<long>(std::max(input_triangles.size(), split.triangles.size()));
    samples = std::clamp(4 * larger, 200000L, 4000000L);
  }

  const std::vector<FaceSample> quad_samples = sample_triangles(Q, split.triangles, samples);
  std::vector<double> quad_face_d2(quad_samples.size()), normal_error(quad_samples.size());
  util::parallel_for(static_cast<long>(quad_samples.size()), threads, [&](long i) {
    const FaceSample& s = quad_samples[i];
    const ClosestPoint c = input_surface.closest_point(s.point);
    quad_face_d2[i] = c.squared_distance;
    const Triangle& t = split.triangles[s.triangle];
    const Eigen::Vector3d n_quad = unit_normal(row(Q, t[0]), row(Q, t[1]), row(Q, t[2]));
    normal_error[i] = (n_quad - input.face_normal(c.triangle)).squaredNorm();
  }, kQueryChunk);
  progress.update("quad → input done");

  const std::vector<FaceSample> input_samples = sample_triangles(input.V(), input_triangles, samples);
  std::vector<double> input_vertex_d2(input.num_vertices()), input_face_d2(input_samples.size());
  util::parallel_for(input.num_vertices(), threads,
               [&](long v) { input_vertex_d2[v] = quad_bvh.closest_point(input.position(static_cast<int>(v))).squared_distance; }, kQueryChunk);
  util::parallel_for(static_cast<long>(input_samples.size()), threads,
               [&](long i) { input_face_d2[i] = quad_bvh.closest_point(input_samples[i].point).squared_distance; }, kQueryChunk);

  r.quad_to_input = summarise(
      quad_vertex_d2, quad_face_d2, [&](std::size_t i) { return row(Q, quad_vertices[i]); },
      [&](std::size_t i) { return quad_samples[i].point; });
  r.input_to_quad = summarise(
      input_vertex_d2, input_face_d2, [&](std::size_t i) { return input.position(static_cast<int>(i)); },
      [&](std::size_t i) { return input_samples[i].point; });
  r.hausdorff = std::max(r.quad_to_input.max, r.input_to_quad.max);
  r.rms = std::max(r.quad_to_input.rms, r.input_to_quad.rms);
  double error_sum = 0;
  for (double e : normal_error) error_sum += e;
  r.normal_error = normal_error.empty() ? 0.0 : error_sum / static_cast<double>(normal_error.size());
  const int m = topo.vertices;
  r.l2_efficiency = efficiency(in.bbox_diagonal > 0 ? r.rms / in.bbox_diagonal : 0.0, m);
  r.l21_efficiency = efficiency(r.normal_error, m);

  // ---- checks
  Checks& c = r.checks;
  c.all_quads = topo.quads == topo.faces;
  c.watertight = in.boundary_loops == 0 ? topo.boundary_edges == 0 : topo.boundary_loops == in.boundary_loops;
  c.manifold = topo.manifold();
  c.oriented = topo.oriented();
  c.topology_preserved = topo.euler_characteristic == in.euler_characteristic && topo.components == in.components &&
                         topo.boundary_loops == in.boundary_loops;
  c.flip_free = r.flipped_faces == 0 && r.inverted_corners == 0;
  c.non_degenerate = r.degenerate_quads == 0;
  progress.done();
  return r;
}

std::vector<int> defective_faces(const SurfaceProjector& input, const mesh::PolygonSoup& quad, int threads) {
  threads = util::thread_count(threads, 8);
  const mesh::Vertices& Q = quad.V;
  std::vector<char> used(Q.rows(), 0);
  for (const auto& face : quad.faces)
    for (int v : face) used[v] = 1;
  std::vector<Eigen::Vector3d> normal(Q.rows(), Eigen::Vector3d::Zero());
  util::parallel_for(Q.rows(), threads, [&](long v) {
    if (used[v]) normal[v] = input.normal_at(input.closest_point(row(Q, static_cast<int>(v))));
  }, kQueryChunk);
  std::vector<char> defective(quad.faces.size(), 0);
  util::parallel_for(static_cast<long>(quad.faces.size()), threads, [&](long f) {
    defective[f] = face_shape(Q, quad.faces[f], input.opposes(Q, quad.faces[f]), normal).defective;
  }, kQueryChunk);
  std::vector<int> out;
  for (std::size_t f = 0; f < defective.size(); ++f)
    if (defective[f]) out.push_back(static_cast<int>(f));
  return out;
}

}  // namespace ssq::quality
