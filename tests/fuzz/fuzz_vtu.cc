// libFuzzer target: ParseVtu() on arbitrary bytes, then ValidateMesh() on what it accepts.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "symmat/io/read_vtu.h"
#include "symmat/mesh/validate_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  symmat::TetMesh mesh;
  std::vector<symmat::VtuField> point_data, cell_data;
  std::string error;
  if (symmat::ParseVtu(bytes, "fuzz.vtu", &mesh, &point_data, &cell_data, &error)) {
    symmat::MeshValidationReport report;
    symmat::ValidateMesh("fuzz.vtu", &mesh, &report, &error);
  }
  return 0;
}
