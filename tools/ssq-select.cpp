// ssq-select: rank the primal and quasi-dual complexes of candidate
// eigenvectors by parametric distortion after one relaxation step (§5.4).
#include <optional>

#include "cli.h"
#include "ssq/complex/complex.h"
#include "ssq/io/file.h"
#include "ssq/io/mesh_io.h"
#include "ssq/io/value_list.h"
#include "ssq/select/select_complex.h"
#include "ssq/util/log.h"

int main(int argc, char** argv) {
  using namespace ssq;
  std::string mesh_path, eigs_path, output = "-", winner_path, align_field;
  std::vector<int> vectors;
  std::vector<double> align;
  std::optional<int> target_patches;
  select::SelectOptions options;

  auto app = cli::make_app("ssq-select", "Rank candidate base complexes by parametric distortion (§5.4)");
  app->add_option("mesh", mesh_path, "Input mesh")->required();
  app->add_option("eigs", eigs_path, "Eigen file of the mesh (the candidates)")->required();
  cli::output(app->add_option("-o,--output", output, "Ranking, ssq-select JSON; - for stdout"))->capture_default_str();
  cli::output(app->add_option("--winner", winner_path, "Write the best complex (ssq-complex JSON) here"));
  app->add_option("--vectors", vectors, "Candidate eigenvectors (positions in the eigen file); default all")
      ->delimiter(',');
  app->add_option("--target-patches", target_patches,
                  "Relax only the --max-candidates complexes whose patch count is closest to this")
      ->check(CLI::PositiveNumber);
  app->add_option("--max-candidates", options.max_candidates, "Complexes relaxed when --target-patches is given")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  auto* align_option =
      cli::add_direction(*app, "--align", align, "Prefer eigenfunctions whose gradient follows this direction X,Y,Z (Fig. 13)");
  app->add_option("--align-field", align_field,
                  "Prefer eigenfunctions whose gradient follows these directions: a file of X Y Z per vertex (sign "
                  "ignored; 0 0 0: no preference)")
      ->excludes(align_option);
  app->add_option("--threads", options.threads, "Candidates evaluated in parallel (0: all cores)")->capture_default_str();

  return cli::run(*app, argc, argv, [&] {
    const mesh::TriMesh mesh = io::load_mesh(mesh_path);
    const spectral::EigenFile eigs = spectral::read_eigen_file(eigs_path);
    options.vectors = vectors;
    options.target_patches = target_patches;
    if (!align.empty()) options.align = Eigen::RowVector3d(align[0], align[1], align[2]);
    if (!align_field.empty()) options.align = io::read_vector_file(align_field, mesh.num_vertices());
    log::Progress progress("select");
    const select::Selection selection = select::select_complex(mesh, eigs, io::display_name(eigs_path), options);
    const select::Candidate& best = selection.ranking.front();
    progress.done("best: eigenvector " + std::to_string(best.vector) + " " + complex::to_string(best.kind) + ", " +
                  std::to_string(best.patches) + " patches, distortion " + std::to_string(best.distortion));
    io::Json parameters = {{"vectors", vectors},
                           {"target_patches", target_patches ? io::Json(*target_patches) : io::Json()},
                           {"max_candidates", options.max_candidates},
                           {"align", align},
                           {"align_field", align_field.empty() ? io::Json() : io::Json(io::display_name(align_field))}};
    io::Json document = io::document_header("select", 1, "ssq-select", parameters);
    document["mesh_fingerprint"] = eigs.mesh_fingerprint;
    document["eigs_file"] = io::display_name(eigs_path);
    io::Json ranking = io::Json::array();
    for (const auto& c : selection.ranking) ranking.push_back(select::to_json(c));
    document["ranking"] = ranking;
    document["winner"] = select::to_json(best);
    io::validate_document(document, "ssq-select output", "select");
    if (!winner_path.empty())
      complex::write_complex(winner_path, selection.winner, io::document_header("complex", 1, "ssq-select", parameters));
    io::write_document(output, document);
  });
}
