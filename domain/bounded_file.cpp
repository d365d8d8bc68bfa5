#include "domain/bounded_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "domain/error.h"

namespace rcll::domain {

std::string read_bounded_file(const std::string& path, const std::string& what, std::size_t max_bytes) {
  auto fail = [&](const std::string& msg) -> InputError { return InputError(format_location(path, 0, 0, "", msg)); };
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw fail("cannot open " + what + ": " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw fail("cannot read " + what + ": not a regular file");
  // O_NONBLOCK: a FIFO swapped in after the stat must not block the open.
  int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw fail("cannot open " + what + ": " + std::strerror(errno));
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw fail("cannot read " + what + ": not a regular file");
  }
  auto too_big = [&] {
    return fail(what + " is larger than the limit of " + std::to_string(max_bytes) + " bytes");
  };
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) {
    ::close(fd);
    throw too_big();
  }
  std::string out;
  out.reserve(static_cast<std::size_t>(st.st_size));
  char buf[1 << 16];
  while (true) {
    ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      int e = errno;
      ::close(fd);
      throw fail("cannot read " + what + ": " + std::strerror(e));
    }
    if (n == 0) break;
    if (out.size() + static_cast<std::size_t>(n) > max_bytes) {  // the file grew while being read
      ::close(fd);
      throw too_big();
    }
    out.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return out;
}

}  // namespace rcll::domain
