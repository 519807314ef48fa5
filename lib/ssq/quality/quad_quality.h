#pragma once
// The quality of a remeshed surface against the triangle mesh it came from:
// the figures of Table 2 of Dong et al. 2006 (valences, angles, edge lengths,
// L2 and L2,1 error efficiency) plus the checks a remesher must pass
// (quads only, watertight, manifold, oriented, topology kept, no flips) and a
// Metro-style two-sided distance. Every figure is defined where it is declared.
#include <string>
#include <vector>

#include "ssq/mesh/polygon_soup.h"
#include "ssq/mesh/tri_mesh.h"
#include "ssq/quality/polygon_topology.h"
#include "ssq/quality/surface_projector.h"
#include "ssq/util/errors.h"

namespace ssq::quality {

// A quad whose shortest side is below this fraction of its longest is
// degenerate: a side has collapsed, which corner angles and scaled
// Jacobians, being scale-free, do not see.
constexpr double kDegenerateSideRatio = 0.01;

struct QualityOptions {
  // Area-uniform face samples on each of the two surfaces (see
  // sample_triangles); 0 chooses max(200000, 4 × the larger triangle count),
  // at most 4000000.
  long samples = 0;
  // Worker threads for the closest-point queries; 0 uses the hardware
  // concurrency (at most 8). The figures do not depend on it.
  int threads = 0;
};

// One direction of the distance: from the samples of surface X to surface Y.
struct OneSidedDistance {
  long vertex_samples = 0;  // X's vertices (referenced ones)
  long face_samples = 0;    // area-uniform samples of X's triangles
  double max = 0;           // largest distance over vertex and face samples
  double mean = 0;          // mean distance over the face samples
  double rms = 0;           // sqrt(mean squared distance) over the face samples
  Eigen::Vector3d farthest = Eigen::Vector3d::Zero();  // the sample of X at the largest distance
};

struct InputSummary {
  std::string fingerprint;  // mesh::fingerprint of the prepared TriMesh
  int vertices = 0, faces = 0, edges = 0, boundary_edges = 0, boundary_loops = 0, components = 0;
  int euler_characteristic = 0, genus = 0;
  double bbox_diagonal = 0, area = 0;
};

struct Checks {
  bool all_quads = false;           // every face has 4 vertices
  bool watertight = false;          // no boundary edge (an open input: as many boundary loops as it has)
  bool manifold = false;            // no non-manifold edge or vertex
  bool oriented = false;            // every two-sided edge is run in opposite directions
  bool topology_preserved = false;  // same χ, components and boundary loops as the input (so the same genus)
  bool flip_free = false;           // no flipped face and no corner with scaled Jacobian ≤ 0
  bool non_degenerate = false;      // no quad with a side below kDegenerateSideRatio of its longest
};

struct QualityReport {
  InputSummary input;
  std::string quad_fingerprint;  // soup_fingerprint of the quad file as read
  PolygonTopology quad;
  double quad_area = 0;  // of the triangles the faces are split into

  // Valence = number of edges at a referenced vertex. Extraordinary: interior
  // valence ≠ 4 or boundary valence ≠ 3. valence_histogram[k] = vertices of valence k.
  int extraordinary_vertices = 0, boundary_vertices = 0, max_valence = 0;
  std::vector<long> valence_histogram;

  // Corner angles of the quad faces (other faces are left out), in degrees:
  // atan2(|e₁ × e₂|, e₁·e₂) with e₁, e₂ the two sides leaving the corner.
  // σ is the population standard deviation. histogram: 36 bins of 5°.
  long angle_corners = 0;
  double angle_mean = 0, angle_sigma = 0, angle_min = 0, angle_max = 0;
  std::vector<long> angle_histogram;

  // Lengths of the undirected edges of all faces, each counted once.
  double edge_mean = 0, edge_sigma = 0, edge_min = 0, edge_max = 0;

  // Scaled Jacobian of each quad corner: ((e₁ × e₂)·n) / (|e₁||e₂|), e₁ to the
  // next corner, e₂ to the previous, n the input's unit normal at the point of
  // the input nearest the corner: the normal of the nearest triangle when the
  // point is inside it, the normalised sum of the two faces' normals when it is
  // on an edge (barycentric coordinate ≤ 1e-6 opposite it), the angle-weighted
  // vertex normal when it is at a vertex. 0 for a corner with a zero-length side.
  double jacobian_min = 0, jacobian_mean = 0;
  long inverted_corners = 0;  // scaled Jacobian ≤ 0
  // Side ratio of a quad: its shortest side over its longest (1 for a
  // rhombus, 0 for a collapsed side); the smallest over the quads (infinite
  // without quads), and the quads below kDegenerateSideRatio.
  double side_ratio_min = 0;
  long degenerate_quads = 0;
  // Faces (of any vertex count) whose Newell normal Σ pᵢ × pᵢ₊₁ has a negative
  // dot product with the input's normal (as above) at the point nearest the
  // face's vertex centroid.
  long flipped_faces = 0;
  // Faces that are flipped, have an inverted corner or are degenerate, ascending (0-based, in
  // file order): where to look, in a viewer that selects faces by index.
  std::vector<int> defective_faces;

  OneSidedDistance quad_to_input, input_to_quad;
  double hausdorff = 0;  // max of the two one-sided maxima
  double rms = 0;        // max of the two one-sided RMS
  // L2,1 normal error (Cohen-Steiner, Alliez, Desbrun 2004) per unit area:
  // mean over the quad's face samples of |n_q − n_t|², n_q the unit normal of
  // the split triangle the sample lies on, n_t the normal of the input
  // triangle nearest the sample. In [0, 4].
  double normal_error = 0;
  // −log E / log m, m = referenced quad vertices; E = rms / input bbox diagonal
  // for L2 and normal_error for L2,1. NaN (undefined) when E = 0 or m ≤ 1.
  double l2_efficiency = 0, l21_efficiency = 0;

  Checks checks;
  bool valid() const;
  // One phrase per failed check ("12 boundary edges"), empty when valid.
  std::vector<std::string> failures() const;
};

// Splits each face into triangles for distances and areas: a triangle stays,
// a quad is cut along its shorter diagonal (0–2 on a tie), a larger polygon
// is fanned from its first vertex. face_of_triangle maps back.
struct Triangulation {
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> face_of_triangle;
};
Triangulation split_faces(const mesh::PolygonSoup& soup);
std::vector<std::array<int, 3>> split_face(const mesh::Vertices& V, const std::vector<int>& face);

// A face's shortest side over its longest (0 when every side has zero
// length); below kDegenerateSideRatio a quad is degenerate.
double side_ratio(const mesh::Vertices& V, const std::vector<int>& face);

// \pre check_polygon_soup(quad) passes; input has at least one face.
QualityReport measure_quality(const mesh::TriMesh& input, const mesh::PolygonSoup& quad,
                              const QualityOptions& options = {});

// QualityReport::defective_faces alone, without the distances: the faces
// that are flipped, have an inverted corner or are degenerate, judged
// against `input` (the input's projector, which a caller moving quads
// keeps). threads as in QualityOptions.
std::vector<int> defective_faces(const SurfaceProjector& input, const mesh::PolygonSoup& quad, int threads = 0);

// What --require-valid throws: exit status 1, like a failed test.
class InvalidQuadMeshError : public Error {
 public:
  using Error::Error;
  int exit_status() const override { return kExitFailure; }
};

}  // namespace ssq::quality
