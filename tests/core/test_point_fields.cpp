// Set-up point data files (write_point_fields, core/io/output.h): what `breach normals`
// writes for ParaView. The HDF5 file is read back with the C API; the XDMF names both grids.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/output.h"
#include "tests/support/temp_dir.h"

namespace breach {
namespace {

template <typename T>
std::vector<T> read_all(hid_t file, const char* name, hid_t mem_type, std::size_t expect_rows,
                        std::size_t expect_cols) {
  std::vector<T> out;
  const hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
  EXPECT_GE(d, 0) << name;
  if (d < 0) return out;
  const hid_t sp = H5Dget_space(d);
  hsize_t dims[2] = {0, 0};
  const int rank = H5Sget_simple_extent_dims(sp, dims, nullptr);
  EXPECT_EQ(rank, expect_cols == 1 ? 1 : 2) << name;
  EXPECT_EQ(dims[0], expect_rows) << name;
  if (rank == 2) {
    EXPECT_EQ(dims[1], expect_cols) << name;
  }
  H5Sclose(sp);
  out.resize(expect_rows * expect_cols);
  EXPECT_GE(H5Dread(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0) << name;
  H5Dclose(d);
  return out;
}

TEST(PointFields, WritesDatasetsAndTwoGrids) {
  testing::TempDir tmp;
  const std::string stem = (tmp.path() / "normals").string();
  PointField pos, ghost, dist, code;
  pos.name = "Position", pos.units = "m", pos.components = 3, pos.values = {0, 0, -0.5, 1, 0, -0.5};
  ghost.name = "GhostPosition", ghost.units = "m", ghost.components = 3, ghost.values = {0, 0, 0.5, 1, 0, 0.5};
  dist.name = "Distance", dist.units = "m", dist.values = {0.5, 0.5};
  code.name = "Code", code.ints = {1, 2};
  write_point_fields(stem, {pos, ghost, dist, code}, {{"boundary", "Position"}, {"ghosts", "GhostPosition"}});

  const hid_t f = H5Fopen((stem + ".h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(read_all<double>(f, "GhostPosition", H5T_NATIVE_DOUBLE, 2, 3), ghost.values);
  EXPECT_EQ(read_all<double>(f, "Distance", H5T_NATIVE_DOUBLE, 2, 1), dist.values);
  EXPECT_EQ(read_all<int>(f, "Code", H5T_NATIVE_INT, 2, 1), (std::vector<int>{1, 2}));
  EXPECT_EQ(read_all<unsigned>(f, "index", H5T_NATIVE_UINT, 2, 1), (std::vector<unsigned>{0, 1}));
  H5Fclose(f);

  std::ifstream in(stem + ".xdmf");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string x = ss.str();
  EXPECT_NE(x.find("<Grid Name=\"boundary\""), std::string::npos);
  EXPECT_NE(x.find("<Grid Name=\"ghosts\""), std::string::npos);
  EXPECT_NE(x.find("normals.h5:/GhostPosition</DataItem>\n      </Geometry>"), std::string::npos) << x;
  EXPECT_NE(x.find("Name=\"Code\" AttributeType=\"Scalar\""), std::string::npos);
}

TEST(PointFields, RejectsUnequalLengthsAndMissingGeometry) {
  testing::TempDir tmp;
  const std::string stem = (tmp.path() / "bad").string();
  PointField a, b;
  a.name = "A", a.components = 3, a.values = {0, 0, 0};
  b.name = "B", b.values = {1, 2};
  EXPECT_THROW(write_point_fields(stem, {a, b}, {{"g", "A"}}), std::runtime_error);
  b.values = {1};
  EXPECT_THROW(write_point_fields(stem, {a, b}, {{"g", "B"}}), std::runtime_error);  // B is a scalar
}

}  // namespace
}  // namespace breach
