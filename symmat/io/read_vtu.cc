#include "symmat/io/read_vtu.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <string_view>

#include "symmat/io/base64.h"
#include "symmat/io/read_file.h"
#include "symmat/io/text_scanner.h"
#include "symmat/io/xml_text.h"

namespace symmat {

namespace {

using io_internal::ParseDouble;
using io_internal::ParseInt64;
using io_internal::Quote;

constexpr int64_t kVtkTetra = 10;
constexpr int64_t kMaxComponents = 1024;

struct ScalarType {
  const char* name;
  int size;
  bool is_float;
  bool is_signed;
};
constexpr ScalarType kScalarTypes[] = {
    {"Int8", 1, false, true},    {"UInt8", 1, false, false},  {"Int16", 2, false, true},
    {"UInt16", 2, false, false}, {"Int32", 4, false, true},   {"UInt32", 4, false, false},
    {"Int64", 8, false, true},   {"UInt64", 8, false, false}, {"Float32", 4, true, true},
    {"Float64", 8, true, true},
};

struct Attribute {
  std::string_view name;
  std::string value;
};

struct Tag {
  std::string_view name;
  bool closing = false;
  bool self_closing = false;
  std::vector<Attribute> attributes;
  size_t begin = 0;  // offset of '<'
  size_t end = 0;    // offset after '>'

  const std::string* Find(std::string_view attribute) const {
    for (const Attribute& a : attributes) {
      if (a.name == attribute) return &a.value;
    }
    return nullptr;
  }
};

// The numbers of one DataArray, integers kept exact.
struct ArrayValues {
  bool is_float = false;
  std::vector<double> reals;
  std::vector<int64_t> integers;
  size_t size() const { return is_float ? reals.size() : integers.size(); }
  double Real(size_t i) const { return is_float ? reals[i] : static_cast<double>(integers[i]); }
};

bool IsSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }
bool IsNameChar(char c) {
  return !IsSpace(c) && c != '/' && c != '>' && c != '=' && c != '<' && c != '"' && c != '\'';
}

bool IsLittleEndian() {
  const uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

class VtuParser {
 public:
  VtuParser(const std::string& bytes, const std::string& source, std::string* error)
      : xml_(bytes), source_(source), error_(error) {}

  bool Parse(TetMesh* mesh, std::vector<VtuField>* point_data, std::vector<VtuField>* cell_data);

 private:
  int LineAt(size_t offset) const {
    offset = std::min(offset, xml_.size());
    return 1 + static_cast<int>(std::count(xml_.begin(), xml_.begin() + offset, '\n'));
  }
  bool FailAt(size_t offset, const std::string& message) {
    *error_ = io_internal::AtLine(source_, LineAt(offset), message);
    return false;
  }

  // Reads the next element tag at or after pos_, skipping text, comments, declarations and
  // processing instructions. Returns false at the end of the input (with *at_end) or on a
  // malformed tag.
  bool NextTag(Tag* tag, bool* at_end);
  bool ParseVtkFile(const Tag& tag);
  bool ParsePiece(const Tag& tag);
  bool ReadCount(const Tag& tag, const char* attribute, int64_t* value);
  // Reads the DataArray `tag` into *values; `expected` < 0 accepts any count.
  bool ReadDataArray(const Tag& tag, const std::string& what, int64_t expected, int64_t* components,
                     ArrayValues* values);
  bool DecodeAscii(std::string_view text, size_t text_offset, const std::string& what,
                   const ScalarType& type, ArrayValues* values);
  bool DecodeBinary(std::string_view text, size_t text_offset, const std::string& what,
                    const ScalarType& type, ArrayValues* values);
  bool BuildCells(TetMesh* mesh);

  std::string_view xml_;
  const std::string& source_;
  std::string* error_;
  size_t pos_ = 0;

  bool swap_ = false;
  bool header64_ = false;
  bool have_piece_ = false;
  int64_t num_points_ = 0;
  int64_t num_cells_ = 0;
  bool have_points_ = false;
  ArrayValues points_;
  // connectivity, offsets, types, and where each was read.
  ArrayValues cell_arrays_[3];
  size_t cell_array_offsets_[3] = {0, 0, 0};
  bool have_cell_array_[3] = {false, false, false};
};

bool VtuParser::NextTag(Tag* tag, bool* at_end) {
  *at_end = false;
  while (true) {
    const size_t open = xml_.find('<', pos_);
    if (open == std::string_view::npos) {
      *at_end = true;
      return false;
    }
    std::string_view skip_to;
    if (xml_.substr(open, 4) == "<!--") {
      skip_to = "-->";
    } else if (xml_.substr(open, 2) == "<?") {
      skip_to = "?>";
    } else if (xml_.substr(open, 2) == "<!") {
      skip_to = ">";
    }
    if (!skip_to.empty()) {
      const size_t close = xml_.find(skip_to, open + 2);
      if (close == std::string_view::npos) return FailAt(open, "unterminated markup");
      pos_ = close + skip_to.size();
      continue;
    }
    *tag = Tag();
    tag->begin = open;
    size_t i = open + 1;
    if (i < xml_.size() && xml_[i] == '/') {
      tag->closing = true;
      ++i;
    }
    const size_t name_begin = i;
    while (i < xml_.size() && IsNameChar(xml_[i])) ++i;
    tag->name = xml_.substr(name_begin, i - name_begin);
    if (tag->name.empty()) return FailAt(open, "malformed tag");
    while (true) {
      while (i < xml_.size() && IsSpace(xml_[i])) ++i;
      if (i >= xml_.size()) return FailAt(open, "unterminated tag <" + std::string(tag->name));
      if (xml_[i] == '>') {
        ++i;
        break;
      }
      if (xml_.substr(i, 2) == "/>") {
        tag->self_closing = true;
        i += 2;
        break;
      }
      const size_t attribute_begin = i;
      while (i < xml_.size() && IsNameChar(xml_[i])) ++i;
      const std::string_view name = xml_.substr(attribute_begin, i - attribute_begin);
      while (i < xml_.size() && IsSpace(xml_[i])) ++i;
      if (name.empty() || i >= xml_.size() || xml_[i] != '=') {
        return FailAt(attribute_begin, "malformed attribute in <" + std::string(tag->name) + ">");
      }
      ++i;
      while (i < xml_.size() && IsSpace(xml_[i])) ++i;
      if (i >= xml_.size() || (xml_[i] != '"' && xml_[i] != '\'')) {
        return FailAt(attribute_begin, "attribute " + std::string(name) + " is not quoted");
      }
      const size_t close = xml_.find(xml_[i], i + 1);
      if (close == std::string_view::npos) {
        return FailAt(attribute_begin, "unterminated value of attribute " + std::string(name));
      }
      tag->attributes.push_back(
          {name, io_internal::UnescapeXml(xml_.substr(i + 1, close - i - 1))});
      i = close + 1;
    }
    tag->end = i;
    pos_ = i;
    return true;
  }
}

bool VtuParser::ParseVtkFile(const Tag& tag) {
  const std::string* type = tag.Find("type");
  if (type == nullptr || *type != "UnstructuredGrid") {
    return FailAt(tag.begin, "not an unstructured grid (VTKFile type is " +
                                 (type == nullptr ? std::string("missing") : Quote(*type)) + ")");
  }
  const std::string* byte_order = tag.Find("byte_order");
  if (byte_order != nullptr && *byte_order != "LittleEndian" && *byte_order != "BigEndian") {
    return FailAt(tag.begin, "unknown byte_order " + Quote(*byte_order));
  }
  const bool file_little = byte_order == nullptr || *byte_order == "LittleEndian";
  swap_ = file_little != IsLittleEndian();
  const std::string* header_type = tag.Find("header_type");
  if (header_type != nullptr && *header_type != "UInt32" && *header_type != "UInt64") {
    return FailAt(tag.begin, "unsupported header_type " + Quote(*header_type));
  }
  header64_ = header_type != nullptr && *header_type == "UInt64";
  const std::string* compressor = tag.Find("compressor");
  if (compressor != nullptr && !compressor->empty()) {
    return FailAt(tag.begin, "compressed data (" + *compressor + ") is not supported");
  }
  return true;
}

bool VtuParser::ReadCount(const Tag& tag, const char* attribute, int64_t* value) {
  const std::string* text = tag.Find(attribute);
  if (text == nullptr) return FailAt(tag.begin, std::string("Piece has no ") + attribute);
  if (!ParseInt64(*text, value) || *value < 0 || *value > std::numeric_limits<int>::max() ||
      static_cast<uint64_t>(*value) > xml_.size()) {
    return FailAt(tag.begin, std::string("invalid ") + attribute + " " + Quote(*text));
  }
  return true;
}

bool VtuParser::ParsePiece(const Tag& tag) {
  if (have_piece_) return FailAt(tag.begin, "more than one Piece (not supported)");
  have_piece_ = true;
  return ReadCount(tag, "NumberOfPoints", &num_points_) &&
         ReadCount(tag, "NumberOfCells", &num_cells_);
}

bool VtuParser::DecodeAscii(std::string_view text, size_t text_offset, const std::string& what,
                            const ScalarType& type, ArrayValues* values) {
  io_internal::TextScanner scanner(text);
  std::string_view token;
  while (scanner.NextToken(&token)) {
    bool ok = false;
    if (type.is_float) {
      double value = 0;
      ok = ParseDouble(token, &value);
      values->reals.push_back(value);
    } else {
      int64_t value = 0;
      ok = ParseInt64(token, &value) && (type.is_signed || value >= 0);
      values->integers.push_back(value);
    }
    if (!ok) {
      return FailAt(text_offset + scanner.offset(),
                    what + ": " + Quote(token) + " is not a valid " + type.name);
    }
  }
  return true;
}

bool VtuParser::DecodeBinary(std::string_view text, size_t text_offset, const std::string& what,
                             const ScalarType& type, ArrayValues* values) {
  std::string bytes;
  if (!io_internal::Base64Decode(text, &bytes)) {
    return FailAt(text_offset, what + ": invalid base64 data");
  }
  const size_t header_size = header64_ ? 8 : 4;
  auto load = [this](const char* source, size_t size, void* value) {
    unsigned char buffer[8];
    std::memcpy(buffer, source, size);
    if (swap_) std::reverse(buffer, buffer + size);
    std::memcpy(value, buffer, size);
  };
  if (bytes.size() < header_size) return FailAt(text_offset, what + ": missing binary header");
  uint64_t num_bytes = 0;
  if (header64_) {
    load(bytes.data(), 8, &num_bytes);
  } else {
    uint32_t small = 0;
    load(bytes.data(), 4, &small);
    num_bytes = small;
  }
  if (num_bytes > bytes.size() - header_size || num_bytes % type.size != 0) {
    return FailAt(text_offset, what + ": the header announces " + std::to_string(num_bytes) +
                                   " bytes, but " + std::to_string(bytes.size() - header_size) +
                                   " follow (or not a whole number of " + type.name + ")");
  }
  const size_t count = num_bytes / type.size;
  const char* data = bytes.data() + header_size;
  for (size_t i = 0; i < count; ++i) {
    const char* p = data + i * type.size;
    if (type.is_float) {
      double value = 0;
      if (type.size == 4) {
        float single = 0;
        load(p, 4, &single);
        value = single;
      } else {
        load(p, 8, &value);
      }
      values->reals.push_back(value);
      continue;
    }
    uint64_t raw = 0;
    load(p, type.size, &raw);  // the low bytes on a little-endian host
    if (!IsLittleEndian()) raw >>= 8 * (8 - type.size);
    int64_t value = 0;
    if (type.is_signed && type.size < 8 && (raw >> (8 * type.size - 1)) != 0) {
      value = static_cast<int64_t>(raw | (~uint64_t{0} << (8 * type.size)));
    } else if (!type.is_signed &&
               raw > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) {
      return FailAt(text_offset, what + ": value " + std::to_string(raw) + " is too large");
    } else {
      value = static_cast<int64_t>(raw);
    }
    values->integers.push_back(value);
  }
  return true;
}

bool VtuParser::ReadDataArray(const Tag& tag, const std::string& what, int64_t expected,
                              int64_t* components, ArrayValues* values) {
  const std::string* type_name = tag.Find("type");
  const ScalarType* type = nullptr;
  for (const ScalarType& t : kScalarTypes) {
    if (type_name != nullptr && *type_name == t.name) type = &t;
  }
  if (type == nullptr) {
    return FailAt(tag.begin,
                  what + ": unsupported type " +
                      (type_name == nullptr ? std::string("(missing)") : Quote(*type_name)));
  }
  *components = 1;
  if (const std::string* text = tag.Find("NumberOfComponents")) {
    if (!ParseInt64(*text, components) || *components < 1 || *components > kMaxComponents) {
      return FailAt(tag.begin, what + ": invalid NumberOfComponents " + Quote(*text));
    }
  }
  const std::string* format = tag.Find("format");
  const bool binary = format != nullptr && *format == "binary";
  if (format == nullptr || (*format != "ascii" && !binary)) {
    return FailAt(tag.begin, what + ": unsupported format " +
                                 (format == nullptr ? std::string("(missing)") : Quote(*format)) +
                                 " (only ascii and inline binary)");
  }
  std::string_view text;
  if (!tag.self_closing) {
    const size_t close = xml_.find("</DataArray>", tag.end);
    if (close == std::string_view::npos) return FailAt(tag.begin, what + ": not closed");
    text = xml_.substr(tag.end, close - tag.end);
    pos_ = close + std::strlen("</DataArray>");
  }
  values->is_float = type->is_float;
  const bool ok = binary ? DecodeBinary(text, tag.end, what, *type, values)
                         : DecodeAscii(text, tag.end, what, *type, values);
  if (!ok) return false;
  if (expected >= 0 && values->size() != static_cast<uint64_t>(expected) * *components) {
    return FailAt(tag.begin, what + ": expected " + std::to_string(expected * *components) +
                                 " values, found " + std::to_string(values->size()));
  }
  return true;
}

bool VtuParser::BuildCells(TetMesh* mesh) {
  static const char* kNames[3] = {"connectivity", "offsets", "types"};
  for (int a = 0; a < 3; ++a) {
    if (!have_cell_array_[a]) {
      *error_ = source_ + ": missing DataArray '" + kNames[a] + "' in Cells";
      return false;
    }
    if (cell_arrays_[a].is_float) {
      return FailAt(cell_array_offsets_[a],
                    std::string("DataArray '") + kNames[a] + "' must have an integer type");
    }
  }
  const std::vector<int64_t>& connectivity = cell_arrays_[0].integers;
  const std::vector<int64_t>& offsets = cell_arrays_[1].integers;
  const std::vector<int64_t>& types = cell_arrays_[2].integers;
  for (int64_t c = 0; c < num_cells_; ++c) {
    if (types[c] != kVtkTetra) {
      return FailAt(cell_array_offsets_[2], "DataArray 'types': cell " + std::to_string(c) +
                                                " has type " + std::to_string(types[c]) +
                                                "; only tetra (10) is supported");
    }
    if (offsets[c] != 4 * (c + 1)) {
      return FailAt(cell_array_offsets_[1], "DataArray 'offsets': cell " + std::to_string(c) +
                                                " ends at " + std::to_string(offsets[c]) +
                                                ", expected " + std::to_string(4 * (c + 1)) +
                                                " for 4-node tetra");
    }
  }
  if (connectivity.size() != 4 * static_cast<uint64_t>(num_cells_)) {
    return FailAt(cell_array_offsets_[0], "DataArray 'connectivity': expected " +
                                              std::to_string(4 * num_cells_) + " values, found " +
                                              std::to_string(connectivity.size()));
  }
  mesh->T.resize(num_cells_, 4);
  for (int64_t c = 0; c < num_cells_; ++c) {
    for (int j = 0; j < 4; ++j) {
      const int64_t n = connectivity[4 * c + j];
      if (n < 0 || n >= num_points_) {
        return FailAt(cell_array_offsets_[0], "DataArray 'connectivity': cell " +
                                                  std::to_string(c) + " references point " +
                                                  std::to_string(n) + ", but there are " +
                                                  std::to_string(num_points_) + " points");
      }
      mesh->T(c, j) = static_cast<int>(n);
    }
  }
  return true;
}

bool VtuParser::Parse(TetMesh* mesh, std::vector<VtuField>* point_data,
                      std::vector<VtuField>* cell_data) {
  Tag tag;
  bool at_end = false;
  if (!NextTag(&tag, &at_end)) {
    return at_end ? FailAt(0, "not a VTK XML file (no VTKFile element)") : false;
  }
  if (tag.name != "VTKFile" || tag.closing) {
    return FailAt(tag.begin,
                  "not a VTK XML file (first element is <" + std::string(tag.name) + ">)");
  }
  if (!ParseVtkFile(tag)) return false;

  std::string_view section;
  bool closed = false;
  while (NextTag(&tag, &at_end)) {
    const std::string name(tag.name);
    if (tag.closing) {
      if (name == section) section = {};
      if (name == "VTKFile") {
        closed = true;
        break;
      }
      continue;
    }
    if (name == "Piece") {
      if (!ParsePiece(tag)) return false;
    } else if (name == "PointData" || name == "CellData" || name == "Points" || name == "Cells") {
      if (!have_piece_) return FailAt(tag.begin, "<" + name + "> outside a Piece");
      if (!tag.self_closing) section = tag.name;
    } else if (name == "DataArray") {
      const std::string* array_name = tag.Find("Name");
      const std::string label = array_name == nullptr ? std::string() : *array_name;
      const std::string what =
          "DataArray '" + label + "' in " +
          (section.empty() ? std::string("(no section)") : std::string(section));
      int64_t components = 0;
      if (section == "PointData" || section == "CellData") {
        const bool points = section == "PointData";
        ArrayValues values;
        if (!ReadDataArray(tag, what, points ? num_points_ : num_cells_, &components, &values)) {
          return false;
        }
        VtuField field;
        field.name = label;
        field.values.resize(points ? num_points_ : num_cells_, components);
        for (Eigen::Index r = 0; r < field.values.rows(); ++r) {
          for (Eigen::Index c = 0; c < components; ++c) {
            field.values(r, c) = values.Real(r * components + c);
          }
        }
        (points ? point_data : cell_data)->push_back(std::move(field));
      } else if (section == "Points") {
        if (have_points_) return FailAt(tag.begin, "a second DataArray in Points");
        if (!ReadDataArray(tag, what, num_points_, &components, &points_)) return false;
        if (components != 3) return FailAt(tag.begin, what + ": NumberOfComponents must be 3");
        for (size_t i = 0; i < points_.size(); ++i) {
          if (!std::isfinite(points_.Real(i))) {
            return FailAt(tag.begin, what + ": coordinate " + std::to_string(i) + " is not finite");
          }
        }
        have_points_ = true;
      } else if (section == "Cells") {
        int a = -1;
        if (label == "connectivity") a = 0;
        if (label == "offsets") a = 1;
        if (label == "types") a = 2;
        if (a < 0)
          return FailAt(tag.begin, what + ": unexpected array (polyhedra are not supported)");
        if (have_cell_array_[a]) return FailAt(tag.begin, what + ": appears twice");
        cell_array_offsets_[a] = tag.begin;
        if (!ReadDataArray(tag, what, a == 0 ? -1 : num_cells_, &components, &cell_arrays_[a])) {
          return false;
        }
        have_cell_array_[a] = true;
      } else {
        return FailAt(tag.begin, what + ": DataArray outside PointData, CellData, Points, Cells");
      }
    } else if (name == "AppendedData") {
      return FailAt(tag.begin, "appended data is not supported");
    }
  }
  if (!at_end && !closed) return false;
  if (!closed) return FailAt(xml_.size(), "file ends before </VTKFile>");
  if (!have_piece_) return FailAt(xml_.size(), "missing Piece");
  if (!have_points_) {
    *error_ = source_ + ": missing DataArray in Points";
    return false;
  }
  if (!BuildCells(mesh)) return false;
  mesh->V.resize(num_points_, 3);
  for (int64_t n = 0; n < num_points_; ++n) {
    for (int d = 0; d < 3; ++d) mesh->V(n, d) = points_.Real(3 * n + d);
  }
  return true;
}

}  // namespace

bool ParseVtu(const std::string& bytes, const std::string& source_name, TetMesh* mesh,
              std::vector<VtuField>* point_data, std::vector<VtuField>* cell_data,
              std::string* error) {
  try {
    std::vector<VtuField> points, cells;
    VtuParser parser(bytes, source_name, error);
    if (!parser.Parse(mesh, &points, &cells)) return false;
    if (point_data != nullptr) *point_data = std::move(points);
    if (cell_data != nullptr) *cell_data = std::move(cells);
    return true;
  } catch (const std::bad_alloc&) {
    *error = source_name + ": out of memory while reading the mesh";
    return false;
  }
}

bool ReadVtu(const std::string& path, TetMesh* mesh, std::vector<VtuField>* point_data,
             std::vector<VtuField>* cell_data, std::string* error) {
  std::string bytes;
  return ReadFileToString(path, &bytes, error) &&
         ParseVtu(bytes, path, mesh, point_data, cell_data, error);
}

}  // namespace symmat
