#include "ssq/util/log.h"

#include <cstdio>

namespace ssq::log {
namespace {
std::string g_program = "ssq";
bool g_quiet = false;

void emit(const std::string& kind, const std::string& message) {
  std::string line = g_program + ": " + kind + message + "\n";
  std::fputs(line.c_str(), stderr);
}
}  // namespace

void set_program(const std::string& name) { g_program = name; }
const std::string& program() { return g_program; }
void set_quiet(bool q) { g_quiet = q; }
bool quiet() { return g_quiet; }

void info(const std::string& message) {
  if (!g_quiet) emit("", message);
}
void warning(const std::string& message) { emit("warning: ", message); }
void error(const std::string& message) { emit("error: ", message); }
void relay(const std::string& text) { std::fputs(text.c_str(), stderr); }

Progress::Progress(std::string stage)
    : stage_(std::move(stage)), start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(const std::string& status) {
  auto now = std::chrono::steady_clock::now();
  if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::seconds(1)) return;
  last_ = now;
  printed_ = true;
  info(stage_ + ": " + status);
}

void Progress::done(const std::string& summary) {
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (!printed_ && seconds < 1.0) return;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, " (%.1f s)", seconds);
  info(stage_ + ": " + (summary.empty() ? std::string("done") : summary) + buffer);
}

}  // namespace ssq::log
