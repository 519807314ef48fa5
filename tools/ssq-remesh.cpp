// ssq-remesh: mesh + parameterization → quadrilateral mesh, N×N quads per patch (§5.3).
#include <cstdio>
#include <optional>

#include "cli.h"
#include "finishing_options.h"
#include "ssq/io/file.h"
#include "ssq/io/mesh_io.h"
#include "ssq/param/param_document.h"
#include "ssq/remesh/remesh.h"
#include "ssq/remesh/smooth_on_surface.h"
#include "ssq/util/errors.h"
#include "ssq/util/log.h"

int main(int argc, char** argv) {
  using namespace ssq;
  std::string mesh_path, param_path, output = "-", format = "auto";
  std::optional<int> density;
  std::optional<long> target_faces;
  bool patch_ids = false, ascii = false;
  remesh::FinishingOptions finishing;

  auto app = cli::make_app("ssq-remesh", "Quadrilateral mesh from a parameterization: N x N quads per patch (§5.3)");
  app->add_option("mesh", mesh_path, "The triangle mesh the parameterization was made on; - for stdin")->required();
  app->add_option("param", param_path, "Parameterization from ssq-relax (ssq-param JSON)")->required();
  cli::output(app->add_option("-o,--output", output, "Quad mesh (OBJ, or PLY by extension or --format); - for stdout"))
      ->capture_default_str();
  auto* d = app->add_option("-d,--density", density, "Quads per patch side (N)")->check(CLI::Range(1, 4096));
  app->add_option("--target-faces", target_faces, "Derive N = round(sqrt(F / patches)) from a face count")
      ->check(CLI::Range(1L, 1000000000L))
      ->excludes(d);
  app->add_option("--format", format, "Output format: auto (from the extension), obj, ply")
      ->check(CLI::IsMember({"auto", "obj", "ply"}))
      ->capture_default_str();
  app->add_flag("--ascii", ascii, "Write PLY as ASCII");
  cli::add_finishing_options(*app, finishing);
  app->add_flag("--patch-ids", patch_ids, "Write each quad's patch (PLY face property label, OBJ groups patch_<id>)");

  return cli::run(*app, argc, argv, [&] {
    if (!density && !target_faces) throw UsageError("give the density -d N or --target-faces F");
    if (mesh_path == "-" && param_path == "-") throw UsageError("only one input can be standard input");
    const mesh::TriMesh mesh = io::load_mesh(mesh_path);
    const param::ParamDocument param = param::read_param(param_path, mesh);
    const int num_patches = static_cast<int>(param.complex.patches.size());
    const int N = density ? *density : remesh::density_for_faces(*target_faces, num_patches);
    remesh::RemeshInput input;
    input.complex = &param.complex;
    input.charts = &param.charts;
    input.sides = param.sides;
    input.side_forward = param.side_forward;
    remesh::RemeshResult result = remesh::remesh(mesh, input, N);
    log::info(std::to_string(num_patches) + " patches × " + std::to_string(N) + "×" + std::to_string(N) + " = " +
              std::to_string(result.quads.faces.size()) + " quads, " + std::to_string(result.quads.V.rows()) +
              " vertices" +
              (result.uncovered_samples ? ", " + std::to_string(result.uncovered_samples) +
                                              " samples outside every chart triangle (snapped)"
                                        : ""));
    remesh::finish_on_surface(mesh, result.quads, finishing);
    io::MeshAttributes attributes;
    if (patch_ids) attributes.face_label = result.face_patch;
    io::write_mesh(output, result.quads, attributes, io::parse_mesh_format(format), ascii);
  });
}
