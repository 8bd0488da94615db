// Writer for ParaView collection files (.pvd): a list of .vtu frames with their times, so that a
// dynamics run or an optimization history plays as an animation.
#ifndef SYMMAT_IO_WRITE_PVD_H_
#define SYMMAT_IO_WRITE_PVD_H_

#include <string>
#include <utility>
#include <vector>

namespace symmat {

// Writes `path` listing each (time, file) pair in order; file names are written as given, so
// make them relative to the directory of `path`. Written atomically (see WriteFileAtomically()).
// On failure (a non-finite time, an empty file name, an unwritable path) returns false and sets
// *error to a message naming the path.
bool WritePvd(const std::string& path,
              const std::vector<std::pair<double, std::string>>& time_and_file, std::string* error);

}  // namespace symmat

#endif  // SYMMAT_IO_WRITE_PVD_H_
