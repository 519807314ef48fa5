#pragma once
// Point location in patch charts (§5.3): which mesh triangle covers a point
// (s, t) of a patch's unit square. Each patch's chart is populated with the
// triangles stored in that chart and, through the transition functions, with
// the neighbouring triangles that reach into its square, so samples near and
// on a patch's sides find a triangle even where it straddles a boundary.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "ssq/mesh/tri_mesh.h"
#include "ssq/param/transition.h"

namespace ssq::param {

// Every face's corners in one chart: the chart of patch face_patch[f].
struct FaceCharts {
  std::vector<int> face_patch;
  std::vector<std::array<Eigen::Vector2d, 3>> face_uv;
};

// For each patch side (4 per patch), the neighbour patch and the transition
// from the neighbour's chart to this patch's chart.
struct SideGluing {
  int neighbour = -1;
  Transition to_this;
};

// The transition from the chart of face g to the chart of face f, which share
// the edge of half-edge h (in f): the rotation by a multiple of π/2 and the
// integer translation that map g's copy of the edge onto f's.
Transition face_transition(const mesh::TriMesh& mesh, const FaceCharts& charts, int h);

class ChartLocator {
 public:
  struct Hit {
    int face = -1;
    Eigen::Vector3d barycentric = Eigen::Vector3d::Zero();  // weights of the face's corners 0, 1, 2
    bool inside = false;  // false: nearest triangle, weights clamped
  };

  // \pre charts sized to the mesh's faces; sides has 4 entries per patch.
  ChartLocator(const mesh::TriMesh& mesh, const FaceCharts& charts, const std::vector<SideGluing>& sides);

  // \pre 0 ≤ patch < number of patches.
  Hit locate(int patch, const Eigen::Vector2d& st) const;
  Eigen::Vector3d position(const Hit& hit) const;
  // Whether patch has any triangle in its chart.
  bool covered(int patch) const { return !entries_[patch].empty(); }

 private:
  struct Entry {
    int face;
    std::array<Eigen::Vector2d, 3> uv;  // in the patch's chart
    int depth;  // dual-graph steps from the patch's own faces (0: its own)
  };
  void build(int patch, const std::vector<SideGluing>& sides);

  const mesh::TriMesh* mesh_;
  const FaceCharts* charts_;
  std::vector<std::vector<Entry>> entries_;
  // A patch's grid cells: cell c holds entries[start[c] .. start[c + 1]), in entry order.
  struct Buckets {
    std::vector<int> start, entries;
  };
  std::vector<Buckets> buckets_;  // per patch
  std::vector<int> resolution_;
  std::vector<std::vector<int>> large_;           // per patch: entries too large to bucket
  std::vector<std::vector<int>> faces_of_patch_;
  std::vector<std::vector<Transition>> tried_;  // per face, while building one patch
  std::vector<Transition> across_;              // per half-edge h, while building: face_transition(h)
};

}  // namespace ssq::param
