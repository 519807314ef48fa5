#pragma once
// The remesh of a relaxation's charts, as ssq-remesh reads them from its
// parameterization: for the remeshing and stretch tests.
#include "ssq/param/relax.h"
#include "ssq/remesh/remesh.h"

namespace ssq::test {

inline remesh::RemeshResult remesh_relaxed(const mesh::TriMesh& mesh, const param::RelaxResult& relaxed, int N) {
  const auto charts = param::face_charts(*relaxed.atlas);
  remesh::RemeshInput input;
  input.complex = &relaxed.relaxed;
  input.charts = &charts;
  input.sides = param::side_gluings(*relaxed.atlas);
  for (int p = 0; p < relaxed.atlas->num_patches(); ++p)
    for (int k = 0; k < 4; ++k) input.side_forward.push_back(relaxed.atlas->side(p, k).forward);
  return remesh::remesh(mesh, input, N);
}

}  // namespace ssq::test
