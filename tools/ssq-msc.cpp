// ssq-msc: mesh + eigenvector (or any per-vertex scalar) → Morse–Smale complex (§4.1–4.2).
#include <chrono>
#include <iostream>
#include <optional>

#include "cli.h"
#include "ssq/complex/complex.h"
#include "ssq/complex/inspect.h"
#include "ssq/io/file.h"
#include "ssq/io/mesh_io.h"
#include "ssq/io/value_list.h"
#include "ssq/mesh/fingerprint.h"
#include "ssq/morse/morse_smale.h"
#include "ssq/spectral/eigen_file.h"
#include "ssq/util/errors.h"
#include "ssq/util/log.h"

int main(int argc, char** argv) {
  using namespace ssq;
  std::string mesh_path, eigs_path, scalar_path, output = "-", export_path;
  std::optional<int> vector;
  std::optional<double> persistence;
  bool stats = false, keep_low_valence = false;
  int split_valence = morse::MorseSmaleOptions{}.split_valence;

  auto app = cli::make_app("ssq-msc", "Morse-Smale complex of an eigenvector or scalar field (primal base complex, §4)");
  app->add_option("mesh", mesh_path, "Closed triangle mesh (OBJ, OFF, PLY, STL); - for stdin")->required();
  app->add_option("eigs", eigs_path, "Eigen file from ssq-eigs (with --vector); - for stdin");
  app->add_option("--vector", vector, "Column of the eigen file to use, counted from 0");
  app->add_option("--scalar", scalar_path, "Use this per-vertex scalar file instead (one value per line)");
  cli::output(app->add_option("-o,--output", output, "Complex (ssq-complex JSON); - for stdout"))->capture_default_str();
  app->add_option("--persistence", persistence,
                  "Fixed noise threshold as a fraction of the range (0.002 = 0.2%) instead of the automatic choice")
      ->check(CLI::NonNegativeNumber);
  app->add_flag("--keep-low-valence", keep_low_valence, "Leave extrema of valence <= 2 as they are (no cancellation or anti-cancellation)");
  app->add_option("--split-valence", split_valence,
                  "Split extrema of at least this valence (>= 6) in two by anti-cancellation; 0: never")
      ->capture_default_str();
  app->add_flag("--stats", stats, "Print counts, valence histogram and threshold on stderr");
  cli::output(app->add_option("--export", export_path, "Also write the arcs as OBJ polylines (.obj) or the mesh coloured by patch (.ply)"));

  return cli::run(*app, argc, argv, [&] {
    if (scalar_path.empty() == eigs_path.empty())
      throw UsageError("give either an eigen file with --vector or --scalar FILE");
    if (!eigs_path.empty() && !vector) throw UsageError("--vector I is required with an eigen file");
    if (scalar_path.empty() && vector && *vector < 0) throw UsageError("--vector must be >= 0");
    if (mesh_path == "-" && (eigs_path == "-" || scalar_path == "-")) throw UsageError("only one input can be stdin");
    const mesh::TriMesh mesh = io::load_mesh(mesh_path);
    const std::string fingerprint = mesh::fingerprint(mesh);

    std::vector<double> f;
    io::Json source;
    if (!scalar_path.empty()) {
      f = io::read_scalar_file(scalar_path, mesh.num_vertices());
      source = {{"scalar_file", io::display_name(scalar_path)}};
    } else {
      const spectral::EigenFile eigs = spectral::read_eigen_file(eigs_path);
      const Eigen::VectorXd e = spectral::eigenvector(eigs, *vector, fingerprint, io::display_name(eigs_path));
      f.assign(e.data(), e.data() + e.size());
      source = {{"eigs_file", io::display_name(eigs_path)}, {"vector", *vector}, {"eigenvalue", eigs.eigenvalues(*vector)}};
    }
    morse::MorseSmaleOptions options;
    options.persistence = persistence;
    options.fix_low_valence = !keep_low_valence;
    options.split_valence = split_valence;
    const auto start = std::chrono::steady_clock::now();
    complex::Complex c = morse::morse_smale_complex(mesh, f, options);
    c.source = source;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    log::info("complex: " + std::to_string(c.nodes.size()) + " nodes, " + std::to_string(c.patches.size()) +
              " patches in " + std::to_string(seconds) + " s");

    io::Json parameters = {{"mesh", io::display_name(mesh_path)}, {"persistence", persistence ? io::Json(*persistence) : io::Json()},
                           {"keep_low_valence", keep_low_valence}, {"split_valence", split_valence}};
    if (vector) parameters["vector"] = *vector;
    const io::Json document = complex::to_json(c, io::document_header("complex", 1, "ssq-msc", parameters));
    io::validate_document(document, io::display_name(output, true), "complex");
    if (!export_path.empty()) complex::export_complex(export_path, mesh, c);
    io::write_document(output, document);
    if (stats) std::cerr << complex::format_stats(c);
  });
}
