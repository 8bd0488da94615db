// Reads a whole file into memory. Every reader in symmat/io parses from a byte string (so that
// the same code runs under the fuzzers), and this is the one place that touches the file system
// on the way in.
#ifndef SYMMAT_IO_READ_FILE_H_
#define SYMMAT_IO_READ_FILE_H_

#include <string>

namespace symmat {

// Stores the contents of `path` in *bytes. On failure returns false and sets *error to a message
// naming the path and the reason (missing file, permission, read error).
bool ReadFileToString(const std::string& path, std::string* bytes, std::string* error);

}  // namespace symmat

#endif  // SYMMAT_IO_READ_FILE_H_
