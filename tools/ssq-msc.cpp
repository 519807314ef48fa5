// ssq-msc: Morse-Smale complex of an eigenvector (§4.1–4.2). This stage is not built yet.
#include "cli.h"

int main(int argc, char** argv) {
  return ssq::cli::stage_not_available(argc, argv, "ssq-msc", "Morse-Smale complex of an eigenvector (§4.1–4.2)", "§4.1–4.2");
}
