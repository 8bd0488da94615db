#include "symmat/io/write_pvd.h"

#include <charconv>
#include <cmath>
#include <new>

#include "symmat/io/atomic_file.h"
#include "symmat/io/xml_text.h"

namespace symmat {

namespace {

using io_internal::EscapeXml;

bool Write(const std::string& path,
           const std::vector<std::pair<double, std::string>>& time_and_file, std::string* error) {
  std::string out = "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (size_t i = 0; i < time_and_file.size(); ++i) {
    const auto& [time, file] = time_and_file[i];
    if (!std::isfinite(time) || file.empty()) {
      *error = path + ": frame " + std::to_string(i) + " has a non-finite time or no file name";
      return false;
    }
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), time);
    out += "    <DataSet timestep=\"" + std::string(buffer, result.ptr) +
           "\" group=\"\" part=\"0\" file=\"" + EscapeXml(file) + "\"/>\n";
  }
  out += "  </Collection>\n</VTKFile>\n";
  return WriteFileAtomically(path, out, error);
}

}  // namespace

bool WritePvd(const std::string& path,
              const std::vector<std::pair<double, std::string>>& time_and_file,
              std::string* error) {
  try {
    return Write(path, time_and_file, error);
  } catch (const std::bad_alloc&) {
    *error = path + ": out of memory while formatting the file";
    return false;
  }
}

}  // namespace symmat
