// libFuzzer target: ParseMedit() on arbitrary bytes, then ValidateMesh() on what it accepts.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "symmat/io/read_medit.h"
#include "symmat/mesh/validate_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  symmat::TetMesh mesh;
  std::vector<std::string> notes;
  std::string error;
  if (symmat::ParseMedit(bytes, "fuzz.mesh", &mesh, &notes, &error)) {
    symmat::MeshValidationReport report;
    symmat::ValidateMesh("fuzz.mesh", &mesh, &report, &error);
  }
  return 0;
}
