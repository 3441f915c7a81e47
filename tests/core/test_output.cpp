// Tests of core/io/output.h: HDF5 snapshots read back through the HDF5 C API bit for bit,
// the XDMF sidecar, atomic writes, the probe series CSV.
#include "core/io/output.h"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/temp_dir.h"

namespace fs = std::filesystem;
using namespace breach;

namespace {

using breach::testing::TempDir;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t count_of(const std::string& hay, const std::string& needle) {
  std::size_t n = 0;
  for (auto pos = hay.find(needle); pos != std::string::npos; pos = hay.find(needle, pos + 1)) ++n;
  return n;
}

// Ten particles with awkward values: negative zero, a subnormal, large and tiny magnitudes.
HostSnapshot make_snapshot(double time, long step, float shift) {
  HostSnapshot s;
  s.time = time;
  s.step = step;
  const code_t codes[] = {kFluid, kFluid, kFixedWall, kBodyBase, kBodyBase + 3, kOut, kFluid, kFixedWall, kFluid, kFluid};
  for (int i = 0; i < 10; ++i) {
    const float f = static_cast<float>(i) + shift;
    Real4 p{0.1f * f, -0.37f * f, 1e-7f * f, code_as_real(codes[i])};
    Real4 v{f == 0 ? -0.0f : 1.0f / f, 3.4e38f / (1 + f), 1e-40f * f, 998.2f + 0.013f * f};
    s.position.push_back(p);
    s.velocity_density.push_back(v);
    s.pressure.push_back(-1234.5f + 101.25f * f);
    s.code.push_back(codes[i]);
  }
  return s;
}

// ---- HDF5 read-back helpers (C API) ----

struct H5File {
  hid_t id;
  explicit H5File(const fs::path& p) : id(H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
  ~H5File() {
    if (id >= 0) H5Fclose(id);
  }
};

// Reads dataset `name`, checks its file type and shape, returns the raw native bytes.
template <typename T>
std::vector<T> read_dataset(hid_t file, const char* name, hid_t expected_file_type, hid_t mem_type,
                            std::vector<hsize_t> expected_dims) {
  std::vector<T> out;
  hid_t d = H5Dopen2(file, name, H5P_DEFAULT);
  EXPECT_GE(d, 0) << name;
  if (d < 0) return out;
  hid_t t = H5Dget_type(d);
  EXPECT_GT(H5Tequal(t, expected_file_type), 0) << name << ": unexpected file type";
  H5Tclose(t);
  hid_t sp = H5Dget_space(d);
  const int rank = H5Sget_simple_extent_ndims(sp);
  EXPECT_EQ(rank, static_cast<int>(expected_dims.size())) << name;
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank > 0 ? rank : 0));
  H5Sget_simple_extent_dims(sp, dims.data(), nullptr);
  EXPECT_EQ(dims, expected_dims) << name;
  H5Sclose(sp);
  std::size_t n = 1;
  for (hsize_t x : dims) n *= x;
  out.resize(n);
  EXPECT_GE(H5Dread(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0) << name;
  H5Dclose(d);
  return out;
}

template <typename T>
T read_scalar_attribute(hid_t obj, const char* name, hid_t expected_file_type, hid_t mem_type) {
  T value{};
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  EXPECT_GE(a, 0) << name;
  if (a < 0) return value;
  hid_t t = H5Aget_type(a);
  EXPECT_GT(H5Tequal(t, expected_file_type), 0) << name << ": unexpected attribute type";
  H5Tclose(t);
  hid_t sp = H5Aget_space(a);
  EXPECT_EQ(H5Sget_simple_extent_type(sp), H5S_SCALAR) << name;
  H5Sclose(sp);
  EXPECT_GE(H5Aread(a, mem_type, &value), 0) << name;
  H5Aclose(a);
  return value;
}

std::string read_units(hid_t file, const char* dataset) {
  hid_t d = H5Dopen2(file, dataset, H5P_DEFAULT);
  if (d < 0) return "<no dataset>";
  hid_t a = H5Aopen(d, "units", H5P_DEFAULT);
  std::string out = "<no units>";
  if (a >= 0) {
    hid_t t = H5Aget_type(a);
    EXPECT_EQ(H5Tget_class(t), H5T_STRING);
    EXPECT_EQ(H5Tis_variable_str(t), 0);
    std::vector<char> buf(H5Tget_size(t) + 1, '\0');
    EXPECT_GE(H5Aread(a, t, buf.data()), 0);
    out = buf.data();
    H5Tclose(t);
    H5Aclose(a);
  }
  H5Dclose(d);
  return out;
}

void expect_bits_equal(const void* a, const void* b, std::size_t bytes, const char* what) {
  EXPECT_EQ(std::memcmp(a, b, bytes), 0) << what << " differs bitwise";
}

void check_snapshot_file(const fs::path& p, const HostSnapshot& s) {
  ASSERT_TRUE(fs::is_regular_file(p)) << p;
  H5File f(p);
  ASSERT_GE(f.id, 0) << p;
  const hsize_t n = s.size();

  auto pos = read_dataset<float>(f.id, "position", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {n, 3});
  auto vel = read_dataset<float>(f.id, "velocity", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {n, 3});
  auto rho = read_dataset<float>(f.id, "density", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {n});
  auto prs = read_dataset<float>(f.id, "pressure", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {n});
  auto code = read_dataset<std::int32_t>(f.id, "code", H5T_STD_I32LE, H5T_NATIVE_INT32, {n});
  auto id = read_dataset<std::uint32_t>(f.id, "id", H5T_STD_U32LE, H5T_NATIVE_UINT32, {n});
  ASSERT_EQ(pos.size(), 3 * n);
  ASSERT_EQ(vel.size(), 3 * n);
  ASSERT_EQ(rho.size(), n);
  ASSERT_EQ(prs.size(), n);
  ASSERT_EQ(code.size(), n);
  ASSERT_EQ(id.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    const float ep[3] = {s.position[i].x, s.position[i].y, s.position[i].z};
    const float ev[3] = {s.velocity_density[i].x, s.velocity_density[i].y, s.velocity_density[i].z};
    expect_bits_equal(&pos[3 * i], ep, sizeof ep, "position");
    expect_bits_equal(&vel[3 * i], ev, sizeof ev, "velocity");
    expect_bits_equal(&rho[i], &s.velocity_density[i].w, sizeof(float), "density");
    expect_bits_equal(&prs[i], &s.pressure[i], sizeof(float), "pressure");
    EXPECT_EQ(code[i], s.code[i]) << i;
    EXPECT_EQ(id[i], i);
  }

  const double time = read_scalar_attribute<double>(f.id, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
  expect_bits_equal(&time, &s.time, sizeof(double), "time attribute");
  EXPECT_EQ(read_scalar_attribute<std::int64_t>(f.id, "step", H5T_STD_I64LE, H5T_NATIVE_INT64),
            static_cast<std::int64_t>(s.step));

  EXPECT_EQ(read_units(f.id, "position"), "m");
  EXPECT_EQ(read_units(f.id, "velocity"), "m/s");
  EXPECT_EQ(read_units(f.id, "density"), "kg/m^3");
  EXPECT_EQ(read_units(f.id, "pressure"), "Pa");
}

}  // namespace

TEST(Output, SnapshotsRoundTripBitExactly) {
  TempDir tmp;
  const fs::path dir = tmp.path() / "run" / "snapshots";  // created by the writer, parents too
  SnapshotWriter w(dir.string());
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_EQ(w.count(), 0);

  const HostSnapshot s0 = make_snapshot(0.0, 0, 0.0f);
  const HostSnapshot s1 = make_snapshot(0.1, 1234567890123L, 0.5f);
  w.write(s0);
  EXPECT_EQ(w.count(), 1);
  w.write(s1);
  EXPECT_EQ(w.count(), 2);

  check_snapshot_file(dir / "snap_00000.h5", s0);
  check_snapshot_file(dir / "snap_00001.h5", s1);

  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".tmp") << "leftover temporary file " << e.path();
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"particles.xdmf", "snap_00000.h5", "snap_00001.h5"}));
}

TEST(Output, XdmfListsAllSnapshotsWithRelativePaths) {
  TempDir tmp;
  SnapshotWriter w(tmp.path().string());
  w.write(make_snapshot(0.0, 0, 0.0f));
  {
    const std::string x = slurp(tmp.path() / "particles.xdmf");
    EXPECT_EQ(count_of(x, "GridType=\"Uniform\""), 1u);  // rewritten after each write
  }
  w.write(make_snapshot(0.125, 50, 1.0f));
  const std::string x = slurp(tmp.path() / "particles.xdmf");

  EXPECT_NE(x.find("<Xdmf Version=\"3.0\""), std::string::npos);
  EXPECT_NE(x.find("GridType=\"Collection\" CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_EQ(count_of(x, "GridType=\"Uniform\""), 2u);
  EXPECT_EQ(count_of(x, "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"10\" NodesPerElement=\"1\">"), 2u);
  EXPECT_EQ(count_of(x, "<Geometry GeometryType=\"XYZ\">"), 2u);
  EXPECT_NE(x.find("<Time Value=\"0\"/>"), std::string::npos);
  EXPECT_NE(x.find("<Time Value=\"0.125\"/>"), std::string::npos);
  // The first grid comes before the second and the times are in that order.
  EXPECT_LT(x.find("snap_00000.h5:/position"), x.find("snap_00001.h5:/position"));
  EXPECT_LT(x.find("<Time Value=\"0\"/>"), x.find("<Time Value=\"0.125\"/>"));

  for (const char* file : {"snap_00000.h5", "snap_00001.h5"}) {
    for (const char* ds : {"position", "velocity"})
      EXPECT_NE(x.find(std::string("Dimensions=\"10 3\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">") + file +
                       ":/" + ds + "<"),
                std::string::npos)
          << file << " " << ds;
    for (const char* ds : {"density", "pressure"})
      EXPECT_NE(x.find(std::string("Dimensions=\"10\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">") + file +
                       ":/" + ds + "<"),
                std::string::npos)
          << file << " " << ds;
    EXPECT_NE(x.find(std::string("Dimensions=\"10\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">") + file +
                     ":/code<"),
              std::string::npos);
    // id serves twice: as the vertex connectivity of the topology and as an attribute.
    EXPECT_EQ(count_of(x, std::string("Dimensions=\"10\" NumberType=\"UInt\" Precision=\"4\" Format=\"HDF\">") + file +
                              ":/id<"),
              2u);
  }
  EXPECT_EQ(count_of(x, "<Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">"), 2u);
  for (const char* a : {"density", "pressure", "code", "id"})
    EXPECT_EQ(count_of(x, std::string("<Attribute Name=\"") + a + "\" AttributeType=\"Scalar\" Center=\"Node\">"), 2u)
        << a;
  // Relative paths only: the folder can be moved.
  EXPECT_EQ(x.find(tmp.path().string()), std::string::npos);
  std::size_t n_items = 0;
  const std::string open_tag = "Format=\"HDF\">";
  for (auto pos = x.find(open_tag); pos != std::string::npos; pos = x.find(open_tag, pos + 1)) {
    const auto b = pos + open_tag.size();
    const std::string ref = x.substr(b, x.find('<', b) - b);  // e.g. snap_00000.h5:/position
    const auto colon = ref.find(":/");
    ASSERT_NE(colon, std::string::npos) << ref;
    EXPECT_EQ(ref.substr(0, colon).find('/'), std::string::npos) << "not a bare file name: " << ref;
    EXPECT_TRUE(ref.rfind("snap_0000", 0) == 0) << ref;
    ++n_items;
  }
  EXPECT_EQ(n_items, 2u * 7u);  // per grid: topology, geometry and five attributes
  EXPECT_FALSE(fs::exists(tmp.path() / "particles.xdmf.tmp"));
}

TEST(Output, SnapshotWithInconsistentSizesThrows) {
  TempDir tmp;
  SnapshotWriter w(tmp.path().string());
  HostSnapshot s = make_snapshot(0.0, 0, 0.0f);
  s.pressure.pop_back();
  EXPECT_THROW(w.write(s), std::runtime_error);
  EXPECT_EQ(w.count(), 0);
  EXPECT_FALSE(fs::exists(tmp.path() / "snap_00000.h5"));
  EXPECT_FALSE(fs::exists(tmp.path() / "particles.xdmf"));
}

TEST(Output, HdfFailureThrowsNamingTheFileAndLeavesNoFile) {
  TempDir tmp;
  SnapshotWriter w(tmp.path().string());
  // A directory in the way of the temporary file: H5Fcreate fails.
  fs::create_directory(tmp.path() / "snap_00000.h5.tmp");
  H5E_auto2_t old_func;
  void* old_data;
  H5Eget_auto2(H5E_DEFAULT, &old_func, &old_data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // keep the HDF5 error stack off the test log
  try {
    w.write(make_snapshot(0.0, 0, 0.0f));
    ADD_FAILURE() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("snap_00000.h5"), std::string::npos) << e.what();
  }
  H5Eset_auto2(H5E_DEFAULT, old_func, old_data);
  EXPECT_EQ(w.count(), 0);
  EXPECT_FALSE(fs::exists(tmp.path() / "snap_00000.h5"));
}

TEST(Output, SnapshotDirectoryThatIsAFileThrows) {
  TempDir tmp;
  const fs::path file = tmp.path() / "not_a_dir";
  std::ofstream(file) << "x";
  try {
    SnapshotWriter w(file.string());
    ADD_FAILURE() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

TEST(Output, SeriesWriterHeaderAndRows) {
  TempDir tmp;
  const fs::path p = tmp.path() / "front.csv";
  {
    SeriesWriter s(p.string(), "xmax_m");
    EXPECT_EQ(slurp(p), "time_s,xmax_m\n");  // flushed at once
    s.append(0.0, 1.0);
    s.append(0.092031603, 1.128);
    s.append(1.0 / 3.0, -2.5e-12);
    EXPECT_EQ(slurp(p), "time_s,xmax_m\n0,1\n0.092031603,1.128\n0.333333333,-2.5e-12\n");  // flushed per row
  }
  EXPECT_EQ(slurp(p), "time_s,xmax_m\n0,1\n0.092031603,1.128\n0.333333333,-2.5e-12\n");
}

TEST(Output, SeriesWriterUnopenableFileThrowsWithPath) {
  TempDir tmp;
  const std::string p = (tmp.path() / "missing_dir" / "front.csv").string();
  try {
    SeriesWriter s(p, "xmax_m");
    ADD_FAILURE() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}
