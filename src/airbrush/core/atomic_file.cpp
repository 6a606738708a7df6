#include "airbrush/core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>

#include "airbrush/core/error.h"

namespace airbrush {
namespace {

namespace fs = std::filesystem;

std::string temp_path_for(const std::string& path) {
  static thread_local std::mt19937_64 rng{std::random_device{}()};
  const fs::path p(path);
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(path, "folder " + dir.string() + " does not exist");
  char suffix[24];
  std::snprintf(suffix, sizeof suffix, ".%016llx.tmp", static_cast<unsigned long long>(rng()));
  return (dir / ("." + p.filename().string() + suffix)).string();
}

}  // namespace

void replace_file_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  if (fs::is_directory(path)) throw Error(path, "is a directory");
  const std::string temp = temp_path_for(path);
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
    throw Error(path, "cannot replace the file (" + reason + ")");
  }
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
  replace_file_atomically(path, [&](const std::string& temp) {
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw Error(path, std::string("cannot write (") + std::strerror(errno) + ")");
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const std::string reason = std::strerror(errno);
        ::close(fd);
        throw Error(path, "write failed (" + reason + ")");
      }
      done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0)
      throw Error(path, "write failed (" + std::string(std::strerror(errno)) + ")");
  });
}

}  // namespace airbrush
