#include "ssq/param/relax.h"
#include "ssq/param/stretch.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <complex>
#include <optional>
#include <string>
#include <tuple>

#include "ssq/complex/refine.h"
#include "ssq/param/untangle.h"
#include "ssq/util/errors.h"
#include "ssq/util/log.h"

namespace ssq::param {

using mesh::TriMesh;

Distortion measure_distortion(const Atlas& atlas) {
  const TriMesh& mesh = atlas.mesh();
  Distortion d;
  double total_area = 0, weighted = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const auto [jacobian, area] = chart_jacobian(atlas, f);
    total_area += area;
    double value = kDistortionCap;
    if (jacobian) {
      const Eigen::Matrix2d& J = *jacobian;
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
// Refinements undone in a row after which the next candidates are not tried
// either: each costs a whole relaxation and they rarely start helping again.
constexpr int kUndoneLimit = 3;
// Solves at most per stretch-reweighting round, each followed by swaps.
constexpr int kStretchSolves = 10;

// How far the node at vertex n is from where the parameterization wants it:
// the incident sectors are unfolded around the node, mapped by z^(4/k) so
// that the k right-angled corners fill the plane, and the node's harmonic
// average of its neighbours' images is measured (and mapped back by |·|^(k/4)).
double node_offset(const Atlas& atlas, const EdgeWeights& weights, int n, int valence) {
  const TriMesh& mesh = atlas.mesh();
  const mesh::HalfedgeFan fan = mesh.outgoing_halfedges(n);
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
  std::vector<std::vector<std::vector<int>>> branches(c.nodes.size());
  for (auto& stretch : complex::merged_stretches(c, traced)) branches[stretch.node].push_back(std::move(stretch.path));
  int moves = 0;
  for (int node = 0; node < static_cast<int>(c.nodes.size()); ++node) {
    const int n = atlas.complex().nodes[node].vertex;
    if (!atlas.is_node_vertex(n)) continue;
    const double own = node_offset(atlas, weights, n, node_valence(c, node));
    std::vector<std::vector<int>> targets = branches[node];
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

// A parameterization worth keeping: the atlas, its quality and its re-traced arcs.
struct Snapshot {
  std::unique_ptr<Atlas> atlas;
  Distortion distortion;
  int merged = 0;
  std::vector<std::vector<int>> arcs;  // separated at the nodes
  bool converged = false;              // its relaxation stopped because nothing improved

  // Fewer flipped triangles, then fewer merged arc edges, then lower distortion.
  bool better_than(const Snapshot& other) const {
    if (!other.atlas) return true;
    const auto rank = [](const Snapshot& s) { return std::make_tuple(s.distortion.flipped, s.merged); };
    return rank(*this) < rank(other) ||
           (rank(*this) == rank(other) && distortion.mean < other.distortion.mean * (1 - 1e-4));
  }
};

// Solve, swap, relocate (§5.2.1–5.2.2) until nothing improves; appends the
// iterations to `log` and returns the best parameterization seen (converged
// unless the iteration limit stopped it).
Snapshot relax_complex(Atlas& atlas, const EdgeWeights& weights, ParamSolver& solver, const RelaxOptions& options,
                       std::vector<IterationRecord>& log) {
  const TriMesh& mesh = atlas.mesh();
  Snapshot best;
  int stale = 0;  // iterations since the last improvement
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    IterationRecord record;
    record.iteration = static_cast<int>(log.size());
    solver.solve(atlas, weights);
    record.solve_seconds = solver.last_seconds();
    record.reused_symbolic = solver.last_reused_pattern();
    record.distortion = measure_distortion(atlas);
    record.swaps = atlas.swap_out_of_range();
    record.swaps += atlas.regrow_patches();
    const FaceCharts charts = face_charts(atlas);
    const ChartLocator locator(mesh, charts, side_gluings(atlas));
    const auto traced = trace_arcs(atlas, locator);
    Snapshot now{nullptr, record.distortion, 0, traced, false};
    separate_at_nodes(atlas, now.arcs);
    now.merged = record.merged_edges = count_merged_edges(mesh, now.arcs);
    const bool improved = now.better_than(best);
    if (improved) {
      now.atlas = std::make_unique<Atlas>(atlas);
      best = std::move(now);
    }
    stale = improved ? 0 : stale + 1;
    if (options.relocate) record.relocations = relocate_nodes(atlas, weights, traced);
    log.push_back(record);
    log::info("iteration " + std::to_string(record.iteration) + ": distortion " +
              std::to_string(record.distortion.mean) + ", " + std::to_string(record.distortion.flipped) +
              " flipped, " + std::to_string(record.swaps) + " swaps, " + std::to_string(record.relocations) +
              " node moves, " + std::to_string(record.merged_edges) + " merged edges, solve " +
              std::to_string(record.solve_seconds) + " s");
    // A node move can make things worse before a later one makes them better
    // (a node sliding along merged paths): stop after a few iterations
    // without improvement, keeping the best parameterization seen.
    if (stale >= kPatience || record.relocations == 0) {
      best.converged = true;
      break;
    }
  }
  return best;
}

// The complex of a snapshot: its atlas's nodes and ownership, its re-traced arcs.
complex::Complex complex_of(const Snapshot& s) {
  complex::Complex c = s.atlas->complex();
  for (std::size_t a = 0; a < s.arcs.size(); ++a) c.arcs[a].path = s.arcs[a];
  c.vertex_patch = s.atlas->vertex_patches();
  return c;
}

// §5.2.3: the stretches at which to try a refinement by anti-cancellation,
// in order. The re-traced arcs of a relaxed complex are snapped to mesh
// edges independently and need not fit its patches, so the split is made on
// the complex the relaxation started from (whose arcs do), at a node whose
// arcs still merge after relaxation: the node with the longest merged
// stretch first, there its longest merged stretch in `base`; then any
// stretch of `base`, longest first.
std::vector<complex::MergedStretch> refinement_candidates(const complex::Complex& base, const Snapshot& relaxed) {
  // The longest stretch left at each node after relaxation (3 vertices at least to count).
  std::vector<std::size_t> pressure(base.nodes.size(), 0);
  for (const auto& stretch : complex::merged_stretches(complex_of(relaxed), relaxed.arcs))
    if (stretch.path.size() >= 3) pressure[stretch.node] = std::max(pressure[stretch.node], stretch.path.size());
  std::vector<std::vector<int>> base_paths;
  for (const auto& arc : base.arcs) base_paths.push_back(arc.path);
  // Sort key: (pressure at the node, length of the stretch in `base`).
  std::vector<std::pair<std::pair<std::size_t, std::size_t>, complex::MergedStretch>> keyed;
  for (auto& stretch : complex::merged_stretches(base, base_paths))
    if (stretch.path.size() >= 3) keyed.push_back({{pressure[stretch.node], stretch.path.size()}, std::move(stretch)});
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<complex::MergedStretch> out;
  for (auto& entry : keyed) out.push_back(std::move(entry.second));
  return out;
}

// The atlas of `base` split at `stretch`, if the split is possible, gives a
// valid complex and charts with at most `base_defects` defects.
std::unique_ptr<Atlas> chart_split(const TriMesh& mesh, const complex::Complex& base, int base_defects,
                                   const complex::MergedStretch& stretch) {
  std::optional<complex::Complex> refined = complex::split_at_branch(mesh, base, stretch);
  if (!refined) return nullptr;
  try {
    complex::validate_complex(mesh, *refined, "refined complex");
    auto atlas = std::make_unique<Atlas>(mesh, *refined, "refined complex", false);
    if (atlas->chart_defects() <= base_defects) return atlas;
  } catch (const InputError&) {
  }
  return nullptr;
}

// Flipped triangles left once a copy of `atlas` is untangled.
int folds_left(const Atlas& atlas) {
  Atlas copy(atlas);
  return untangle_charts(copy).flipped_after;
}

// Stretch-minimizing reweighting of the relaxed charts (stretch.h), the
// complex as relaxed: each round divides the weights by the stretch of the
// last and solves again; a round is kept when the stretch falls by 0.1 % or
// more with no more flipped triangles left after untangling (untangle.h,
// which the returned charts go through), else tried again with half the
// exponent (1, 1/2, 1/4, 1/8), and the exponent that worked is where the next
// round starts. Arcs re-traced through the reweighted charts may merge where
// they did not (the charts open up in the middle of a patch and close in at
// its corners): the merged edges are reported, not judged, as the grid is
// sampled from the charts. Returns the rounds kept.
int reduce_stretch(Snapshot& best, const EdgeWeights& harmonic, ParamSolver& solver, int rounds, RelaxResult& result) {
  constexpr double kSmallestExponent = 0.125;
  const TriMesh& mesh = best.atlas->mesh();
  Stretch current = measure_stretch(*best.atlas);
  result.stretch_before = result.stretch_after = current.mean;
  if (rounds == 0) return 0;
  EdgeWeights weights = harmonic;
  double exponent = 1;
  int best_folds = folds_left(*best.atlas);
  int kept = 0;
  while (kept < rounds && exponent >= kSmallestExponent) {
    const EdgeWeights trial_weights = divide_by_stretch(mesh, weights, current.vertex, exponent);
    // Solve and swap (§5.2.1) until no vertex is out of range: the charts
    // open up, and vertices cross into the patches they now belong to.
    auto atlas = std::make_unique<Atlas>(*best.atlas);
    Snapshot now{nullptr, {}, 0, {}, best.converged};
    for (int solve = 0; solve < kStretchSolves; ++solve) {
      solver.solve(*atlas, trial_weights);
      now.distortion = measure_distortion(*atlas);
      const int swaps = atlas->swap_out_of_range();
      if (swaps + atlas->regrow_patches() == 0) break;
    }
    const FaceCharts charts = face_charts(*atlas);
    const ChartLocator locator(mesh, charts, side_gluings(*atlas));
    now.arcs = trace_arcs(*atlas, locator);
    separate_at_nodes(*atlas, now.arcs);
    now.merged = count_merged_edges(mesh, now.arcs);
    const Stretch next = measure_stretch(*atlas);
    const int folds = folds_left(*atlas);
    const bool better = folds <= best_folds && next.mean < current.mean * (1 - 1e-3);
    char line[256];
    std::snprintf(line, sizeof line,
                  "stretch round %d (exponent %g): L2 stretch %.6g -> %.6g, %d flipped (%d after untangling), "
                  "%d merged edges%s",
                  kept + 1, exponent, current.mean, next.mean, now.distortion.flipped, folds, now.merged,
                  better ? "" : ": undone");
    log::info(line);
    if (!better) {
      exponent /= 2;
      continue;
    }
    now.atlas = std::move(atlas);
    best = std::move(now);
    weights = trial_weights;
    current = next;
    best_folds = folds;
    ++kept;
  }
  result.stretch_after = current.mean;
  return kept;
}

}  // namespace

RelaxResult relax(const mesh::TriMesh& mesh, const complex::Complex& complex, const RelaxOptions& options) {
  RelaxResult result;
  auto atlas = std::make_unique<Atlas>(mesh, complex);
  const EdgeWeights weights = harmonic_weights(mesh);
  result.mean_value_vertices = weights.mean_value_vertices;
  result.chart_defects = atlas->chart_defects();
  ParamSolver solver;
  // Each refinement is tried on the complex whose relaxation is the best so
  // far and kept only if relaxing it gives a better parameterization; a
  // refinement that does not is undone and the next candidate tried.
  Snapshot best;
  complex::Complex best_base = complex;
  int best_defects = result.chart_defects, tried = 0;  // tried: refinements undone in a row
  std::vector<complex::MergedStretch> candidates;  // refinements of best_base, in order
  std::size_t next = 0;                            // the first not tried yet
  for (int attempt = 0;; ++attempt) {
    const complex::Complex relaxing = atlas->complex();  // before relaxation moves its nodes
    const int relaxing_defects = atlas->chart_defects();
    Snapshot reached = relax_complex(*atlas, weights, solver, options, result.iterations);
    if (reached.better_than(best)) {
      if (attempt > 0) {
        best_base = relaxing;
        best_defects = relaxing_defects;
        ++result.refinements;
        ++result.iterations.back().refinements;
        log::info("refinement kept: " + std::to_string(best_base.patches.size()) + " patches");
      }
      best = std::move(reached);
      candidates = refinement_candidates(best_base, best);
      next = 0;
      tried = 0;
    } else {
      ++tried;
      log::info("refinement undone: the relaxation was not better");
    }
    if ((best.merged == 0 && best.distortion.flipped == 0) || attempt == options.max_refinements ||
        tried == kUndoneLimit)
      break;
    atlas = nullptr;
    while (!atlas && next < candidates.size()) atlas = chart_split(mesh, best_base, best_defects, candidates[next++]);
    if (!atlas) break;
    log::info("refinement: " + std::to_string(atlas->num_patches()) + " patches");
  }
  // Refinements are judged by what the relaxation reached; the parameterization
  // returned has its folds untangled.
  result.stretch_rounds = reduce_stretch(best, weights, solver, options.stretch_rounds, result);
  result.relaxed_distortion = best.distortion;
  const UntangleResult untangled = options.untangle ? untangle_charts(*best.atlas) : UntangleResult{};
  if (untangled.flipped_before > 0) {
    best.distortion = measure_distortion(*best.atlas);
    log::info("untangling: " + std::to_string(untangled.flipped_before) + " -> " +
              std::to_string(untangled.flipped_after) + " flipped triangles, " + std::to_string(untangled.moves) +
              " vertex moves in " + std::to_string(untangled.sweeps) + " sweeps");
  }
  result.relaxed = complex_of(best);
  result.converged = best.converged;
  result.atlas = std::move(best.atlas);
  result.distortion = best.distortion;
  result.merged_edges = best.merged;
  for (int v = 0; v < mesh.num_vertices(); ++v) result.unknowns += !result.atlas->is_node_vertex(v);
  return result;
}

}  // namespace ssq::param
