#include "symmat/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>

namespace symmat {

namespace {

// A name that is unlikely to be taken; O_EXCL on open settles any collision.
std::string TemporaryName(const std::string& path, int attempt) {
  static std::atomic<unsigned> counter{0};
  const unsigned long long stamp =
      static_cast<unsigned long long>(std::chrono::steady_clock::now().time_since_epoch().count()) ^
      (static_cast<unsigned long long>(getpid()) << 32) ^ counter.fetch_add(1) ^
      (static_cast<unsigned long long>(attempt) << 48);
  char suffix[16];
  std::snprintf(suffix, sizeof(suffix), "%06llx", stamp & 0xffffffULL);
  return path + ".tmp-" + suffix;
}

bool WriteAll(int fd, const std::string& contents) {
  size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    written += static_cast<size_t>(n);
  }
  return true;
}

}  // namespace

bool WriteFileAtomically(const std::string& path, const std::string& contents, std::string* error) {
  std::string temp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temp = TemporaryName(path, attempt);
    fd = open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    *error = path + ": cannot create temporary file " + temp + ": " + std::strerror(errno);
    return false;
  }
  const char* failed_step = nullptr;
  int reason = 0;
  if (!WriteAll(fd, contents)) {
    failed_step = "write";
    reason = errno;
  } else if (fsync(fd) != 0) {
    failed_step = "fsync";
    reason = errno;
  }
  if (close(fd) != 0 && failed_step == nullptr) {
    failed_step = "close";
    reason = errno;
  }
  if (failed_step == nullptr && std::rename(temp.c_str(), path.c_str()) != 0) {
    failed_step = "rename";
    reason = errno;
  }
  if (failed_step != nullptr) {
    unlink(temp.c_str());
    *error = path + ": " + failed_step + " failed: " + std::strerror(reason);
    return false;
  }
  return true;
}

}  // namespace symmat
