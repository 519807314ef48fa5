#include "ssq/remesh/offset_fit.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "ssq/laplacian/mass.h"
#include "ssq/quality/quad_quality.h"
#include "ssq/quality/surface_projector.h"
#include "ssq/quality/triangle_bvh.h"
#include "ssq/util/parallel.h"

namespace ssq::remesh {
namespace {

// A vertex moves at most this fraction of its mean edge length per sweep.
constexpr double kLargestStep = 0.25;
// Rounds of putting back the vertices whose neighbourhood came further from
// the input, or whose faces became defective.
constexpr int kRevertRounds = 4;
constexpr long kQueryChunk = 1024;

struct Measure {
  double hausdorff = 0, rms = 0;
  std::set<int> defective;
};

// With the samples ssq-quality takes.
Measure measure(const mesh::TriMesh& surface, const mesh::PolygonSoup& quads, int threads) {
  quality::QualityOptions options;
  options.threads = threads;
  const quality::QualityReport report = quality::measure_quality(surface, quads, options);
  return {report.hausdorff, report.rms, {report.defective_faces.begin(), report.defective_faces.end()}};
}

// Per vertex, the largest distance between its quads and the input, both
// ways: their corners, edge midpoints, centres and split triangles'
// centroids to the input, and the input vertices, edge midpoints and face
// centroids whose nearest quad it is to the quads.
std::vector<double> local_distance(const mesh::TriMesh& surface, const quality::SurfaceProjector& projector,
                                   const mesh::PolygonSoup& quads, const std::vector<std::vector<int>>& incident,
                                   int threads) {
  const int nf = static_cast<int>(quads.faces.size());
  std::vector<double> face_max(nf, 0.0);
  util::parallel_for(nf, threads, [&](long f) {
    const auto& face = quads.faces[f];
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double worst = 0;
    for (std::size_t k = 0; k < face.size(); ++k) {
      const Eigen::Vector3d p = quads.V.row(face[k]).transpose(), q = quads.V.row(face[(k + 1) % face.size()]).transpose();
      centre += p / double(face.size());
      worst = std::max({worst, std::sqrt(projector.closest_point(p).squared_distance),
                        std::sqrt(projector.closest_point(0.5 * (p + q)).squared_distance)});
    }
    face_max[f] = std::max(worst, std::sqrt(projector.closest_point(centre).squared_distance));
  }, kQueryChunk);
  const quality::Triangulation split = quality::split_faces(quads);
  const quality::TriangleBvh bvh(quads.V, split.triangles);
  // Input samples: vertices, edge midpoints (each edge from both faces) and face centroids.
  const int ni = surface.num_vertices(), nt = surface.num_faces();
  std::vector<quality::ClosestPoint> nearest(ni + 4 * static_cast<long>(nt));
  util::parallel_for(static_cast<long>(nearest.size()), threads, [&](long i) {
    Eigen::Vector3d p;
    if (i < ni) {
      p = surface.position(static_cast<int>(i));
    } else {
      const long f = (i - ni) / 4, k = (i - ni) % 4;
      const Eigen::Vector3d a = surface.position(surface.F()(f, 0)), b = surface.position(surface.F()(f, 1)),
                            c = surface.position(surface.F()(f, 2));
      p = k == 3 ? Eigen::Vector3d((a + b + c) / 3) : k == 0 ? Eigen::Vector3d(0.5 * (a + b)) : k == 1 ? Eigen::Vector3d(0.5 * (b + c)) : Eigen::Vector3d(0.5 * (c + a));
    }
    nearest[i] = bvh.closest_point(p);
  }, kQueryChunk);
  for (const auto& c : nearest) {
    double& m = face_max[split.face_of_triangle[c.triangle]];
    m = std::max(m, std::sqrt(c.squared_distance));
  }
  // ... and the split triangles' centroids to the input.
  std::vector<double> centroid_distance(split.triangles.size());
  util::parallel_for(static_cast<long>(split.triangles.size()), threads, [&](long t) {
    const auto& tr = split.triangles[t];
    const Eigen::Vector3d g = (quads.V.row(tr[0]) + quads.V.row(tr[1]) + quads.V.row(tr[2])).transpose() / 3;
    centroid_distance[t] = std::sqrt(projector.closest_point(g).squared_distance);
  }, kQueryChunk);
  for (std::size_t t = 0; t < split.triangles.size(); ++t) {
    double& m = face_max[split.face_of_triangle[t]];
    m = std::max(m, centroid_distance[t]);
  }
  std::vector<double> local(quads.V.rows(), 0.0);
  for (std::size_t v = 0; v < incident.size(); ++v)
    for (int f : incident[v]) local[v] = std::max(local[v], face_max[f]);
  return local;
}

// One Jacobi sweep of the Gauss-Newton steps along the vertex normals.
void offset_sweep(const mesh::TriMesh& surface, const quality::SurfaceProjector& projector, mesh::PolygonSoup& quads,
                  const Eigen::VectorXd& input_area, int threads) {
  const long nv = quads.V.rows();
  const quality::Triangulation split = quality::split_faces(quads);
  const quality::TriangleBvh bvh(quads.V, split.triangles);
  std::vector<Eigen::Vector3d> normal(nv, Eigen::Vector3d::Zero()), tri_normal(split.triangles.size());
  std::vector<double> area(nv, 0.0), edge_sum(nv, 0.0);
  std::vector<int> edges(nv, 0);
  for (std::size_t t = 0; t < split.triangles.size(); ++t) {
    const auto& tr = split.triangles[t];
    const Eigen::Vector3d a = quads.V.row(tr[0]), b = quads.V.row(tr[1]), c = quads.V.row(tr[2]);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    tri_normal[t] = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      normal[tr[k]] += n;
      area[tr[k]] += 0.5 * n.norm() / 3;
    }
  }
  for (auto& n : normal)
    if (n.norm() > 0) n.normalize();
  for (const auto& face : quads.faces)
    for (std::size_t k = 0; k < face.size(); ++k) {
      edge_sum[face[k]] += (quads.V.row(face[k]) - quads.V.row(face[(k + 1) % face.size()])).norm();
      edges[face[k]] += 1;
    }
  // Σ area · w · r over the residuals r a vertex's step t changes by w · t.
  std::vector<double> numerator(nv, 0.0), denominator(nv, 0.0);
  std::vector<quality::ClosestPoint> nearest(surface.num_vertices());
  util::parallel_for(surface.num_vertices(), threads, [&](long i) { nearest[i] = bvh.closest_point(surface.position(static_cast<int>(i))); },
                     kQueryChunk);
  for (int i = 0; i < surface.num_vertices(); ++i) {  // input → quads, along the split triangle's normal
    const auto& c = nearest[i];
    const auto& tr = split.triangles[c.triangle];
    const double r = (surface.position(i) - c.point).dot(tri_normal[c.triangle]);
    for (int k = 0; k < 3; ++k) {
      const double w = c.barycentric[k] * normal[tr[k]].dot(tri_normal[c.triangle]);
      numerator[tr[k]] += input_area[i] * w * r;
      denominator[tr[k]] += input_area[i] * w * w;
    }
  }
  std::vector<double> own(nv, 0.0);  // quads → input: the vertex's own residual along its normal
  util::parallel_for(nv, threads, [&](long v) {
    if (area[v] > 0) {
      const Eigen::Vector3d p = quads.V.row(v).transpose();
      own[v] = (projector.closest_point(p).point - p).dot(normal[v]);
    }
  }, kQueryChunk);
  for (long v = 0; v < nv; ++v) {
    numerator[v] += area[v] * own[v];
    denominator[v] += area[v];
    if (denominator[v] <= 0 || edges[v] == 0) continue;
    const double limit = kLargestStep * edge_sum[v] / edges[v];
    quads.V.row(v) += std::clamp(numerator[v] / denominator[v], -limit, limit) * normal[v].transpose();
  }
}

}  // namespace

OffsetResult offset_fit(const mesh::TriMesh& surface, mesh::PolygonSoup& quads, int sweeps, int threads) {
  OffsetResult result;
  if (sweeps <= 0 || quads.faces.empty()) return result;
  const Measure before = measure(surface, quads, threads);
  result.hausdorff_before = result.hausdorff_after = before.hausdorff;
  result.rms_before = result.rms_after = before.rms;
  const quality::SurfaceProjector projector(surface);
  std::vector<std::vector<int>> incident(quads.V.rows());
  for (int f = 0; f < static_cast<int>(quads.faces.size()); ++f)
    for (int v : quads.faces[f]) incident[v].push_back(f);
  const Eigen::VectorXd input_area = laplacian::mass_matrix(surface, laplacian::MassKind::Barycentric).diagonal();
  const mesh::Vertices original = quads.V;
  const std::vector<double> local_before = local_distance(surface, projector, quads, incident, threads);
  for (int sweep = 0; sweep < sweeps; ++sweep) offset_sweep(surface, projector, quads, input_area, threads);

  // Where a neighbourhood came further from the input (a feature the sagitta
  // model does not describe) or a face became defective, its vertices go back.
  for (int round = 0; round < kRevertRounds; ++round) {
    std::vector<int> back;
    const std::vector<double> local_after = local_distance(surface, projector, quads, incident, threads);
    for (std::size_t v = 0; v < local_after.size(); ++v)
      if (local_after[v] > local_before[v] && quads.V.row(v) != original.row(v)) back.push_back(static_cast<int>(v));
    for (int f : quality::defective_faces(projector, quads, threads))
      if (!before.defective.count(f))
        for (int v : quads.faces[f])
          if (quads.V.row(v) != original.row(v)) back.push_back(v);
    if (back.empty()) break;
    for (int v : back) quads.V.row(v) = original.row(v);
  }
  const Measure after = measure(surface, quads, threads);
  const bool new_defect = std::any_of(after.defective.begin(), after.defective.end(),
                                      [&](int f) { return !before.defective.count(f); });
  if (new_defect || after.hausdorff > before.hausdorff || after.rms >= before.rms) {
    quads.V = original;
    return result;
  }
  result.kept = true;
  result.hausdorff_after = after.hausdorff;
  result.rms_after = after.rms;
  return result;
}

}  // namespace ssq::remesh
