#pragma once
// The multiresolution band search of §3.2 (Fig. 4): on a coarse mesh, the
// critical-point count of each low eigenfunction's complex after noise
// removal, and the eigenvalue whose complex best meets a target size.
#include <string>
#include <vector>

#include "ssq/complex/complex.h"
#include "ssq/mesh/tri_mesh.h"
#include "ssq/morse/morse_smale.h"
#include "ssq/spectral/eigen_file.h"

namespace ssq::select {

struct BandRow {
  int index = 0;                   // position in the eigen file
  double eigenvalue = 0;
  // Comparable across resolutions: the generalized eigenvalue itself (the mass
  // matrix already normalises by area), or for the standard problem the
  // eigenvalue scaled by the fraction of vertices kept, as the paper does.
  double mass_adjusted_eigenvalue = 0;
  complex::CriticalCounts counts;  // after noise removal
  int critical_points = 0;         // min + max + saddle
  int primal_patches = 0;          // 2 · #saddle
  int dual_patches = 0;            // #saddle
  double threshold = 0;            // persistence threshold chosen for it
};

struct BandTable {
  std::string problem;           // of the eigen file
  double vertex_fraction = 1.0;  // coarse / fine vertex count
  std::vector<BandRow> rows;
};

// One row per eigenvector of `eigs` from `first_index` on (index 0, the
// constant, has no complex), the complexes built on `threads` threads (the
// table does not depend on it). \pre eigs belongs to `mesh` (checked).
BandTable band_table(const mesh::TriMesh& mesh, const spectral::EigenFile& eigs, const std::string& eigs_source,
                     double vertex_fraction, int first_index = 1, const morse::MorseSmaleOptions& options = {},
                     int threads = 1);

// The patch count to aim for when the final mesh should have `faces` quads at
// about density² quads per patch. On a closed surface of Euler characteristic
// χ < 0 a complex with S saddles has S + χ extrema sharing the 4S arc ends, so
// their mean valence is 4S/(S + χ), above 4.5 for S < −9χ: at low frequency a
// high-genus surface gets extrema of valence 10 or more, fans of thin patches
// that relaxation cannot straighten (Fig. 3: surfaces whose ideal complex has
// more nodes need higher frequencies). The target is then raised towards that
// balanced count (2S primal or S quasi-dual patches), as far as 5 × 5 quads
// per patch allow. At least 4.
int target_patches(int faces, int density, int euler_characteristic, bool dual);

// The row whose patch count (primal, or quasi-dual when `dual`) is closest to
// `target_patches`; ties go to the lower frequency. \pre table not empty.
const BandRow& choose_band(const BandTable& table, int target_patches, bool dual);

io::Json to_json(const BandTable& table);
std::string to_csv(const BandTable& table);

}  // namespace ssq::select
