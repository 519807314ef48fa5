#include "cli.h"

#include <cmath>
#include <exception>
#include <iostream>
#include <new>
#include <vector>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "ssq/io/file.h"
#include "ssq/util/errors.h"
#include "ssq/util/log.h"

namespace ssq::cli {

std::unique_ptr<CLI::App> make_app(const std::string& name, const std::string& description) {
  auto app = std::make_unique<CLI::App>(description, name);
  log::set_program(name);
  app->set_version_flag("--version", std::string(name) + " (ssq) " + SSQ_VERSION);
  app->add_flag_callback("-q,--quiet", [] { log::set_quiet(true); }, "Print no progress or information on stderr");
  app->footer("Exit status: 0 ok, 1 failure, 2 usage, 65 bad input data, 74 I/O error, 70 internal error.\n"
              "See " + name + "(1).\n");
  return app;
}

namespace {

std::vector<const CLI::Option*> g_outputs;  // the options output() marked, of the one app a tool runs
std::vector<std::pair<std::string, const std::vector<double>*>> g_directions;  // what add_direction() added

// Freed memory stays in the heap for the next allocation instead of going
// back to the system. ssq-relax factorizes a matrix of the same size every
// iteration, and UMFPACK's workspace for it (hundreds of MB at 70k vertices)
// is above glibc's default mmap threshold: each factorization mapped fresh
// pages and faulted them in (ssq-relax on the 70k torus: 17.8 -> 10.1 s wall,
// 4.4 -> 0.4 s system time, the same peak memory and output).
void keep_freed_memory() {
#if defined(__GLIBC__)
  constexpr int kLargest = 1 << 30;
  mallopt(M_MMAP_THRESHOLD, kLargest);
  mallopt(M_TRIM_THRESHOLD, kLargest);
#endif
}

}  // namespace

CLI::Option* output(CLI::Option* option) {
  g_outputs.push_back(option);
  return option;
}

CLI::Option* add_direction(CLI::App& app, const std::string& name, std::vector<double>& xyz, const std::string& help) {
  g_directions.emplace_back(name, &xyz);
  return app.add_option(name, xyz, help)->delimiter(',')->expected(3);
}

int run(CLI::App& app, int argc, char** argv, const std::function<void()>& body) {
  io::install_cleanup_signal_handlers();
  keep_freed_memory();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    log::error(e.what());
    std::cerr << "Run with --help for usage.\n";
    return kExitUsage;
  }
  try {
    for (const CLI::Option* option : g_outputs) {
      const std::string path = option->count() > 0 ? option->as<std::string>() : option->get_default_str();
      if (!path.empty()) io::require_writable_folder(path);
    }
    for (const auto& [name, xyz] : g_directions) {
      if (xyz->empty()) continue;
      double length = 0;
      for (double x : *xyz) length += x * x;
      if (!(length > 0) || !std::isfinite(length)) throw UsageError(name + " needs a non-zero direction");
    }
    body();
    return kExitOk;
  } catch (const Error& e) {
    log::error(e.what());
    return e.exit_status();
  } catch (const std::bad_alloc&) {
    log::error("out of memory");
    return kExitFailure;
  } catch (const std::exception& e) {
    log::error(std::string("internal error: ") + e.what());
    return kExitInternal;
  }
}

}  // namespace ssq::cli
