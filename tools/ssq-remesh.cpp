// ssq-remesh: Conforming semi-regular quad mesh from a parameterization (§5.3). This stage is not built yet.
#include "cli.h"

int main(int argc, char** argv) {
  return ssq::cli::stage_not_available(argc, argv, "ssq-remesh", "Conforming semi-regular quad mesh from a parameterization (§5.3)", "§5.3");
}
