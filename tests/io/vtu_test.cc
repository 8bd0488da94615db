#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "symmat/io/base64.h"
#include "symmat/io/read_vtu.h"
#include "symmat/io/write_vtu.h"
#include "tests/io/io_test_util.h"

namespace symmat {
namespace {

using testing::ReplaceOnce;

struct Fields {
  std::vector<VtuField> point_data;
  std::vector<VtuField> cell_data;
};

Fields MakeFields(const TetMesh& mesh) {
  Fields fields;
  fields.point_data.push_back({"displacement", Eigen::MatrixXd::Random(mesh.num_nodes(), 3)});
  fields.point_data.push_back({"mass & <scale>", Eigen::MatrixXd::Random(mesh.num_nodes(), 1)});
  fields.cell_data.push_back({"young", Eigen::MatrixXd::Random(mesh.num_tets(), 1) * 1e9});
  return fields;
}

void ExpectSameFields(const std::vector<VtuField>& expected, const std::vector<VtuField>& actual) {
  ASSERT_EQ(expected.size(), actual.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(expected[i].name, actual[i].name);
    EXPECT_TRUE(expected[i].values == actual[i].values) << expected[i].name;
  }
}

std::string ParseError(const std::string& bytes) {
  TetMesh mesh;
  std::string error;
  EXPECT_FALSE(ParseVtu(bytes, "tiny.vtu", &mesh, nullptr, nullptr, &error));
  return error;
}

// The text WriteVtu() writes for `mesh` in the given encoding.
std::string WrittenVtu(const TetMesh& mesh, VtuEncoding encoding, const Fields& fields = {}) {
  const testing::ScopedTempDir temp;
  const std::string path = temp.File("mesh.vtu");
  std::string error;
  EXPECT_TRUE(WriteVtu(path, mesh, fields.point_data, fields.cell_data, encoding, &error)) << error;
  return testing::ReadStringFromFile(path);
}

TetMesh OneTet() {
  TetMesh mesh;
  mesh.V.resize(4, 3);
  mesh.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  mesh.T.resize(1, 4);
  mesh.T << 0, 1, 2, 3;
  return mesh;
}

class VtuRoundTrip : public ::testing::TestWithParam<VtuEncoding> {};

TEST_P(VtuRoundTrip, ReadsBackMeshAndFieldsExactly) {
  const TetMesh mesh = testing::MakeJitteredBox();
  const Fields fields = MakeFields(mesh);
  const testing::ScopedTempDir temp;
  const std::string path = temp.File("box.vtu");
  std::string error;
  ASSERT_TRUE(WriteVtu(path, mesh, fields.point_data, fields.cell_data, GetParam(), &error))
      << error;
  TetMesh read;
  Fields read_fields;
  ASSERT_TRUE(ReadVtu(path, &read, &read_fields.point_data, &read_fields.cell_data, &error))
      << error;
  testing::ExpectSameMesh(mesh, read);
  ExpectSameFields(fields.point_data, read_fields.point_data);
  ExpectSameFields(fields.cell_data, read_fields.cell_data);
}

INSTANTIATE_TEST_SUITE_P(BothEncodings, VtuRoundTrip,
                         ::testing::Values(VtuEncoding::kAscii, VtuEncoding::kBase64));

TEST(WriteVtu, WritesTheVtkLayout) {
  const std::string text = WrittenVtu(OneTet(), VtuEncoding::kAscii);
  EXPECT_CONTAINS(text, "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\"");
  EXPECT_CONTAINS(text, "header_type=\"UInt64\"");
  EXPECT_CONTAINS(text, "<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">");
  EXPECT_CONTAINS(text, "<DataArray type=\"Int64\" Name=\"connectivity\"");
  EXPECT_CONTAINS(text,
                  "<DataArray type=\"UInt8\" Name=\"types\" NumberOfComponents=\"1\" "
                  "format=\"ascii\">\n          10\n");
  const std::string binary = WrittenVtu(OneTet(), VtuEncoding::kBase64);
  // offsets: UInt64 header 8, then the Int64 value 4.
  std::string raw(16, '\0');
  const uint64_t header = 8, offset = 4;
  std::memcpy(&raw[0], &header, 8);
  std::memcpy(&raw[8], &offset, 8);
  EXPECT_CONTAINS(binary, io_internal::Base64Encode(raw));
}

TEST(WriteVtu, RejectsFieldsOfTheWrongSize) {
  const TetMesh mesh = testing::MakeJitteredBox();
  const testing::ScopedTempDir temp;
  const std::string path = temp.File("bad.vtu");
  std::string error;
  std::vector<VtuField> wrong = {{"stress", Eigen::MatrixXd::Zero(mesh.num_nodes(), 1)}};
  EXPECT_FALSE(WriteVtu(path, mesh, {}, wrong, VtuEncoding::kAscii, &error));
  EXPECT_CONTAINS(error, "cell field 'stress' is 36 x 1, expected 72 rows");
  EXPECT_FALSE(testing::FileExists(path));
  std::vector<VtuField> unnamed = {{"", Eigen::MatrixXd::Zero(mesh.num_nodes(), 1)}};
  EXPECT_FALSE(WriteVtu(path, mesh, unnamed, {}, VtuEncoding::kAscii, &error));
  EXPECT_CONTAINS(error, "a point field has no name");
  TetMesh bad = mesh;
  bad.T(5, 1) = 99;
  EXPECT_FALSE(WriteVtu(path, bad, {}, {}, VtuEncoding::kAscii, &error));
  EXPECT_CONTAINS(error, "element 5 references node 99");
}

TEST(WriteVtu, ReportsUnwritablePathAndLeavesNoFile) {
  const testing::ScopedTempDir temp;
  const std::string& dir = temp.path();
  std::string error;
  EXPECT_FALSE(
      WriteVtu(dir + "/no/such/dir/out.vtu", OneTet(), {}, {}, VtuEncoding::kBase64, &error));
  EXPECT_CONTAINS(error, dir + "/no/such/dir/out.vtu");
  EXPECT_TRUE(testing::ListDir(dir).empty());
}

TEST(ReadVtu, ReadsUInt32HeadersFloat32AndInt32Arrays) {
  // A file as VTK writes by default: UInt32 header encoded separately, 32-bit arrays.
  auto array = [](const void* data, uint32_t size) {
    std::string header(4, '\0');
    std::memcpy(&header[0], &size, 4);
    return io_internal::Base64Encode(header) +
           io_internal::Base64Encode(std::string(static_cast<const char*>(data), size));
  };
  const float points[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1.5f};
  const int32_t connectivity[4] = {0, 1, 2, 3}, offsets[1] = {4};
  const uint8_t types[1] = {10};
  const float field[4] = {1, 2, 3, 4};
  const std::string xml =
      "<?xml version=\"1.0\"?>\n<!-- comment -->\n"
      "<VTKFile type='UnstructuredGrid' version='0.1' byte_order='LittleEndian'>\n"
      "<UnstructuredGrid><Piece NumberOfPoints='4' NumberOfCells='1'>\n"
      "<PointData><DataArray type='Float32' Name='f' format='binary'>" +
      array(field, 16) +
      "</DataArray></PointData><CellData/>\n"
      "<Points><DataArray type='Float32' NumberOfComponents='3' format='binary'>" +
      array(points, 48) +
      "</DataArray></Points>\n<Cells>"
      "<DataArray type='Int32' Name='connectivity' format='binary'>" +
      array(connectivity, 16) +
      "</DataArray><DataArray type='Int32' Name='offsets' format='binary'>" + array(offsets, 4) +
      "</DataArray><DataArray type='UInt8' Name='types' format='binary'>" + array(types, 1) +
      "</DataArray></Cells></Piece></UnstructuredGrid></VTKFile>\n";
  TetMesh mesh;
  std::vector<VtuField> point_data, cell_data;
  std::string error;
  ASSERT_TRUE(ParseVtu(xml, "vtk.vtu", &mesh, &point_data, &cell_data, &error)) << error;
  EXPECT_EQ(mesh.V(3, 2), 1.5);
  EXPECT_EQ(mesh.T.row(0), Eigen::RowVector4i(0, 1, 2, 3));
  ASSERT_EQ(point_data.size(), 1u);
  EXPECT_EQ(point_data[0].values(2, 0), 3.0);
  EXPECT_TRUE(cell_data.empty());
}

TEST(ReadVtu, RejectsCellsOtherThanTetra) {
  std::string text = WrittenVtu(OneTet(), VtuEncoding::kAscii);
  ReplaceOnce(&text, "format=\"ascii\">\n          10\n", "format=\"ascii\">\n          12\n");
  EXPECT_CONTAINS(ParseError(text), "DataArray 'types': cell 0 has type 12; only tetra");
}

TEST(ReadVtu, RejectsMalformedFiles) {
  const std::string text = WrittenVtu(OneTet(), VtuEncoding::kAscii);
  EXPECT_CONTAINS(ParseError("hello"), "tiny.vtu:1: not a VTK XML file");
  EXPECT_CONTAINS(ParseError(text.substr(0, text.size() / 2)), "tiny.vtu:");
  EXPECT_CONTAINS(ParseError(text.substr(0, text.find("</VTKFile>"))), "file ends before");

  std::string wrong_count = text;
  ReplaceOnce(&wrong_count, "          0 1 0\n", "          0 1\n");
  EXPECT_CONTAINS(ParseError(wrong_count),
                  "tiny.vtu:6: DataArray 'Points' in Points: expected 12 values, found 11");

  std::string non_numeric = text;
  ReplaceOnce(&non_numeric, "          0 1 0\n", "          0 one 0\n");
  EXPECT_CONTAINS(ParseError(non_numeric),
                  "tiny.vtu:9: DataArray 'Points' in Points: 'one' is not a valid Float64");

  std::string missing = text;
  ReplaceOnce(&missing, "Name=\"offsets\"", "Name=\"offset\"");
  EXPECT_CONTAINS(ParseError(missing), "DataArray 'offset' in Cells: unexpected array");

  std::string out_of_range = text;
  ReplaceOnce(&out_of_range, "          0\n          1\n          2\n          3\n",
              "          0\n          1\n          2\n          4\n");
  EXPECT_CONTAINS(ParseError(out_of_range), "cell 0 references point 4, but there are 4 points");

  std::string compressed = text;
  ReplaceOnce(&compressed, "header_type=\"UInt64\"",
              "header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"");
  EXPECT_CONTAINS(ParseError(compressed), "tiny.vtu:2: compressed data");

  std::string appended = text;
  ReplaceOnce(&appended, "format=\"ascii\"", "format=\"appended\" offset=\"0\"");
  EXPECT_CONTAINS(ParseError(appended), "unsupported format 'appended'");
}

TEST(ReadVtu, RejectsGarbageBase64) {
  const std::string text = WrittenVtu(OneTet(), VtuEncoding::kBase64);
  const std::string points_tag = "NumberOfComponents=\"3\" format=\"binary\">\n          ";
  const size_t points = text.find(points_tag) + points_tag.size();
  std::string bad = text;
  bad[points + 3] = '!';
  EXPECT_CONTAINS(ParseError(bad), "DataArray 'Points' in Points: invalid base64 data");
  // Keep the 8-byte header and 4 bytes of data: 16 base64 characters.
  std::string short_data = text;
  short_data.erase(points + 16, short_data.find('\n', points) - points - 16);
  EXPECT_CONTAINS(ParseError(short_data),
                  "DataArray 'Points' in Points: the header announces 96 bytes, but 4 follow");
}

TEST(ReadVtu, SurvivesRandomCorruption) {
  const TetMesh mesh = testing::MakeJitteredBox();
  for (VtuEncoding encoding : {VtuEncoding::kAscii, VtuEncoding::kBase64}) {
    const std::string original = WrittenVtu(mesh, encoding, MakeFields(mesh));
    unsigned state = 3;
    auto next = [&state]() { return state = state * 1103515245u + 12345u; };
    for (int trial = 0; trial < 300; ++trial) {
      std::string bytes = original;
      for (int k = 0; k < 3; ++k)
        bytes[(next() >> 8) % bytes.size()] = static_cast<char>(next() >> 16);
      if (trial % 5 == 0) bytes.resize((next() >> 8) % bytes.size());
      TetMesh read;
      std::vector<VtuField> fields;
      std::string error;
      if (!ParseVtu(bytes, "x.vtu", &read, &fields, &fields, &error))
        EXPECT_CONTAINS(error, "x.vtu");
    }
  }
}

}  // namespace
}  // namespace symmat
