// SPDX-License-Identifier: BSD-3-Clause
#include "atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace sketch::detail {

std::filesystem::path folder_of(const std::filesystem::path& path) {
  const auto parent = path.parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::string name = path.string();
  const std::filesystem::path folder = folder_of(path);
  std::string temp_name(".");
  temp_name.append(path.filename().string()).append(".XXXXXX");
  std::string temp = (folder / temp_name).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0)
    throw std::runtime_error(
        name + ": cannot create a temporary file next to it: " + std::strerror(errno));
  auto give_up = [&](const std::string& what) {
    const int err = errno;
    ::close(fd);
    ::unlink(temp.c_str());
    throw std::runtime_error(name + ": " + what + ": " + std::strerror(err));
  };
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      give_up("writing failed");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) give_up("flushing failed");
  // mkstemp makes 0600: keep the mode of the file being replaced, or make an ordinary 0644.
  struct stat old {};
  ::fchmod(fd, ::stat(path.c_str(), &old) == 0 ? (old.st_mode & 07777) : 0644);
  if (::close(fd) != 0) {
    ::unlink(temp.c_str());
    throw std::runtime_error(name + ": closing failed: " + std::strerror(errno));
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    throw std::runtime_error(name + ": cannot replace the file: " + std::strerror(err));
  }
}

}  // namespace sketch::detail
