// ssq-simplify: quadric-error edge collapse to a target vertex count (§3.2).
#include "cli.h"
#include "ssq/io/file.h"
#include "ssq/io/matrix_market.h"
#include "ssq/io/mesh_io.h"
#include "ssq/laplacian/mass.h"
#include "ssq/mesh/fingerprint.h"
#include "ssq/simplify/qslim.h"
#include "ssq/util/log.h"

int main(int argc, char** argv) {
  using namespace ssq;
  std::string mesh_path = "-", output = "-", mass_output, format = "auto";
  simplify::SimplifyOptions options;

  auto app = cli::make_app("ssq-simplify", "Quadric-error edge collapse to a target vertex count, topology kept");
  app->add_option("mesh", mesh_path, "Input mesh; - for stdin")->capture_default_str();
  app->add_option("-n,--vertices", options.target_vertices, "Target vertex count")->capture_default_str()
      ->check(CLI::Range(4, 1 << 30));
  cli::output(app->add_option("-o,--output", output, "Coarse mesh (.obj or .ply); - for stdout (OBJ)"))->capture_default_str();
  cli::output(app->add_option("--mass", mass_output,
                  "Also write the coarse lumped mass: each coarse vertex carries the Voronoi mass of the fine "
                  "vertices merged into it"));
  app->add_option("--max-normal-change", options.max_normal_change_degrees,
                  "Refuse collapses that turn a face normal by more than this (degrees)")
      ->capture_default_str();
  app->add_option("--format", format, "Input format: auto, obj, off, ply, stl")->capture_default_str();

  return cli::run(*app, argc, argv, [&] {
    const mesh::TriMesh fine = io::load_mesh(mesh_path, {}, io::parse_mesh_format(format));
    log::Progress progress("simplify");
    const simplify::SimplifyResult result = simplify::simplify_qslim(fine, options);
    const auto& coarse = result.mesh;
    progress.done(std::to_string(fine.num_vertices()) + " → " + std::to_string(coarse.num_vertices()) + " vertices");
    if (!result.reached_target)
      log::warning("stopped at " + std::to_string(coarse.num_vertices()) +
                   " vertices: no further collapse keeps the topology and the face orientations");
    log::info(std::to_string(coarse.num_vertices()) + " vertices, " + std::to_string(coarse.num_faces()) +
              " faces, genus " + std::to_string(coarse.genus()) + " (input genus " + std::to_string(fine.genus()) + ")");
    std::string mass_text;
    if (!mass_output.empty()) {
      const Eigen::VectorXd fine_mass = laplacian::mass_matrix(fine).diagonal();
      const auto coarse_mass = simplify::transfer_mass(
          std::vector<double>(fine_mass.data(), fine_mass.data() + fine_mass.size()), result.fine_to_coarse,
          coarse.num_vertices());
      Eigen::SparseMatrix<double> M(coarse.num_vertices(), coarse.num_vertices());
      for (int v = 0; v < coarse.num_vertices(); ++v) M.insert(v, v) = coarse_mass[v];
      mass_text = io::format_matrix_market(
          M, {{"kind", "mass"},
              {"fingerprint", mesh::fingerprint(coarse)},
              {"vertices", std::to_string(coarse.num_vertices())},
              {"mass_type", "transferred"},
              {"vertex_fraction", std::to_string(double(coarse.num_vertices()) / fine.num_vertices())},
              {"fine_vertices", std::to_string(fine.num_vertices())},
              {"fine_fingerprint", mesh::fingerprint(fine)}});
    }
    if (!mass_output.empty()) io::write_file_atomically(mass_output, mass_text);
    io::write_mesh(output, io::to_soup(coarse));
  });
}
