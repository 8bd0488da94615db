#include "symmat/io/read_medit.h"

#include <cctype>
#include <cmath>
#include <limits>
#include <new>
#include <string_view>

#include "symmat/io/read_file.h"
#include "symmat/io/text_scanner.h"

namespace symmat {

namespace {

using io_internal::Quote;

// Sections that are skipped, with the number of tokens per entry.
struct SkippedSection {
  const char* name;
  int tokens_each;
};
constexpr SkippedSection kSkippedSections[] = {
    {"Edges", 3},
    {"Triangles", 4},
    {"Quadrilaterals", 5},
    {"Hexahedra", 9},
    {"Prisms", 7},
    {"Pyramids", 6},
    {"Corners", 1},
    {"RequiredVertices", 1},
    {"Ridges", 1},
    {"RequiredEdges", 1},
    {"RequiredTriangles", 1},
    {"RequiredQuadrilaterals", 1},
    {"Normals", 3},
    {"NormalAtVertices", 2},
    {"Tangents", 3},
    {"TangentAtVertices", 2},
    {"TangentAtEdges", 3},
    {"NormalAtTriangleVertices", 3},
    {"EdgesP2", 4},
    {"TrianglesP2", 7},
    {"TetrahedraP2", 11},
};

bool SameKeyword(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i]))) {
      return false;
    }
  }
  return true;
}

class MeditParser {
 public:
  MeditParser(const std::string& bytes, const std::string& source, std::string* error)
      : scanner_(bytes, '#', source, error) {}

  bool Parse(TetMesh* mesh, std::vector<std::string>* notes);

 private:
  bool Fail(const std::string& message) const { return scanner_.Fail(message); }

  // The entry count after a section keyword; each entry has `tokens_each` tokens of at least
  // 2 bytes.
  bool ReadCount(const std::string& section, int tokens_each, int64_t* count) {
    if (!scanner_.ReadInt(count, "the number of " + section)) return false;
    if (*count < 0 || *count > std::numeric_limits<int>::max() ||
        static_cast<uint64_t>(*count) > scanner_.remaining() / (2 * tokens_each)) {
      return Fail("number of " + section + " " + std::to_string(*count) +
                  " is out of range for this file");
    }
    return true;
  }

  bool ParseHeader();
  bool ParseVertices();
  bool ParseTetrahedra();

  io_internal::TokenReader scanner_;
  bool have_vertices_ = false;
  bool have_tetrahedra_ = false;
  std::vector<double> coordinates_;
  std::vector<int64_t> tets_;
  std::vector<int> tet_lines_;
};

bool MeditParser::ParseHeader() {
  std::string_view token;
  if (!scanner_.NextToken(&token) || !SameKeyword(token, "MeshVersionFormatted")) {
    return Fail("not a Medit file: expected MeshVersionFormatted at the start");
  }
  int64_t version = 0;
  if (!scanner_.ReadInt(&version, "the format version")) return false;
  if (version < 1 || version > 4) {
    return Fail("unsupported MeshVersionFormatted " + std::to_string(version));
  }
  if (!scanner_.NextToken(&token) || !SameKeyword(token, "Dimension")) {
    return Fail("expected Dimension after MeshVersionFormatted");
  }
  int64_t dimension = 0;
  if (!scanner_.ReadInt(&dimension, "the dimension")) return false;
  if (dimension != 3) return Fail("dimension " + std::to_string(dimension) + " is not 3");
  return true;
}

bool MeditParser::ParseVertices() {
  if (have_vertices_) return Fail("a second Vertices section");
  have_vertices_ = true;
  int64_t count = 0;
  if (!ReadCount("Vertices", 4, &count)) return false;
  coordinates_.reserve(3 * count);
  for (int64_t i = 0; i < count; ++i) {
    for (int d = 0; d < 3; ++d) {
      double x = 0;
      if (!scanner_.ReadDouble(&x, "a coordinate of vertex " + std::to_string(i + 1))) return false;
      if (!std::isfinite(x)) {
        return Fail("vertex " + std::to_string(i + 1) + " has a non-finite coordinate");
      }
      coordinates_.push_back(x);
    }
    int64_t reference = 0;
    if (!scanner_.ReadInt(&reference, "the reference of vertex " + std::to_string(i + 1))) {
      return false;
    }
  }
  return true;
}

bool MeditParser::ParseTetrahedra() {
  if (have_tetrahedra_) return Fail("a second Tetrahedra section");
  have_tetrahedra_ = true;
  int64_t count = 0;
  if (!ReadCount("Tetrahedra", 5, &count)) return false;
  tets_.reserve(4 * count);
  tet_lines_.reserve(count);
  for (int64_t i = 0; i < count; ++i) {
    for (int j = 0; j < 4; ++j) {
      int64_t vertex = 0;
      if (!scanner_.ReadInt(&vertex, "a vertex of tetrahedron " + std::to_string(i + 1))) {
        return false;
      }
      tets_.push_back(vertex);
    }
    tet_lines_.push_back(scanner_.line());
    int64_t reference = 0;
    if (!scanner_.ReadInt(&reference, "the reference of tetrahedron " + std::to_string(i + 1))) {
      return false;
    }
  }
  return true;
}

bool MeditParser::Parse(TetMesh* mesh, std::vector<std::string>* notes) {
  if (!ParseHeader()) return false;
  std::vector<std::string> skipped;
  std::string_view token;
  while (scanner_.NextToken(&token) && !SameKeyword(token, "End")) {
    if (SameKeyword(token, "Vertices")) {
      if (!ParseVertices()) return false;
      continue;
    }
    if (SameKeyword(token, "Tetrahedra")) {
      if (!ParseTetrahedra()) return false;
      continue;
    }
    const SkippedSection* section = nullptr;
    for (const SkippedSection& s : kSkippedSections) {
      if (SameKeyword(token, s.name)) section = &s;
    }
    if (section == nullptr) return Fail("unknown section " + Quote(token));
    int64_t count = 0;
    if (!ReadCount(section->name, section->tokens_each, &count)) return false;
    for (int64_t i = 0; i < count * section->tokens_each; ++i) {
      double ignored = 0;
      if (!scanner_.ReadDouble(&ignored, std::string("an entry of ") + section->name)) return false;
    }
    skipped.push_back(scanner_.source() + ": skipped " + std::to_string(count) + " " +
                      section->name);
  }
  if (!have_vertices_) return Fail("missing section Vertices");
  if (!have_tetrahedra_) return Fail("missing section Tetrahedra");
  const int64_t num_vertices = static_cast<int64_t>(coordinates_.size() / 3);
  Eigen::MatrixX4i T(static_cast<Eigen::Index>(tet_lines_.size()), 4);
  for (Eigen::Index e = 0; e < T.rows(); ++e) {
    for (int j = 0; j < 4; ++j) {
      const int64_t vertex = tets_[4 * e + j];
      if (vertex < 1 || vertex > num_vertices) {
        return scanner_.FailAt(tet_lines_[e],
                               "tetrahedron " + std::to_string(e + 1) + " references vertex " +
                                   std::to_string(vertex) + ", but there are " +
                                   std::to_string(num_vertices) + " vertices (numbered from 1)");
      }
      T(e, j) = static_cast<int>(vertex - 1);
    }
  }
  mesh->V = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
      coordinates_.data(), num_vertices, 3);
  mesh->T = std::move(T);
  if (notes != nullptr) notes->insert(notes->end(), skipped.begin(), skipped.end());
  return true;
}

}  // namespace

bool ParseMedit(const std::string& bytes, const std::string& source_name, TetMesh* mesh,
                std::vector<std::string>* notes, std::string* error) {
  try {
    MeditParser parser(bytes, source_name, error);
    return parser.Parse(mesh, notes);
  } catch (const std::bad_alloc&) {
    *error = source_name + ": out of memory while reading the mesh";
    return false;
  }
}

bool ReadMedit(const std::string& path, TetMesh* mesh, std::vector<std::string>* notes,
               std::string* error) {
  std::string bytes;
  return ReadFileToString(path, &bytes, error) && ParseMedit(bytes, path, mesh, notes, error);
}

}  // namespace symmat
