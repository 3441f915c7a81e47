// Breach: run outputs. HDF5 snapshots with an XDMF sidecar (ParaView opens
// snapshots/particles.xdmf directly), probe series as CSV, summary.json.
#pragma once

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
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
  std::size_t size() const { return position.size(); }
};

// Writes DIR/snap_NNNNN.h5 files (datasets: position N x 3, velocity N x 3, density,
// pressure, code, id; attributes time, step) and keeps DIR/particles.xdmf, a temporal
// collection of all written snapshots, up to date after every write (written to a temporary
// file and renamed, so a crash never leaves a broken sidecar).
class SnapshotWriter {
 public:
  explicit SnapshotWriter(std::string directory);
  void write(const HostSnapshot& s);
  int count() const { return static_cast<int>(entries_.size()); }

 private:
  struct Entry { std::string file; double time; std::size_t n; };
  void write_xdmf() const;
  std::string dir_;
  std::vector<Entry> entries_;
};

// A probe series: a CSV file with header `time_s,<quantity>` flushed after every row, so a
// crash loses nothing already measured.
class SeriesWriter {
 public:
  SeriesWriter(const std::string& path, const std::string& quantity);
  void append(double time, double value);

 private:
  std::ofstream out_;
};

}  // namespace breach
