#pragma once
// The spectrum plot (the paper's Fig. 4): eigenvalue against index and, where
// known, the number of critical points of each eigenfunction's complex against
// index. Drawn as a list of primitives that becomes SVG text or, through the
// rasterizer's lines and a small bitmap font, a PNG.
#include <string>
#include <vector>

#include "ssq/render/image.h"

namespace ssq::render {

struct SpectrumTable {
  std::vector<int> index;
  std::vector<double> eigenvalue;
  std::vector<int> critical_points;   // empty, or one per row with −1 where unknown
  std::vector<double> mass_adjusted;  // empty, or one per row (NaN where unknown): λ scaled by the vertex fraction
  std::string value_label = "eigenvalue";
};

// Plots the mass-adjusted eigenvalues (the paper's Fig. 4, comparable across
// resolutions) instead of the eigenvalues. \throw InputError "<source>: ..."
// when the table has none.
void use_mass_adjusted(SpectrumTable& table, const std::string& source);

// Reads any of: an ssq-eigs document (eigenvalue i has index i); a CSV with
// columns index,eigenvalue[,critical_points] (an optional header names the
// columns, in any order; "lambda" and "count" are accepted too, and
// "mass_adjusted_eigenvalue" is kept); a JSON table — an array of objects with
// those keys, an object holding such an array (the "rows" of ssq-band), or an
// object of parallel arrays "index"/"eigenvalues"/"critical_points".
// \throw InputError "<file>: ..." for anything else.
SpectrumTable read_spectrum_table(const std::string& path);

// Takes the critical-point counts of `counts` (matched by index) into `spectrum`;
// rows of `counts` missing from `spectrum` are added.
void merge_counts(SpectrumTable& spectrum, const SpectrumTable& counts);

std::string spectrum_svg(const SpectrumTable& table, int width, int height, const Color& background);
Image spectrum_image(const SpectrumTable& table, int width, int height, const Color& background);

}  // namespace ssq::render
