#pragma once
// Closest points on a triangle mesh with the surface's normal there, the one
// notion of "the input's normal at a point" that ssq-quality judges quad
// orientation by and that ssq-remesh's smoothing keeps corners valid by.
#include <Eigen/Core>
#include <vector>

#include "ssq/mesh/tri_mesh.h"
#include "ssq/quality/triangle_bvh.h"

namespace ssq::quality {

// The mesh's faces as a triangle list (for TriangleBvh and sampling).
std::vector<Triangle> triangles_of(const mesh::TriMesh& mesh);

// Angle-weighted vertex normals (Thürmer and Wüthrich 1998), unit length.
std::vector<Eigen::Vector3d> vertex_normals(const mesh::TriMesh& mesh);

class SurfaceProjector {
 public:
  // \pre mesh has at least one face; it must outlive the projector.
  explicit SurfaceProjector(const mesh::TriMesh& mesh);

  ClosestPoint closest_point(const Eigen::Vector3d& p) const { return bvh_.closest_point(p); }

  // The unit normal at a closest point: inside a triangle that triangle's
  // normal; on an edge the mean of its two faces' normals; at a vertex its
  // angle-weighted normal, so that a point on a crease is not judged against
  // one side only.
  Eigen::Vector3d normal_at(const ClosestPoint& c) const;

  // Whether polygon `face` of vertices V is flipped: its Newell normal points
  // against the surface's normal at the point nearest its centroid.
  bool opposes(const mesh::Vertices& V, const std::vector<int>& face) const;

 private:
  const mesh::TriMesh& mesh_;
  TriangleBvh bvh_;
  std::vector<Eigen::Vector3d> vertex_normals_;
};

}  // namespace ssq::quality
