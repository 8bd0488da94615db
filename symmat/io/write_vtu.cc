#include "symmat/io/write_vtu.h"

#include <charconv>
#include <cstdint>
#include <cstring>
#include <new>

#include "symmat/io/atomic_file.h"
#include "symmat/io/base64.h"
#include "symmat/io/xml_text.h"

namespace symmat {

namespace {

using io_internal::EscapeXml;

constexpr int kVtkTetra = 10;

template <typename T>
void AppendNumber(T value, std::string* out) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out->append(buffer, result.ptr);
}

// One DataArray: `values` holds rows x components numbers in row-major order.
template <typename T>
void AppendDataArray(const char* type, const std::string& name, int components,
                     const std::vector<T>& values, VtuEncoding encoding, std::string* out) {
  *out += "        <DataArray type=\"";
  *out += type;
  *out += "\"";
  if (!name.empty()) *out += " Name=\"" + EscapeXml(name) + "\"";
  *out += " NumberOfComponents=\"" + std::to_string(components) + "\" format=\"";
  if (encoding == VtuEncoding::kAscii) {
    *out += "ascii\">\n";
    for (size_t i = 0; i < values.size(); ++i) {
      *out += i % components == 0 ? "          " : " ";
      AppendNumber(values[i], out);
      if ((i + 1) % components == 0) *out += "\n";
    }
  } else {
    *out += "binary\">\n          ";
    const uint64_t num_bytes = values.size() * sizeof(T);
    std::string raw(sizeof(num_bytes) + num_bytes, '\0');
    std::memcpy(&raw[0], &num_bytes, sizeof(num_bytes));
    if (num_bytes > 0) std::memcpy(&raw[sizeof(num_bytes)], values.data(), num_bytes);
    *out += io_internal::Base64Encode(raw);
    *out += "\n";
  }
  *out += "        </DataArray>\n";
}

std::vector<double> RowMajor(const Eigen::MatrixXd& values) {
  std::vector<double> flat(values.size());
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      flat.data(), values.rows(), values.cols()) = values;
  return flat;
}

bool CheckFields(const std::string& path, const std::vector<VtuField>& fields, const char* kind,
                 Eigen::Index rows, const char* row_name, std::string* error) {
  for (const VtuField& field : fields) {
    if (field.name.empty()) {
      *error = path + ": a " + kind + " field has no name";
      return false;
    }
    if (field.values.rows() != rows || field.values.cols() < 1) {
      *error = path + ": " + kind + " field '" + field.name + "' is " +
               std::to_string(field.values.rows()) + " x " + std::to_string(field.values.cols()) +
               ", expected " + std::to_string(rows) + " rows (one per " + row_name +
               ") and at least one column";
      return false;
    }
  }
  return true;
}

void AppendFields(const char* section, const std::vector<VtuField>& fields, VtuEncoding encoding,
                  std::string* out) {
  if (fields.empty()) return;
  *out += "      <" + std::string(section) + ">\n";
  for (const VtuField& field : fields) {
    AppendDataArray("Float64", field.name, static_cast<int>(field.values.cols()),
                    RowMajor(field.values), encoding, out);
  }
  *out += "      </" + std::string(section) + ">\n";
}

bool IsLittleEndian() {
  const uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

bool Write(const std::string& path, const TetMesh& mesh, const std::vector<VtuField>& point_data,
           const std::vector<VtuField>& cell_data, VtuEncoding encoding, std::string* error) {
  if (!CheckFields(path, point_data, "point", mesh.num_nodes(), "node", error) ||
      !CheckFields(path, cell_data, "cell", mesh.num_tets(), "tet", error)) {
    return false;
  }
  std::vector<int64_t> connectivity(4 * static_cast<size_t>(mesh.num_tets()));
  std::vector<int64_t> offsets(mesh.num_tets());
  for (int e = 0; e < mesh.num_tets(); ++e) {
    for (int j = 0; j < 4; ++j) {
      const int n = mesh.T(e, j);
      if (n < 0 || n >= mesh.num_nodes()) {
        *error = path + ": element " + std::to_string(e) + " references node " + std::to_string(n) +
                 ", but the mesh has " + std::to_string(mesh.num_nodes()) + " nodes";
        return false;
      }
      connectivity[4 * e + j] = n;
    }
    offsets[e] = 4 * (static_cast<int64_t>(e) + 1);
  }
  const std::vector<uint8_t> types(mesh.num_tets(), kVtkTetra);

  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"";
  out += IsLittleEndian() ? "LittleEndian" : "BigEndian";
  out += "\" header_type=\"UInt64\">\n";
  out += "  <UnstructuredGrid>\n";
  out += "    <Piece NumberOfPoints=\"" + std::to_string(mesh.num_nodes()) + "\" NumberOfCells=\"" +
         std::to_string(mesh.num_tets()) + "\">\n";
  AppendFields("PointData", point_data, encoding, &out);
  AppendFields("CellData", cell_data, encoding, &out);
  out += "      <Points>\n";
  AppendDataArray("Float64", "Points", 3, RowMajor(mesh.V), encoding, &out);
  out += "      </Points>\n";
  out += "      <Cells>\n";
  AppendDataArray("Int64", "connectivity", 1, connectivity, encoding, &out);
  AppendDataArray("Int64", "offsets", 1, offsets, encoding, &out);
  if (encoding == VtuEncoding::kAscii) {
    // Written as numbers, not characters.
    AppendDataArray("UInt8", "types", 1, std::vector<int>(types.begin(), types.end()), encoding,
                    &out);
  } else {
    AppendDataArray("UInt8", "types", 1, types, encoding, &out);
  }
  out += "      </Cells>\n";
  out += "    </Piece>\n";
  out += "  </UnstructuredGrid>\n";
  out += "</VTKFile>\n";
  return WriteFileAtomically(path, out, error);
}

}  // namespace

bool WriteVtu(const std::string& path, const TetMesh& mesh, const std::vector<VtuField>& point_data,
              const std::vector<VtuField>& cell_data, VtuEncoding encoding, std::string* error) {
  try {
    return Write(path, mesh, point_data, cell_data, encoding, error);
  } catch (const std::bad_alloc&) {
    *error = path + ": out of memory while formatting the file";
    return false;
  }
}

}  // namespace symmat
