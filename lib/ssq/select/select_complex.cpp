#include "ssq/select/select_complex.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ssq/complex/quasi_dual.h"
#include "ssq/mesh/fingerprint.h"
#include "ssq/morse/morse_smale.h"
#include "ssq/param/relax.h"
#include "ssq/util/errors.h"
#include "ssq/util/parallel.h"

namespace ssq::select {
namespace {

// Eigenvalues closer than this fraction of the candidates' mean spacing are
// one value split by a slight asymmetry (a torus of revolution with noise of
// 0.3 % of its radius: pairs 0.2 % apart, the next pair 3.5 % away). Two
// distinct eigenvalues of an asymmetric shape come this close rarely: level
// repulsion makes a gap under a tenth of the mean about 1 % likely.
constexpr double kRepeatedEigenvalue = 0.1;

struct Work {
  Candidate candidate;
  complex::Complex complex;
};

int irregular(const complex::Complex& c) {
  int count = 0;
  for (int valence : c.node_valences()) count += valence != 4;
  return count;
}

// A node of valence 2 is a corner of two patches whose angles there add up to
// 2π: its quads have straight or reflex corners whatever the relaxation does
// (the paper removes such extrema, §4.2). Such complexes come last.
bool has_valence_two_node(const complex::Complex& c) {
  for (int valence : c.node_valences())
    if (valence < 3) return true;
  return false;
}

// Whether two complexes of one kind come from one (nearly) repeated
// eigenvalue, `spacing` being the candidates' mean eigenvalue spacing, with
// the same critical structure: on a symmetric shape, one is the other turned
// by the symmetry.
bool is_rotated_copy(const Work& a, const Work& b, double spacing) {
  return a.candidate.kind == b.candidate.kind && a.candidate.nodes == b.candidate.nodes &&
         a.candidate.patches == b.candidate.patches && a.candidate.irregular_nodes == b.candidate.irregular_nodes &&
         std::abs(a.candidate.eigenvalue - b.candidate.eigenvalue) <= kRepeatedEigenvalue * spacing;
}

void require_direction_rows(const mesh::TriMesh& mesh, const Eigen::MatrixX3d& directions) {
  if (directions.rows() != 1 && directions.rows() != mesh.num_vertices())
    throw InputError("alignment field: " + std::to_string(directions.rows()) + " directions, but the mesh has " +
                     std::to_string(mesh.num_vertices()) + " vertices");
}

// The wanted direction at triangle t (see gradient_alignment): unit, or zero
// when none of its corners has one (or they cancel out).
Eigen::Vector3d triangle_direction(const mesh::TriMesh& mesh, const Eigen::MatrixX3d& directions, int t) {
  if (directions.rows() == 1) return directions.row(0).transpose().normalized();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), first = Eigen::Vector3d::Zero();
  int count = 0;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d d = directions.row(mesh.F()(t, k)).transpose();
    const double length = d.norm();
    if (length == 0) continue;
    Eigen::Vector3d unit = d / length;
    if (count == 0) first = unit;
    else if (unit.dot(first) < 0) unit = -unit;
    sum += unit;
    ++count;
  }
  return count > 0 ? Eigen::Vector3d(sum / count) : sum;
}

}  // namespace

double gradient_alignment(const mesh::TriMesh& mesh, const Eigen::VectorXd& f, const Eigen::MatrixX3d& directions) {
  require_direction_rows(mesh, directions);
  double sum = 0, weight = 0;
  for (int t = 0; t < mesh.num_faces(); ++t) {
    const Eigen::Vector3d d = triangle_direction(mesh, directions, t);
    const Eigen::Vector3d a = mesh.position(mesh.F()(t, 0)), b = mesh.position(mesh.F()(t, 1)),
                          c = mesh.position(mesh.F()(t, 2));
    Eigen::Vector3d n = (b - a).cross(c - a);
    const double twice_area = n.norm();
    if (twice_area == 0) continue;
    n /= twice_area;
    // Gradient of the linear interpolant: Σ f_i (n × e_i) / (2A), e_i the edge opposite corner i.
    const Eigen::Vector3d g = (f[mesh.F()(t, 0)] * n.cross(c - b) + f[mesh.F()(t, 1)] * n.cross(a - c) +
                               f[mesh.F()(t, 2)] * n.cross(b - a)) /
                              twice_area;
    const Eigen::Vector3d tangent = d - d.dot(n) * n;
    const double g_norm = g.norm(), t_norm = tangent.norm();
    if (g_norm == 0 || t_norm == 0) continue;
    const double w = 0.5 * twice_area * t_norm;
    sum += w * std::abs(g.dot(tangent)) / (g_norm * t_norm);
    weight += w;
  }
  return weight > 0 ? sum / weight : 0;
}

Selection select_complex(const mesh::TriMesh& mesh, const spectral::EigenFile& eigs, const std::string& eigs_source,
                         const SelectOptions& options) {
  const std::string fingerprint = mesh::fingerprint(mesh);
  if (options.align) require_direction_rows(mesh, *options.align);
  std::vector<int> vectors = options.vectors;
  if (vectors.empty())
    for (int i = 0; i < eigs.eigenvalues.size(); ++i)
      if (!(eigs.which == "smallest" && i == 0)) vectors.push_back(i);  // the constant has no complex
  const int threads = util::thread_count(options.threads);

  // Complexes first (cheap), then relaxation of the most promising ones.
  std::vector<Work> work(2 * vectors.size());
  util::parallel_for(static_cast<int>(vectors.size()), threads, [&](int i) {
    const int index = vectors[i];
    const Eigen::VectorXd f = spectral::eigenvector(eigs, index, fingerprint, eigs_source);
    const std::vector<double> values(f.data(), f.data() + f.size());
    Work& primal = work[2 * i];
    Work& dual = work[2 * i + 1];
    for (Work* w : {&primal, &dual}) {
      w->candidate.vector = index;
      w->candidate.eigenvalue = eigs.eigenvalues[index];
      if (options.align) w->candidate.alignment = gradient_alignment(mesh, f, *options.align);
    }
    dual.candidate.kind = complex::ComplexKind::Dual;
    try {
      primal.complex = morse::morse_smale_complex(mesh, values);
      primal.complex.source = {{"eigs_file", eigs_source}, {"vector", index}, {"eigenvalue", eigs.eigenvalues[index]}};
      dual.complex = complex::quasi_dual_complex(mesh, primal.complex);
    } catch (const std::exception& e) {
      primal.candidate.failure = dual.candidate.failure = e.what();
      return;
    }
    for (Work* w : {&primal, &dual}) {
      w->candidate.nodes = static_cast<int>(w->complex.nodes.size());
      w->candidate.irregular_nodes = irregular(w->complex);
      w->candidate.patches = static_cast<int>(w->complex.patches.size());
    }
  });

  // With a target, complexes are relaxed in order of closeness to it, a batch
  // of max_candidates at a time, until max_candidates have relaxed (a complex
  // the relaxation cannot chart does not use up a place). Batches do not depend
  // on the thread count, so neither does the result.
  // Primal and quasi-dual complexes take turns: a dual has half the patches
  // of its primal, so by patch count alone the primal ones would fill every
  // place, yet the remesh density adapts to either, and the paper finds the
  // dual family better on some shapes (the torus, Fig. 8).
  std::vector<int> order_to_relax;
  {
    std::vector<int> by_kind[2];
    for (int i = 0; i < static_cast<int>(work.size()); ++i)
      if (work[i].candidate.failure.empty()) by_kind[work[i].candidate.kind == complex::ComplexKind::Dual].push_back(i);
    if (options.target_patches) {
      const int target = *options.target_patches;
      auto closeness = [&](int i) {
        return std::make_pair(has_valence_two_node(work[i].complex), std::abs(work[i].candidate.patches - target));
      };
      for (auto& list : by_kind)
        std::stable_sort(list.begin(), list.end(), [&](int a, int b) { return closeness(a) < closeness(b); });
    }
    // A symmetric shape's repeated eigenvalue (a torus of revolution: g(φ)
    // cos kθ and g(φ) sin kθ) gives complexes that are rotations of each
    // other; relaxing both would spend a place on the same layout, so later
    // copies go after the rest (a torus with R / r = 5: its well-shaped
    // quasi-dual was crowded out by copies of sheared layouts).
    double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
    for (const Work& w : work) {
      lowest = std::min(lowest, w.candidate.eigenvalue);
      highest = std::max(highest, w.candidate.eigenvalue);
    }
    const double spacing = vectors.size() > 1 ? (highest - lowest) / static_cast<double>(vectors.size() - 1) : 0.0;
    for (auto& list : by_kind) {
      std::vector<int> firsts, copies;
      for (int i : list) {
        const bool copy = std::any_of(firsts.begin(), firsts.end(),
                                      [&](int j) { return is_rotated_copy(work[i], work[j], spacing); });
        (copy ? copies : firsts).push_back(i);
      }
      firsts.insert(firsts.end(), copies.begin(), copies.end());
      list = firsts;
    }
    for (std::size_t k = 0; k < std::max(by_kind[0].size(), by_kind[1].size()); ++k)
      for (const auto& list : by_kind)
        if (k < list.size()) order_to_relax.push_back(list[k]);
  }
  const int batch = options.target_patches ? options.max_candidates : static_cast<int>(order_to_relax.size());
  int relaxed = 0;
  for (std::size_t first = 0; first < order_to_relax.size() && (!options.target_patches || relaxed < options.max_candidates);
       first += batch) {
    const int count = std::min<int>(batch, static_cast<int>(order_to_relax.size() - first));
    util::parallel_for(count, threads, [&](int j) {
      Work& w = work[order_to_relax[first + j]];
      try {
        param::RelaxOptions relax_options;
        relax_options.max_iterations = 1;
        relax_options.max_refinements = 0;  // §5.4 ranks complexes after one step, unrefined
        relax_options.untangle = false;
        const param::RelaxResult result = param::relax(mesh, w.complex, relax_options);
        w.candidate.relaxed = true;
        w.candidate.distortion = result.distortion.mean;
        w.candidate.flipped = result.distortion.flipped;
      } catch (const std::exception& e) {
        w.candidate.failure = e.what();
      }
    });
    for (int j = 0; j < count; ++j) relaxed += work[order_to_relax[first + j]].candidate.relaxed;
  }

  double best_distortion = std::numeric_limits<double>::infinity();
  for (const auto& w : work)
    if (w.candidate.relaxed) best_distortion = std::min(best_distortion, w.candidate.distortion);
  if (!std::isfinite(best_distortion)) {
    std::string reason;
    for (const auto& w : work)
      if (!w.candidate.failure.empty()) {
        reason = " (first failure: " + w.candidate.failure + ")";
        break;
      }
    throw NumericalError(eigs_source + ": no candidate complex could be relaxed" + reason);
  }

  std::vector<int> order(work.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  auto key = [&](int i) {
    const Candidate& c = work[i].candidate;
    // Relaxed first; with --align, those close enough to the best distortion by alignment.
    const bool in_slack = options.align && c.relaxed && c.distortion <= options.align_distortion_slack * best_distortion;
    return std::make_tuple(!c.relaxed, has_valence_two_node(work[i].complex), !in_slack, in_slack ? -c.alignment : 0.0,
                           c.relaxed ? c.distortion : 0.0, i);
  };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });

  Selection selection;
  for (int i : order) selection.ranking.push_back(work[i].candidate);
  selection.winner = std::move(work[order.front()].complex);
  return selection;
}

io::Json to_json(const Candidate& c) {
  io::Json j = {{"vector", c.vector},
                {"eigenvalue", c.eigenvalue},
                {"kind", complex::to_string(c.kind)},
                {"nodes", c.nodes},
                {"irregular_nodes", c.irregular_nodes},
                {"patches", c.patches},
                {"relaxed", c.relaxed},
                {"distortion", c.relaxed ? io::Json(c.distortion) : io::Json()},
                {"flipped", c.flipped},
                {"alignment", c.alignment}};
  if (!c.failure.empty()) j["failure"] = c.failure;
  return j;
}

}  // namespace ssq::select
