#include "finishing_options.h"

namespace ssq::cli {

void add_finishing_options(CLI::App& app, remesh::FinishingOptions& options) {
  app.add_option("--smooth", options.smooth_sweeps,
                 "Sweeps of tangential smoothing near inverted corners and flipped faces, on the input surface (0: off)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  app.add_option("--fit", options.fit_sweeps,
                 "Sweeps (per pass) of fitting: vertices of quads that step over a feature (further than 0.2 edge from "
                 "the input, or leaving input points that far) moved onto it, on the input surface (0: off)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  app.add_option("--fair", options.fair_sweeps,
                 "Sweeps of fairing: every vertex moved on the input surface to bring corner angles nearer 90 degrees, "
                 "the quads no further from the input (0: off) [default: 40 up to 5000 quads, then 200000/quads, "
                 "at least 10]")
      ->check(CLI::Range(0, 1000));
  app.add_option("--offset", options.offset_sweeps,
                 "Sweeps of least-squares offset after fairing: vertices moved along their normals, off the input, "
                 "splitting the quads' sagitta between their corners and middles; undone unless the two-sided "
                 "distance drops (0: off)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100));
  app.add_option("--threads", options.threads,
                 "Threads for smoothing, fitting and fairing (0: all cores); the result is the same for any count")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
}

}  // namespace ssq::cli
