#include "airbrush/core/read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "airbrush/core/error.h"

namespace airbrush {

std::string read_file_bytes(const std::string& path, const char* what, std::size_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) throw Error(path, "no such file", Error::Kind::not_found);
    throw Error(path, std::strerror(errno), Error::Kind::cannot_read);
  }
  if (S_ISDIR(st.st_mode)) throw Error(path, std::string("is a directory, not ") + what);
  if (!S_ISREG(st.st_mode))
    throw Error(path, std::string("not a regular file (a pipe or a device), not ") + what);
  // O_NONBLOCK: should the path have become a FIFO since the stat, opening it does not wait for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0)
    throw Error(path, std::string("cannot open for reading (") + std::strerror(errno) + ")",
                Error::Kind::cannot_read);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
    throw Error(path, std::string("not a regular file, not ") + what);
  const auto cap_message = [&] {
    return "larger than the limit of " + std::to_string(max_bytes >> 20) + " MiB for " + what;
  };
  if (static_cast<std::size_t>(st.st_size) > max_bytes) throw Error(path, cap_message());
  std::string bytes(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t done = 0;
  for (;;) {
    if (done == bytes.size()) {
      // Full: one byte more says whether the file has grown since the stat (growing the buffer first would
      // double the memory of every read).
      char probe;
      ssize_t more;
      do more = ::read(fd, &probe, 1);
      while (more < 0 && errno == EINTR);
      if (more < 0)
        throw Error(path, std::string("read failed (") + std::strerror(errno) + ")",
                    Error::Kind::cannot_read);
      if (more == 0) break;
      if (bytes.size() >= max_bytes) throw Error(path, cap_message());
      bytes.resize(std::min(max_bytes, std::max<std::size_t>(2 * bytes.size(), 1 << 16)));
      bytes[done++] = probe;
      continue;
    }
    const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      throw Error(path, std::string("read failed (") + std::strerror(errno) + ")", Error::Kind::cannot_read);
    if (n == 0) break;
    done += static_cast<std::size_t>(n);
  }
  bytes.resize(done);
  if (bytes.empty()) throw Error(path, "file is empty");
  return bytes;
}

}  // namespace airbrush
