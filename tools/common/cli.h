#pragma once
// What every ssq tool shares: CLI11 set-up, --quiet/--version, and the one
// place where exceptions become messages and exit statuses.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace ssq::cli {

// An app named `name` with the suite's common flags (--quiet, --version).
// `description` is the one-line summary --help shows.
std::unique_ptr<CLI::App> make_app(const std::string& name, const std::string& description);

// Marks `option` as naming a file the tool writes, and returns it: after
// parsing, run() refuses a path whose folder is missing or not writable
// (status 74) before body() starts, instead of when the result is ready.
CLI::Option* output(CLI::Option* option);

// Adds an option `name` reading a direction X,Y,Z (three comma-separated
// numbers) into `xyz`; after parsing, run() refuses (status 2) one that is
// zero or not finite, before body() starts.
CLI::Option* add_direction(CLI::App& app, const std::string& name, std::vector<double>& xyz, const std::string& help);

// Parses argv, then runs body(). Exit status: 0 on success (also for --help and
// --version), 2 for usage errors, and the status of the ssq::Error thrown
// (1 failure, 65 bad data, 74 I/O), 70 for anything unexpected. Every error is
// one line on stderr: "<tool>: error: <what>".
int run(CLI::App& app, int argc, char** argv, const std::function<void()>& body);

}  // namespace ssq::cli
