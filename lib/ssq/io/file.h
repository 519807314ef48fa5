#pragma once
// Reading whole inputs and writing outputs atomically. "-" means stdin/stdout.
#include <signal.h>

#include <cstddef>
#include <sstream>
#include <string>

namespace ssq::io {

// Name used in messages: the path, or "<stdin>" / "<stdout>" for "-".
std::string display_name(const std::string& path, bool output = false);

// Reads the whole file (or stdin for "-"). Refuses inputs larger than max_bytes
// with an InputError, and unreadable files with an IoError.
std::string read_file(const std::string& path, std::size_t max_bytes = std::size_t(4) << 30);

// An output that appears only when commit() is called: a temporary file in the
// target's folder is renamed over the target, or, for "-", the buffered bytes
// go to stdout. Destroyed uncommitted (an exception, SIGINT, SIGTERM), it
// leaves nothing behind.
class AtomicOutput {
 public:
  explicit AtomicOutput(std::string path);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  std::ostream& stream() { return buffer_; }
  const std::string& path() const { return path_; }
  void commit();

 private:
  std::string path_;
  std::ostringstream buffer_;
  bool committed_ = false;
};

// For long stages: fails early, before any work, when `path` ("-" is
// always fine) could not be created because its folder is missing or not writable.
// \throw IoError "<path>: ...".
void require_writable_folder(const std::string& path);

// Convenience: writes `bytes` to `path` atomically.
void write_file_atomically(const std::string& path, const std::string& bytes);

// Installs SIGINT/SIGTERM handlers that remove temporary files being written.
void install_cleanup_signal_handlers();
// SIGINT and SIGTERM are passed on to child process pid (a driver's stage)
// before the cleanup, until stop_forwarding_signals(slot) with the slot this
// returns; several children may be registered at once (thread-safe).
int forward_signals_to(int pid);
void stop_forwarding_signals(int slot);

// While one exists, SIGINT and SIGTERM are blocked in this thread and the
// handler, on whichever thread it runs, waits for it to end before passing
// signals on: a child started in its lifetime and given to
// forward_signals_to() cannot be missed by a signal arriving in between,
// nor a temporary output file created in it before the handler knows it.
// Start the child with previous_mask() as its signal mask.
class SpawnWindow {
 public:
  SpawnWindow();
  ~SpawnWindow();
  SpawnWindow(const SpawnWindow&) = delete;
  SpawnWindow& operator=(const SpawnWindow&) = delete;
  const sigset_t& previous_mask() const { return previous_; }

 private:
  sigset_t previous_;
};

}  // namespace ssq::io
