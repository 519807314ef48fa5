// ssq-band: critical-point counts of each eigenfunction's complex on a coarse
// mesh (Fig. 4), and the eigenvalue whose complex best meets a target (§3.2).
#include <cmath>
#include <optional>

#include "cli.h"
#include "ssq/io/file.h"
#include "ssq/io/mesh_io.h"
#include "ssq/select/band.h"
#include "ssq/util/errors.h"
#include "ssq/util/log.h"
#include "ssq/util/parallel.h"

int main(int argc, char** argv) {
  using namespace ssq;
  std::string mesh_path, eigs_path, output = "-", csv_output;
  std::optional<int> fine_vertices, target_patches, target_faces;
  int density = 8, threads = 0;
  bool dual = false;

  auto app = cli::make_app("ssq-band", "Critical-point counts of the low eigenfunctions (Fig. 4) and the band choice");
  app->add_option("mesh", mesh_path, "Mesh the eigenvectors belong to (usually the coarse one)")->required();
  app->add_option("eigs", eigs_path, "Eigen file of that mesh (ssq-eigs)")->required();
  cli::output(app->add_option("-o,--output", output, "Band table, ssq-band JSON; - for stdout"))->capture_default_str();
  cli::output(app->add_option("--csv", csv_output, "Also write the table as CSV (index,eigenvalue,...,critical_points,...)"));
  app->add_option("--fine-vertices", fine_vertices,
                  "Vertex count of the full mesh when MESH is an approximation of it [default: MESH's]")
      ->check(CLI::PositiveNumber);
  auto* patches = app->add_option("--target-patches", target_patches,
                                  "Choose the eigenvector whose complex has about this many patches")
                      ->check(CLI::PositiveNumber);
  app->add_option("--target-faces", target_faces,
                  "Or: wanted quads of the final mesh, patches = faces / density², more on a surface of genus > 1 (see ssq-band(1)) [default: 0.6 × fine vertices]")
      ->check(CLI::PositiveNumber)
      ->excludes(patches);
  app->add_option("--density", density, "Preferred d × d quads per patch for --target-faces")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--threads", threads, "Threads building the complexes (0: all cores); the table does not depend on it")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  app->add_flag("--dual", dual, "Count quasi-dual patches (#saddle) instead of primal ones (2·#saddle) for the choice");

  return cli::run(*app, argc, argv, [&] {
    const mesh::TriMesh mesh = io::load_mesh(mesh_path);
    const spectral::EigenFile eigs = spectral::read_eigen_file(eigs_path);
    const int fine = fine_vertices ? *fine_vertices : mesh.num_vertices();
    if (fine < mesh.num_vertices())
      throw UsageError("--fine-vertices " + std::to_string(fine) + " is smaller than the mesh's " +
                       std::to_string(mesh.num_vertices()) + " vertices");
    const double vertex_fraction = double(mesh.num_vertices()) / fine;
    const int faces = target_faces ? *target_faces : std::max(1, static_cast<int>(std::lround(0.6 * fine)));
    const int target = target_patches ? *target_patches
                                      : select::target_patches(faces, density, mesh.euler_characteristic(), dual);
    log::Progress progress("band");
    const select::BandTable table = select::band_table(mesh, eigs, io::display_name(eigs_path), vertex_fraction, 1, {},
                                                         util::thread_count(threads));
    progress.done(std::to_string(table.rows.size()) + " complexes");
    io::Json document = io::document_header(
        "band", 1, "ssq-band",
        {{"fine_vertices", fine}, {"target_patches", target}, {"target_faces", target_patches ? io::Json() : io::Json(faces)},
         {"density", density}, {"dual", dual}});
    document.update(select::to_json(table));
    document["mesh_fingerprint"] = eigs.mesh_fingerprint;
    document["eigs_file"] = io::display_name(eigs_path);
    const select::BandRow& row = select::choose_band(table, target, dual);
    document["choice"] = {{"index", row.index},
                          {"eigenvalue", row.eigenvalue},
                          {"mass_adjusted_eigenvalue", row.mass_adjusted_eigenvalue},
                          {"kind", dual ? "dual" : "primal"},
                          {"patches", dual ? row.dual_patches : row.primal_patches},
                          {"target_patches", target}};
    log::info("chosen: eigenvector " + std::to_string(row.index) + ", λ = " + std::to_string(row.eigenvalue) + ", " +
              std::to_string(dual ? row.dual_patches : row.primal_patches) + " patches (target " +
              std::to_string(target) + ")");
    io::validate_document(document, "ssq-band output", "band");
    if (!csv_output.empty()) io::write_file_atomically(csv_output, select::to_csv(table));
    io::write_document(output, document);
  });
}
