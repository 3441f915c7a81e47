// Breach: run outputs (output.h). HDF5 snapshots through the HDF5 C API, an XDMF 3
// sidecar for ParaView, probe series as CSV.
#include "core/io/output.h"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <fmt/format.h>

namespace breach {

namespace fs = std::filesystem;

namespace {

// ---------------------------------------------------------------------------
// HDF5 helpers: every id is owned by a Handle that closes it; every call that returns a
// status or an id is checked, and a failure throws std::runtime_error naming the file.
// ---------------------------------------------------------------------------

using CloseFn = herr_t (*)(hid_t);

class Handle {
 public:
  Handle(hid_t id, CloseFn close, const std::string& file, const char* what) : id_(id), close_(close) {
    if (id_ < 0) throw std::runtime_error(fmt::format("HDF5: {} failed for '{}'", what, file));
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0) close_(id_);  // error path only; the checked close is close_checked()
  }
  hid_t get() const { return id_; }
  // Closes now and checks the result (used for the file, whose close flushes the data).
  void close_checked(const std::string& file, const char* what) {
    const hid_t id = std::exchange(id_, H5I_INVALID_HID);
    if (close_(id) < 0) throw std::runtime_error(fmt::format("HDF5: {} failed for '{}'", what, file));
  }

 private:
  hid_t id_;
  CloseFn close_;
};

void check(herr_t status, const std::string& file, const std::string& what) {
  if (status < 0) throw std::runtime_error(fmt::format("HDF5: {} failed for '{}'", what, file));
}

// A fixed-length, NUL-terminated ASCII string attribute `name` = `value` on object `obj`.
void write_string_attribute(hid_t obj, const char* name, const std::string& value, const std::string& file,
                            const std::string& where) {
  const std::string what = fmt::format("attribute '{}' of {}", name, where);
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, file, ("H5Tcopy for " + what).c_str());
  check(H5Tset_size(type.get(), value.size() + 1), file, "H5Tset_size for " + what);
  check(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), file, "H5Tset_strpad for " + what);
  check(H5Tset_cset(type.get(), H5T_CSET_ASCII), file, "H5Tset_cset for " + what);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, file, ("H5Screate for " + what).c_str());
  Handle attr(H5Acreate2(obj, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, file,
              ("H5Acreate2 for " + what).c_str());
  check(H5Awrite(attr.get(), type.get(), value.c_str()), file, "H5Awrite for " + what);
  attr.close_checked(file, ("H5Aclose for " + what).c_str());
}

template <typename T>
void write_scalar_attribute(hid_t obj, const char* name, hid_t file_type, hid_t mem_type, T value,
                            const std::string& file) {
  const std::string what = fmt::format("file attribute '{}'", name);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, file, ("H5Screate for " + what).c_str());
  Handle attr(H5Acreate2(obj, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, file,
              ("H5Acreate2 for " + what).c_str());
  check(H5Awrite(attr.get(), mem_type, &value), file, "H5Awrite for " + what);
  attr.close_checked(file, ("H5Aclose for " + what).c_str());
}

// Dataset `name` of shape n (cols == 1) or n x cols, file type `file_type`, written from
// `data` of memory type `mem_type`, with a `units` attribute.
void write_dataset(hid_t file_id, const char* name, hid_t file_type, hid_t mem_type, const void* data,
                   std::size_t n, std::size_t cols, const char* units, const std::string& file) {
  const std::string what = fmt::format("dataset '{}'", name);
  const hsize_t dims[2] = {static_cast<hsize_t>(n), static_cast<hsize_t>(cols)};
  Handle space(H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), H5Sclose, file,
               ("H5Screate_simple for " + what).c_str());
  Handle dset(H5Dcreate2(file_id, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
              H5Dclose, file, ("H5Dcreate2 for " + what).c_str());
  if (n > 0) check(H5Dwrite(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), file, "H5Dwrite for " + what);
  if (units) write_string_attribute(dset.get(), "units", units, file, what);
  dset.close_checked(file, ("H5Dclose for " + what).c_str());
}

// Writes `text` to `path` through `path.tmp` and a rename, so `path` is either the old or
// the new content, never a partial one.
void write_text_atomically(const fs::path& path, const std::string& text) {
  fs::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("cannot open '{}' for writing", tmp.string()));
    out << text;
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error(fmt::format("cannot write '{}'", tmp.string()));
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error(
        fmt::format("cannot rename '{}' to '{}': {}", tmp.string(), path.string(), ec.message()));
  }
}

}  // namespace

// ---------------------------------------------------------------------------
// SnapshotWriter
// ---------------------------------------------------------------------------

SnapshotWriter::SnapshotWriter(std::string directory) : dir_(std::move(directory)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_))
    throw std::runtime_error(fmt::format("cannot create snapshot directory '{}': {}", dir_,
                                         ec ? ec.message() : "not a directory"));
}

SnapshotWriter::SnapshotWriter(std::string directory, const std::vector<double>& times, std::size_t n)
    : SnapshotWriter(std::move(directory)) {
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::string name = fmt::format("snap_{:05d}.h5", k);
    if (!fs::exists(fs::path(dir_) / name))
      throw std::runtime_error(fmt::format("cannot resume: snapshot '{}' is missing", (fs::path(dir_) / name).string()));
    entries_.push_back(Entry{name, times[k], n});
  }
  // Snapshots written after the checkpoint belong to the lost part of the run.
  for (std::size_t k = times.size();; ++k) {
    const fs::path extra = fs::path(dir_) / fmt::format("snap_{:05d}.h5", k);
    if (!fs::exists(extra)) break;
    fs::remove(extra);
  }
  write_xdmf();
}

void SnapshotWriter::write(const HostSnapshot& s) {
  const std::size_t n = s.size();
  const std::string name = fmt::format("snap_{:05d}.h5", entries_.size());
  const fs::path final_path = fs::path(dir_) / name;
  fs::path tmp_path = final_path;
  tmp_path += ".tmp";
  const std::string file = final_path.string();

  if (s.velocity_density.size() != n || s.pressure.size() != n || s.code.size() != n)
    throw std::runtime_error(fmt::format(
        "snapshot for '{}' has inconsistent sizes: position {}, velocity_density {}, pressure {}, code {}",
        file, n, s.velocity_density.size(), s.pressure.size(), s.code.size()));

  // Host buffers in the layout of the datasets.
  std::vector<float> position(3 * n), velocity(3 * n), density(n);
  std::vector<std::uint32_t> id(n);
  for (std::size_t i = 0; i < n; ++i) {
    position[3 * i + 0] = s.position[i].x;
    position[3 * i + 1] = s.position[i].y;
    position[3 * i + 2] = s.position[i].z;
    velocity[3 * i + 0] = s.velocity_density[i].x;
    velocity[3 * i + 1] = s.velocity_density[i].y;
    velocity[3 * i + 2] = s.velocity_density[i].z;
    density[i] = s.velocity_density[i].w;
    id[i] = static_cast<std::uint32_t>(i);
  }
  static_assert(sizeof(real) == 4, "snapshot datasets are float32");

  try {
    Handle f(H5Fcreate(tmp_path.string().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, file,
             "H5Fcreate (temporary file)");
    write_dataset(f.get(), "position", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, position.data(), n, 3, "m", file);
    write_dataset(f.get(), "velocity", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, velocity.data(), n, 3, "m/s", file);
    write_dataset(f.get(), "density", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, density.data(), n, 1, "kg/m^3", file);
    write_dataset(f.get(), "pressure", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, s.pressure.data(), n, 1, "Pa", file);
    if (s.viscosity.size() == n && s.shear_rate.size() == n) {
      write_dataset(f.get(), "viscosity", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, s.viscosity.data(), n, 1, "Pa s", file);
      write_dataset(f.get(), "shear_rate", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, s.shear_rate.data(), n, 1, "1/s", file);
      rheology_fields_ = true;
    }
    write_dataset(f.get(), "code", H5T_STD_I32LE, H5T_NATIVE_INT32, s.code.data(), n, 1, nullptr, file);
    write_dataset(f.get(), "id", H5T_STD_U32LE, H5T_NATIVE_UINT32, id.data(), n, 1, nullptr, file);
    write_scalar_attribute(f.get(), "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, s.time, file);
    write_scalar_attribute(f.get(), "step", H5T_STD_I64LE, H5T_NATIVE_INT64, static_cast<std::int64_t>(s.step),
                           file);
    check(H5Fflush(f.get(), H5F_SCOPE_LOCAL), file, "H5Fflush");
    f.close_checked(file, "H5Fclose");
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp_path, ignored);
    throw;
  }

  std::error_code ec;
  fs::rename(tmp_path, final_path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp_path, ignored);
    throw std::runtime_error(fmt::format("cannot rename '{}' to '{}': {}", tmp_path.string(), file, ec.message()));
  }

  entries_.push_back(Entry{name, s.time, n});
  write_xdmf();
}

void SnapshotWriter::write_xdmf() const {
  // XDMF 3: one Uniform grid per snapshot in a Temporal collection. Paths are bare file
  // names, relative to the .xdmf file, so the folder can be moved as a whole.
  std::string x;
  x += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n";
  x += "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n";
  x += "  <Domain>\n";
  x += "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const Entry& e : entries_) {
    const auto item = [&](const char* dataset, bool vector, const char* number_type) {
      return fmt::format(
          "<DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"4\" Format=\"HDF\">{}:/{}</DataItem>",
          vector ? fmt::format("{} 3", e.n) : fmt::format("{}", e.n), number_type, e.file, dataset);
    };
    const auto attribute = [&](const char* dataset, bool vector, const char* number_type) {
      return fmt::format(
          "        <Attribute Name=\"{0}\" AttributeType=\"{1}\" Center=\"Node\">\n"
          "          {2}\n"
          "        </Attribute>\n",
          dataset, vector ? "Vector" : "Scalar", item(dataset, vector, number_type));
    };
    const std::string stem = e.file.substr(0, e.file.size() - 3);  // without ".h5"
    x += fmt::format("      <Grid Name=\"{}\" GridType=\"Uniform\">\n", stem);
    x += fmt::format("        <Time Value=\"{}\"/>\n", e.time);
    // One vertex cell per particle, its connectivity the id dataset (0..N-1). Without a
    // connectivity item ParaView's Xdmf3 reader makes points but no cells, which the
    // default Surface representation does not draw.
    x += fmt::format("        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\">\n",
                     e.n);
    x += "          " + item("id", false, "UInt") + "\n";
    x += "        </Topology>\n";
    x += "        <Geometry GeometryType=\"XYZ\">\n";
    x += "          " + item("position", true, "Float") + "\n";
    x += "        </Geometry>\n";
    x += attribute("velocity", true, "Float");
    x += attribute("density", false, "Float");
    x += attribute("pressure", false, "Float");
    if (rheology_fields_) {
      x += attribute("viscosity", false, "Float");
      x += attribute("shear_rate", false, "Float");
    }
    x += attribute("code", false, "Int");
    x += attribute("id", false, "UInt");
    x += "      </Grid>\n";
  }
  x += "    </Grid>\n";
  x += "  </Domain>\n";
  x += "</Xdmf>\n";
  write_text_atomically(fs::path(dir_) / "particles.xdmf", x);
}

// ---------------------------------------------------------------------------
// Point fields (set-up data)
// ---------------------------------------------------------------------------

void write_point_fields(const std::string& stem, const std::vector<PointField>& fields,
                        const std::vector<std::pair<std::string, std::string>>& grids) {
  const std::string file = stem + ".h5";
  const fs::path h5 = file;
  std::size_t n = 0;
  bool first = true;
  for (const PointField& f : fields) {
    if (f.components != 1 && f.components != 3)
      throw std::runtime_error(fmt::format("point field '{}' for '{}': components must be 1 or 3", f.name, file));
    const std::size_t len = f.ints.empty() ? f.values.size() : f.ints.size();
    if (len % f.components != 0 || (!first && len / f.components != n))
      throw std::runtime_error(fmt::format("point field '{}' for '{}' has {} values, expected {} x {}", f.name,
                                           file, len, n, f.components));
    n = len / f.components;
    first = false;
  }
  std::vector<std::uint32_t> index(n);
  for (std::size_t i = 0; i < n; ++i) index[i] = static_cast<std::uint32_t>(i);

  fs::path tmp = h5;
  tmp += ".tmp";
  try {
    Handle f(H5Fcreate(tmp.string().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, file,
             "H5Fcreate (temporary file)");
    for (const PointField& p : fields) {
      const char* units = p.units.empty() ? nullptr : p.units.c_str();
      if (p.ints.empty())
        write_dataset(f.get(), p.name.c_str(), H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, p.values.data(), n, p.components,
                      units, file);
      else
        write_dataset(f.get(), p.name.c_str(), H5T_STD_I32LE, H5T_NATIVE_INT32, p.ints.data(), n, p.components, units,
                      file);
    }
    write_dataset(f.get(), "index", H5T_STD_U32LE, H5T_NATIVE_UINT32, index.data(), n, 1, nullptr, file);
    f.close_checked(file, "H5Fclose");
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
  std::error_code ec;
  fs::rename(tmp, h5, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot rename '{}' to '{}': {}", tmp.string(), file, ec.message()));

  const std::string base = h5.filename().string();
  const auto item = [&](const PointField& p) {
    return fmt::format("<DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" Format=\"HDF\">{}:/{}</DataItem>",
                       p.components == 3 ? fmt::format("{} 3", n) : fmt::format("{}", n),
                       p.ints.empty() ? "Float" : "Int", p.ints.empty() ? 8 : 4, base, p.name);
  };
  std::string x;
  x += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n";
  x += "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n";
  x += "  <Domain>\n";
  for (const auto& [grid, geometry] : grids) {
    const auto g = std::find_if(fields.begin(), fields.end(), [&](const PointField& p) { return p.name == geometry; });
    if (g == fields.end() || g->components != 3 || !g->ints.empty())
      throw std::runtime_error(fmt::format("grid '{}' for '{}': no float 3-component field '{}'", grid, file, geometry));
    x += fmt::format("    <Grid Name=\"{}\" GridType=\"Uniform\">\n", grid);
    x += fmt::format("      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\">\n", n);
    x += fmt::format("        <DataItem Dimensions=\"{}\" NumberType=\"UInt\" Precision=\"4\" Format=\"HDF\">{}:/index</DataItem>\n",
                     n, base);
    x += "      </Topology>\n";
    x += "      <Geometry GeometryType=\"XYZ\">\n";
    x += "        " + item(*g) + "\n";
    x += "      </Geometry>\n";
    for (const PointField& p : fields)
      x += fmt::format("      <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n        {}\n      </Attribute>\n",
                       p.name, p.components == 3 ? "Vector" : "Scalar", item(p));
    x += "    </Grid>\n";
  }
  x += "  </Domain>\n";
  x += "</Xdmf>\n";
  write_text_atomically(fs::path(stem + ".xdmf"), x);
}

// ---------------------------------------------------------------------------
// SeriesWriter
// ---------------------------------------------------------------------------

SeriesWriter::SeriesWriter(const std::string& path, const std::string& quantity) {
  out_.open(path, std::ios::out | std::ios::trunc);
  if (!out_) throw std::runtime_error(fmt::format("cannot open series file '{}' for writing", path));
  out_ << "time_s," << quantity << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error(fmt::format("cannot write series file '{}'", path));
}

SeriesWriter::SeriesWriter(const std::string& path, const std::string& quantity, double resume_time) {
  std::vector<std::string> keep;
  {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(fmt::format("cannot resume: series file '{}' is missing", path));
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
      if (header) {
        header = false;
        continue;
      }
      const double t = std::strtod(line.c_str(), nullptr);
      if (t <= resume_time + 1e-7 * std::max(1.0, std::abs(resume_time))) keep.push_back(line);
    }
  }
  out_.open(path, std::ios::out | std::ios::trunc);
  if (!out_) throw std::runtime_error(fmt::format("cannot open series file '{}' for writing", path));
  out_ << "time_s," << quantity << '\n';
  for (const auto& l : keep) out_ << l << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error(fmt::format("cannot write series file '{}'", path));
}

void SeriesWriter::append(double time, double value) {
  char line[64];
  const int len = std::snprintf(line, sizeof line, "%.9g,%.9g\n", time, value);
  out_.write(line, len);
  out_.flush();
  if (!out_) throw std::runtime_error("cannot append to series file (write failed)");
}

// ---------------------------------------------------------------------------
// Checkpoints
// ---------------------------------------------------------------------------

namespace {

template <typename T>
T read_scalar_attribute(hid_t obj, const char* name, hid_t mem_type, const std::string& file) {
  Handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose, file, fmt::format("H5Aopen '{}'", name).c_str());
  T v{};
  check(H5Aread(attr.get(), mem_type, &v), file, fmt::format("H5Aread '{}'", name));
  return v;
}

template <typename T>
std::vector<T> read_dataset(hid_t f, const char* name, hid_t mem_type, std::size_t cols, const std::string& file) {
  Handle dset(H5Dopen2(f, name, H5P_DEFAULT), H5Dclose, file, fmt::format("H5Dopen2 '{}'", name).c_str());
  Handle space(H5Dget_space(dset.get()), H5Sclose, file, "H5Dget_space");
  hsize_t dims[2] = {0, 0};
  const int rank = H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (rank < 1) throw std::runtime_error(fmt::format("HDF5: bad dataset '{}' in '{}'", name, file));
  std::vector<T> v(static_cast<std::size_t>(dims[0]) * cols);
  if (!v.empty()) check(H5Dread(dset.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), file,
                        fmt::format("H5Dread '{}'", name));
  return v;
}

}  // namespace

void write_checkpoint(const std::string& path, const EngineState& st, const std::vector<double>& snapshot_times) {
  static_assert(sizeof(Real4) == 16, "Real4 is four float32");
  fs::path tmp = path;
  tmp += ".tmp";
  const std::size_t n = st.position.size();
  try {
    Handle f(H5Fcreate(tmp.string().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, path,
             "H5Fcreate (temporary checkpoint)");
    write_dataset(f.get(), "position_code", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, st.position.data(), n, 4,
                  "m (w: particle code bits)", path);
    write_dataset(f.get(), "velocity_density", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, st.velocity_density.data(), n, 4,
                  "m/s, kg/m^3", path);
    if (!st.velocity_density_prev.empty())
      write_dataset(f.get(), "velocity_density_prev", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT,
                    st.velocity_density_prev.data(), n, 4, "m/s, kg/m^3", path);
    if (!st.position_carry.empty())
      write_dataset(f.get(), "position_carry", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, st.position_carry.data(), n, 4,
                    "m (rounding remainders of the positions)", path);
    write_dataset(f.get(), "id", H5T_STD_U32LE, H5T_NATIVE_UINT32, st.id.data(), n, 1, nullptr, path);
    write_dataset(f.get(), "snapshot_times", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, snapshot_times.data(),
                  snapshot_times.size(), 1, "s", path);
    write_scalar_attribute(f.get(), "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, st.time, path);
    write_scalar_attribute(f.get(), "dt_next", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, st.dt_next, path);
    write_scalar_attribute(f.get(), "step", H5T_STD_I64LE, H5T_NATIVE_INT64, static_cast<std::int64_t>(st.step), path);
    write_scalar_attribute(f.get(), "verlet_counter", H5T_STD_I32LE, H5T_NATIVE_INT32,
                           static_cast<std::int32_t>(st.verlet_counter), path);
    check(H5Fflush(f.get(), H5F_SCOPE_LOCAL), path, "H5Fflush");
    f.close_checked(path, "H5Fclose");
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot rename '{}' to '{}': {}", tmp.string(), path, ec.message()));
}

EngineState read_checkpoint(const std::string& path, std::vector<double>& snapshot_times) {
  if (!fs::exists(path)) throw std::runtime_error(fmt::format("no checkpoint '{}' to resume from", path));
  Handle f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, path, "H5Fopen");
  EngineState st;
  st.time = read_scalar_attribute<double>(f.get(), "time", H5T_NATIVE_DOUBLE, path);
  st.dt_next = read_scalar_attribute<double>(f.get(), "dt_next", H5T_NATIVE_DOUBLE, path);
  st.step = static_cast<long>(read_scalar_attribute<std::int64_t>(f.get(), "step", H5T_NATIVE_INT64, path));
  st.verlet_counter = read_scalar_attribute<std::int32_t>(f.get(), "verlet_counter", H5T_NATIVE_INT32, path);
  st.position = read_dataset<Real4>(f.get(), "position_code", H5T_NATIVE_FLOAT, 1, path);
  st.velocity_density = read_dataset<Real4>(f.get(), "velocity_density", H5T_NATIVE_FLOAT, 1, path);
  if (H5Lexists(f.get(), "velocity_density_prev", H5P_DEFAULT) > 0)
    st.velocity_density_prev = read_dataset<Real4>(f.get(), "velocity_density_prev", H5T_NATIVE_FLOAT, 1, path);
  if (H5Lexists(f.get(), "position_carry", H5P_DEFAULT) > 0)
    st.position_carry = read_dataset<Real4>(f.get(), "position_carry", H5T_NATIVE_FLOAT, 1, path);
  st.id = read_dataset<std::uint32_t>(f.get(), "id", H5T_NATIVE_UINT32, 1, path);
  snapshot_times = read_dataset<double>(f.get(), "snapshot_times", H5T_NATIVE_DOUBLE, 1, path);
  return st;
}

}  // namespace breach
