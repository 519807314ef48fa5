// ssq-dual: Quasi-dual complex of a Morse-Smale complex (§4.3). This stage is not built yet.
#include "cli.h"

int main(int argc, char** argv) {
  return ssq::cli::stage_not_available(argc, argv, "ssq-dual", "Quasi-dual complex of a Morse-Smale complex (§4.3)", "§4.3");
}
