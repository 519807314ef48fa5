// ssq-quadrangulate: the whole pipeline, each stage as its own executable.
#include <cstdio>
#include <map>
#include <optional>
#include <string>

#include "cli.h"
#include "ssq/pipeline/process.h"
#include "ssq/pipeline/quadrangulate.h"
#include "ssq/util/log.h"

int main(int argc, char** argv) {
  using namespace ssq;
  pipeline::QuadrangulateOptions options;
  std::optional<int> target_faces, target_vertices;

  auto app = cli::make_app("ssq-quadrangulate", "Triangle mesh to pure-quad mesh: every stage of ssq in order");
  app->add_option("input", options.input, "Input triangle mesh (closed, manifold; several parts are remeshed one by one); - for stdin")->required();
  app->add_option("-o,--output", options.output, "Output quad mesh (.obj or .ply); - for stdout (OBJ)")->required();
  auto* faces = app->add_option("--target-faces", target_faces, "Wanted number of quads [default: 0.6 × input vertices]")
                    ->check(CLI::PositiveNumber);
  app->add_option("--target-vertices", target_vertices, "Wanted number of output vertices (≈ faces on a closed mesh)")
      ->check(CLI::PositiveNumber)
      ->excludes(faces);
  app->add_option("--keep", options.keep_folder, "Keep every intermediate file (and commands.sh) in this folder");
  app->add_option("--density", options.preferred_density,
                  "Preferred d × d quads per patch: the face target divided by d² gives the patch count")
      ->check(CLI::Range(2, 64))
      ->capture_default_str();
  app->add_option("--smaller-layouts", options.smaller_layouts,
                  "Layouts of smaller patches (d × 0.62 each) tried when no candidate is valid, within 2 % Hausdorff "
                  "distance and on target, then one between two when the best misses only the target (0: never)")
      ->check(CLI::Range(0, 4))
      ->capture_default_str();
  app->add_option("--larger-targets", options.larger_targets,
                  "With the default target only: when the result is not valid, run again at 2, 4, ... times the "
                  "target, this many times at most, and take the first valid result (0: never)")
      ->check(CLI::Range(0, 4))
      ->capture_default_str();
  const std::map<std::string, pipeline::Bisection> bisections = {{"auto", pipeline::Bisection::Automatic},
                                                                 {"always", pipeline::Bisection::Always},
                                                                 {"never", pipeline::Bisection::Never}};
  std::string bisection = "auto";
  app->add_option("--bisect", bisection,
                  "Split the input's edges longer than two target quads first (ssq-bisect): auto (when such "
                  "triangles cover a quarter of the surface, as on CAD tessellations), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->capture_default_str();
  app->add_flag("--require-valid", options.require_valid,
               "Exit 1 and write nothing unless some candidate gives a valid quad mesh (see ssq-quality)");
  app->add_option("--coarse-vertices", options.coarse_vertices, "Size of the band-search approximation (§3.2)")
      ->check(CLI::Range(50, 100000))
      ->capture_default_str();
  app->add_option("--max-band-pairs", options.max_band_pairs,
                  "Most eigenpairs of the approximation a band search computes; a patch count beyond their reach "
                  "is sought at the eigenvalue Weyl's law predicts")
      ->check(CLI::Range(2, 5000))
      ->capture_default_str();
  app->add_option("--stretch-rounds", options.stretch_rounds,
                  "Rounds of stretch-minimizing reweighting (ssq-relax) for a second try of the chosen complex, "
                  "taken when valid, nearer the input and its angle sigma at most 1 degree worse; 0: harmonic "
                  "charts only, as in the paper")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cli::add_direction(*app, "--align", options.align,
                     "Prefer eigenfunctions whose gradient follows this direction X,Y,Z (ssq-select --align, Fig. 13)");
  app->add_option("--candidates", options.fine_pairs, "Eigenpairs near the chosen band to consider (§5.4)")
      ->check(CLI::Range(1, 200))
      ->capture_default_str();

  app->add_option("--threads", options.threads, "Threads for ssq-band, ssq-select, ssq-remesh and ssq-quality, and candidates relaxed at once (0: all cores); the result does not depend on it")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();

  return cli::run(*app, argc, argv, [&] {
    options.target_faces = target_faces;
    options.target_vertices = target_vertices;
    options.bisection = bisections.at(bisection);
    options.quiet = log::quiet();
    options.tools_folder = pipeline::executable_folder();
    log::Progress progress("quadrangulate");
    const pipeline::QuadrangulateReport report = pipeline::quadrangulate(options);
    double total = 0;
    for (const auto& s : report.stages) total += s.wall_seconds;
    if (!report.valid) {
      std::string reasons;
      for (const auto& failure : report.failures) reasons += (reasons.empty() ? "" : "; ") + failure;
      log::warning(options.output + ": the quad mesh is not valid (" + reasons + "); see ssq-quality(1)");
    }
    if (const std::optional<std::string> off = pipeline::target_warning(report))
      log::warning(options.output + ": " + *off);
    if (const std::optional<std::string> far = pipeline::distance_warning(report.figures))
      log::warning(options.output + ": " + *far);
    char time[64];
    std::snprintf(time, sizeof time, "%zu stages, %.1f s of stage time", report.stages.size(), total);
    progress.done(options.output + " written (" + (report.valid ? "valid" : "not valid") + "): " +
                  pipeline::describe(report.figures) + "; " + time +
                  (options.keep_folder.empty() ? "" : "; work files in " + report.work_folder));
  });
}
