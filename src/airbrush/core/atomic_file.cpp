#include "airbrush/core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>

#include "airbrush/core/error.h"

namespace airbrush {
namespace {

namespace fs = std::filesystem;

// The temporary file of a save: one predictable name per output, ".NAME.airbrush-tmp" beside it, so that a
// save killed outright (SIGKILL, a power cut) leaves at most one, which the next save of that file replaces;
// two processes saving the same file at once would share it, which no workflow of ours does.
std::string temp_path_for(const std::string& path) {
  const fs::path p(path);
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw Error(path, "folder " + dir.string() + " does not exist", Error::Kind::not_found);
  return (dir / ("." + p.filename().string() + ".airbrush-tmp")).string();
}

// Saves in flight, for the SIGINT/SIGTERM handler: fixed slots of plain chars, so the handler only reads
// memory and calls unlink (both async-signal-safe).
constexpr int kSlots = 16;
constexpr std::size_t kPathMax = 4096;
char g_in_flight[kSlots][kPathMax];
std::atomic<int> g_slot_state[kSlots];  ///< 0 free, 1 being written, 2 holds a temp path
struct sigaction g_previous[2];
constexpr int kSignals[2] = {SIGINT, SIGTERM};

extern "C" void remove_temps_and_reraise(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (g_slot_state[i].load() == 2) ::unlink(g_in_flight[i]);
  for (int k = 0; k < 2; ++k)
    if (kSignals[k] == sig) ::sigaction(sig, &g_previous[k], nullptr);
  ::raise(sig);
}

// Installs the handler for each signal still at its default action (an app that handles one keeps its own).
// Checked on every save, so a process that resets a signal to the default (a forked child) is covered too.
void install_handlers() {
  for (int k = 0; k < 2; ++k) {
    struct sigaction current {};
    ::sigaction(kSignals[k], nullptr, &current);
    if (current.sa_handler != SIG_DFL) continue;
    struct sigaction handler {};
    handler.sa_handler = remove_temps_and_reraise;
    sigemptyset(&handler.sa_mask);
    ::sigaction(kSignals[k], &handler, &g_previous[k]);
  }
}

/// Registers a temporary file for removal should the process be interrupted; unregisters when destroyed.
class InFlight {
 public:
  explicit InFlight(const std::string& temp) {
    install_handlers();
    if (temp.size() >= kPathMax) return;
    for (int i = 0; i < kSlots; ++i) {
      int expected = 0;
      if (!g_slot_state[i].compare_exchange_strong(expected, 1)) continue;
      std::memcpy(g_in_flight[i], temp.c_str(), temp.size() + 1);
      g_slot_state[i].store(2);  // published: the handler may unlink it from now on
      slot_ = i;
      return;
    }
  }
  ~InFlight() {
    if (slot_ >= 0) g_slot_state[slot_].store(0);
  }
  InFlight(const InFlight&) = delete;
  InFlight& operator=(const InFlight&) = delete;

 private:
  int slot_ = -1;
};

}  // namespace

void replace_file_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  if (fs::is_directory(path)) throw Error(path, "is a directory");
  const std::string temp = temp_path_for(path);
  const InFlight in_flight(temp);
  try {
    write(temp);
  } catch (...) {
    std::error_code ec;
    fs::remove(temp, ec);
    throw;
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::error_code ec;
    fs::remove(temp, ec);
    throw Error(path, "cannot replace the file (" + reason + ")", Error::Kind::cannot_write);
  }
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
  replace_file_atomically(path, [&](const std::string& temp) {
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
      throw Error(path, std::string("cannot write (") + std::strerror(errno) + ")",
                  Error::Kind::cannot_write);
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const std::string reason = std::strerror(errno);
        ::close(fd);
        throw Error(path, "write failed (" + reason + ")", Error::Kind::cannot_write);
      }
      done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0)
      throw Error(path, "write failed (" + std::string(std::strerror(errno)) + ")",
                  Error::Kind::cannot_write);
  });
}

}  // namespace airbrush
