// Breach: probes that measure what the experiments measured (PHYSICS.md section 9):
//  front     first point along a line (from its start) where the fluid kernel sum
//            sum_j V_j W drops below the threshold, linearly interpolated; reported as the
//            coordinate along the line's dominant axis (x for a horizontal line along x).
//  height    the same along a vertical line from the bed up: the free-surface z, where the
//            sum first drops below the threshold after it has been above it. A line that
//            starts on the bed or inside it starts dry: there the fluid fills at most half
//            the kernel support (less across DBC's gap), at or under the 3D threshold 0.5.
//            Until session 32 that dry start was the surface: the 3D gate scenes' sensors
//            read 0 under 4 cm of gel behind DBC walls. 0 if no sample is wet.
//  pressure  Shepard-interpolated pressure at a point (0 where the kernel sum is below
//            the threshold, i.e. the point is dry).
//  force     one component of the fluid's force on a [[body]] (pressure and viscous pair
//            terms of the last force pass), N in 3D, N per metre of depth in 2D.
//  tip       the leading edge of the fluid as a camera sees it: the coordinate, along the
//            dominant axis of the box with corners start and end, of the fluid particle
//            furthest from start inside the box that has at least min_neighbours other fluid
//            particles within 2 dp (or the kernel support 2h, if smaller), so that a lone
//            splash ahead does not count; start's
//            coordinate if there is none. Where the layer behind the front is thinner than a
//            kernel support, the front probe's kernel sum falls below its threshold behind the
//            edge and reads short; this one does not.
//  volume    the fluid in the box with corners start and end, half-open (lo <= x < hi in each
//            axis; in 2D y is not tested): its mass over the reference density rho0, i.e.
//            the volume it fills at rest density (m^3; m^2 per metre of depth in 2D). Each
//            particle counts whole, as its m / rho0 = dp^dim, so boxes that split the domain
//            (sharing faces) sum to the volume of the fluid still in it exactly: a box
//            downstream of a gate measures what has passed it.
// Thresholds default to 0.5 in 3D and 0.4 in 2D (DualSPHysics' gauges). Each probe writes
// DIR/probes/<name>.csv with header time_s,<quantity>.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/io/output.h"
#include "core/solver/run.h"

namespace breach::validation {

// Position along [0, 1] of the line where `ksum` first drops below `threshold`, with linear
// interpolation between samples; 0 if the first sample is already below, 1 if none is.
// from_first_wet: the crossing after the first sample at or above the threshold (height
// probes); 0 if there is none.
double first_crossing(const std::vector<double>& ksum, double threshold, bool from_first_wet = false);

// The tip probe's value (above) over positions with code bits in w (a snapshot's), searched on
// the host. Runs take it from the backend (EngineBase::tip, one pass and one reduction); this
// is the reference the tests hold that pass to.
double tip_position(const std::vector<Real4>& pos, const Vec3d& start, const Vec3d& end, double radius,
                    int min_neighbours);

class ProbeSet final : public Observer {
 public:
  // resume_time >= 0: continue existing series, dropping rows after that time.
  ProbeSet(const Scene& scene, const SolverSetup& setup, const std::string& out_dir, double resume_time = -1);
  void observe(EngineBase& engine) override;
  std::string name() const override { return "probes"; }
  // Last value of each probe, in scene order (for tests and the summary).
  const std::vector<double>& last_values() const { return last_; }

 private:
  struct Probe {
    ProbeSpec spec;
    std::vector<Vec3d> points;
    int axis = 0;
    double threshold = 0.5;
    int min_neighbours = 0;  // tip
    double radius = 0;       // tip: 2 dp
    double volume_per_particle = 0;  // volume: m / rho0
    std::unique_ptr<SeriesWriter> csv;
  };
  std::vector<Probe> probes_;
  std::vector<double> last_;
};

// The observer factory `breach run` uses: the scene's [[probe]] list.
ObserverFactory scene_probes();

}  // namespace breach::validation
