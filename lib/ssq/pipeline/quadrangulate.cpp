#include "ssq/pipeline/quadrangulate.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <optional>
#include <sstream>
#include <thread>
#include <tuple>

#include "ssq/io/file.h"
#include "ssq/io/mesh_io.h"
#include "ssq/mesh/components.h"
#include "ssq/mesh/prepare.h"
#include "ssq/mesh/signed_volume.h"
#include "ssq/mesh/split_long_edges.h"
#include "ssq/pipeline/process.h"
#include "ssq/remesh/remesh.h"
#include "ssq/util/log.h"
#include "ssq/util/parallel.h"

namespace ssq::pipeline {
namespace {

namespace fs = std::filesystem;

// Relaxed candidates of the ranking tried, best first, before settling for the least defective.
constexpr std::size_t kRelaxationAttempts = 8;
// A valid quad mesh this close to the input (Hausdorff distance over the
// bounding-box diagonal: issue 5's target) ends the search; a valid one that
// cuts across thin features (a quad spanning a leg's tip is as valid as any)
// does not. At 1 %, the search stopped at bob's first candidate, 0.75 % away;
// a later one is at 0.48 %, and universal_joint's at 0.62 % and 7.7° instead
// of 0.77 % and 12.4°.
constexpr double kFaithfulHausdorff = 0.005;
// ... and so must a face count within this fraction of the target (with d × d
// quads per patch, the face count moves in steps of (2d + 1) per patch).
constexpr double kTargetTolerance = 0.15;
// ... and so must an angle σ (unfaired, degrees) within this: grid lines
// wound round a tube (the diamond patches of a quasi-dual on a thin torus,
// 40° before fairing and 33° after) are as valid and close as any, but a
// later candidate of the ranking may run along it (a primal one: 9.1°, then
// 6.6°). Fairing about halves σ where the grid is not sheared throughout, so
// below this the distance decides, as for every other candidate (at 20°, a
// 4:1:1 ellipsoid went from 0.44 % at 9.8° to 0.95 % at 6.1°).
constexpr double kSettledAngleSigma = 25;
// Short of kFaithfulHausdorff, closeness counts in steps of this factor (Attempt::remoteness).
constexpr double kRemotenessStep = 2;
// Layouts of smaller patches are tried unless a valid result on target is
// this close: they cost irregular nodes (spot at 3 × 3 quads per patch: 62
// extraordinary vertices instead of 10, for a Hausdorff distance of 0.72 %
// instead of 1.49 %), worth it where a protrusion is cut, not for that.
constexpr double kAcceptableHausdorff = 0.02;
// Degrees of angle σ the stretch-minimizing charts may cost (stretch_choice).
constexpr double kStretchAngleCost = 1.0;
// Within this (relative to the bounding-box diagonal, as the paper's results
// are) a result is not tried again with stretch-minimizing charts: the second
// relaxation would add about half the driver's time (the bunny: 15 s to 32 s).
constexpr double kCloseHausdorff = 0.005;
// A band search whose best complex has fewer than this fraction of the target
// patches is repeated with more pairs, up to QuadrangulateOptions::max_band_pairs.
constexpr double kBandShortfall = 0.85;
// The fewest quads a component of an assembly is given (a cube's 6).
constexpr int kLeastComponentFaces = 6;
// The default target's floor, and the finest a surface is bisected for
// whatever the target: a complex with a saddle needs more vertices than a
// tetrahedron's 4, which a small part of an assembly may have.
constexpr int kLeastSamplingFaces = 64;
// Each layout of smaller patches tried has this fraction of the previous
// one's d (rounded, at least 2): 8, 5, 3 by default, about 2.6 and 7 times
// the patches.
constexpr double kSmallerDensity = 0.62;

std::string shell_quote(const std::string& s) {
  if (s.find_first_of(" \t\n'\"\\$`*?[]{}()<>|&;#~") == std::string::npos && !s.empty()) return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string to_text(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

// The --align option of ssq-select and of a nested driver, when there is one.
std::vector<std::string> align_arguments(const QuadrangulateOptions& options) {
  if (options.align.empty()) return {};
  std::string xyz;
  for (double x : options.align) xyz += (xyz.empty() ? "" : ",") + to_text(x);
  return {"--align", xyz};
}

// The extension of the quads' files, lower case: the output's own, .obj for stdout.
std::string quads_extension(const std::string& output) {
  if (output == "-") return ".obj";
  std::string extension = fs::path(output).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// One run of a stage: what the report and the script record of it.
struct StageRun {
  StageRecord record;
  std::string script_line;
  std::string tool;
  int status = 0;
  std::string stderr_path;  // with --quiet: where its stderr went
};

class Runner {
 public:
  Runner(const QuadrangulateOptions& options, QuadrangulateReport& report, const std::string& folder)
      : options_(options), report_(report), folder_(folder) {}

  // Runs tool `name` with `args` in the work folder and records it; a failure stops the pipeline.
  void stage(const std::string& label, const std::string& tool, const std::vector<std::string>& args) {
    const StageRun run = execute(label, tool, args);
    record(run);
    require_success(run);
  }

  // Runs a stage without recording it (several may run at once, from
  // different threads); record() them afterwards in pipeline order.
  StageRun execute(const std::string& label, const std::string& tool, const std::vector<std::string>& args) const {
    std::vector<std::string> argv = {options_.tools_folder.empty() ? tool : options_.tools_folder + "/" + tool};
    argv.insert(argv.end(), args.begin(), args.end());
    if (options_.quiet) argv.push_back("--quiet");
    const int number = ++started_;
    log::info("[" + std::to_string(number) + "] " + label);
    StageRun run;
    run.tool = tool;
    for (const auto& a : argv) run.script_line += (run.script_line.empty() ? "" : " ") + shell_quote(a);
    // Quiet, a stage's warnings are the driver's to act on (a candidate's
    // complex that needs its ownership charts, a relaxation left with folds),
    // not the user's: they go to a file of the work folder, and are passed on
    // only if the stage's failure stops the pipeline.
    if (options_.quiet) run.stderr_path = file("stage-" + std::to_string(number) + ".err");
    const ProcessResult result = run_process(argv, {}, run.stderr_path);
    std::error_code ec;
    if (!run.stderr_path.empty() && fs::file_size(run.stderr_path, ec) == 0 && !ec) {
      fs::remove(run.stderr_path, ec);
      run.stderr_path.clear();
    }
    run.record = {label, argv, result.wall_seconds, result.peak_memory_kb};
    run.status = result.exit_status;
    if (run.status != 0) {
      // The script keeps a failed command as a comment, so that it re-runs as it went.
      run.script_line = "# failed (status " + std::to_string(run.status) + "): " + run.script_line;
      log::info("stage '" + label + "' failed (" + tool + " exited with status " + std::to_string(run.status) + ")");
    }
    return run;
  }

  void record(const StageRun& run) {
    report_.stages.push_back(run.record);
    script_ += run.script_line + "\n";
  }

  void require_success(const StageRun& run) const {
    if (run.status != 0 && !run.stderr_path.empty()) log::relay(io::read_file(run.stderr_path));
    if (run.status != 0)
      throw StageFailed("stage '" + run.record.name + "' failed (" + run.tool + " exited with status " +
                            std::to_string(run.status) + ")" + where(),
                        run.status);
  }

  // Copies `from` to `to` atomically (- for stdout); the script gets the same cp (or cat).
  void copy(const std::string& from, const std::string& to) {
    io::write_file_atomically(to, io::read_file(from));
    script_ += (to == "-" ? "cat " + shell_quote(from) : "cp " + shell_quote(from) + " " + shell_quote(to)) + "\n";
  }

  // A comment line in the script, for what the driver does itself.
  void note(const std::string& text) { script_ += "# " + text + "\n"; }

  std::string file(const std::string& name) const { return folder_ + "/" + subfolder_ + name; }
  // Where file() puts later files: `name` inside the work folder ("" for the folder itself).
  void enter_subfolder(const std::string& name) {
    subfolder_ = name.empty() ? "" : name + "/";
    if (name.empty()) return;
    std::error_code ec;
    fs::create_directories(folder_ + "/" + name, ec);
    if (ec) throw IoError(folder_ + "/" + name + ": cannot create the folder: " + ec.message());
    script_ += "mkdir -p " + shell_quote(folder_ + "/" + name) + "\n";
  }
  // For error messages: where the work files are, if they are kept.
  std::string where() const { return options_.keep_folder.empty() ? "" : "; work files in " + folder_; }
  const std::string& script() const { return script_; }

 private:
  const QuadrangulateOptions& options_;
  QuadrangulateReport& report_;
  std::string folder_;
  std::string subfolder_;
  mutable std::atomic<int> started_{0};
  std::string script_ = "#!/bin/sh\n# The stages ssq-quadrangulate ran, in order; each can be re-run on its own.\nset -e\n";
};

// Flipped faces + inverted corners + degenerate quads of an ssq-quality report.
long defects_of(const io::Json& quality) {
  return quality["flipped_faces"].get<long>() + quality["jacobian"]["inverted_corners"].get<long>() +
         quality["sides"]["degenerate_quads"].get<long>();
}

// A candidate's quad mesh and how good it is.
struct Attempt {
  std::string complex, param, quads, quality_file;
  io::Json candidate, quality;
  std::size_t failed_checks = 0;  // 0: valid
  bool bijective = false;          // the relaxation reached a bijective parameterization with separate arcs
  long defects = 0;                // defects_of(quality)
  double hausdorff = 0;            // relative to the bounding-box diagonal
  double angle_sigma = 0;          // of the quads' corner angles, degrees (unfaired)
  bool on_target = false;          // quads within ±15 % of the target
  int grid_density = 0;            // N × N quads per patch ssq-remesh sampled
  // Closeness to the input in steps of a factor kRemotenessStep: 0 within
  // kFaithfulHausdorff, 1 within twice that, 2 within 4 times, ... Candidates
  // a step or more closer win; those alike in closeness are told apart by the
  // other criteria (spot: a bijective parameterization's quads at 1.54 %
  // have an angle σ of 6.3°, a folded one's at 1.46 % of 11.8°).
  int remoteness() const {
    return hausdorff <= kFaithfulHausdorff
               ? 0
               : 1 + static_cast<int>(std::floor(std::log(hausdorff / kFaithfulHausdorff) / std::log(kRemotenessStep)));
  }
  bool faithful() const { return remoteness() == 0; }
  // Farther than this, a protrusion is cut: that weighs more than the face target
  // (the bunny at 3,000 quads: 3,024 quads 23 % away, or 2,538 quads within 0.7 %).
  bool near() const { return hausdorff <= kAcceptableHausdorff; }
  // Grid lines not wound or sheared throughout (see kSettledAngleSigma): this
  // weighs more than closeness (a genus-8 surface: 0.48 % away at 25.3°, faired
  // to 17.5°, or 0.74 % at 16.3°, faired to 5.4°).
  bool settled() const { return angle_sigma <= kSettledAngleSigma; }
  // Good enough to stop trying the others. With a direction to follow
  // (--align), candidates come best aligned first and nearness is enough:
  // the user trades closeness within kAcceptableHausdorff for the direction.
  bool final(bool aligning) const {
    return failed_checks == 0 && (aligning ? near() : faithful()) && on_target && settled();
  }
  // Good enough not to try layouts of smaller patches.
  bool acceptable() const { return failed_checks == 0 && near() && on_target; }
  bool better_than(const Attempt& other) const {
    return std::make_tuple(failed_checks, !near(), !on_target, !settled(), remoteness(), !bijective, defects,
                           angle_sigma) < std::make_tuple(other.failed_checks, !other.near(), !other.on_target,
                                                          !other.settled(), other.remoteness(), !other.bijective,
                                                          other.defects, other.angle_sigma);
  }
  // Across layouts: one of smaller patches replaces the preferred one only for
  // what that lacks (validity, nearness, the target, a step of closeness,
  // fewer defects), not for a distance smaller within the step, which smaller
  // patches pay for in irregular nodes and angles.
  bool improves_on(const Attempt& other) const {
    return std::make_tuple(failed_checks, !near(), !on_target, !settled(), remoteness(), defects) <
           std::make_tuple(other.failed_checks, !other.near(), !other.on_target, !other.settled(), other.remoteness(),
                           other.defects);
  }
};

// Everything one candidate ran, to be recorded in order once its batch is done.
struct CandidateRun {
  std::vector<StageRun> stages;
  std::optional<Attempt> attempt;  // none: its relaxation failed (status 1) or a stage failed
  std::exception_ptr error;        // a stage failure or bad document, rethrown in order
};

struct CandidateContext {
  std::string surface;  // the mesh the stages work on (the input, or its bisection)
  std::string input;    // the user's mesh, which quality is measured against
  std::string eigs, extension;
  int target_faces = 0, threads = 0;
};

// Rebuilds ranking[r]'s complex as ssq-select built it (ranking[0] is the
// winner it wrote), relaxes it (best effort), remeshes and measures it; the
// files carry the number `tag`.
CandidateRun evaluate_candidate(const Runner& run, const CandidateContext& context, const io::Json& candidate,
                                std::size_t r, int tag) {
  CandidateRun out;
  auto step = [&](const std::string& label, const std::string& tool, const std::vector<std::string>& args) {
    out.stages.push_back(run.execute(label, tool, args));
    return out.stages.back();
  };
  try {
    const std::string& surface = context.surface;
    std::string complex_file = run.file("complex.json");
    if (r > 0) {
      const std::string vector = std::to_string(candidate["vector"].get<int>());
      complex_file = run.file("complex." + vector + ".json");
      run.require_success(step("complex of candidate " + std::to_string(r + 1) + " (vector " + vector + ")", "ssq-msc",
                               {surface, context.eigs, "--vector", vector, "-o", complex_file}));
      if (candidate["kind"].get<std::string>() == "dual") {
        const std::string primal = complex_file;
        complex_file = run.file("dual." + vector + ".json");
        run.require_success(step("its quasi-dual", "ssq-dual", {surface, primal, "-o", complex_file}));
      }
    }
    const std::string number = std::to_string(tag);
    Attempt attempt{complex_file, run.file("param." + number + ".json"), run.file("quads." + number + context.extension),
                    run.file("quality." + number + ".json"), candidate, {}};
    const StageRun relax = step("relax and parameterize (candidate " + std::to_string(r + 1) + ")", "ssq-relax",
                                {surface, complex_file, "--best-effort", "--max-refinements", "0", "-o", attempt.param});
    if (relax.status == 1) return out;  // numerical trouble with this complex: try the others
    run.require_success(relax);
    const io::Json relaxed = io::read_document(attempt.param, "param");
    attempt.grid_density =
        remesh::density_for_faces(context.target_faces, static_cast<int>(relaxed["complex"]["patches"].size()));
    attempt.bijective = relaxed["distortion"]["flipped_triangles"].get<long>() == 0 &&
                        relaxed["merged_edges"].get<long>() == 0 && relaxed["chart_defects"].get<long>() == 0;
    // Fitted (it changes the distance to the input the choice looks at) but
    // unfaired and on the surface: fairing keeps validity and that distance,
    // and the offset lowers it alike, so the choice is the same without them,
    // and only the chosen mesh is faired and offset.
    const StageRun remesh = step("remesh (candidate " + std::to_string(r + 1) + ")", "ssq-remesh",
                                 {surface, attempt.param, "--target-faces", std::to_string(context.target_faces), "--fair",
                                  "0", "--offset", "0", "--threads", std::to_string(context.threads), "-o", attempt.quads});
    // A parameterization that cannot be sampled (a patch relaxed away to no
    // triangle of its own, or with a slit to a node of valence 1): this candidate only.
    if (remesh.status == kExitDataError) return out;
    run.require_success(remesh);
    run.require_success(step("quality (candidate " + std::to_string(r + 1) + ")", "ssq-quality",
                             {context.input, attempt.quads, "--json", "-o", attempt.quality_file, "--threads",
                              std::to_string(context.threads)}));
    attempt.quality = io::read_document(attempt.quality_file, "quality");
    attempt.failed_checks = attempt.quality["failures"].size();
    attempt.hausdorff = attempt.quality["distance"]["hausdorff_relative"].get<double>();
    attempt.angle_sigma = attempt.quality["angles"]["sigma"].get<double>();
    attempt.on_target = std::abs(attempt.quality["quad"]["quads"].get<double>() - context.target_faces) <=
                        kTargetTolerance * context.target_faces;
    attempt.defects = defects_of(attempt.quality);
    out.attempt = attempt;
  } catch (...) {
    out.error = std::current_exception();
  }
  return out;
}

// The band table of one search (§3.2, Fig. 4) and how it was computed.
struct BandSearch {
  io::Json table;
  int pairs = 0;
  bool multiresolution = false;
};

// The `pairs` lowest eigenpairs of a `coarse_vertices` approximation of the
// input (of the input itself when it has fewer than twice as many vertices),
// their complexes' patch counts and the one nearest the target.
BandSearch band_search(Runner& run, const std::string& input, int n, int target_faces, int density, int coarse_vertices,
                       int pairs, int threads) {
  BandSearch band;
  band.multiresolution = n > 2 * coarse_vertices;
  band.pairs = std::min(pairs, (band.multiresolution ? coarse_vertices : n) - 1);
  std::string band_mesh = input, band_mass;
  if (band.multiresolution) {
    band_mesh = run.file("coarse.obj");
    band_mass = run.file("coarse.M.mtx");
    run.stage("simplify to " + std::to_string(coarse_vertices) + " vertices", "ssq-simplify",
              {input, "-n", std::to_string(coarse_vertices), "-o", band_mesh, "--mass", band_mass});
    run.stage("coarse Laplacian", "ssq-laplace", {band_mesh, "-o", run.file("coarse.L.mtx")});
  } else {
    band_mass = run.file("M.mtx");
    run.stage("Laplacian", "ssq-laplace", {input, "-o", run.file("coarse.L.mtx"), "--mass", band_mass});
  }
  run.stage(std::to_string(band.pairs) + " lowest eigenpairs", "ssq-eigs",
            {run.file("coarse.L.mtx"), "--mass", band_mass, "-k", std::to_string(band.pairs), "-o",
             run.file("coarse.eigs.json")});
  run.stage("band table (Fig. 4)", "ssq-band",
            {band_mesh, run.file("coarse.eigs.json"), "--fine-vertices", std::to_string(n), "--target-faces",
             std::to_string(target_faces), "--density", std::to_string(density), "--csv", run.file("band.csv"),
             "--threads", std::to_string(threads), "-o", run.file("band.json")});
  band.table = io::read_document(run.file("band.json"), "band");
  return band;
}

// One layout (§3.2, §5.4): the band for `density` d × d quads per patch, the
// pairs nearest it, the complexes ranked, and the best of their relaxed candidates.
struct Layout {
  std::optional<Attempt> best;  // none: no candidate could be relaxed and remeshed
  int target_patches = 0;
  std::size_t tried = 0;
  double eigenvalue = 0;          // the band's choice (mass-adjusted)
  bool repeats_previous = false;  // the band chose `previous_eigenvalue` again: nothing else was run
};

// A layout whose band choice is one of `earlier_eigenvalues` (the band search
// reaches no higher frequency, as on the dragon at 5 × 5 and 3 × 3) stops after the band search.
Layout search_layout(Runner& run, const QuadrangulateOptions& options, const std::string& surface,
                     int surface_vertices, const std::string& input, int target_faces, int density,
                     const std::vector<double>& earlier_eigenvalues) {
  // §3.2: the band on a coarse approximation (or on the mesh itself when it is small).
  BandSearch band = band_search(run, surface, surface_vertices, target_faces, density,
                                  options.coarse_vertices, options.band_pairs, options.threads);
  // The lowest 80 pairs may not reach the patch count a large target asks for
  // (a 35k-vertex bunny at d = 8 wants ~330 patches, pair 80 gives ~110): too
  // low a frequency leaves thin features such as ears without a node, and the
  // harmonic charts squeeze them away. Patches grow about linearly with the
  // index (Weyl), so one more search with proportionally more pairs, on an
  // approximation keeping the pairs-to-vertices ratio of the first one.
  const int reached = band.table["choice"]["patches"].get<int>();
  const int wanted = band.table["choice"]["target_patches"].get<int>();
  if (reached < kBandShortfall * wanted && band.pairs == options.band_pairs && band.pairs < options.max_band_pairs) {
    const int top = band.table["choice"]["index"].get<int>();
    const int pairs = std::min(options.max_band_pairs, static_cast<int>(std::ceil(1.2 * top * wanted / std::max(1, reached))) + 1);
    if (pairs > band.pairs) {
      const int coarse = std::max(options.coarse_vertices,
                                  static_cast<int>(std::lround(double(options.coarse_vertices) * pairs / options.band_pairs)));
      band = band_search(run, surface, surface_vertices, target_faces, density, coarse, pairs, options.threads);
    }
  }
  Layout layout;
  layout.target_patches = band.table["choice"]["target_patches"].get<int>();  // ssq-band derives it from the face target
  layout.eigenvalue = band.table["choice"]["mass_adjusted_eigenvalue"].get<double>();
  // Still short (the pair count is capped, or the patches grow more slowly
  // than the index at these frequencies): Weyl's law once more. The eigenvalue
  // grows about linearly with the index, as the patch count does, so the
  // choice's eigenvalue scaled by the shortfall is about where the wanted
  // patch count is, and the pairs nearest it on the full mesh are the
  // candidates (the dragon at 3 × 3 quads per patch wants 3,333 patches; pair
  // 500 of its approximation gives 664). Not beyond the spectrum of a mesh
  // the band covered whole.
  const int chosen_patches = band.table["choice"]["patches"].get<int>();
  const bool extrapolated = chosen_patches < kBandShortfall * layout.target_patches &&
                            (band.multiresolution || band.pairs < surface_vertices - 1 - options.fine_pairs);
  if (extrapolated) layout.eigenvalue *= double(layout.target_patches) / std::max(1, chosen_patches);
  if (std::find(earlier_eigenvalues.begin(), earlier_eigenvalues.end(), layout.eigenvalue) !=
      earlier_eigenvalues.end()) {
    layout.repeats_previous = true;
    return layout;
  }

  // Eq. 4: the pairs nearest the chosen eigenvalue on the full mesh.
  std::string eigs = run.file("coarse.eigs.json");
  std::vector<std::string> candidates;
  if (band.multiresolution || extrapolated) {
    eigs = run.file("eigs.json");
    run.stage("Laplacian", "ssq-laplace", {surface, "-o", run.file("L.mtx"), "--mass", run.file("M.mtx")});
    run.stage(std::to_string(options.fine_pairs) + " eigenpairs nearest the band", "ssq-eigs",
              {run.file("L.mtx"), "--mass", run.file("M.mtx"), "-k",
               std::to_string(std::min(options.fine_pairs, surface_vertices - 1)),
               "--sigma", to_text(layout.eigenvalue), "-o", eigs});
  } else {
    // The band was computed on this very mesh: the candidates are the rows around the choice.
    const int chosen = band.table["choice"]["index"].get<int>();
    const int first = std::max(1, std::min(chosen - options.fine_pairs / 2, band.pairs - options.fine_pairs));
    std::string list;
    for (int i = first; i < std::min(band.pairs, first + options.fine_pairs); ++i)
      list += (list.empty() ? "" : ",") + std::to_string(i);
    candidates = {"--vectors", list};
  }

  // §5.4: rank primal and quasi-dual complexes by distortion after one relaxation step.
  std::vector<std::string> select_args = {surface, eigs, "--target-patches", std::to_string(layout.target_patches),
                                          "--winner", run.file("complex.json"), "-o", run.file("select.json"),
                                          "--threads", std::to_string(options.threads)};
  select_args.insert(select_args.end(), candidates.begin(), candidates.end());
  const std::vector<std::string> align = align_arguments(options);
  select_args.insert(select_args.end(), align.begin(), align.end());
  run.stage("select the base complex", "ssq-select", select_args);
  const io::Json selection = io::read_document(run.file("select.json"), "select");

  // The winner's relaxation may still leave defects (merged paths, a fold):
  // each relaxed candidate of the ranking in turn, rebuilt as ssq-select built
  // it, is relaxed (best effort), remeshed into the work folder and measured;
  // the first valid quad mesh within 0.5 % (with --align, 2 %) Hausdorff distance of the input,
  // ±15 % of the face target and 25° of angle σ (before fairing) wins, else
  // the one failing fewest checks, within 2 % if any, on target if any,
  // within 25° of angle σ if any, closest by steps (Attempt::remoteness), from a bijective
  // parameterization if any, with the fewest flipped faces and inverted
  // corners, then the one of smallest angle σ (the earlier candidate on a
  // tie): within a step of closeness, angles tell quads apart
  // more than the distance does (spot: 1.45 % at 21.9°, or 1.71 % at 15.2°).
  // Candidates run a batch of --threads at a time; the choice is made in
  // ranking order, so it does not depend on the batch size.
  const io::Json& ranking = selection["ranking"];
  std::vector<std::size_t> relaxed;
  for (std::size_t r = 0; r < ranking.size() && relaxed.size() < kRelaxationAttempts; ++r)
    if (ranking[r]["relaxed"].get<bool>()) relaxed.push_back(r);
  const CandidateContext context{surface, input, eigs, quads_extension(options.output), target_faces,
                                 options.threads};
  const std::size_t batch = util::thread_count(options.threads);
  std::optional<Attempt>& best = layout.best;
  const bool aligning = !options.align.empty();
  for (std::size_t first = 0; first < relaxed.size() && !(best && best->final(aligning)); first += batch) {
    const std::size_t count = std::min(batch, relaxed.size() - first);
    std::vector<CandidateRun> runs(count);
    std::vector<std::thread> workers;
    for (std::size_t i = 0; i < count; ++i)
      workers.emplace_back([&, i] {
        const std::size_t r = relaxed[first + i];
        runs[i] = evaluate_candidate(run, context, ranking[r], r, static_cast<int>(first + i + 1));
      });
    for (auto& w : workers) w.join();
    for (const CandidateRun& c : runs) {
      for (const StageRun& stage : c.stages) run.record(stage);
      if (best && best->final(aligning)) continue;  // later ones of the batch ran, but the choice is made
      if (c.error) std::rethrow_exception(c.error);
      ++layout.tried;
      if (c.attempt && (!best || c.attempt->better_than(*best))) best = c.attempt;
    }
  }
  return layout;
}

// What a run of the stages leaves to deliver: the quads, their
// parameterization (none for an assembly: each part has its own) and what
// --require-valid says when they are not valid.
struct Result {
  std::string quads, param, refusal;
};

// ssq-quality's report on `quads` against the input, written to `name` in the current folder.
io::Json measure(Runner& run, const QuadrangulateOptions& options, const std::string& input, const std::string& quads,
                 const std::string& label, const std::string& name) {
  run.stage(label, "ssq-quality",
            {input, quads, "--json", "-o", run.file(name), "--threads", std::to_string(options.threads)});
  return io::read_document(run.file(name), "quality");
}

// The figures the closing line and pipeline.json give, from ssq-quality's report.
ResultFigures result_figures(const io::Json& quality) {
  ResultFigures f;
  f.quads = quality["quad"]["faces"].get<long>();
  f.vertices = quality["quad"]["vertices"].get<long>();
  f.extraordinary = quality["valence"]["extraordinary"].get<long>();
  f.angle_sigma = quality["angles"]["sigma"].get<double>();
  const io::Json& distance = quality["distance"];
  f.hausdorff = distance["hausdorff_relative"].get<double>();
  const io::Json& side = distance["input_to_quad"]["max"].get<double>() >= distance["quad_to_input"]["max"].get<double>()
                             ? distance["input_to_quad"]
                             : distance["quad_to_input"];
  f.farthest = side["farthest"].get<std::array<double, 3>>();
  return f;
}

// The result measured against the input (quality.json): its verdict is the report's.
io::Json measure_result(Runner& run, const QuadrangulateOptions& options, const std::string& input,
                        const std::string& quads, QuadrangulateReport& report) {
  io::Json quality = measure(run, options, input, quads, "quality of the result", "quality.json");
  report.valid = quality["valid"].get<bool>();
  report.failures = quality["failures"].get<std::vector<std::string>>();
  report.figures = result_figures(quality);
  return quality;
}

// The measured result copied to the output; with --require-valid an invalid
// one is refused, `refusal` followed by the first failed check.
void deliver(Runner& run, const QuadrangulateOptions& options, const Result& result,
             const QuadrangulateReport& report) {
  if (options.require_valid && !report.valid)
    throw StageFailed(result.refusal + report.failures.front() + "); nothing written" + run.where(), 1);
  run.copy(result.quads, options.output == "-" ? options.output : fs::absolute(options.output).string());
  if (!result.param.empty()) run.copy(result.param, run.file("param.json"));
}

// The options a nested ssq-quadrangulate (an assembly's part, a larger
// target) is given besides its input, output, target and work folder.
std::vector<std::string> forwarded_options(const QuadrangulateOptions& options) {
  const char* bisection = options.bisection == Bisection::Always  ? "always"
                          : options.bisection == Bisection::Never ? "never"
                                                                  : "auto";
  std::vector<std::string> forwarded = {
      "--density", std::to_string(options.preferred_density), "--smaller-layouts",
      std::to_string(options.smaller_layouts), "--bisect", bisection, "--coarse-vertices",
      std::to_string(options.coarse_vertices), "--max-band-pairs", std::to_string(options.max_band_pairs),
      "--candidates", std::to_string(options.fine_pairs), "--stretch-rounds",
      std::to_string(options.stretch_rounds), "--threads", std::to_string(options.threads)};
  const std::vector<std::string> align = align_arguments(options);
  forwarded.insert(forwarded.end(), align.begin(), align.end());
  return forwarded;
}

// With the default target, an invalid result is tried again at 2, 4, ...
// times the target (QuadrangulateOptions::larger_targets), each a nested
// ssq-quadrangulate in target.N/ of the work folder; the first valid one
// replaces it. A mesh about as coarse as its genus allows has too few quads
// for a valid layout at 0.6 quads per vertex: 3holes simplified to 359
// vertices (genus 3; 215 quads wanted, an inverted corner) is valid at 430,
// fertility at 449 vertices (genus 4) at 538. A user's own target is kept.
// Each further doubling is tried only if the one before left fewer defects than the
// result before it: where more quads do not help (a dumbbell's neck sampled
// in needles: 21 defects at the default target, 82 at twice it), a run at 4
// times the target would cost 3 times the rest.
// The nested run measured its quads against the same input: its quality.json
// becomes the result's, and its verdict the report's.
std::optional<Result> larger_target(Runner& run, const QuadrangulateOptions& options, const std::string& input,
                                    const Result& invalid, const io::Json& quality, QuadrangulateReport& report) {
  const std::string extension = quads_extension(options.output);
  const std::vector<std::string> forwarded = forwarded_options(options);
  long defects = defects_of(quality);
  int target = report.target_faces;
  for (int k = 0; k < options.larger_targets; ++k) {
    target *= 2;
    const std::string folder = run.file("target." + std::to_string(target));
    const Result raised{folder + "/quads" + extension, invalid.param.empty() ? "" : folder + "/param.json",
                        invalid.refusal};
    std::vector<std::string> args = {input, "-o", raised.quads, "--target-faces", std::to_string(target), "--keep",
                                     folder};
    args.insert(args.end(), forwarded.begin(), forwarded.end());
    log::info((k == 0 ? "the result is not valid (" + report.failures.front() + "): " : std::string()) + "trying " +
              std::to_string(target) + " quads");
    const StageRun nested = run.execute("the pipeline at " + std::to_string(target) + " quads", "ssq-quadrangulate", args);
    run.record(nested);
    if (nested.status != 0) break;  // its stages' failures are its own; the result so far stands
    const io::Json record = io::read_document(folder + "/pipeline.json", "pipeline");
    if (!record["valid"].get<bool>()) {
      const long nested_defects = defects_of(io::read_document(folder + "/quality.json", "quality"));
      log::info("at " + std::to_string(target) + " quads: " + std::to_string(nested_defects) + " defects, " +
                std::to_string(defects) + " before");
      if (nested_defects >= defects) break;
      defects = nested_defects;
      continue;
    }
    report.raised_from = report.target_faces;
    report.target_faces = target;
    report.target_patches = record["target_patches"].get<int>();
    report.density = record.value("density", 0);
    report.grid_density = record.value("grid_density", 0);
    report.stretched = record.value("stretched", false);
    report.choice = record["winner"];
    if (record.contains("components")) report.components = record["components"];
    report.valid = true;
    report.failures.clear();
    run.copy(folder + "/quality.json", run.file("quality.json"));
    report.figures = result_figures(io::read_document(run.file("quality.json"), "quality"));
    return raised;
  }
  log::info("no larger target gave a valid quad mesh: the result at " + std::to_string(report.target_faces) +
            " quads stands");
  return std::nullopt;
}

// The chosen complex relaxed again with stretch-minimizing charts (ssq-relax
// --stretch-rounds), remeshed, repaired, fitted and faired as the choice was.
// The choice is made on the paper's harmonic charts; these trade conformality
// for even sampling (a protrusion inside a patch gets quads as large as the
// rest rather than a few large ones): taken when the result is valid and on
// target, nearer the input than the harmonic one and its angle σ worse by at
// most kStretchAngleCost (bob: Hausdorff 0.70 -> 0.48 %, angle σ 3.4 -> 4.3°).
struct Stretched {
  std::string param, quads;
};
struct StretchTry {
  std::optional<Stretched> taken;
  bool measured = false;  // quality.harmonic.json and quality.stretched.json were written
};
StretchTry stretch_choice(Runner& run, const QuadrangulateOptions& options, const std::string& surface,
                          const std::string& input, const Attempt& choice, const std::string& quads, int target_faces) {
  const std::string extension = fs::path(quads).extension().string();
  const Stretched stretched{run.file("param.stretched.json"), run.file("quads.stretched" + extension)};
  const std::string threads = std::to_string(options.threads);
  const StageRun relax =
      run.execute("relax the choice with stretch-minimizing charts", "ssq-relax",
                  {surface, choice.complex, "--best-effort", "--max-refinements", "0", "--stretch-rounds",
                   std::to_string(options.stretch_rounds), "-o", stretched.param});
  run.record(relax);
  if (relax.status == 1) return {};
  run.require_success(relax);
  if (io::read_document(stretched.param, "param")["stretch"]["rounds"].get<int>() == 0) return {};
  const StageRun remesh = run.execute("remesh it", "ssq-remesh",
                                      {surface, stretched.param, "--target-faces", std::to_string(target_faces),
                                       "--threads", threads, "-o", stretched.quads});
  run.record(remesh);
  if (remesh.status == kExitDataError) return {};
  run.require_success(remesh);
  const io::Json harmonic =
      measure(run, options, input, quads, "quality of the choice (harmonic charts)", "quality.harmonic.json");
  const io::Json stretched_quality =
      measure(run, options, input, stretched.quads, "quality of the choice (stretch-minimizing charts)",
              "quality.stretched.json");
  auto hausdorff = [](const io::Json& q) { return q["distance"]["hausdorff_relative"].get<double>(); };
  auto sigma = [](const io::Json& q) { return q["angles"]["sigma"].get<double>(); };
  const bool on_target = std::abs(stretched_quality["quad"]["quads"].get<double>() - target_faces) <=
                         kTargetTolerance * target_faces;
  const bool taken = stretched_quality["failures"].empty() && on_target &&
                     hausdorff(stretched_quality) < hausdorff(harmonic) &&
                     sigma(stretched_quality) <= sigma(harmonic) + kStretchAngleCost;
  char line[240];
  std::snprintf(line, sizeof line,
                "stretch-minimizing charts: Hausdorff %.3f %% -> %.3f %%, angle sigma %.2f -> %.2f degrees%s: %s",
                100 * hausdorff(harmonic), 100 * hausdorff(stretched_quality), sigma(harmonic),
                sigma(stretched_quality), stretched_quality["failures"].empty() ? "" : ", not valid",
                taken ? "taken" : "harmonic charts kept");
  log::info(line);
  if (!taken) return {std::nullopt, true};
  return {stretched, true};
}

// The chosen candidate finished in the current folder: its quads (already
// repaired and fitted) faired, and its complex tried again with
// stretch-minimizing charts when it is farther than kCloseHausdorff.
struct Finished {
  std::string quads, param;
  bool stretched = false;
  std::string quality;  // ssq-quality's report on `quads`, when the stretch-minimizing try wrote one
};
Finished finish_choice(Runner& run, const QuadrangulateOptions& options, const std::string& surface,
                       const std::string& input, const Attempt& choice, int target_faces) {
  const std::string quads = run.file("quads" + quads_extension(options.output));
  run.stage("fair the choice", "ssq-fair",
            {surface, choice.quads, "--smooth", "0", "--fit", "0", "--threads", std::to_string(options.threads), "-o",
             quads});
  const StretchTry stretch = options.stretch_rounds > 0 && choice.hausdorff > kCloseHausdorff
                                 ? stretch_choice(run, options, surface, input, choice, quads, target_faces)
                                 : StretchTry{};
  if (stretch.taken) return {stretch.taken->quads, stretch.taken->param, true, run.file("quality.stretched.json")};
  return {quads, choice.param, false, stretch.measured ? run.file("quality.harmonic.json") : ""};
}

// The pipeline on one connected surface `mesh` (read from `input`).
Result quadrangulate_surface(Runner& run, const QuadrangulateOptions& options, const mesh::TriMesh& mesh,
                             const std::string& input, QuadrangulateReport& report) {
  const int n = mesh.num_vertices();
  // A CAD tessellation's slivers, cut where they are longer than two target
  // quads (mesh/split_long_edges.h); every later stage works on the same
  // surface in these triangles, and the result is measured against the input.
  std::string surface = input;
  int surface_vertices = n;
  const double long_edge = mesh::long_edge_length(mesh, std::max(report.target_faces, kLeastSamplingFaces));
  const bool bisect = options.bisection == Bisection::Always
                          ? mesh::longest_edge_length(mesh) > long_edge
                          : options.bisection == Bisection::Automatic && mesh::is_coarse_tessellation(mesh, long_edge);
  if (bisect) {
    surface = run.file("bisected.obj");
    run.stage("bisect edges longer than two target quads", "ssq-bisect",
              {input, "--max-edge", to_text(long_edge), "-o", surface});
    surface_vertices = io::load_mesh(surface).num_vertices();
  }
  // Layouts of smaller patches when no candidate of the preferred one is
  // valid, within 2 % of the input and on target: too few patches leave
  // protrusions such as a bunny's ears without a node, and their charts
  // squeeze them into a few quads (the bunny at 8,000 quads: Hausdorff 17.6 %).
  std::optional<Attempt> best;
  std::size_t tried = 0;
  const std::vector<int> densities = layout_densities(options.preferred_density, options.smaller_layouts);
  std::vector<int> searched;               // the densities whose candidates ran, in order
  std::vector<double> earlier_eigenvalues;  // their band choices
  int previous_target_patches = 0;
  const auto grid = [](int d) { return std::to_string(d) + "×" + std::to_string(d); };
  // One layout's candidates, in layout.<d>/ but for the first; the best so far
  // is replaced only for what it lacks (Attempt::improves_on).
  const auto search = [&](int density, bool first) {
    if (!first) run.enter_subfolder("layout." + std::to_string(density));
    Layout layout = search_layout(run, options, surface, surface_vertices, input, report.target_faces, density,
                                  earlier_eigenvalues);
    if (layout.repeats_previous) return layout;
    earlier_eigenvalues.push_back(layout.eigenvalue);
    searched.push_back(density);
    tried += layout.tried;
    if (layout.best && (!best || layout.best->improves_on(*best))) {
      best = layout.best;
      report.target_patches = layout.target_patches;
      report.density = density;
    } else if (first) {
      report.target_patches = layout.target_patches;
    }
    return layout;
  };
  for (std::size_t k = 0; k < densities.size() && !(best && best->acceptable()); ++k) {
    const std::string next = k + 1 < densities.size() ? ": trying " + grid(densities[k + 1]) : std::string();
    const Layout layout = search(densities[k], k == 0);
    if (layout.repeats_previous && layout.target_patches == previous_target_patches) {
      // A high-genus surface's patch target is raised as far as 5 × 5 quads
      // per patch allow (select::target_patches), so the 5 × 5 layout may ask
      // for what the 8 × 8 one did (the wheel simplified to 9,308 vertices:
      // 223 patches for both); a smaller one still asks for more.
      log::info("the " + grid(densities[k]) + " layout asks for the same " + std::to_string(layout.target_patches) +
                " patches as the one before" + next);
      continue;
    }
    if (layout.repeats_previous) {
      log::info("the band search reaches no higher frequency: no layout of smaller patches");
      break;
    }
    previous_target_patches = layout.target_patches;
    if (k + 1 < densities.size() && !(best && best->acceptable()))
      log::info("no candidate at " + grid(densities[k]) +
                " quads per patch is valid, within 2 % of the input and on target" + next);
  }
  // Valid and near but off target: its patch count fell between two grids'
  // (the bunny at 3,000 quads: 139 patches at 5 × 5 are 3,475 quads, at 4 × 4
  // 2,224), and a layout between its own and the next asks for other counts.
  // Its candidate valid and on target but farther than 2 % is finished
  // (faired, then stretch-minimizing charts tried) before it is judged: the
  // bunny's at 4 × 4, 4.1 % away on harmonic charts, is 1.4 % on stretched ones.
  std::optional<Attempt> between;
  int between_density = 0, between_patches = 0;
  if (best && best->failed_checks == 0 && best->near() && !best->on_target)
    for (const int density : in_between_densities(searched, report.density)) {
      log::info("the best candidate has " + std::to_string(best->quality["quad"]["quads"].get<long>()) +
                " quads, not within 15 % of " + std::to_string(report.target_faces) + ": trying " + grid(density));
      const Layout layout = search(density, false);
      if (best->acceptable()) break;
      if (layout.best && layout.best->failed_checks == 0 && layout.best->on_target) {
        between = layout.best;
        between_density = density;
        between_patches = layout.target_patches;
        break;
      }
    }
  if (!best)
    throw StageFailed("no candidate could be relaxed and remeshed (ssq-relax exited with status 1, or ssq-remesh with " +
                          std::to_string(kExitDataError) + ", on each of " + std::to_string(tried) + ")" + run.where(),
                      1);
  const std::string refusal =
      "none of the " + std::to_string(tried) + " candidates gave a valid quad mesh (the best: ";
  if (between) {
    const Finished finished = finish_choice(run, options, surface, input, *between, report.target_faces);
    // The stretch-minimizing try measured the finished quads already, unless it did not run.
    if (finished.quality.empty())
      measure(run, options, input, finished.quads, "quality of the in-between choice", "quality.finished.json");
    else
      run.copy(finished.quality, run.file("quality.finished.json"));
    const io::Json quality = io::read_document(run.file("quality.finished.json"), "quality");
    const bool taken = quality["failures"].empty() &&
                       quality["distance"]["hausdorff_relative"].get<double>() <= kAcceptableHausdorff;
    log::info(std::string("the ") + grid(between_density) + " layout's choice, finished: " +
              (taken ? "valid, on target and within 2 % of the input: taken"
                     : "not valid or farther than 2 % from the input: the best candidate kept"));
    if (taken) {
      report.choice = between->candidate;
      report.grid_density = between->grid_density;
      report.density = between_density;
      report.target_patches = between_patches;
      report.stretched = finished.stretched;
      run.enter_subfolder("");
      return {finished.quads, finished.param, refusal};
    }
  }
  run.enter_subfolder("");
  report.choice = best->candidate;
  report.grid_density = best->grid_density;
  const Finished finished = finish_choice(run, options, surface, input, *best, report.target_faces);
  report.stretched = finished.stretched;
  return {finished.quads, finished.param, refusal};
}

// An assembly: each connected component through its own ssq-quadrangulate
// (every stage needs one connected surface), with a share of the face target
// proportional to its area so that quads are alike in size across parts,
// then the parts' quads joined in component order and measured together.
Result quadrangulate_components(Runner& run, const QuadrangulateOptions& options, const mesh::TriMesh& mesh,
                                const std::string& input, QuadrangulateReport& report) {
  const std::vector<mesh::Component> components = mesh::split_components(mesh);
  double total_area = 0;
  for (const mesh::Component& c : components) total_area += c.area;
  const std::string extension = quads_extension(options.output);
  const std::vector<std::string> forwarded = forwarded_options(options);
  std::vector<mesh::PolygonSoup> parts;
  report.components = io::Json::array();
  double largest = -1;
  for (std::size_t i = 0; i < components.size(); ++i) {
    const std::string name = "component." + std::to_string(i + 1);
    const std::string part = run.file(name + ".obj"), quads = run.file(name + ".quads" + extension);
    io::write_mesh(part, components[i].soup);
    run.note(name + ".obj: connected component " + std::to_string(i + 1) + " of " + std::to_string(components.size()) +
             " of " + input + ", written by ssq-quadrangulate");
    const int target = std::max(kLeastComponentFaces, static_cast<int>(std::lround(report.target_faces *
                                                                                   components[i].area / total_area)));
    std::vector<std::string> args = {part, "-o", quads, "--target-faces", std::to_string(target), "--keep",
                                     run.file(name)};
    args.insert(args.end(), forwarded.begin(), forwarded.end());
    if (options.require_valid) args.push_back("--require-valid");
    run.stage("component " + std::to_string(i + 1) + " of " + std::to_string(components.size()) + " (" +
                  std::to_string(components[i].soup.V.rows()) + " vertices)",
              "ssq-quadrangulate", args);
    const io::Json record = io::read_document(run.file(name + "/pipeline.json"), "pipeline");
    report.target_patches += record["target_patches"].get<int>();
    report.components.push_back({{"mesh", part},
                                 {"vertices", components[i].soup.V.rows()},
                                 {"area", components[i].area},
                                 {"target_faces", target},
                                 {"work_folder", run.file(name)},
                                 {"winner", record["winner"]},
                                 {"valid", record["valid"]},
                                 {"failures", record["failures"]}});
    if (components[i].area > largest) largest = components[i].area, report.choice = record["winner"];
    parts.push_back(io::read_polygon_soup(quads));
  }
  const std::string quads = run.file("quads" + extension);
  io::write_mesh(quads, mesh::concatenate(parts));
  run.note("quads" + extension + ": the components' quads joined in order, written by ssq-quadrangulate");
  return {quads, "", "the joined components are not a valid quad mesh ("};
}

}  // namespace

std::vector<int> layout_densities(int preferred, int smaller_layouts) {
  std::vector<int> densities = {preferred};
  while (static_cast<int>(densities.size()) <= smaller_layouts && densities.back() > 2)
    densities.push_back(std::max(2, static_cast<int>(std::lround(kSmallerDensity * densities.back()))));
  return densities;
}

std::vector<int> in_between_densities(const std::vector<int>& searched, int chosen) {
  std::vector<int> sorted = searched;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  const auto at = std::find(sorted.begin(), sorted.end(), chosen);
  std::vector<int> between;
  if (at == sorted.end()) return between;
  // The geometric mean: patch counts go as 1 / d².
  const auto mean = [](int a, int b) { return static_cast<int>(std::lround(std::sqrt(double(a) * b))); };
  const auto add = [&](int d) {
    if (!std::binary_search(sorted.begin(), sorted.end(), d) &&
        std::find(between.begin(), between.end(), d) == between.end())
      between.push_back(d);
  };
  if (at != sorted.begin()) add(mean(*(at - 1), chosen));
  if (at + 1 != sorted.end()) add(mean(chosen, *(at + 1)));
  return between;
}

namespace {

// The quads keep the input's orientation (ssq-quality checks that they do),
// so an inside-out input is worth one line before the stages start.
void warn_if_inside_out(const mesh::TriMesh& mesh, const std::string& source) {
  const std::vector<int> inward = mesh::inside_out_components(mesh);
  if (inward.empty()) return;
  const std::string which = mesh.num_components() == 1 ? "the faces point"
                            : std::to_string(inward.size()) + " of the " + std::to_string(mesh.num_components()) +
                                  " components' faces point";
  log::warning(source + ": " + which +
               " inward (a negative enclosed volume); the quads keep that orientation (reverse the faces' vertex "
               "order for outward normals)");
}

}  // namespace

std::string describe(const ResultFigures& f) {
  char line[256];
  std::snprintf(line, sizeof line,
                "%ld quads, %ld extraordinary vertices, angle sigma %.2f degrees, Hausdorff %.3f %% of the diagonal",
                f.quads, f.extraordinary, f.angle_sigma, 100 * f.hausdorff);
  return line;
}

std::optional<std::string> distance_warning(const ResultFigures& f) {
  if (f.hausdorff <= kAcceptableHausdorff) return std::nullopt;
  char line[256];
  std::snprintf(line, sizeof line,
                "the quads are up to %.2f %% of the bounding-box diagonal from the input, at (%.6g, %.6g, %.6g): "
                "they do not follow a part there thinner than the quads or squeezed by the charts",
                100 * f.hausdorff, f.farthest[0], f.farthest[1], f.farthest[2]);
  return std::string(line);
}

std::optional<std::string> target_warning(const QuadrangulateReport& report) {
  const long quads = report.figures.quads, target = report.target_faces;
  if (target <= 0 || std::abs(quads - target) <= kTargetTolerance * target) return std::nullopt;
  const bool fewer = quads < target;
  char line[320];
  int length = std::snprintf(line, sizeof line, "%ld quads, %.0f %% %s than the %ld asked for", quads,
                             100.0 * std::abs(quads - target) / target, fewer ? "fewer" : "more", target);
  const int n = report.grid_density, other = fewer ? n + 1 : n - 1;
  if (n > 0 && other > 0 && quads % (n * n) == 0) {
    const long patches = quads / (n * n);
    length += std::snprintf(line + length, sizeof line - length,
                            ": the chosen complex's %ld patches give %ld quads at %dx%d each, %ld at %dx%d", patches,
                            quads, n, n, patches * other * other, other, other);
  }
  std::snprintf(line + length, sizeof line - length,
                "; validity and closeness to the input come before the target (see ssq-quadrangulate(1))");
  return std::string(line);
}

int default_target_faces(int input_vertices) {
  return std::max(kLeastSamplingFaces, static_cast<int>(std::lround(0.6 * input_vertices)));
}

QuadrangulateReport quadrangulate(const QuadrangulateOptions& options) {
  QuadrangulateReport report;
  // Refuse now what would fail only when the result is written, minutes later.
  const std::string extension = quads_extension(options.output);
  if (extension != ".obj" && extension != ".ply")
    throw UsageError(options.output + ": the output must be an .obj or .ply file, or - for stdout (OBJ)");
  // Refuse a bad input before creating anything.
  mesh::PreparePolicy policy;  // an assembly is remeshed part by part
  policy.allow_components = true;
  const mesh::PolygonSoup soup = io::read_polygon_soup(options.input);
  const mesh::TriMesh mesh = mesh::prepare_mesh(soup, io::display_name(options.input), policy);
  warn_if_inside_out(mesh, options.input);
  // What preparing changed (zero-area triangles removed, polygons split,
  // unused vertices dropped) every stage would change again, warning each time.
  const mesh::PolygonSoup prepared = io::to_soup(mesh);
  const bool edited = prepared.V != soup.V || prepared.faces != soup.faces;
  std::string input = fs::absolute(options.input).string();
  report.target_faces = options.target_faces ? *options.target_faces
                        : options.target_vertices ? *options.target_vertices  // V ≈ F on a closed quad mesh
                                                  : default_target_faces(mesh.num_vertices());
  if (report.target_faces < 1) throw UsageError("the target size must be positive");

  std::string folder = options.keep_folder;
  if (folder.empty()) {
    std::string pattern = (fs::temp_directory_path() / "ssq-quadrangulate.XXXXXX").string();
    if (!mkdtemp(&pattern[0])) throw IoError("cannot create a temporary work folder: " + std::string(std::strerror(errno)));
    folder = pattern;
  } else {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throw IoError(folder + ": cannot create the work folder: " + ec.message());
    folder = fs::absolute(folder).string();
  }
  report.work_folder = folder;
  struct Cleanup {
    std::string folder;
    bool keep;
    ~Cleanup() {
      if (!keep) {
        std::error_code ec;
        fs::remove_all(folder, ec);
      }
    }
  } cleanup{folder, !options.keep_folder.empty()};
  // Once the work folder exists: the output may be written into it (as a nested run's is).
  io::require_writable_folder(options.output);

  Runner run(options, report, folder);
  if (options.input == "-" || edited) {
    // Every stage reads the input from a file: stdin's mesh, or the input as
    // prepared, is kept in the work folder, and the result is measured against it.
    input = run.file("input.obj");
    io::write_mesh(input, prepared);
    run.note(options.input == "-"
                 ? "input.obj: the mesh read from stdin, written by ssq-quadrangulate"
                 : "input.obj: " + options.input + " as prepared (see its warnings), written by ssq-quadrangulate");
  }
  Result result = mesh.num_components() > 1 ? quadrangulate_components(run, options, mesh, input, report)
                                            : quadrangulate_surface(run, options, mesh, input, report);
  const io::Json quality = measure_result(run, options, input, result.quads, report);
  if (!report.valid && !options.target_faces && !options.target_vertices)
    if (std::optional<Result> raised = larger_target(run, options, input, result, quality, report))
      result = std::move(*raised);
  deliver(run, options, result, report);
  io::write_file_atomically(run.file("commands.sh"), run.script());
  chmod(run.file("commands.sh").c_str(), 0755);
  io::write_document(run.file("pipeline.json"), to_json(report));
  return report;
}

io::Json to_json(const QuadrangulateReport& report) {
  io::Json stages = io::Json::array();
  for (const auto& s : report.stages)
    stages.push_back(
        {{"name", s.name}, {"command", s.command}, {"wall_seconds", s.wall_seconds}, {"peak_memory_kb", s.peak_memory_kb}});
  io::Json document = io::document_header("pipeline", 1, "ssq-quadrangulate", io::Json::object());
  document["target_faces"] = report.target_faces;
  if (report.raised_from) document["target_raised_from"] = *report.raised_from;
  document["target_patches"] = report.target_patches;
  if (report.density) document["density"] = report.density;
  if (report.grid_density) document["grid_density"] = report.grid_density;
  document["winner"] = report.choice;
  if (report.components.is_null()) document["stretched"] = report.stretched;
  document["stages"] = stages;
  document["work_folder"] = report.work_folder;
  document["valid"] = report.valid;
  document["failures"] = report.failures;
  const ResultFigures& f = report.figures;
  document["result"] = {{"quads", f.quads},
                        {"vertices", f.vertices},
                        {"extraordinary_vertices", f.extraordinary},
                        {"angle_sigma", f.angle_sigma},
                        {"hausdorff_relative", f.hausdorff},
                        {"farthest", f.farthest}};
  if (!report.components.is_null()) document["components"] = report.components;
  return document;
}

}  // namespace ssq::pipeline
