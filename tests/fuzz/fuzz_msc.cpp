// libFuzzer target: ssq-msc and ssq-dual on arbitrary scalar fields over small
// closed meshes (input layout: msc_fuzz_input.h). The complex must satisfy
// every invariant; anything thrown is a finding.
#include "msc_fuzz_input.h"
#include "ssq/complex/complex.h"
#include "ssq/complex/quasi_dual.h"
#include "ssq/morse/morse_smale.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const ssq::fuzz::MscInput input = ssq::fuzz::decode_msc_input(data, size);
  if (!input.mesh) return 0;
  const ssq::complex::Complex primal = ssq::morse::morse_smale_complex(*input.mesh, input.values);
  ssq::complex::validate_complex(*input.mesh, primal, "fuzz primal");
  const ssq::complex::Complex dual = ssq::complex::quasi_dual_complex(*input.mesh, primal);
  ssq::complex::validate_complex(*input.mesh, dual, "fuzz dual");
  return 0;
}
