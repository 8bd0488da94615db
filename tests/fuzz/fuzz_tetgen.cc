// libFuzzer target: ParseTetgen() on arbitrary bytes, split at the first NUL byte into the .node
// and the .ele contents (no NUL: all .node, empty .ele), then ValidateMesh() on what it accepts.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "symmat/io/read_tetgen.h"
#include "symmat/mesh/validate_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const size_t split = bytes.find('\0');
  const std::string node = bytes.substr(0, split);
  const std::string ele = split == std::string::npos ? std::string() : bytes.substr(split + 1);
  symmat::TetMesh mesh;
  std::vector<std::string> notes;
  std::string error;
  if (symmat::ParseTetgen(node, "fuzz.node", ele, "fuzz.ele", &mesh, &notes, &error)) {
    symmat::MeshValidationReport report;
    symmat::ValidateMesh("fuzz.node", &mesh, &report, &error);
  }
  return 0;
}
