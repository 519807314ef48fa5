#pragma once
// The ssq-param document (schemas/ssq-param.v1.schema.json) that ssq-relax
// writes and ssq-remesh and ssq-render --param read.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ssq/complex/complex.h"
#include "ssq/io/json_document.h"
#include "ssq/mesh/tri_mesh.h"
#include "ssq/param/chart_locator.h"
#include "ssq/param/relax.h"

namespace ssq::param {

// What the later stages need from a parameterization.
struct ParamDocument {
  complex::Complex complex;                 // relaxed: nodes moved, arcs re-traced
  std::vector<int> vertex_patch;            // -1 at node vertices
  std::vector<Eigen::Vector2d> uv;          // each vertex in its own patch's chart
  FaceCharts charts;                        // each face in one patch chart
  std::vector<SideGluing> sides;            // 4 per patch
  std::vector<char> side_forward;           // 4 per patch
  double distortion = 0;
  int flipped = 0;
};

// `header` is io::document_header("param", 1, ...); `source` names the inputs.
io::Json to_json(const mesh::TriMesh& mesh, const RelaxResult& result, const io::Json& header, const io::Json& source);

// Reads and schema-validates, checks the mesh fingerprint and every size.
// \throw InputError "<path>: ..." otherwise, IoError when unreadable.
ParamDocument read_param(const std::string& path, const mesh::TriMesh& mesh);

}  // namespace ssq::param
