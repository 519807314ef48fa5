#pragma once
// Looking at a complex: a text summary (ssq-msc/ssq-dual --stats) and exports
// to lay over the mesh in MeshLab or Blender (--export).
#include <string>

#include "ssq/complex/complex.h"
#include "ssq/io/mesh_io.h"
#include "ssq/mesh/tri_mesh.h"

namespace ssq::complex {

// Counts, node valence histogram, simplification threshold and counts, one
// fact per line.
std::string format_stats(const Complex& complex);

// OBJ with every mesh vertex ("v") and one polyline ("l") per arc.
std::string format_arcs_obj(const mesh::TriMesh& mesh, const Complex& complex);

// Per-vertex colours by owning patch (node vertices black) and per-face labels
// (the patch owning most of the face's vertices), for io::write_mesh.
io::MeshAttributes patch_attributes(const mesh::TriMesh& mesh, const Complex& complex);

// Writes format_arcs_obj to a path ending in ".obj", or the mesh coloured by
// patch_attributes to a path ending in ".ply". \throw UsageError for another extension.
void export_complex(const std::string& path, const mesh::TriMesh& mesh, const Complex& complex);

}  // namespace ssq::complex
