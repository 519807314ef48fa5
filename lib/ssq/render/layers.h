#pragma once
// What can be drawn on a mesh, read from the suite's files. Each reader checks
// that the file belongs to the mesh (fingerprint, vertex count) and names the
// file in every error.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "ssq/io/json_document.h"
#include "ssq/render/colormap.h"

namespace ssq::render {

// A per-vertex field drawn with the diverging colour map: `low` maps to the
// blue end and `high` to the red end.
struct ScalarLayer {
  std::vector<double> value;
  double low = 0, high = 1;
  int isolines = 0;  // evenly spaced levels strictly inside (low, high)
};

// Colour-map range: [−m, m] with m = max |value| when `symmetric`, else [min, max].
// A constant field gets a range of width 1 around its value.
void fit_scalar_range(ScalarLayer& layer, bool symmetric);

// The field of `--scalar PATH`, read once (so "-" works): an ssq-eigs file
// (JSON or binary, recognised by its leading '{') gives its column `vector`,
// checked against the mesh's fingerprint(), per mesh vertex; anything else is
// a value list of `file_vertices` numbers ('#' comments allowed), per file vertex.
struct ScalarSource {
  bool eigen_file = false;
  std::vector<double> values;
};
// \throw UsageError when `vector` is given (≥ 0) for a value list or missing
//        (< 0) for an eigen file; InputError "<file>: ..." for bad contents.
ScalarSource read_scalar_source(const std::string& path, int vector, const std::function<std::string()>& fingerprint,
                                std::size_t file_vertices);

// A Morse–Smale (primal) or quasi-dual complex (the ssq-complex document).
struct ComplexLayer {
  struct Node {
    int vertex;
    NodeType type;
  };
  std::vector<Node> nodes;
  std::vector<std::vector<int>> arc_paths;  // mesh vertex sequences
  std::vector<int> vertex_patch;            // −1 for nodes (and when absent)
};

// \throw InputError "<source>: ..." for another mesh's complex, out-of-range
// vertices, arcs whose path does not start and end at their nodes.
ComplexLayer complex_layer_from_document(const io::Json& document, const std::string& source,
                                         const std::string& fingerprint, int num_vertices);
// Reads an ssq-complex document, or the relaxed complex inside an ssq-param document.
ComplexLayer read_complex_layer(const std::string& path, const std::string& fingerprint, int num_vertices);

// Chart coordinates of a parameterization over the complex. Per vertex: v has
// coordinates uv[v] in the chart of patch vertex_patch[v] (−1: none, e.g. nodes).
// Per face, when the document has them: the three corners of triangle f in one
// chart, face_chart[f], so that triangles straddling patches are drawn too.
struct ParamLayer {
  std::vector<int> vertex_patch;
  std::vector<std::array<double, 2>> uv;
  std::vector<int> face_chart;                  // empty, or one per triangle
  std::vector<std::array<double, 6>> face_uv;   // s0, t0, s1, t1, s2, t2
};

// The one place that knows the layout of the parameterization document
// (ssq-param v1 of ssq-relax), so that a change of schema touches only this
// function. Read: "vertex_patch" (one int per vertex) and "uv" (one [s, t] or
// null per vertex), from the document or from its first member object holding
// both; and "face_patch" with "face_uv" (6 numbers per face) next to them when
// present. "mesh_fingerprint", when present at the top level, must match.
// \throw InputError "<source>: ..." otherwise.
ParamLayer param_layer_from_document(const io::Json& document, const std::string& source,
                                     const std::string& fingerprint, int num_vertices, int num_triangles);
ParamLayer read_param_layer(const std::string& path, const std::string& fingerprint, int num_vertices,
                            int num_triangles);

}  // namespace ssq::render
