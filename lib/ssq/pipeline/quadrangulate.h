#pragma once
// The pipeline driver behind ssq-quadrangulate: every stage runs as its own
// executable on files in a work folder, so that a user can inspect and re-run
// any of them (with --keep). Defaults follow the paper: band search on a
// 1000-vertex approximation (§3.2), the 20 pairs nearest the chosen
// eigenvalue on the full mesh (Eq. 4), primal and quasi-dual complexes ranked
// by parametric distortion after one relaxation step (§5.4), full relaxation,
// then remeshing at the density that meets the target size (§5.3).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ssq/io/json_document.h"
#include "ssq/util/errors.h"

namespace ssq::pipeline {

// Whether the input's long edges are split first (mesh/split_long_edges.h).
enum class Bisection {
  Automatic,  // when triangles longer than two target quads cover a quarter of the surface
  Always,     // whenever any edge is longer than two target quads
  Never,
};

struct QuadrangulateOptions {
  std::string input;
  std::string output;
  std::optional<int> target_faces;     // default: 0.6 × input vertices (a closed quad mesh has about as many faces as vertices)
  std::optional<int> target_vertices;  // alternative to target_faces
  std::string keep_folder;             // empty: a temporary folder, removed at the end
  std::string tools_folder;            // where the ssq-* executables are
  int coarse_vertices = 1000;          // band search mesh size (skipped for smaller inputs)
  int band_pairs = 81;                 // eigenpairs on the coarse mesh (constant + 80)
  int max_band_pairs = 501;            // most eigenpairs a repeated band search computes; beyond, Weyl's law
  int fine_pairs = 20;                 // eigenpairs nearest the chosen eigenvalue on the full mesh
  int threads = 0;                     // for ssq-select and ssq-quality, and candidates relaxed at once; 0: all cores
  int stretch_rounds = 3;              // ssq-relax --stretch-rounds for the choice's second try (0: none)
  int preferred_density = 8;           // d × d quads per patch the target is divided by to get a patch count
  // Layouts of smaller patches (layout_densities) tried when no candidate of
  // the previous one is valid, within 2 % Hausdorff distance of the input and
  // within ±15 % of the target.
  int smaller_layouts = 2;
  // With the default target only: when the result is not valid, the whole
  // pipeline again at 2, 4, ... times the target, up to this many times, the
  // first valid result taken (0: never).
  int larger_targets = 2;
  Bisection bisection = Bisection::Automatic;
  // X, Y, Z for ssq-select --align (Fig. 13): the ranking prefers, among
  // candidates near the best distortion, those whose gradient follows it;
  // candidates are tried in ranking order and the first valid one within
  // kAcceptableHausdorff (not kFaithfulHausdorff), on target and settled is
  // taken. Empty: none.
  std::vector<double> align;
  bool require_valid = false;          // fail (writing nothing) unless some candidate gives a valid quad mesh
  bool quiet = false;
};

struct StageRecord {
  std::string name;
  std::vector<std::string> command;
  double wall_seconds = 0;
  long peak_memory_kb = 0;
};

// The delivered quad mesh as ssq-quality measured it, for the closing line
// and pipeline.json: what a batch log should show without opening quality.json.
struct ResultFigures {
  long quads = 0, vertices = 0, extraordinary = 0;
  double angle_sigma = 0;  // degrees, of the quads' corner angles
  double hausdorff = 0;    // two-sided, relative to the input's bounding-box diagonal
  std::array<double, 3> farthest{};  // where that distance is reached (on the input or on the quads)
};

// "1872 quads, 10 extraordinary vertices, angle sigma 6.56 degrees, Hausdorff
// 1.373 % of the diagonal".
std::string describe(const ResultFigures& figures);

// When the quads are farther from the input than the driver accepts of a
// candidate if it can choose (2 % of the diagonal), where: a protrusion cut
// short is worth a warning. None otherwise.
std::optional<std::string> distance_warning(const ResultFigures& figures);

struct QuadrangulateReport {
  std::vector<StageRecord> stages;
  int target_faces = 0;
  // The default target, when no candidate at it was valid and the result
  // comes from a larger one (target_faces; QuadrangulateOptions::larger_targets).
  std::optional<int> raised_from;
  int target_patches = 0;
  int density = 0;  // the d × d of the chosen layout (0: none chosen, or an assembly)
  // The N × N quads per patch of the output grid, from the face target and the
  // relaxed complex's patch count: a layout's complex can have fewer patches
  // than it asked for, and then a denser grid meets the target (0: an assembly).
  int grid_density = 0;
  io::Json choice;  // the winning candidate of ssq-select (of the largest component's, for an assembly)
  io::Json components;  // for an assembly: per connected component, its target, work folder, winner and verdict
  std::string work_folder;
  bool stretched = false;             // the output comes from stretch-minimizing charts of the choice
  bool valid = false;                 // ssq-quality's verdict on the output
  std::vector<std::string> failures;  // its reasons when not valid
  ResultFigures figures;              // of the output
};

// When the output's quads are more than 15 % off the face target, by how much
// and what the grid allowed: N × N quads per patch move in steps of
// (N + 1)² / N², and a valid result off target is kept over an invalid one on it.
std::optional<std::string> target_warning(const QuadrangulateReport& report);

// A stage that exited non-zero: its status becomes the driver's.
class StageFailed : public Error {
 public:
  StageFailed(const std::string& what, int status) : Error(what), status_(status) {}
  int exit_status() const override { return status_; }

 private:
  int status_;
};

// The face target when none is given: 0.6 × the input's vertices (a closed
// quad mesh has about as many faces as vertices), at least 64.
int default_target_faces(int input_vertices);

// The d of each layout tried in turn: `preferred`, then up to
// `smaller_layouts` more, each 0.62 times the previous d (rounded), down to 2
// (8 → 8, 5, 3).
std::vector<int> layout_densities(int preferred, int smaller_layouts);

// The layouts between `chosen` and its neighbours among the `searched`
// densities (the geometric mean of each pair, rounded), the smaller d first,
// leaving out any already searched: where a valid, near result missed the face
// target, a layout asking for another patch count may not (8, 5, 3 and 3 → 4).
std::vector<int> in_between_densities(const std::vector<int>& searched, int chosen);

// \throw StageFailed with the failing stage's exit status and its name,
// InputError for an unusable input mesh, IoError for the work folder.
QuadrangulateReport quadrangulate(const QuadrangulateOptions& options);

io::Json to_json(const QuadrangulateReport& report);

}  // namespace ssq::pipeline
