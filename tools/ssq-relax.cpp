// ssq-relax: Relaxed complex and globally smooth parameterization (§5.1–5.2). This stage is not built yet.
#include "cli.h"

int main(int argc, char** argv) {
  return ssq::cli::stage_not_available(argc, argv, "ssq-relax", "Relaxed complex and globally smooth parameterization (§5.1–5.2)", "§5.1–5.2");
}
