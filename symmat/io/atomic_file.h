// Writes a file so that readers never see it half written: the contents go to a temporary file
// next to the target, which is flushed to disk and then renamed over the target. If anything
// fails the temporary file is removed and the target is left as it was. Every writer of symmat
// (VTU, PVD, JSON, CSV) goes through this, so an interrupted optimization never leaves a
// truncated output that a later run or a viewer would trip over.
#ifndef SYMMAT_IO_ATOMIC_FILE_H_
#define SYMMAT_IO_ATOMIC_FILE_H_

#include <string>

namespace symmat {

// Replaces (or creates) `path` with `contents`. The temporary file is `path + ".tmp-XXXXXX"` in
// the same directory, created with mode 0666 minus the umask. On failure returns false, sets
// *error to a message naming `path` and the reason, and leaves no temporary file behind.
bool WriteFileAtomically(const std::string& path, const std::string& contents, std::string* error);

}  // namespace symmat

#endif  // SYMMAT_IO_ATOMIC_FILE_H_
