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
  std::optional<Eigen::Vector3d> align;  // prefer gradients along this direction (Fig. 13)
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
  double alignment = 0;     // area-weighted mean |cos| between the gradient and `align` (1 = along it)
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

// Area-weighted mean over triangles of |∇f · d_t| / (|∇f| |d_t|), d_t the
// direction projected onto the triangle's plane, weighted by area · |d_t|.
double gradient_alignment(const mesh::TriMesh& mesh, const Eigen::VectorXd& f, const Eigen::Vector3d& direction);

io::Json to_json(const Candidate& candidate);

}  // namespace ssq::select
