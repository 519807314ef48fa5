#include "ssq/param/relax.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <tuple>

#include "ssq/util/errors.h"
#include "ssq/util/log.h"

namespace ssq::param {

using mesh::TriMesh;

Distortion measure_distortion(const Atlas& atlas) {
  const TriMesh& mesh = atlas.mesh();
  Distortion d;
  double total_area = 0, weighted = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const auto q = atlas.face_uv(f);
    const Eigen::Vector3d p0 = mesh.position(mesh.F()(f, 0)), e1 = mesh.position(mesh.F()(f, 1)) - p0,
                          e2 = mesh.position(mesh.F()(f, 2)) - p0;
    const double area = 0.5 * e1.cross(e2).norm();
    total_area += area;
    double value = kDistortionCap;
    const double l1 = e1.norm();
    if (area > 1e-300 && l1 > 0) {
      const Eigen::Vector3d x = e1 / l1;
      const Eigen::Vector3d y = (e2 - e2.dot(x) * x).normalized();
      Eigen::Matrix2d P, Q;
      P << l1, e2.dot(x), 0, e2.dot(y);
      Q.col(0) = q[1] - q[0];
      Q.col(1) = q[2] - q[0];
      const Eigen::Matrix2d J = Q * P.inverse();
      const double det = J.determinant();
      if (det > 0) {
        // Singular values from ‖J‖_F² = σ1² + σ2² and det = σ1σ2.
        const double fro2 = J.squaredNorm();
        const double disc = std::sqrt(std::max(0.0, fro2 * fro2 - 4 * det * det));
        const double s1 = std::sqrt((fro2 + disc) / 2), s2 = det / s1;
        if (s2 > 0) value = std::min(kDistortionCap, s1 / s2 + s2 / s1);
      } else {
        ++d.flipped;
      }
    } else {
      ++d.flipped;
    }
    weighted += area * value;
    d.max = std::max(d.max, value);
  }
  d.mean = total_area > 0 ? weighted / total_area : 0;
  return d;
}

FaceCharts face_charts(const Atlas& atlas) {
  const TriMesh& mesh = atlas.mesh();
  FaceCharts charts;
  charts.face_patch.resize(mesh.num_faces());
  charts.face_uv.resize(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    int k = 0;
    while (k < 3 && atlas.is_node_vertex(mesh.F()(f, k))) ++k;
    if (k == 3) {
      charts.face_patch[f] = atlas.face_frame(f);
      charts.face_uv[f] = atlas.face_uv(f);
    } else {
      charts.face_patch[f] = atlas.vertex_patch(mesh.F()(f, k));
      charts.face_uv[f] = atlas.face_uv_in_vertex_chart(f, k);
    }
  }
  return charts;
}

std::vector<SideGluing> side_gluings(const Atlas& atlas) {
  std::vector<SideGluing> out(4 * atlas.num_patches());
  for (int p = 0; p < atlas.num_patches(); ++p)
    for (int k = 0; k < 4; ++k) out[4 * p + k] = {atlas.side(p, k).neighbour, atlas.side(p, k).to_this};
  return out;
}

namespace {

constexpr int kPatience = 3;

// How far the node at vertex n is from where the parameterization wants it:
// the incident sectors are unfolded around the node, mapped by z^(4/k) so
// that the k right-angled corners fill the plane, and the node's harmonic
// average of its neighbours' images is measured (and mapped back by |·|^(k/4)).
double node_offset(const Atlas& atlas, const EdgeWeights& weights, int n, int valence) {
  const TriMesh& mesh = atlas.mesh();
  const std::vector<int> fan = mesh.outgoing_halfedges(n);
  const double power = 4.0 / std::max(valence, 1);
  std::complex<double> sum = 0;
  double phi = 0;
  for (std::size_t i = 0; i < fan.size(); ++i) {
    const int h = fan[i], f = TriMesh::face(h), k = h % 3;
    const auto q = atlas.face_uv(f);
    const Eigen::Vector2d a = q[(k + 1) % 3] - q[k], b = q[(k + 2) % 3] - q[k];
    if (i == 0) phi = std::atan2(a.y(), a.x());
    const double r = a.norm();
    sum += weights.weight[h] * std::polar(std::pow(r, power), phi * power);
    phi += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  }
  return std::pow(std::abs(sum), 1.0 / power);
}

int node_valence(const complex::Complex& c, int node) {
  int k = 0;
  for (const auto& patch : c.patches)
    for (int corner : patch.nodes) k += corner == node;
  return k;
}

// §5.2.2 on the re-traced arcs: a node whose incident arcs merge moves to the
// branch point (where they diverge) that is closest to its corner, if that is
// closer than the node itself; any other node moves to the adjacent vertex
// closest to its corner when that is closer. Returns the number of one-edge moves.
int relocate_nodes(Atlas& atlas, const EdgeWeights& weights, const std::vector<std::vector<int>>& traced) {
  const TriMesh& mesh = atlas.mesh();
  const complex::Complex c = atlas.complex();
  // Incident traced paths of each node, oriented away from it.
  std::vector<std::vector<std::vector<int>>> leaving(c.nodes.size());
  for (int a = 0; a < static_cast<int>(c.arcs.size()); ++a) {
    const auto& path = traced[a];
    if (path.size() < 2) continue;
    leaving[c.arcs[a].nodes[0]].push_back(path);
    leaving[c.arcs[a].nodes[1]].push_back(std::vector<int>(path.rbegin(), path.rend()));
  }
  int moves = 0;
  for (int node = 0; node < static_cast<int>(c.nodes.size()); ++node) {
    const int n = atlas.complex().nodes[node].vertex;
    if (!atlas.is_node_vertex(n)) continue;
    const double own = node_offset(atlas, weights, n, node_valence(c, node));
    // Branch points of merging paths, each with the prefix leading to it.
    std::vector<std::vector<int>> targets;
    const auto& paths = leaving[node];
    for (std::size_t i = 0; i < paths.size(); ++i)
      for (std::size_t j = i + 1; j < paths.size(); ++j) {
        std::size_t m = 1;
        while (m < paths[i].size() && m < paths[j].size() && paths[i][m] == paths[j][m]) ++m;
        if (m > 1) targets.emplace_back(paths[i].begin(), paths[i].begin() + m);
      }
    if (targets.empty())
      for (int w : mesh.one_ring(n))
        if (!atlas.is_node_vertex(w)) targets.push_back({n, w});
    double best = own;
    const std::vector<int>* best_target = nullptr;
    for (const auto& target : targets) {
      // The node's corner carried along the prefix into the branch point's chart.
      bool ok = true;
      Eigen::Vector2d corner = atlas.node_point_from(target[1], n);
      for (std::size_t i = 2; i < target.size() && ok; ++i) {
        if (atlas.is_node_vertex(target[i])) ok = false;
        else corner = atlas.transition(mesh.halfedge(target[i], target[i - 1])).apply(corner);
      }
      if (!ok) continue;
      const double distance = (atlas.uv(target.back()) - corner).norm();
      if (distance < best) best = distance, best_target = &target;
    }
    if (!best_target) continue;
    for (std::size_t i = 1; i < best_target->size(); ++i) {
      if (!atlas.move_node((*best_target)[i - 1], (*best_target)[i])) break;
      ++moves;
    }
  }
  return moves;
}

}  // namespace

RelaxResult relax(const mesh::TriMesh& mesh, const complex::Complex& complex, const RelaxOptions& options) {
  RelaxResult result;
  auto atlas = std::make_unique<Atlas>(mesh, complex);
  const EdgeWeights weights = harmonic_weights(mesh);
  result.mean_value_vertices = weights.mean_value_vertices;
  result.chart_defects = atlas->chart_defects();
  ParamSolver solver;
  std::unique_ptr<Atlas> best;
  Distortion best_distortion;
  int best_merged = 0;
  std::vector<std::vector<int>> best_arcs;  // the best parameterization's arcs, separated at the nodes
  int stale = 0;  // iterations since the last improvement
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    IterationRecord record;
    record.iteration = iteration;
    solver.solve(*atlas, weights);
    record.solve_seconds = solver.last_seconds();
    record.reused_symbolic = solver.last_reused_pattern();
    record.distortion = measure_distortion(*atlas);
    record.swaps = atlas->swap_out_of_range();
    record.swaps += atlas->regrow_patches();
    const FaceCharts charts = face_charts(*atlas);
    const ChartLocator locator(mesh, charts, side_gluings(*atlas));
    const auto traced = trace_arcs(*atlas, locator);
    auto separated = traced;
    separate_at_nodes(*atlas, separated);
    record.merged_edges = count_merged_edges(mesh, separated);
    // Better = fewer flipped triangles, then fewer merged arc edges, then lower distortion.
    const auto rank = [](const Distortion& d, int merged) { return std::make_tuple(d.flipped, merged); };
    const bool improved =
        !best || rank(record.distortion, record.merged_edges) < rank(best_distortion, best_merged) ||
        (rank(record.distortion, record.merged_edges) == rank(best_distortion, best_merged) &&
         record.distortion.mean < best_distortion.mean * (1 - 1e-4));
    if (improved) {
      best = std::make_unique<Atlas>(*atlas);
      best_distortion = record.distortion;
      best_merged = record.merged_edges;
      best_arcs = separated;
    }
    stale = improved ? 0 : stale + 1;
    if (options.relocate) record.relocations = relocate_nodes(*atlas, weights, traced);
    result.iterations.push_back(record);
    const std::string status = "iteration " + std::to_string(iteration) + ": distortion " +
                               std::to_string(record.distortion.mean) + ", " +
                               std::to_string(record.distortion.flipped) + " flipped, " +
                               std::to_string(record.swaps) + " swaps, " + std::to_string(record.relocations) +
                               " node moves, " + std::to_string(record.merged_edges) + " merged edges, solve " +
                               std::to_string(record.solve_seconds) + " s";
    log::info(status);
    // A node move can make things worse before a later one makes them better
    // (a node sliding along merged paths): stop after a few iterations
    // without improvement, keeping the best parameterization seen.
    if (stale >= kPatience || record.relocations == 0) {
      result.converged = true;
      break;
    }
  }
  result.atlas = std::move(best);
  result.distortion = best_distortion;
  result.relaxed = result.atlas->complex();
  for (std::size_t a = 0; a < best_arcs.size(); ++a) result.relaxed.arcs[a].path = best_arcs[a];
  result.relaxed.vertex_patch = result.atlas->vertex_patches();
  result.merged_edges = best_merged;
  for (int v = 0; v < mesh.num_vertices(); ++v) result.unknowns += !result.atlas->is_node_vertex(v);
  return result;
}

}  // namespace ssq::param
