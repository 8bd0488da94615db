#include "symmat/io/read_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <new>

namespace symmat {

bool ReadFileToString(const std::string& path, std::string* bytes, std::string* error) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    *error = path + ": cannot open: " + std::strerror(errno);
    return false;
  }
  bytes->clear();
  char buffer[1 << 16];
  bool ok = true;
  try {
    size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof(buffer), file)) > 0) bytes->append(buffer, n);
    if (std::ferror(file)) {
      *error = path + ": read error: " + std::strerror(errno);
      ok = false;
    }
  } catch (const std::bad_alloc&) {
    *error = path + ": file too large to read into memory";
    ok = false;
  }
  std::fclose(file);
  if (!ok) bytes->clear();
  return ok;
}

}  // namespace symmat
