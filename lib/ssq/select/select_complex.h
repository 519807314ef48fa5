#pragma once
// Selecting the base complex (§5.4): for each candidate eigenvector, the
// primal Morse–Smale complex and its quasi-dual are relaxed for one step and
// ranked by parametric distortion, which the paper finds ranks complexes as
// full relaxation does, at a fraction of the cost.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "ssq/complex/complex.h"
#include "ssq/mesh/tri_mesh.h"
#include "ssq/spectral/eigen_file.h"

namespace ssq::select {

struct SelectOptions {
  std::vector<int> vectors;            // candidate eigenvectors; empty: every one but a constant one
  std::optional<int> target_patches;   // when set, only the max_candidates complexes closest to it are relaxed
  int max_candidates = 8;
  // Prefer gradients along these directions (Fig. 13): one row for the whole
  // surface, or one per vertex (see gradient_alignment).
  std::optional<Eigen::MatrixX3d> align;
  // With align: candidates within this factor of the best distortion are ranked by alignment.
  double align_distortion_slack = 1.25;
  int threads = 0;                     // 0: all available cores
};

struct Candidate {
  int vector = -1;
  double eigenvalue = 0;
  complex::ComplexKind kind = complex::ComplexKind::Primal;
  int nodes = 0;
  int irregular_nodes = 0;  // valence ≠ 4
  int patches = 0;
  bool relaxed = false;     // false: not among the complexes relaxed (see max_candidates) or failed
  double distortion = 0;    // mean parametric distortion after one relaxation step
  int flipped = 0;          // flipped triangles after that step
  double alignment = 0;     // gradient_alignment with `align` (1 = along it), 0 without
  std::string failure;      // why building or relaxing failed, if it did
};

struct Selection {
  std::vector<Candidate> ranking;  // best first: relaxed ones, those free of valence-2 nodes first, by distortion; unrelaxed and failed last
  complex::Complex winner;
};

// \throw InputError when the eigen file does not belong to the mesh or a
// vector is out of range; NumericalError when no candidate could be relaxed.
Selection select_complex(const mesh::TriMesh& mesh, const spectral::EigenFile& eigs, const std::string& eigs_source,
                         const SelectOptions& options);

// Mean over triangles of |∇f · d_t| / (|∇f| |d_t|), weighted by area · |d_t|:
// d_t is the wanted direction projected onto the triangle's plane, so a
// triangle facing it counts little. `directions` has one row, the same unit
// direction everywhere, or one per vertex, a line field: a triangle's d is
// the mean of its corners' unit rows, each turned to agree with the first
// (a row and its negative ask for the same quads), and zero rows (no
// preference there) left out. Triangles without a direction do not count;
// 0 when none has one.
double gradient_alignment(const mesh::TriMesh& mesh, const Eigen::VectorXd& f, const Eigen::MatrixX3d& directions);

io::Json to_json(const Candidate& candidate);

}  // namespace ssq::select
