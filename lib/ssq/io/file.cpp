#include "ssq/io/file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <signal.h>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>

#include "ssq/util/errors.h"

namespace ssq::io {
namespace {

// Temporary files currently being written, for the signal handler. Fixed-size
// storage so that the handler does nothing but async-signal-safe unlink().
constexpr int kMaxPending = 16;
constexpr int kMaxPath = 4096;
char g_pending[kMaxPending][kMaxPath];
volatile std::sig_atomic_t g_pending_used[kMaxPending];

int register_pending(const std::string& path) {
  for (int i = 0; i < kMaxPending; ++i) {
    if (!g_pending_used[i] && path.size() < kMaxPath) {
      std::memcpy(g_pending[i], path.c_str(), path.size() + 1);
      g_pending_used[i] = 1;
      return i;
    }
  }
  return -1;
}

void unregister_pending(int slot) {
  if (slot >= 0) g_pending_used[slot] = 0;
}

// Running child processes to pass the signal on to (0: free slot); lock-free
// atomics, so that the handler may read them.
constexpr int kMaxChildren = 16;
std::atomic<int> g_children[kMaxChildren];
// Open SpawnWindows (on threads that block the signals, so never this one).
std::atomic<int> g_spawning{0};

extern "C" void remove_pending_and_reraise(int sig) {
  while (g_spawning.load() > 0) {
  }
  for (auto& child : g_children) {
    const int pid = child.load();
    if (pid > 0) kill(static_cast<pid_t>(pid), sig);
  }
  for (int i = 0; i < kMaxPending; ++i)
    if (g_pending_used[i]) unlink(g_pending[i]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

std::string display_name(const std::string& path, bool output) {
  if (path == "-") return output ? "<stdout>" : "<stdin>";
  return path;
}

std::string read_file(const std::string& path, std::size_t max_bytes) {
  std::string bytes;
  if (path == "-") {
    std::ios::sync_with_stdio(false);
    char chunk[1 << 16];
    while (std::cin.read(chunk, sizeof chunk) || std::cin.gcount() > 0) {
      bytes.append(chunk, static_cast<std::size_t>(std::cin.gcount()));
      if (bytes.size() > max_bytes)
        throw InputError("<stdin>: input larger than " + std::to_string(max_bytes) + " bytes");
    }
    return bytes;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open for reading: " + errno_text());
  in.seekg(0, std::ios::end);
  std::streamoff size = in.tellg();
  if (size < 0) throw IoError(path + ": cannot determine size (not a regular file?)");
  if (static_cast<std::size_t>(size) > max_bytes)
    throw InputError(path + ": file of " + std::to_string(size) + " bytes exceeds the limit of " +
                     std::to_string(max_bytes));
  in.seekg(0, std::ios::beg);
  bytes.resize(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(&bytes[0], size)) throw IoError(path + ": read failed");
  return bytes;
}

AtomicOutput::AtomicOutput(std::string path) : path_(std::move(path)) {
  buffer_.precision(17);
}

AtomicOutput::~AtomicOutput() = default;

void AtomicOutput::commit() {
  if (committed_) return;
  const std::string bytes = buffer_.str();
  if (path_ == "-") {
    std::fwrite(bytes.data(), 1, bytes.size(), stdout);
    if (std::fflush(stdout) != 0) throw IoError("<stdout>: write failed: " + errno_text());
    committed_ = true;
    return;
  }
  // The temporary file lives beside the target so that rename() is atomic.
  std::string tmp = path_ + ".tmp.XXXXXX";
  int fd = -1, slot = -1, create_error = 0;
  {
    // A signal between creating the file and registering it would leave it
    // behind (a driver killed in its coarse Laplacian stage once did): held
    // off until the handler knows the file.
    const SpawnWindow held;
    fd = mkstemp(&tmp[0]);
    create_error = errno;
    if (fd >= 0) slot = register_pending(tmp);
  }
  if (fd < 0) throw IoError(path_ + ": cannot create temporary file: " + std::strerror(create_error));
  auto fail = [&](const std::string& what) {
    int saved = errno;
    close(fd);
    unlink(tmp.c_str());
    unregister_pending(slot);
    throw IoError(path_ + ": " + what + ": " + std::strerror(saved));
  };
  const char* data = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    ssize_t n = write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed");
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  // mkstemp creates 0600; give the output the usual permissions under the umask.
  mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  if (close(fd) != 0) {
    unlink(tmp.c_str());
    unregister_pending(slot);
    throw IoError(path_ + ": close failed: " + errno_text());
  }
  if (std::rename(tmp.c_str(), path_.c_str()) != 0) {
    int saved = errno;
    unlink(tmp.c_str());
    unregister_pending(slot);
    throw IoError(path_ + ": cannot rename temporary file into place: " + std::strerror(saved));
  }
  unregister_pending(slot);
  committed_ = true;
}

void require_writable_folder(const std::string& path) {
  if (path == "-") return;
  const std::size_t slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  if (access(folder.c_str(), W_OK | X_OK) != 0)
    throw IoError(path + ": cannot write into " + folder + ": " + errno_text());
}

void write_file_atomically(const std::string& path, const std::string& bytes) {
  AtomicOutput out(path);
  out.stream() << bytes;
  out.commit();
}

int forward_signals_to(int pid) {
  for (int slot = 0; slot < kMaxChildren; ++slot) {
    int expected = 0;
    if (g_children[slot].compare_exchange_strong(expected, pid)) return slot;
  }
  return -1;  // more children than slots: this one is not signalled
}

void stop_forwarding_signals(int slot) {
  if (slot >= 0) g_children[slot].store(0);
}

SpawnWindow::SpawnWindow() {
  sigset_t block;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigaddset(&block, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &block, &previous_);
  ++g_spawning;
}

SpawnWindow::~SpawnWindow() {
  --g_spawning;
  pthread_sigmask(SIG_SETMASK, &previous_, nullptr);  // a signal that came meanwhile is handled now
}

void install_cleanup_signal_handlers() {
  std::signal(SIGINT, remove_pending_and_reraise);
  std::signal(SIGTERM, remove_pending_and_reraise);
}

}  // namespace ssq::io
