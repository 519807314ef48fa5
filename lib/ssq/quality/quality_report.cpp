#include "ssq/quality/quality_report.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace ssq::quality {
namespace {

io::Json number_or_null(double x) { return std::isfinite(x) ? io::Json(x) : io::Json(nullptr); }

double relative(double x, double diagonal) { return diagonal > 0 ? x / diagonal : std::nan(""); }

io::Json one_sided(const OneSidedDistance& d, double diagonal) {
  return {{"vertex_samples", d.vertex_samples},
          {"face_samples", d.face_samples},
          {"max", d.max},
          {"mean", d.mean},
          {"rms", d.rms},
          {"farthest", {d.farthest.x(), d.farthest.y(), d.farthest.z()}},
          {"max_relative", number_or_null(relative(d.max, diagonal))},
          {"rms_relative", number_or_null(relative(d.rms, diagonal))}};
}

std::string printf_string(const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return buffer;
}

std::string yes_no(bool b) { return b ? "yes" : "NO"; }

}  // namespace

io::Json report_document(const QualityReport& r, const std::string& input_source, const std::string& quad_source,
                         const io::Json& parameters) {
  const double diagonal = r.input.bbox_diagonal;
  const bool has_corners = r.angle_corners > 0;
  io::Json doc = io::document_header("quality", 1, "ssq-quality", parameters);
  doc["input"] = {{"source", input_source},
                  {"fingerprint", r.input.fingerprint},
                  {"vertices", r.input.vertices},
                  {"faces", r.input.faces},
                  {"edges", r.input.edges},
                  {"boundary_edges", r.input.boundary_edges},
                  {"boundary_loops", r.input.boundary_loops},
                  {"components", r.input.components},
                  {"euler_characteristic", r.input.euler_characteristic},
                  {"genus", r.input.genus},
                  {"bbox_diagonal", diagonal},
                  {"area", r.input.area}};
  const PolygonTopology& t = r.quad;
  doc["quad"] = {{"source", quad_source},
                 {"fingerprint", r.quad_fingerprint},
                 {"vertices", t.vertices},
                 {"unreferenced_vertices", t.unreferenced_vertices},
                 {"faces", t.faces},
                 {"quads", t.quads},
                 {"triangles", t.triangles},
                 {"other_polygons", t.other_polygons},
                 {"edges", t.edges},
                 {"area", r.quad_area}};
  doc["valence"] = {{"extraordinary", r.extraordinary_vertices},
                    {"boundary_vertices", r.boundary_vertices},
                    {"max", r.max_valence},
                    {"histogram", r.valence_histogram}};
  doc["angles"] = {{"corners", r.angle_corners},
                   {"mean", has_corners ? io::Json(r.angle_mean) : io::Json(nullptr)},
                   {"sigma", has_corners ? io::Json(r.angle_sigma) : io::Json(nullptr)},
                   {"min", has_corners ? io::Json(r.angle_min) : io::Json(nullptr)},
                   {"max", has_corners ? io::Json(r.angle_max) : io::Json(nullptr)},
                   {"histogram_bin_width", 5},
                   {"histogram", r.angle_histogram}};
  doc["edge_lengths"] = {{"count", t.edges},
                         {"mean", r.edge_mean},
                         {"sigma", r.edge_sigma},
                         {"min", r.edge_min},
                         {"max", r.edge_max},
                         {"mean_relative", number_or_null(relative(r.edge_mean, diagonal))},
                         {"sigma_relative", number_or_null(relative(r.edge_sigma, diagonal))}};
  doc["jacobian"] = {{"corners", r.angle_corners},
                     {"min", has_corners ? io::Json(r.jacobian_min) : io::Json(nullptr)},
                     {"mean", has_corners ? io::Json(r.jacobian_mean) : io::Json(nullptr)},
                     {"inverted_corners", r.inverted_corners}};
  doc["sides"] = {{"min_ratio", has_corners ? io::Json(r.side_ratio_min) : io::Json(nullptr)},
                  {"degenerate_ratio", kDegenerateSideRatio},
                  {"degenerate_quads", r.degenerate_quads}};
  doc["flipped_faces"] = r.flipped_faces;
  doc["defective_faces"] = r.defective_faces;
  doc["topology"] = {{"boundary_edges", t.boundary_edges},
                     {"boundary_loops", t.boundary_loops},
                     {"nonmanifold_edges", t.nonmanifold_edges},
                     {"nonmanifold_vertices", t.nonmanifold_vertices},
                     {"inconsistent_edges", t.inconsistent_edges},
                     {"components", t.components},
                     {"euler_characteristic", t.euler_characteristic},
                     {"genus", t.genus ? io::Json(*t.genus) : io::Json(nullptr)}};
  doc["distance"] = {{"hausdorff", r.hausdorff},
                     {"hausdorff_relative", number_or_null(relative(r.hausdorff, diagonal))},
                     {"rms", r.rms},
                     {"rms_relative", number_or_null(relative(r.rms, diagonal))},
                     {"quad_to_input", one_sided(r.quad_to_input, diagonal)},
                     {"input_to_quad", one_sided(r.input_to_quad, diagonal)}};
  doc["efficiency"] = {{"l2", number_or_null(r.l2_efficiency)},
                       {"l2_error", number_or_null(relative(r.rms, diagonal))},
                       {"l21", number_or_null(r.l21_efficiency)},
                       {"l21_error", r.normal_error},
                       {"vertices", t.vertices}};
  doc["checks"] = {{"all_quads", r.checks.all_quads},
                   {"watertight", r.checks.watertight},
                   {"manifold", r.checks.manifold},
                   {"oriented", r.checks.oriented},
                   {"topology_preserved", r.checks.topology_preserved},
                   {"flip_free", r.checks.flip_free},
                   {"non_degenerate", r.checks.non_degenerate}};
  doc["failures"] = r.failures();
  doc["valid"] = r.valid();
  return doc;
}

std::string format_report_text(const QualityReport& r, const std::string& input_source,
                               const std::string& quad_source) {
  const PolygonTopology& t = r.quad;
  const double diagonal = r.input.bbox_diagonal;
  std::string out;
  out += "quad mesh    " + quad_source + "  " + r.quad_fingerprint + "\n";
  out += "input mesh   " + input_source + "  " + r.input.fingerprint + "\n";
  out += printf_string("input        %d vertices, %d triangles, chi %d, genus %d, %d components, %d boundary loops, bbox diagonal %.6g\n",
                       r.input.vertices, r.input.faces, r.input.euler_characteristic, r.input.genus,
                       r.input.components, r.input.boundary_loops, diagonal);
  out += printf_string("faces        %d: %d quads, %d triangles, %d other polygons\n", t.faces, t.quads, t.triangles,
                       t.other_polygons);
  out += printf_string("vertices     %d (%d extraordinary, %d on the boundary, %d unreferenced), max valence %d\n",
                       t.vertices, r.extraordinary_vertices, r.boundary_vertices, t.unreferenced_vertices,
                       r.max_valence);
  out += "valence     ";
  for (std::size_t k = 0; k < r.valence_histogram.size(); ++k)
    if (r.valence_histogram[k] > 0) out += printf_string(" %zu:%ld", k, r.valence_histogram[k]);
  out += "\n";
  if (r.angle_corners > 0) {
    out += printf_string("angles       mean %.2f deg, sigma %.2f deg, min %.2f, max %.2f (%ld quad corners)\n",
                         r.angle_mean, r.angle_sigma, r.angle_min, r.angle_max, r.angle_corners);
    out += printf_string("jacobian     scaled min %.4f, mean %.4f, %ld corners <= 0\n", r.jacobian_min,
                         r.jacobian_mean, r.inverted_corners);
    out += printf_string("sides        shortest/longest side of a quad: min %.4f, %ld quads below %g (degenerate)\n",
                         r.side_ratio_min, r.degenerate_quads, kDegenerateSideRatio);
  } else {
    out += "angles       no quad corners\n";
  }
  out += printf_string("edges        %ld, mean %.6g, sigma %.6g (relative to bbox diagonal %.6g, %.6g), min %.6g, max %.6g\n",
                       t.edges, r.edge_mean, r.edge_sigma, relative(r.edge_mean, diagonal),
                       relative(r.edge_sigma, diagonal), r.edge_min, r.edge_max);
  out += printf_string("topology     %ld boundary edges in %d loops, %ld non-manifold edges, %d non-manifold vertices, "
                       "%ld inconsistently oriented edges\n",
                       t.boundary_edges, t.boundary_loops, t.nonmanifold_edges, t.nonmanifold_vertices,
                       t.inconsistent_edges);
  out += printf_string("             chi %ld (input %d), %d components (input %d), genus %s (input %d)\n",
                       t.euler_characteristic, r.input.euler_characteristic, t.components, r.input.components,
                       t.genus ? std::to_string(*t.genus).c_str() : "undefined", r.input.genus);
  out += printf_string("flips        %ld flipped faces, %ld inverted corners\n", r.flipped_faces, r.inverted_corners);
  if (!r.defective_faces.empty()) {
    // The first few; --json lists them all.
    constexpr std::size_t kListed = 10;
    std::string list;
    for (std::size_t i = 0; i < std::min(kListed, r.defective_faces.size()); ++i)
      list += (i ? " " : "") + std::to_string(r.defective_faces[i]);
    if (r.defective_faces.size() > kListed) list += " ...";
    out += printf_string("             in %zu faces (0-based): %s\n", r.defective_faces.size(), list.c_str());
  }
  out += printf_string("distance     Hausdorff %.6g (%.6g of diagonal), RMS %.6g (%.6g of diagonal)\n", r.hausdorff,
                       relative(r.hausdorff, diagonal), r.rms, relative(r.rms, diagonal));
  out += printf_string("             quad->input max %.6g rms %.6g, input->quad max %.6g rms %.6g (%ld + %ld samples)\n",
                       r.quad_to_input.max, r.quad_to_input.rms, r.input_to_quad.max, r.input_to_quad.rms,
                       r.quad_to_input.face_samples, r.input_to_quad.face_samples);
  out += printf_string("             furthest: quad point (%.6g, %.6g, %.6g), input point (%.6g, %.6g, %.6g)\n",
                       r.quad_to_input.farthest.x(), r.quad_to_input.farthest.y(), r.quad_to_input.farthest.z(),
                       r.input_to_quad.farthest.x(), r.input_to_quad.farthest.y(), r.input_to_quad.farthest.z());
  auto efficiency_text = [](double e) { return std::isfinite(e) ? printf_string("%.4f", e) : std::string("undefined"); };
  out += "efficiency   L2 " + efficiency_text(r.l2_efficiency) + " (E = " +
         printf_string("%.6g", relative(r.rms, diagonal)) + "), L2,1 " + efficiency_text(r.l21_efficiency) +
         " (E = " + printf_string("%.6g", r.normal_error) + "), m = " + std::to_string(t.vertices) + "\n";
  out += "checks       all quads " + yes_no(r.checks.all_quads) + ", watertight " + yes_no(r.checks.watertight) +
         ", manifold " + yes_no(r.checks.manifold) + ", oriented " + yes_no(r.checks.oriented) +
         ", topology preserved " + yes_no(r.checks.topology_preserved) + ", flip-free " + yes_no(r.checks.flip_free) +
         ", non-degenerate " + yes_no(r.checks.non_degenerate) + "\n";
  out += printf_string("table 2      %d %d %.2f %.2f %.6g %.6g %s %s  (vertices, ext., angle mean, sigma, edge mean, "
                       "sigma, L2, L2,1)\n",
                       t.vertices, r.extraordinary_vertices, r.angle_mean, r.angle_sigma, r.edge_mean, r.edge_sigma,
                       efficiency_text(r.l2_efficiency).c_str(), efficiency_text(r.l21_efficiency).c_str());
  const auto failures = r.failures();
  if (failures.empty()) {
    out += "verdict      valid\n";
  } else {
    out += "verdict      not valid:";
    for (std::size_t i = 0; i < failures.size(); ++i) out += (i ? "; " : " ") + failures[i];
    out += "\n";
  }
  return out;
}

}  // namespace ssq::quality
