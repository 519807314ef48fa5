// ssq-laplace: mesh → cotangent stiffness matrix (and lumped mass), §3.1–3.2.
#include <map>

#include "cli.h"
#include "ssq/io/file.h"
#include "ssq/io/matrix_market.h"
#include "ssq/io/mesh_io.h"
#include "ssq/io/value_list.h"
#include "ssq/laplacian/feature_shift.h"
#include "ssq/laplacian/mass.h"
#include "ssq/laplacian/stiffness.h"
#include "ssq/mesh/fingerprint.h"
#include "ssq/util/errors.h"
#include "ssq/util/log.h"

int main(int argc, char** argv) {
  using namespace ssq;
  std::string mesh_path = "-", output = "-", mass_output, format = "auto", weights = "cotan", mass_kind,
              feature_file;
  double feature_angle = -1, feature_shift = 1.0;
  bool allow_boundary = false;
  // What ssq-eigs and every other reader of the Laplacian accept.
  long long max_vertices = io::kMaxMatrixDimension;

  auto app = cli::make_app("ssq-laplace", "Cotangent Laplacian (stiffness) and lumped mass of a triangle mesh");
  app->add_option("mesh", mesh_path, "Input mesh (OBJ, OFF, PLY, STL); - for stdin")->capture_default_str();
  cli::output(app->add_option("-o,--output", output, "Stiffness matrix, Matrix Market; - for stdout"))->capture_default_str();
  cli::output(app->add_option("--mass", mass_output, "Also write the lumped mass matrix to this file"));
  app->add_option("--format", format, "Input format: auto, obj, off, ply, stl")->capture_default_str();
  app->add_option("--weights", weights,
                  "Edge weights: cotan (Eq. 2), intrinsic (Eq. 2 on the intrinsic Delaunay triangulation: never "
                  "negative) or graph (combinatorial, pairs with degree mass)")
      ->check(CLI::IsMember({"cotan", "intrinsic", "graph"}))
      ->capture_default_str();
  app->add_option("--mass-type", mass_kind, "Lumped mass: voronoi (mixed Voronoi), barycentric or degree "
                                            "[default: voronoi for cotan, degree for graph]")
      ->check(CLI::IsMember({"voronoi", "barycentric", "degree"}));
  app->add_option("--feature-vertices", feature_file, "Feature vertices to shift (0-based indices, one per line)");
  app->add_option("--feature-angle", feature_angle,
                  "Detect feature vertices on edges whose dihedral angle exceeds this (degrees)");
  app->add_option("--feature-shift", feature_shift, "σ added to the diagonal at feature vertices (§3.2)")
      ->capture_default_str();
  app->add_flag("--allow-boundary", allow_boundary, "Accept meshes with boundary (natural Neumann condition)");
  app->add_option("--max-vertices", max_vertices,
                  "Refuse meshes with more vertices than this (at most the largest matrix a Matrix Market reader here accepts)")
      ->check(CLI::Range(1LL, io::kMaxMatrixDimension))
      ->capture_default_str();

  return cli::run(*app, argc, argv, [&] {
    mesh::PreparePolicy policy;
    policy.allow_boundary = allow_boundary;
    policy.max_vertices = max_vertices;
    const mesh::TriMesh mesh = io::load_mesh(mesh_path, policy, io::parse_mesh_format(format));
    const bool graph = weights == "graph";
    if (mass_kind.empty()) mass_kind = graph ? "degree" : "voronoi";

    const auto weight_kind = graph                    ? laplacian::Weights::Graph
                             : weights == "intrinsic" ? laplacian::Weights::IntrinsicDelaunay
                                                      : laplacian::Weights::Cotan;
    laplacian::SparseMatrix L = laplacian::stiffness_matrix(mesh, weight_kind);
    std::vector<int> features;
    if (!feature_file.empty()) features = io::read_index_file(feature_file, mesh.num_vertices());
    if (feature_angle >= 0) {
      auto detected = laplacian::feature_vertices_by_dihedral(mesh, feature_angle);
      features.insert(features.end(), detected.begin(), detected.end());
      std::sort(features.begin(), features.end());
      features.erase(std::unique(features.begin(), features.end()), features.end());
    }
    if (!features.empty()) laplacian::apply_feature_shift(L, features, feature_shift);

    std::map<std::string, std::string> metadata = {
        {"fingerprint", mesh::fingerprint(mesh)},
        {"vertices", std::to_string(mesh.num_vertices())},
        {"source", io::display_name(mesh_path)},
        {"mass_type", mass_kind},
    };
    auto stiffness_metadata = metadata;
    stiffness_metadata["kind"] = "stiffness";
    stiffness_metadata["weights"] = weights;
    stiffness_metadata["feature_vertices"] = std::to_string(features.size());
    stiffness_metadata["feature_shift"] = features.empty() ? "0" : std::to_string(feature_shift);
    log::info(std::to_string(mesh.num_vertices()) + " vertices, " + std::to_string(mesh.num_faces()) + " faces, χ = " +
              std::to_string(mesh.euler_characteristic()) +
              (features.empty() ? "" : ", " + std::to_string(features.size()) + " feature vertices shifted"));

    // Compute everything first, then write, so that a bad input leaves no file.
    const std::string stiffness_text = io::format_matrix_market(L, stiffness_metadata);
    std::string mass_text;
    if (!mass_output.empty()) {
      const auto kind = mass_kind == "degree"        ? laplacian::MassKind::Degree
                        : mass_kind == "barycentric" ? laplacian::MassKind::Barycentric
                                                     : laplacian::MassKind::VoronoiMixed;
      metadata["kind"] = "mass";
      mass_text = io::format_matrix_market(laplacian::mass_matrix(mesh, kind), metadata);
    }
    if (!mass_output.empty() && mass_output == output) throw UsageError("--mass and -o name the same file");
    if (!mass_output.empty()) io::write_file_atomically(mass_output, mass_text);
    io::write_file_atomically(output, stiffness_text);
  });
}
