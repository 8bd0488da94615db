#include "symmat/io/read_mesh.h"

#include <cctype>

#include "symmat/io/read_gmsh.h"
#include "symmat/io/read_medit.h"
#include "symmat/io/read_tetgen.h"
#include "symmat/io/read_vtu.h"
#include "symmat/mesh/validate_mesh.h"

namespace symmat {

namespace {

std::string LowercaseExtension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string extension = path.substr(dot);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

}  // namespace

bool ReadMesh(const std::string& path, TetMesh* mesh, std::vector<std::string>* notes,
              std::string* error) {
  const std::string extension = LowercaseExtension(path);
  std::vector<std::string> reader_notes;
  TetMesh read;
  bool ok = false;
  if (extension == ".msh") {
    ok = ReadGmshMsh(path, &read, &reader_notes, error);
  } else if (extension == ".node" || extension == ".ele") {
    ok = ReadTetgen(path, &read, &reader_notes, error);
  } else if (extension == ".mesh") {
    ok = ReadMedit(path, &read, &reader_notes, error);
  } else if (extension == ".vtu") {
    ok = ReadVtu(path, &read, nullptr, nullptr, error);
  } else {
    *error = path + ": unknown mesh format '" + extension +
             "' (supported: .msh, .node/.ele, .mesh, .vtu)";
    return false;
  }
  if (!ok) return false;
  MeshValidationReport report;
  if (!ValidateMesh(path, &read, &report, error)) return false;
  if (notes != nullptr) {
    notes->insert(notes->end(), reader_notes.begin(), reader_notes.end());
    notes->insert(notes->end(), report.warnings.begin(), report.warnings.end());
  }
  *mesh = std::move(read);
  return true;
}

}  // namespace symmat
