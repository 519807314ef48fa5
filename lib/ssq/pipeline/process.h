#pragma once
// Running the suite's executables as child processes, for the pipeline driver:
// stages stay separate programs exchanging files, as a user would run them.
#include <string>
#include <vector>

namespace ssq::pipeline {

struct ProcessResult {
  int exit_status = 0;       // the child's exit status, or 128 + signal
  double wall_seconds = 0;
  long peak_memory_kb = 0;   // maximum resident set size of the child
};

// Runs argv[0] (a path, or a name looked up on PATH) with the given arguments;
// the child inherits stdin, stdout and stderr, except that stdout goes to
// `stdout_path` and stderr to `stderr_path` when given. Never throws for a
// non-zero exit status; throws IoError when the program cannot be started.
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& stdout_path = {},
                          const std::string& stderr_path = {});

// The folder holding the running executable (so that installed tools find
// their siblings before anything else on PATH).
std::string executable_folder();

}  // namespace ssq::pipeline
