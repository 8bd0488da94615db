#include "symmat/io/read_gmsh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <new>
#include <string_view>
#include <utility>

#include "symmat/io/read_file.h"
#include "symmat/io/text_scanner.h"

namespace symmat {

namespace {

using io_internal::ParseDouble;
using io_internal::ParseInt64;
using io_internal::Quote;
using io_internal::TextScanner;

struct ElementType {
  int type;
  int num_nodes;
  const char* name;
};

// The Gmsh element types up to order 5 (gmsh/src/common/GmshDefines.h numbering).
constexpr ElementType kElementTypes[] = {
    {1, 2, "line"},
    {2, 3, "triangle"},
    {3, 4, "quadrangle"},
    {4, 4, "tetrahedron"},
    {5, 8, "hexahedron"},
    {6, 6, "prism"},
    {7, 5, "pyramid"},
    {8, 3, "3-node line"},
    {9, 6, "6-node triangle"},
    {10, 9, "9-node quadrangle"},
    {11, 10, "10-node tetrahedron"},
    {12, 27, "27-node hexahedron"},
    {13, 18, "18-node prism"},
    {14, 14, "14-node pyramid"},
    {15, 1, "point"},
    {16, 8, "8-node quadrangle"},
    {17, 20, "20-node hexahedron"},
    {18, 15, "15-node prism"},
    {19, 13, "13-node pyramid"},
    {20, 9, "9-node incomplete triangle"},
    {21, 10, "10-node triangle"},
    {22, 12, "12-node incomplete triangle"},
    {23, 15, "15-node triangle"},
    {24, 15, "15-node incomplete triangle"},
    {25, 21, "21-node triangle"},
    {26, 4, "4-node line"},
    {27, 5, "5-node line"},
    {28, 6, "6-node line"},
    {29, 20, "20-node tetrahedron"},
    {30, 35, "35-node tetrahedron"},
    {31, 56, "56-node tetrahedron"},
};
constexpr int kTetrahedron = 4;

const ElementType* FindElementType(int64_t type) {
  for (const ElementType& t : kElementTypes) {
    if (t.type == type) return &t;
  }
  return nullptr;
}

class GmshParser {
 public:
  GmshParser(const std::string& bytes, const std::string& source, std::string* error)
      : scanner_(bytes), source_(source), error_(error) {}

  bool Parse(TetMesh* mesh, std::vector<std::string>* notes);

 private:
  // Errors at the line of the last token.
  bool Fail(const std::string& message) {
    *error_ = io_internal::AtLine(source_, scanner_.line(), message);
    return false;
  }
  bool FailAtOffset(size_t offset, const std::string& message) {
    *error_ = source_ + ": byte offset " + std::to_string(offset) + ": " + message;
    return false;
  }

  // Text tokens.
  bool ReadToken(std::string_view* token, const std::string& what);
  bool ReadInt64(int64_t* value, const std::string& what);
  // A count of items that each take at least `min_bytes` of the rest of the file.
  bool ReadCount(int64_t* value, const std::string& what, size_t min_bytes);
  bool ReadDouble(double* value, const std::string& what);
  bool Expect(std::string_view keyword);

  // Binary values at pos_, byte-swapped if the file's byte order is not ours.
  bool ReadBinary(void* value, size_t size, const char* what);
  bool ReadInt32(int32_t* value, const char* what) { return ReadBinary(value, 4, what); }
  bool ReadUInt64(uint64_t* value, const char* what) { return ReadBinary(value, 8, what); }
  bool ReadDoubleBinary(double* value, const char* what) { return ReadBinary(value, 8, what); }
  bool ReadBinaryCount(uint64_t count, size_t bytes_each, const char* what);
  // Starts binary reading after the current line; ends it by moving the text scanner past.
  void BeginBinary() {
    scanner_.SkipLine();
    pos_ = scanner_.offset();
  }
  void EndBinary() { scanner_.Seek(pos_); }

  bool ParseFormat();
  bool SkipSection(std::string_view name);
  bool ParseNodes();
  bool ParseNodesV2Ascii();
  bool ParseNodesV4Ascii();
  bool ParseNodesV2Binary();
  bool ParseNodesV4Binary();
  bool ParseElements();
  bool ParseElementsV2Ascii();
  bool ParseElementsV4Ascii();
  bool ParseElementsV2Binary();
  bool ParseElementsV4Binary();

  // `where` is a line (text) or a byte offset (binary) for messages.
  bool AddNode(uint64_t tag, const double x[3], size_t where);
  bool FinishNodes();
  bool AddTet(uint64_t element_tag, const uint64_t node_tags[4], size_t where);
  bool FailAt(size_t where, const std::string& message) {
    if (binary_) return FailAtOffset(where, message);
    *error_ = io_internal::AtLine(source_, static_cast<int>(where), message);
    return false;
  }
  size_t TextWhere() const { return static_cast<size_t>(scanner_.line()); }

  TextScanner scanner_;
  const std::string& source_;
  std::string* error_;

  bool version4_ = false;
  bool binary_ = false;
  bool swap_ = false;
  size_t pos_ = 0;

  std::vector<double> coordinates_;
  std::vector<std::pair<uint64_t, int>> tag_to_index_;  // sorted by FinishNodes()
  std::vector<size_t> node_where_;
  std::vector<int> tets_;
  std::map<int, int64_t> skipped_;
};

bool GmshParser::ReadToken(std::string_view* token, const std::string& what) {
  if (!scanner_.NextToken(token)) return Fail("unexpected end of file, expected " + what);
  return true;
}

bool GmshParser::ReadInt64(int64_t* value, const std::string& what) {
  std::string_view token;
  if (!ReadToken(&token, what)) return false;
  if (!ParseInt64(token, value)) return Fail("expected " + what + ", found " + Quote(token));
  return true;
}

bool GmshParser::ReadCount(int64_t* value, const std::string& what, size_t min_bytes) {
  if (!ReadInt64(value, what)) return false;
  if (*value < 0 || *value > std::numeric_limits<int>::max()) {
    return Fail(what + " " + std::to_string(*value) + " is out of range");
  }
  if (static_cast<uint64_t>(*value) > scanner_.remaining() / min_bytes) {
    return Fail(what + " " + std::to_string(*value) + " is more than the rest of the file holds");
  }
  return true;
}

bool GmshParser::ReadDouble(double* value, const std::string& what) {
  std::string_view token;
  if (!ReadToken(&token, what)) return false;
  if (!ParseDouble(token, value)) return Fail("expected " + what + ", found " + Quote(token));
  return true;
}

bool GmshParser::Expect(std::string_view keyword) {
  std::string_view token;
  if (!ReadToken(&token, std::string(keyword))) return false;
  if (token != keyword) {
    return Fail("expected " + std::string(keyword) + ", found " + Quote(token));
  }
  return true;
}

bool GmshParser::ReadBinary(void* value, size_t size, const char* what) {
  const std::string_view bytes = scanner_.bytes();
  if (bytes.size() - pos_ < size) {
    return FailAtOffset(pos_, std::string("file ends inside ") + what);
  }
  unsigned char buffer[8];
  std::memcpy(buffer, bytes.data() + pos_, size);
  if (swap_) std::reverse(buffer, buffer + size);
  std::memcpy(value, buffer, size);
  pos_ += size;
  return true;
}

bool GmshParser::ReadBinaryCount(uint64_t count, size_t bytes_each, const char* what) {
  const size_t remaining = scanner_.bytes().size() - pos_;
  if (count > static_cast<uint64_t>(std::numeric_limits<int>::max()) ||
      count > remaining / bytes_each) {
    return FailAtOffset(pos_, std::string(what) + " " + std::to_string(count) +
                                  " is more than the rest of the file holds");
  }
  return true;
}

bool GmshParser::ParseFormat() {
  std::string_view token;
  if (!scanner_.NextToken(&token) || token != "$MeshFormat") {
    return Fail("not a Gmsh file: expected $MeshFormat at the start");
  }
  if (!ReadToken(&token, "MSH version")) return false;
  if (token == "4.1") {
    version4_ = true;
  } else if (token != "2.2" && token != "2.1" && token != "2") {
    return Fail("unsupported MSH version " + Quote(token) + " (supported: 2.2 and 4.1)");
  }
  int64_t file_type = 0, data_size = 0;
  if (!ReadInt64(&file_type, "file type (0 = ASCII, 1 = binary)")) return false;
  if (file_type != 0 && file_type != 1) {
    return Fail("file type " + std::to_string(file_type) + " is neither 0 (ASCII) nor 1 (binary)");
  }
  if (!ReadInt64(&data_size, "data size")) return false;
  if (data_size != 8) {
    return Fail("data size " + std::to_string(data_size) + " is not supported (only 8)");
  }
  binary_ = file_type == 1;
  if (binary_) {
    BeginBinary();
    const size_t marker_offset = pos_;
    int32_t one = 0;
    if (!ReadInt32(&one, "the byte-order marker")) return false;
    if (one != 1) {
      swap_ = true;
      pos_ = marker_offset;
      if (!ReadInt32(&one, "the byte-order marker") || one != 1) {
        return FailAtOffset(marker_offset, "the byte-order marker is not the integer 1");
      }
    }
    EndBinary();
  }
  return Expect("$EndMeshFormat");
}

bool GmshParser::SkipSection(std::string_view name) {
  const std::string end = "$End" + std::string(name.substr(1));
  std::string_view token;
  while (scanner_.NextToken(&token)) {
    if (token == end) return true;
  }
  return Fail("section " + std::string(name) + " is not closed by " + end);
}

bool GmshParser::AddNode(uint64_t tag, const double x[3], size_t where) {
  for (int d = 0; d < 3; ++d) {
    if (!std::isfinite(x[d])) {
      return FailAt(where, "node tag " + std::to_string(tag) + " has a non-finite coordinate");
    }
    coordinates_.push_back(x[d]);
  }
  tag_to_index_.emplace_back(tag, static_cast<int>(node_where_.size()));
  node_where_.push_back(where);
  return true;
}

bool GmshParser::FinishNodes() {
  std::sort(tag_to_index_.begin(), tag_to_index_.end());
  for (size_t i = 1; i < tag_to_index_.size(); ++i) {
    if (tag_to_index_[i].first == tag_to_index_[i - 1].first) {
      return FailAt(node_where_[tag_to_index_[i].second],
                    "node tag " + std::to_string(tag_to_index_[i].first) + " appears twice");
    }
  }
  return true;
}

bool GmshParser::AddTet(uint64_t element_tag, const uint64_t node_tags[4], size_t where) {
  for (int j = 0; j < 4; ++j) {
    const auto it = std::lower_bound(tag_to_index_.begin(), tag_to_index_.end(),
                                     std::make_pair(node_tags[j], 0));
    if (it == tag_to_index_.end() || it->first != node_tags[j]) {
      return FailAt(where, "element " + std::to_string(element_tag) + " references node tag " +
                               std::to_string(node_tags[j]) + ", which is not in $Nodes");
    }
    tets_.push_back(it->second);
  }
  return true;
}

bool GmshParser::ParseNodes() {
  if (!node_where_.empty()) return Fail("a second $Nodes section");
  bool ok = false;
  if (binary_) {
    ok = version4_ ? ParseNodesV4Binary() : ParseNodesV2Binary();
    if (ok) EndBinary();
  } else {
    ok = version4_ ? ParseNodesV4Ascii() : ParseNodesV2Ascii();
  }
  return ok && FinishNodes() && Expect("$EndNodes");
}

bool GmshParser::ParseNodesV2Ascii() {
  int64_t num_nodes = 0;
  // The shortest node line, "1 0 0 0\n", has 8 bytes.
  if (!ReadCount(&num_nodes, "number of nodes", 8)) return false;
  coordinates_.reserve(3 * num_nodes);
  for (int64_t i = 0; i < num_nodes; ++i) {
    int64_t tag = 0;
    double x[3];
    if (!ReadInt64(&tag, "node tag")) return false;
    if (tag < 0) return Fail("negative node tag " + std::to_string(tag));
    for (double& c : x) {
      if (!ReadDouble(&c, "a node coordinate")) return false;
    }
    if (!AddNode(static_cast<uint64_t>(tag), x, TextWhere())) return false;
  }
  return true;
}

bool GmshParser::ParseNodesV4Ascii() {
  int64_t num_blocks = 0, num_nodes = 0, min_tag = 0, max_tag = 0;
  if (!ReadCount(&num_blocks, "number of node blocks", 8) ||
      !ReadCount(&num_nodes, "number of nodes", 8) || !ReadInt64(&min_tag, "minimum node tag") ||
      !ReadInt64(&max_tag, "maximum node tag")) {
    return false;
  }
  coordinates_.reserve(3 * num_nodes);
  int64_t total = 0;
  std::vector<uint64_t> tags;
  for (int64_t b = 0; b < num_blocks; ++b) {
    int64_t dim = 0, entity = 0, parametric = 0, count = 0;
    if (!ReadInt64(&dim, "entity dimension") || !ReadInt64(&entity, "entity tag") ||
        !ReadInt64(&parametric, "parametric flag") ||
        !ReadCount(&count, "number of nodes in block", 8)) {
      return false;
    }
    if (dim < 0 || dim > 3) return Fail("entity dimension " + std::to_string(dim) + " is not 0-3");
    if (parametric != 0 && parametric != 1) {
      return Fail("parametric flag " + std::to_string(parametric) + " is neither 0 nor 1");
    }
    total += count;
    if (total > num_nodes)
      return Fail("more nodes in the blocks than the " + std::to_string(num_nodes) +
                  " in the $Nodes header");
    tags.resize(count);
    for (uint64_t& tag : tags) {
      int64_t value = 0;
      if (!ReadInt64(&value, "node tag")) return false;
      if (value < 0) return Fail("negative node tag " + std::to_string(value));
      tag = static_cast<uint64_t>(value);
    }
    for (uint64_t tag : tags) {
      double x[3], ignored = 0;
      for (double& c : x) {
        if (!ReadDouble(&c, "a node coordinate")) return false;
      }
      for (int64_t p = 0; p < parametric * dim; ++p) {
        if (!ReadDouble(&ignored, "a parametric coordinate")) return false;
      }
      if (!AddNode(tag, x, TextWhere())) return false;
    }
  }
  if (total != num_nodes) {
    return Fail("the node blocks hold " + std::to_string(total) +
                " nodes, the $Nodes header says " + std::to_string(num_nodes));
  }
  return true;
}

bool GmshParser::ParseNodesV2Binary() {
  int64_t num_nodes = 0;
  if (!ReadCount(&num_nodes, "number of nodes", 1)) return false;
  BeginBinary();
  if (!ReadBinaryCount(num_nodes, 28, "number of nodes")) return false;
  coordinates_.reserve(3 * num_nodes);
  for (int64_t i = 0; i < num_nodes; ++i) {
    const size_t where = pos_;
    int32_t tag = 0;
    double x[3];
    if (!ReadInt32(&tag, "a node tag")) return false;
    for (double& c : x) {
      if (!ReadDoubleBinary(&c, "a node coordinate")) return false;
    }
    if (tag < 0) return FailAtOffset(where, "negative node tag " + std::to_string(tag));
    if (!AddNode(static_cast<uint64_t>(tag), x, where)) return false;
  }
  return true;
}

bool GmshParser::ParseNodesV4Binary() {
  BeginBinary();
  uint64_t num_blocks = 0, num_nodes = 0, min_tag = 0, max_tag = 0;
  if (!ReadUInt64(&num_blocks, "the $Nodes header") ||
      !ReadUInt64(&num_nodes, "the $Nodes header") || !ReadUInt64(&min_tag, "the $Nodes header") ||
      !ReadUInt64(&max_tag, "the $Nodes header")) {
    return false;
  }
  // A block header has 20 bytes, a node at least 32.
  if (!ReadBinaryCount(num_blocks, 20, "number of node blocks") ||
      !ReadBinaryCount(num_nodes, 32, "number of nodes")) {
    return false;
  }
  coordinates_.reserve(3 * num_nodes);
  uint64_t total = 0;
  std::vector<uint64_t> tags;
  for (uint64_t b = 0; b < num_blocks; ++b) {
    const size_t block_offset = pos_;
    int32_t dim = 0, entity = 0, parametric = 0;
    uint64_t count = 0;
    if (!ReadInt32(&dim, "a node block header") || !ReadInt32(&entity, "a node block header") ||
        !ReadInt32(&parametric, "a node block header") ||
        !ReadUInt64(&count, "a node block header")) {
      return false;
    }
    if (dim < 0 || dim > 3 || (parametric != 0 && parametric != 1)) {
      return FailAtOffset(block_offset, "invalid node block header (entity dimension " +
                                            std::to_string(dim) + ", parametric " +
                                            std::to_string(parametric) + ")");
    }
    const size_t doubles_each = 3 + static_cast<size_t>(parametric * dim);
    if (!ReadBinaryCount(count, 8 + 8 * doubles_each, "number of nodes in block")) return false;
    total += count;
    if (total > num_nodes) {
      return FailAtOffset(block_offset, "more nodes in the blocks than the " +
                                            std::to_string(num_nodes) + " in the $Nodes header");
    }
    tags.resize(count);
    for (uint64_t& tag : tags) {
      if (!ReadUInt64(&tag, "a node tag")) return false;
    }
    for (uint64_t tag : tags) {
      const size_t where = pos_;
      double x[3], ignored = 0;
      for (double& c : x) {
        if (!ReadDoubleBinary(&c, "a node coordinate")) return false;
      }
      for (size_t p = 3; p < doubles_each; ++p) {
        if (!ReadDoubleBinary(&ignored, "a parametric coordinate")) return false;
      }
      if (!AddNode(tag, x, where)) return false;
    }
  }
  if (total != num_nodes) {
    return FailAtOffset(pos_, "the node blocks hold " + std::to_string(total) +
                                  " nodes, the $Nodes header says " + std::to_string(num_nodes));
  }
  return true;
}

bool GmshParser::ParseElements() {
  if (node_where_.empty()) return Fail("$Elements before $Nodes (or $Nodes is empty)");
  bool ok = false;
  if (binary_) {
    ok = version4_ ? ParseElementsV4Binary() : ParseElementsV2Binary();
    if (ok) EndBinary();
  } else {
    ok = version4_ ? ParseElementsV4Ascii() : ParseElementsV2Ascii();
  }
  return ok && Expect("$EndElements");
}

bool GmshParser::ParseElementsV2Ascii() {
  int64_t num_elements = 0;
  // The shortest element line, "1 15 0 1\n", has 9 bytes.
  if (!ReadCount(&num_elements, "number of elements", 9)) return false;
  tets_.reserve(4 * num_elements);
  for (int64_t i = 0; i < num_elements; ++i) {
    int64_t tag = 0, type = 0, num_tags = 0, ignored = 0;
    if (!ReadInt64(&tag, "element tag") || !ReadInt64(&type, "element type")) return false;
    const ElementType* element_type = FindElementType(type);
    if (element_type == nullptr) return Fail("unknown element type " + std::to_string(type));
    if (!ReadCount(&num_tags, "number of element tags", 2)) return false;
    for (int64_t t = 0; t < num_tags; ++t) {
      if (!ReadInt64(&ignored, "element tag")) return false;
    }
    uint64_t nodes[4] = {0, 0, 0, 0};
    for (int n = 0; n < element_type->num_nodes; ++n) {
      int64_t node = 0;
      if (!ReadInt64(&node, "node tag of element " + std::to_string(tag))) return false;
      if (node < 0) return Fail("negative node tag " + std::to_string(node));
      if (type == kTetrahedron) nodes[n] = static_cast<uint64_t>(node);
    }
    if (type == kTetrahedron) {
      if (!AddTet(static_cast<uint64_t>(tag), nodes, TextWhere())) return false;
    } else {
      ++skipped_[element_type->type];
    }
  }
  return true;
}

bool GmshParser::ParseElementsV4Ascii() {
  int64_t num_blocks = 0, num_elements = 0, min_tag = 0, max_tag = 0;
  if (!ReadCount(&num_blocks, "number of element blocks", 8) ||
      !ReadCount(&num_elements, "number of elements", 4) ||
      !ReadInt64(&min_tag, "minimum element tag") || !ReadInt64(&max_tag, "maximum element tag")) {
    return false;
  }
  int64_t total = 0;
  for (int64_t b = 0; b < num_blocks; ++b) {
    int64_t dim = 0, entity = 0, type = 0, count = 0;
    if (!ReadInt64(&dim, "entity dimension") || !ReadInt64(&entity, "entity tag") ||
        !ReadInt64(&type, "element type")) {
      return false;
    }
    const ElementType* element_type = FindElementType(type);
    if (element_type == nullptr) return Fail("unknown element type " + std::to_string(type));
    if (!ReadCount(&count, "number of elements in block", 2 * (1 + element_type->num_nodes))) {
      return false;
    }
    total += count;
    if (total > num_elements) {
      return Fail("more elements in the blocks than the " + std::to_string(num_elements) +
                  " in the $Elements header");
    }
    if (type == kTetrahedron) tets_.reserve(tets_.size() + 4 * count);
    for (int64_t i = 0; i < count; ++i) {
      int64_t tag = 0;
      uint64_t nodes[4] = {0, 0, 0, 0};
      if (!ReadInt64(&tag, "element tag")) return false;
      for (int n = 0; n < element_type->num_nodes; ++n) {
        int64_t node = 0;
        if (!ReadInt64(&node, "node tag of element " + std::to_string(tag))) return false;
        if (node < 0) return Fail("negative node tag " + std::to_string(node));
        if (type == kTetrahedron) nodes[n] = static_cast<uint64_t>(node);
      }
      if (type == kTetrahedron && !AddTet(static_cast<uint64_t>(tag), nodes, TextWhere())) {
        return false;
      }
    }
    if (type != kTetrahedron) skipped_[element_type->type] += count;
  }
  if (total != num_elements) {
    return Fail("the element blocks hold " + std::to_string(total) +
                " elements, the $Elements header says " + std::to_string(num_elements));
  }
  return true;
}

bool GmshParser::ParseElementsV2Binary() {
  int64_t num_elements = 0;
  if (!ReadCount(&num_elements, "number of elements", 1)) return false;
  BeginBinary();
  int64_t total = 0;
  while (total < num_elements) {
    const size_t block_offset = pos_;
    int32_t type = 0, count = 0, num_tags = 0;
    if (!ReadInt32(&type, "an element block header") ||
        !ReadInt32(&count, "an element block header") ||
        !ReadInt32(&num_tags, "an element block header")) {
      return false;
    }
    const ElementType* element_type = FindElementType(type);
    if (element_type == nullptr) {
      return FailAtOffset(block_offset, "unknown element type " + std::to_string(type));
    }
    if (count <= 0 || num_tags < 0 || count > num_elements - total) {
      return FailAtOffset(block_offset, "invalid element block header (" + std::to_string(count) +
                                            " elements, " + std::to_string(num_tags) + " tags)");
    }
    const size_t ints_each = 1 + static_cast<size_t>(num_tags) + element_type->num_nodes;
    if (!ReadBinaryCount(count, 4 * ints_each, "number of elements in block")) return false;
    for (int32_t i = 0; i < count; ++i) {
      const size_t where = pos_;
      int32_t tag = 0, value = 0;
      uint64_t nodes[4] = {0, 0, 0, 0};
      if (!ReadInt32(&tag, "an element")) return false;
      for (int32_t t = 0; t < num_tags; ++t) {
        if (!ReadInt32(&value, "an element")) return false;
      }
      for (int n = 0; n < element_type->num_nodes; ++n) {
        if (!ReadInt32(&value, "an element")) return false;
        if (value < 0) return FailAtOffset(where, "negative node tag " + std::to_string(value));
        if (type == kTetrahedron) nodes[n] = static_cast<uint64_t>(value);
      }
      if (type == kTetrahedron && !AddTet(static_cast<uint64_t>(tag), nodes, where)) return false;
    }
    if (type != kTetrahedron) skipped_[type] += count;
    total += count;
  }
  return true;
}

bool GmshParser::ParseElementsV4Binary() {
  BeginBinary();
  uint64_t num_blocks = 0, num_elements = 0, min_tag = 0, max_tag = 0;
  if (!ReadUInt64(&num_blocks, "the $Elements header") ||
      !ReadUInt64(&num_elements, "the $Elements header") ||
      !ReadUInt64(&min_tag, "the $Elements header") ||
      !ReadUInt64(&max_tag, "the $Elements header")) {
    return false;
  }
  // A block header has 20 bytes, an element at least 16.
  if (!ReadBinaryCount(num_blocks, 20, "number of element blocks") ||
      !ReadBinaryCount(num_elements, 16, "number of elements")) {
    return false;
  }
  uint64_t total = 0;
  for (uint64_t b = 0; b < num_blocks; ++b) {
    const size_t block_offset = pos_;
    int32_t dim = 0, entity = 0, type = 0;
    uint64_t count = 0;
    if (!ReadInt32(&dim, "an element block header") ||
        !ReadInt32(&entity, "an element block header") ||
        !ReadInt32(&type, "an element block header") ||
        !ReadUInt64(&count, "an element block header")) {
      return false;
    }
    const ElementType* element_type = FindElementType(type);
    if (element_type == nullptr) {
      return FailAtOffset(block_offset, "unknown element type " + std::to_string(type));
    }
    const size_t words_each = 1 + static_cast<size_t>(element_type->num_nodes);
    if (!ReadBinaryCount(count, 8 * words_each, "number of elements in block")) return false;
    total += count;
    if (total > num_elements) {
      return FailAtOffset(block_offset, "more elements in the blocks than the " +
                                            std::to_string(num_elements) +
                                            " in the $Elements header");
    }
    if (type == kTetrahedron) tets_.reserve(tets_.size() + 4 * count);
    for (uint64_t i = 0; i < count; ++i) {
      const size_t where = pos_;
      uint64_t tag = 0, value = 0;
      uint64_t nodes[4] = {0, 0, 0, 0};
      if (!ReadUInt64(&tag, "an element")) return false;
      for (int n = 0; n < element_type->num_nodes; ++n) {
        if (!ReadUInt64(&value, "an element")) return false;
        if (type == kTetrahedron) nodes[n] = value;
      }
      if (type == kTetrahedron && !AddTet(tag, nodes, where)) return false;
    }
    if (type != kTetrahedron) skipped_[type] += static_cast<int64_t>(count);
  }
  if (total != num_elements) {
    return FailAtOffset(pos_, "the element blocks hold " + std::to_string(total) +
                                  " elements, the $Elements header says " +
                                  std::to_string(num_elements));
  }
  return true;
}

bool GmshParser::Parse(TetMesh* mesh, std::vector<std::string>* notes) {
  if (!ParseFormat()) return false;
  bool have_elements = false;
  std::string_view token;
  while (scanner_.NextToken(&token)) {
    if (token == "$Nodes") {
      if (!ParseNodes()) return false;
    } else if (token == "$Elements") {
      if (have_elements) return Fail("a second $Elements section");
      if (!ParseElements()) return false;
      have_elements = true;
    } else if (token.size() > 1 && token[0] == '$' && token.substr(0, 4) != "$End") {
      if (!SkipSection(token)) return false;
    } else {
      return Fail("expected a section such as $Nodes, found " + Quote(token));
    }
  }
  if (node_where_.empty()) return Fail("missing $Nodes section");
  if (!have_elements) return Fail("missing $Elements section");

  std::vector<std::string> skipped_notes;
  for (const auto& [type, count] : skipped_) {
    skipped_notes.push_back(source_ + ": skipped " + std::to_string(count) + " elements of type " +
                            std::to_string(type) + " (" + FindElementType(type)->name + ")");
  }
  if (tets_.empty()) {
    std::string message = source_ + ": no linear tetrahedra (element type 4) in the file";
    for (const std::string& note : skipped_notes) message += "; " + note;
    *error_ = message;
    return false;
  }
  const int num_nodes = static_cast<int>(node_where_.size());
  mesh->V = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
      coordinates_.data(), num_nodes, 3);
  mesh->T = Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>>(
      tets_.data(), static_cast<Eigen::Index>(tets_.size() / 4), 4);
  if (notes != nullptr) notes->insert(notes->end(), skipped_notes.begin(), skipped_notes.end());
  return true;
}

}  // namespace

bool ParseGmshMsh(const std::string& bytes, const std::string& source_name, TetMesh* mesh,
                  std::vector<std::string>* notes, std::string* error) {
  try {
    GmshParser parser(bytes, source_name, error);
    return parser.Parse(mesh, notes);
  } catch (const std::bad_alloc&) {
    *error = source_name + ": out of memory while reading the mesh";
    return false;
  }
}

bool ReadGmshMsh(const std::string& path, TetMesh* mesh, std::vector<std::string>* notes,
                 std::string* error) {
  std::string bytes;
  return ReadFileToString(path, &bytes, error) && ParseGmshMsh(bytes, path, mesh, notes, error);
}

}  // namespace symmat
