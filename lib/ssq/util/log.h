#pragma once
// Diagnostics on stderr. Only a tool's payload ever goes to stdout.
#include <chrono>
#include <string>

namespace ssq::log {

// Program name used as the prefix of every message ("ssq-eigs: ...").
void set_program(const std::string& name);
const std::string& program();
void set_quiet(bool quiet);
bool quiet();

void info(const std::string& message);     // suppressed by --quiet
void warning(const std::string& message);  // always shown
void error(const std::string& message);    // always shown
// Lines another program printed, passed on as they are (always shown).
void relay(const std::string& text);

// Progress of a long stage: at most one line per second, only once the stage
// has run for a second, so short runs stay silent.
class Progress {
 public:
  explicit Progress(std::string stage);
  void update(const std::string& status);
  void done(const std::string& summary = {});

 private:
  std::string stage_;
  std::chrono::steady_clock::time_point start_, last_;
  bool printed_ = false;
};

}  // namespace ssq::log
