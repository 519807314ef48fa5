#pragma once
// Pictures of a mesh with its layers: the camera, the surface pass (z-buffer,
// then Lambert + ambient shading once per visible sample), then lines and
// discs, supersampled and box-filtered. Deterministic: no threads, no clocks.
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ssq/mesh/polygon_soup.h"
#include "ssq/render/camera.h"
#include "ssq/render/image.h"
#include "ssq/render/layers.h"

namespace ssq::render {

// The drawable form of a polygon mesh. Vertices no face uses are dropped, the
// others keep their order — the same numbering mesh::prepare_mesh gives, so
// per-vertex data of derived files (eigenvectors, complexes) index it directly.
struct RenderMesh {
  mesh::Vertices V;
  std::vector<std::array<int, 3>> triangles;  // faces fan-triangulated, for the z-buffer only
  std::vector<std::array<int, 2>> edges;      // polygon edges, each once (no triangulation diagonals)
  std::vector<int> render_vertex;             // file vertex → vertex of V, −1 if unused
  Eigen::AlignedBox3d box;
};

// \throw InputError "<source>: ..." for a mesh with no faces, indices out of
// range, faces with fewer than three vertices or non-finite used coordinates.
RenderMesh make_render_mesh(const mesh::PolygonSoup& soup, const std::string& source);

// The fingerprint derived files of this mesh carry (mesh::fingerprint of the
// prepared mesh). \throw InputError when the mesh cannot be prepared at all.
std::string soup_fingerprint(const mesh::PolygonSoup& soup, const std::string& source);

// Per-vertex values of the file's vertices (e.g. io::read_scalar_file with
// render_vertex.size() values) renumbered to the vertices of V.
std::vector<double> per_render_vertex(const RenderMesh& mesh, const std::vector<double>& file_values);

struct Layers {
  const ScalarLayer* scalar = nullptr;
  const ComplexLayer* complex = nullptr;
  const ParamLayer* param = nullptr;
  bool wire = false;
};

// A close-up: only the faces with a vertex within `radius` of `center` (and
// the lines and nodes there) are drawn, each view framed on the ball.
struct Focus {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0;
};

struct RenderOptions {
  int width = 1024, height = 1024;     // of the whole picture
  std::vector<ViewDirection> views{ViewDirection{}};  // several: tiles of a contact sheet
  Color background{1, 1, 1, 1};
  int supersample = 2;                 // samples per pixel along x and y
  bool lighting = true;                // false: flat layer colours (for exact colour tests)
  bool smooth_shading = true;          // per-pixel interpolated vertex normals, else face normals
  double line_width = 0;               // arcs, in pixels; 0 picks one from the picture size
  int checker = 8;                     // parameterization checker cells per unit of s and t
  std::optional<Focus> focus;          // none: the whole mesh
};

// The four directions of a contact sheet: from the corners of a tetrahedron,
// so that every point of a convex shape faces at least one of them.
std::vector<ViewDirection> contact_sheet_views();

// Where view `view` sits in the picture and its camera, in output pixels.
struct Tile {
  int x0, y0, width, height;
  Camera camera;
};
Tile view_tile(const RenderMesh& mesh, const RenderOptions& options, int view);

// \pre options.width, height ≥ 1, supersample in [1, 4], layer arrays sized to mesh.V.
// \throw UsageError for option values outside those ranges or a focus with no vertex in it.
Image render(const RenderMesh& mesh, const Layers& layers, const RenderOptions& options);

}  // namespace ssq::render
