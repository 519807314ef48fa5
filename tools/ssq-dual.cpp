// ssq-dual: mesh + primal complex → quasi-dual complex (§4.3).
#include <chrono>
#include <iostream>

#include "cli.h"
#include "ssq/complex/complex.h"
#include "ssq/complex/inspect.h"
#include "ssq/complex/quasi_dual.h"
#include "ssq/io/file.h"
#include "ssq/io/mesh_io.h"
#include "ssq/util/errors.h"
#include "ssq/util/log.h"

int main(int argc, char** argv) {
  using namespace ssq;
  std::string mesh_path, complex_path, output = "-", export_path;
  bool stats = false;

  auto app = cli::make_app("ssq-dual", "Quasi-dual complex of a Morse-Smale complex (§4.3)");
  app->add_option("mesh", mesh_path, "The mesh the complex was made on; - for stdin")->required();
  app->add_option("complex", complex_path, "Primal complex from ssq-msc; - for stdin")->required();
  cli::output(app->add_option("-o,--output", output, "Quasi-dual complex (ssq-complex JSON); - for stdout"))->capture_default_str();
  app->add_flag("--stats", stats, "Print counts, valence histogram and threshold on stderr");
  cli::output(app->add_option("--export", export_path, "Also write the arcs as OBJ polylines (.obj) or the mesh coloured by patch (.ply)"));

  return cli::run(*app, argc, argv, [&] {
    if (mesh_path == "-" && complex_path == "-") throw UsageError("only one input can be stdin");
    const mesh::TriMesh mesh = io::load_mesh(mesh_path);
    const complex::Complex primal = complex::read_complex(complex_path, mesh);
    if (primal.kind != complex::ComplexKind::Primal)
      throw InputError(io::display_name(complex_path) + ": is a dual complex; ssq-dual needs a primal one");
    const auto start = std::chrono::steady_clock::now();
    complex::Complex dual = complex::quasi_dual_complex(mesh, primal);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    log::info("quasi-dual: " + std::to_string(dual.nodes.size()) + " nodes, " + std::to_string(dual.patches.size()) +
              " patches in " + std::to_string(seconds) + " s");
    dual.source["primal_complex"] = io::display_name(complex_path);
    const io::Json document = complex::to_json(
        dual, io::document_header("complex", 1, "ssq-dual", {{"mesh", io::display_name(mesh_path)},
                                                             {"complex", io::display_name(complex_path)}}));
    io::validate_document(document, io::display_name(output, true), "complex");
    if (!export_path.empty()) complex::export_complex(export_path, mesh, dual);
    io::write_document(output, document);
    if (stats) std::cerr << complex::format_stats(dual);
  });
}
