#pragma once
// The matrices of L e = λ M e as ssq-laplace writes them (Matrix Market with
// %ssq metadata), checked before any solving: each square, symmetric up to
// rounding, of the kind its place asks for; the mass of L's size and mesh,
// with a positive diagonal.
#include <optional>
#include <string>

#include "ssq/io/matrix_market.h"

namespace ssq::spectral {

struct LaplacianInput {
  io::MatrixFile stiffness;
  std::optional<io::MatrixFile> mass;  // none: the standard problem L e = λ e
  std::string fingerprint;             // of the mesh L was built from (%ssq fingerprint=); empty when unknown
};

// `stiffness_bytes` and `mass_bytes` are the files' contents, named
// `stiffness_name` and `mass_name` in messages.
// \throw InputError naming the file and the problem.
LaplacianInput parse_laplacian_input(const std::string& stiffness_bytes, const std::string& stiffness_name,
                                     const std::optional<std::string>& mass_bytes, const std::string& mass_name);

}  // namespace ssq::spectral
