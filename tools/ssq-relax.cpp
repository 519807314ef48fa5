// ssq-relax: mesh + complex → relaxed complex with a globally smooth parameterization (§5.1–5.2).
#include "cli.h"
#include "ssq/complex/complex.h"
#include "ssq/io/file.h"
#include "ssq/io/json_document.h"
#include "ssq/io/mesh_io.h"
#include "ssq/param/param_document.h"
#include "ssq/param/relax.h"
#include "ssq/util/errors.h"
#include "ssq/util/log.h"

int main(int argc, char** argv) {
  using namespace ssq;
  std::string mesh_path, complex_path, output = "-";
  param::RelaxOptions options;
  bool best_effort = false, no_relocation = false;

  auto app = cli::make_app("ssq-relax", "Relaxed complex and globally smooth parameterization (§5.1-5.2)");
  app->add_option("mesh", mesh_path, "Closed triangle mesh (OBJ, OFF, PLY, STL); - for stdin")->required();
  app->add_option("complex", complex_path, "Complex from ssq-msc or ssq-dual (ssq-complex JSON)")->required();
  cli::output(app->add_option("-o,--output", output, "Parameterization (ssq-param JSON); - for stdout"))->capture_default_str();
  app->add_option("--max-iterations", options.max_iterations, "Relaxation iterations at most")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app->add_option("--max-refinements", options.max_refinements,
                  "Refinements by anti-cancellation (§5.2.3) at most when merged arcs or flipped triangles remain; 0: none")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  app->add_option("--stretch-rounds", options.stretch_rounds,
                  "Rounds of stretch-minimizing reweighting of the relaxed charts (Yoshizawa et al. 2004), each kept "
                  "while the L2 stretch falls; 0: harmonic charts only")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  app->add_flag("--no-relocation", no_relocation, "Only solve and swap: do not move nodes (§5.2.2)");
  app->add_flag("--best-effort", best_effort,
                "Exit 0 even when the iteration limit is reached or flipped triangles or merged arcs remain");

  return cli::run(*app, argc, argv, [&] {
    if (mesh_path == "-" && complex_path == "-") throw UsageError("only one input can be standard input");
    options.relocate = !no_relocation;
    const mesh::TriMesh mesh = io::load_mesh(mesh_path);
    const complex::Complex complex = complex::read_complex(complex_path, mesh);
    log::info(std::to_string(complex.nodes.size()) + " nodes, " + std::to_string(complex.arcs.size()) + " arcs, " +
              std::to_string(complex.patches.size()) + " patches (" + complex::to_string(complex.kind) + ")");
    const param::RelaxResult result = param::relax(mesh, complex, options);
    log::info("distortion " + std::to_string(result.distortion.mean) + ", " +
              std::to_string(result.distortion.flipped) + " flipped triangles, " +
              std::to_string(result.merged_edges) + " merged arc edges after " +
              std::to_string(result.iterations.size()) + " iterations, " + std::to_string(result.refinements) +
              " refinements" +
              (result.converged ? "" : " (iteration limit reached)"));
    // Refuse before writing: a Makefile must not find a parameterization next to a failed status.
    if (!best_effort && (!result.converged || result.distortion.flipped > 0 || result.merged_edges > 0 || result.chart_defects > 0))
      throw NumericalError("relaxation did not reach a bijective parameterization with separate arcs (" +
                           std::to_string(result.distortion.flipped) + " flipped triangles, " +
                           std::to_string(result.merged_edges) + " merged arc edges, " +
                           std::to_string(result.chart_defects) + " chart defects" +
                           (result.converged ? "" : ", iteration limit reached") +
                           "); nothing written; --best-effort writes it anyway");
    const io::Json header = io::document_header("param", 1, "ssq-relax",
                                                {{"max_iterations", options.max_iterations},
                                                 {"relocation", options.relocate},
                                                 {"max_refinements", options.max_refinements},
                                                 {"stretch_rounds", options.stretch_rounds}});
    const io::Json source = {{"mesh", io::display_name(mesh_path)}, {"complex", io::display_name(complex_path)}};
    io::write_document(output, param::to_json(mesh, result, header, source));
  });
}
