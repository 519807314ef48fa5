#pragma once
// The options of remesh::finish_on_surface, shared by ssq-remesh and ssq-fair
// so that both tools spell and document them alike.
#include <CLI/CLI.hpp>

#include "ssq/remesh/smooth_on_surface.h"

namespace ssq::cli {

void add_finishing_options(CLI::App& app, remesh::FinishingOptions& options);

}  // namespace ssq::cli
