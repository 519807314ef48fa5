// ssq-quality: a remeshed quad mesh against its input triangle mesh — the
// figures of Table 2 of the paper (§6) plus validity checks and distances.
#include "cli.h"
#include "ssq/io/file.h"
#include "ssq/io/json_document.h"
#include "ssq/io/mesh_io.h"
#include "ssq/quality/polygon_topology.h"
#include "ssq/quality/quad_quality.h"
#include "ssq/quality/quality_report.h"
#include "ssq/util/errors.h"

int main(int argc, char** argv) {
  using namespace ssq;
  std::string input_path, quad_path, output = "-";
  bool json = false, require_valid = false;
  quality::QualityOptions options;

  auto app = cli::make_app("ssq-quality", "Quality of a quad remesh against its input: Table 2 of the paper, "
                                          "topology checks, Hausdorff and RMS distance");
  app->add_option("input", input_path, "Original triangle mesh (OBJ, OFF, PLY, STL); - for stdin")->required();
  app->add_option("quad", quad_path, "Remeshed quad (or mixed polygon) mesh; - for stdin")->required();
  cli::output(app->add_option("-o,--output", output, "Report; - for stdout"))->capture_default_str();
  app->add_flag("--json", json, "Write the ssq-quality JSON document instead of the text report");
  app->add_flag("--require-valid", require_valid,
                "Exit 1 (and write no report) unless the quad mesh is all quads, watertight, manifold, "
                "oriented, topology-preserving and flip-free");
  app->add_option("--samples", options.samples,
                  "Area-uniform face samples per surface for the distances (0: max(200000, 4 x triangles), "
                  "at most 4000000)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app->add_option("--threads", options.threads, "Threads for closest-point queries (0: all cores, at most 8)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();

  return cli::run(*app, argc, argv, [&] {
    if (input_path == "-" && quad_path == "-") throw UsageError("INPUT and QUAD cannot both be standard input");
    mesh::PreparePolicy policy;  // the original may be open or in pieces; the report compares against it
    policy.allow_boundary = true;
    policy.allow_components = true;
    const mesh::TriMesh input = io::load_mesh(input_path, policy);
    const mesh::PolygonSoup quad = io::read_polygon_soup(quad_path);
    quality::check_polygon_soup(quad, io::display_name(quad_path));

    const quality::QualityReport report = quality::measure_quality(input, quad, options);
    if (require_valid && !report.valid()) {
      std::string why;
      for (const auto& failure : report.failures()) why += (why.empty() ? "" : "; ") + failure;
      throw quality::InvalidQuadMeshError(io::display_name(quad_path) + ": not a valid quad remesh of " +
                                          io::display_name(input_path) + ": " + why);
    }
    const io::Json parameters = {{"samples", options.samples}, {"require_valid", require_valid}};
    if (json)
      io::write_document(output, quality::report_document(report, io::display_name(input_path),
                                                          io::display_name(quad_path), parameters));
    else
      io::write_file_atomically(output, quality::format_report_text(report, io::display_name(input_path),
                                                                    io::display_name(quad_path)));
  });
}
