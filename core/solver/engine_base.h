// Breach: the backend-independent face of the step engine. The driver (simulation.h)
// holds one EngineBase; engine.h implements it once, for CpuExec and for CudaExec.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/output.h"
#include "core/scene/geometry.h"
#include "core/solver/setup.h"

namespace breach {

// A numerical blow-up: which particle, where, when, and the probable cause.
class NumericalBlowUp : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StepReport {
  double time = 0, dt = 0;
  long step = 0;
  bool dt_clamped = false;  // dt fell below dt_min and was clamped
  bool dt_viscous = false;  // the viscous limit h^2/(lambda nu_max) set dt (laminar or non-Newtonian)
  double nu_max = 0;        // non-Newtonian: largest apparent kinematic viscosity, m^2/s
};

// Kernel-weighted sums at sample points over fluid particles:
//   kernel_sum = sum_j V_j W(x - x_j), pressure = sum_j p_j V_j W / kernel_sum.
struct Sample {
  double kernel_sum = 0, pressure = 0;
};

class EngineBase {
 public:
  virtual ~EngineBase() = default;
  virtual StepReport step() = 0;
  virtual double time() const = 0;
  virtual long steps() const = 0;
  virtual HostSnapshot snapshot() = 0;
  virtual std::vector<Sample> sample(const std::vector<Vec3d>& points) = 0;
  // The tip probe (validation/probes.h): along the dominant axis of the box with corners
  // start and end, the coordinate of the fluid particle furthest from start inside the box
  // with at least min_neighbours other fluid particles closer than radius (at most the
  // kernel support 2h); start's coordinate if there is none. One pass and one reduction on the
  // backend; one number comes back.
  virtual double tip(const Vec3d& start, const Vec3d& end, double radius, int min_neighbours) = 0;
  virtual std::int64_t count_out() = 0;
  // Fluid particles in the domain inside the box with corners a and b, half-open: lo <= x < hi
  // in each axis (in 2D, y is not tested). The volume probe (validation/probes.h). One pass
  // and one reduction on the backend.
  virtual std::int64_t count_fluid(const Vec3d& a, const Vec3d& b) = 0;
  // Force of the fluid on the body named by the scene's force probes (zero without one).
  virtual Vec3d body_force() = 0;
  virtual std::size_t size() const = 0;
  virtual std::size_t bytes_per_particle() const = 0;
  virtual std::string backend() const = 0;
  virtual std::string device_name() const = 0;
  // The per-step neighbour list: whether this run uses one, and how many particles overflowed
  // its capacity in the last build (they fall back to the cell-grid query: correct, slower).
  virtual bool neighbour_list_on() const = 0;
  virtual std::int64_t list_overflows() = 0;
  // Sorts with a list build since the engine started (run.neighbour_list_steps > 1 lets one
  // list serve several steps), and, for tests, the pairs within 2h the current list lacks.
  virtual std::int64_t list_builds() const { return 0; }
  virtual std::int64_t list_missing_pairs() { return -1; }
  // Threads per particle in the force pass (run.cuda_lanes; 1 on the CPU).
  virtual int force_lanes() const { return 1; }
  virtual int boundary_lanes() const { return 1; }  // the mDBC/ghost pass's (run.cuda_boundary_lanes)
  virtual int contact_lanes() const { return 1; }   // the wall-contact clamp's own pass's (run.cuda_contact_lanes; 0: none)
  // run.step_overlap: steps whose successor's first force pass was queued before their read,
  // and how many of those passes the next step's sort made void.
  virtual std::int64_t overlapped_steps() const { return 0; }
  virtual std::int64_t overlap_misses() const { return 0; }
  // Times the wall-contact clamp moved a fluid particle (boundaries/contact/wall_contact.h).
  virtual std::int64_t wall_contacts() { return 0; }
  // Checkpoints: the whole state, and a restore that continues bit for bit.
  virtual EngineState save_state() = 0;
  virtual void restore_state(const EngineState& state) = 0;
};

std::unique_ptr<EngineBase> make_engine_cpu(const SolverSetup& setup, const ParticleSet& particles);
#if defined(BREACH_WITH_CUDA)
std::unique_ptr<EngineBase> make_engine_cuda(const SolverSetup& setup, const ParticleSet& particles);
#endif
// Whether this build has the CUDA backend and a usable GPU is present.
bool cuda_available();

// backend: "auto" (CUDA when available), "cpu" or "cuda".
std::unique_ptr<EngineBase> make_engine(const std::string& backend, const SolverSetup& setup,
                                        const ParticleSet& particles);

}  // namespace breach
