// Breach: run outputs. HDF5 snapshots with an XDMF sidecar (ParaView opens
// snapshots/particles.xdmf directly), probe series as CSV, summary.json.
#pragma once

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/exec/hd.h"

namespace breach {

// One snapshot's host copy of the particle fields, in particle-id order.
struct HostSnapshot {
  double time = 0;
  long step = 0;
  std::vector<Real4> position;       // x, y, z (m), w = particle code bits (see hd.h)
  std::vector<Real4> velocity_density;  // vx, vy, vz (m/s), w = density (kg/m^3)
  std::vector<float> pressure;       // Pa
  std::vector<std::int32_t> code;    // particle code
  // Non-Newtonian runs only (empty otherwise): apparent dynamic viscosity (Pa s) and shear
  // rate sqrt(2 D:D) (1/s) of the last strain-rate pass; 0 for boundary particles.
  std::vector<float> viscosity, shear_rate;
  std::size_t size() const { return position.size(); }
};

// Writes DIR/snap_NNNNN.h5 files (datasets: position N x 3, velocity N x 3, density,
// pressure, code, id; attributes time, step) and keeps DIR/particles.xdmf, a temporal
// collection of all written snapshots, up to date after every write (written to a temporary
// file and renamed, so a crash never leaves a broken sidecar).
class SnapshotWriter {
 public:
  explicit SnapshotWriter(std::string directory);
  // Resuming a run: the first `times.size()` snapshots already in the directory (of n
  // particles each) are kept, later ones are removed, and numbering continues after them.
  SnapshotWriter(std::string directory, const std::vector<double>& times, std::size_t n);
  const std::vector<double> times() const {
    std::vector<double> t;
    for (const auto& e : entries_) t.push_back(e.time);
    return t;
  }
  void write(const HostSnapshot& s);
  int count() const { return static_cast<int>(entries_.size()); }

 private:
  struct Entry { std::string file; double time; std::size_t n; };
  void write_xdmf() const;
  std::string dir_;
  std::vector<Entry> entries_;
  bool rheology_fields_ = false;  // snapshots carry viscosity and shear_rate (one scene: all do)
};

// Set-up point data for ParaView (wall normals and ghost nodes, `breach normals`): fields of
// n points, each either float64 `values` or int32 `ints`, n rows of `components` (1 or 3).
struct PointField {
  std::string name;
  std::string units;            // "" for none
  std::size_t components = 1;   // 1 (scalar) or 3 (vector)
  std::vector<double> values;   // n * components, row-major; or
  std::vector<std::int32_t> ints;
};

// Writes STEM.h5 (one dataset per field, `units` attributes, and `index` = 0..n-1) and its
// sidecar STEM.xdmf: one Polyvertex grid per entry {grid name, geometry field} of `grids`,
// placed by that 3-component field and carrying every field as an attribute. Throws
// std::runtime_error naming the file on any failure or on fields of unequal length.
void write_point_fields(const std::string& stem, const std::vector<PointField>& fields,
                        const std::vector<std::pair<std::string, std::string>>& grids);

// A probe series: a CSV file with header `time_s,<quantity>` flushed after every row, so a
// crash loses nothing already measured.
class SeriesWriter {
 public:
  SeriesWriter(const std::string& path, const std::string& quantity);
  // Resuming a run: keeps the header and the rows with time <= resume_time of an existing
  // file (rows written after the checkpoint are dropped), then appends.
  SeriesWriter(const std::string& path, const std::string& quantity, double resume_time);
  void append(double time, double value);

 private:
  std::ofstream out_;
};

// The complete state of an engine, in its own (sorted) particle order, so that a run
// continued from it takes exactly the steps the uninterrupted run would have taken.
struct EngineState {
  double time = 0, dt_next = 0;
  long step = 0;
  int verlet_counter = 0;
  std::vector<Real4> position, velocity_density, velocity_density_prev;  // prev: Verlet only
  std::vector<Real4> position_carry;  // the positions' rounding remainders (run.position_update = "compensated")
  std::vector<std::uint32_t> id;
};

// Checkpoint file: the engine state plus the times of the snapshots written so far. Written
// to PATH.tmp and renamed over PATH, so a crash while writing leaves the previous checkpoint
// intact. Throws std::runtime_error naming the file on any HDF5 failure.
void write_checkpoint(const std::string& path, const EngineState& state, const std::vector<double>& snapshot_times);
EngineState read_checkpoint(const std::string& path, std::vector<double>& snapshot_times);

}  // namespace breach
