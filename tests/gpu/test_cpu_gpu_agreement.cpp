// CPU-GPU agreement (label gpu): the same scene on both backends, field by field, after
// 200 steps with a fixed time step (so both take the same steps), for several effect sets.
// Skipped where no CUDA device is present.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/scene/geometry.h"
#include "core/scene/scene_reader.h"
#include "core/solver/engine_base.h"
#include "core/solver/setup.h"
#include "tests/support/run_helpers.h"
#include "validation/reference_series.h"

namespace breach {
namespace {

struct Diff {
  double pos = 0, vel = 0, rho = 0, vmax = 0;
};

Diff run_both_scene(const Scene& scene, int steps);

Diff run_both(const std::vector<std::string>& sets, int steps) {
  return run_both_scene(read_scene(testing::case_path("gate3d_water.toml"), sets), steps);
}

Diff run_both_scene(const Scene& scene, int steps) {
  const ParticleSet ps = build_particles(scene);
  const SolverSetup setup = make_setup(scene, ps);
  auto cpu = make_engine("cpu", setup, ps);
  auto gpu = make_engine("cuda", setup, ps);
  for (int k = 0; k < steps; ++k) {
    cpu->step();
    gpu->step();
  }
  EXPECT_NEAR(cpu->time(), gpu->time(), 1e-12);
  const HostSnapshot a = cpu->snapshot(), b = gpu->snapshot();
  Diff d;
  std::size_t i_vel = 0, i_rho = 0;  // where the largest differences are (printed)
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.code[i], b.code[i]) << "particle " << i;
    const auto &pa = a.position[i], &pb = b.position[i];
    const auto &va = a.velocity_density[i], &vb = b.velocity_density[i];
    d.pos = std::max(d.pos, double(std::max({std::abs(pa.x - pb.x), std::abs(pa.y - pb.y), std::abs(pa.z - pb.z)})));
    const double dv = std::max({std::abs(va.x - vb.x), std::abs(va.y - vb.y), std::abs(va.z - vb.z)});
    if (dv > d.vel) d.vel = dv, i_vel = i;
    if (std::abs(va.w - vb.w) > d.rho) d.rho = std::abs(va.w - vb.w), i_rho = i;
    d.vmax = std::max(d.vmax, double(std::sqrt(va.x * va.x + va.y * va.y + va.z * va.z)));
  }
  std::printf("CPU-GPU after %d steps: max |dx| = %.3g m (%.3g dp), max |dv| = %.3g m/s (vmax %.3g), max |drho| = %.3g\n",
              steps, d.pos, d.pos / scene.run.dp, d.vel, d.vmax, d.rho);
  if (a.size() > 0)
    for (const auto& [what, k] : {std::pair{"dv", i_vel}, std::pair{"drho", i_rho}})
      std::printf("  largest %s at particle %zu (code %d) at (%.4f, %.4f, %.4f) m\n", what, k, int(a.code[k]),
                  a.position[k].x, a.position[k].y, a.position[k].z);
  // The tip probe's pass and reduction (EngineBase::tip) over the whole domain, on both
  // backends: the positions agree to 1e-3 dp, so the tips agree unless a neighbour count flips
  // at its radius, which moves the tip by a spacing at most.
  const Vec3d lo = scene.domain.min, hi = scene.domain.max;
  const double r = std::min(2 * scene.run.dp, 2 * setup.h);
  const double tip_cpu = cpu->tip(lo, hi, r, 6), tip_gpu = gpu->tip(lo, hi, r, 6);
  std::printf("  tip over the domain: CPU %.6f m, GPU %.6f m\n", tip_cpu, tip_gpu);
  EXPECT_NEAR(tip_gpu, tip_cpu, scene.run.dp);
  // The volume probe's count (EngineBase::count_fluid): the whole domain holds every fluid
  // particle still in it on both; so does a box that ends in the middle of the widest gap
  // between the CPU's fluid x values in the fluid's middle half, which lies far from any
  // particle of either backend (their positions agree to 1e-3 dp).
  std::vector<double> xs;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (is_fluid(code_t(a.code[i]))) xs.push_back(a.position[i].x);
  std::sort(xs.begin(), xs.end());
  double split = 0.5 * (lo[0] + hi[0]), gap = -1;
  for (std::size_t k = xs.size() / 4; k + 1 < 3 * xs.size() / 4; ++k)
    if (xs[k + 1] - xs[k] > gap) gap = xs[k + 1] - xs[k], split = 0.5 * (xs[k] + xs[k + 1]);
  const Vec3d mid{split, hi[1], hi[2]};
  const std::int64_t all_cpu = cpu->count_fluid(lo, hi), all_gpu = gpu->count_fluid(lo, hi);
  const std::int64_t half_cpu = cpu->count_fluid(lo, mid), half_gpu = gpu->count_fluid(lo, mid);
  std::printf("  fluid in the domain: CPU %lld, GPU %lld; below x = %.4f m: CPU %lld, GPU %lld\n",
              static_cast<long long>(all_cpu), static_cast<long long>(all_gpu), split, static_cast<long long>(half_cpu),
              static_cast<long long>(half_gpu));
  EXPECT_EQ(all_gpu, all_cpu);
  if (gap > 0.01 * scene.run.dp) {  // no particle of either within 0.005 dp of the face
    EXPECT_EQ(half_gpu, half_cpu);
  } else {
    EXPECT_LE(std::llabs(static_cast<long long>(half_gpu - half_cpu)), 2);
  }
  if (xs.size() > 4) {
    EXPECT_LT(half_cpu, all_cpu);  // the box splits the fluid
  }
  EXPECT_LT(d.pos, 1e-3 * scene.run.dp);
  EXPECT_LT(d.vel, 1e-3 * std::max(d.vmax, 0.1));
  EXPECT_LT(d.rho, 0.05);  // kg/m^3, i.e. 5e-5 relative
  return d;
}

class CpuGpu : public ::testing::TestWithParam<std::vector<std::string>> {
 protected:
  void SetUp() override {
    if (!cuda_available()) GTEST_SKIP() << "no CUDA device";
  }
};

TEST_P(CpuGpu, FieldsAgreeAfter200Steps) {
  std::vector<std::string> sets = {"run.dp=0.02", "run.dt_fixed=2e-4", "output.snapshot_interval=0"};
  for (const auto& s : GetParam()) sets.push_back(s);
  run_both(sets, 200);
}

INSTANTIATE_TEST_SUITE_P(
    Effects, CpuGpu,
    ::testing::Values(
        std::vector<std::string>{},  // the scene's own set: Wendland, artificial, Fourtakas, Symplectic
        std::vector<std::string>{"physics.kernel=cubic", "physics.integrator=verlet",
                                 "physics.density_diffusion=molteni"},
        std::vector<std::string>{"physics.viscosity=laminar", "physics.density_diffusion=fourtakas-full"},
        std::vector<std::string>{"physics.viscosity=laminar+sps", "physics.density_diffusion=none"},
        std::vector<std::string>{"domain.periodic=[\"y\"]", "domain.min=[-0.05,0.0,-0.05]", "wall.0.open_faces=[\"+z\",\"-y\",\"+y\"]",
                                 "domain.max=[1.55,0.3,0.5]"},
        // The boundary modules' passes and their wall-contact clamp (boundaries/contact).
        std::vector<std::string>{"physics.boundary=mdbc"},
        // The module's pass and the clamp with more lanes than the automatic choice.
        std::vector<std::string>{"physics.boundary=mdbc", "run.cuda_boundary_lanes=8", "run.cuda_contact_lanes=16"},
        // Without the clamp: it takes the approach velocity off a particle closer than 0.25 dp
        // and leaves it on one just farther, a jump that a rounding difference can flip. Here
        // it flipped for one particle at the gate's face: the CPU against itself, cells of 2h
        // against cells of h (another summation order), differed by 7.3e-4 m/s and 0.14 kg/m^3
        // after 200 steps with the clamp and by 1.2e-5 m/s and 0.003 kg/m^3 without (session
        // 6); the GPU run with the clamp differed from the CPU by the same 7.3e-4 and 0.14.
        std::vector<std::string>{"physics.boundary=mdbc", "physics.mdbc_slip=no-slip-viscous",
                                 "physics.viscosity=laminar", "physics.wall_contact=none"},
        std::vector<std::string>{"physics.boundary=ghost", "physics.viscosity=laminar", "physics.integrator=verlet"},
        // Session 11's opt-in pair: the quadratic no-slip continuation (five-field corrected
        // system at every ghost node) and the normalised Morris term of the Newtonian fluid.
        std::vector<std::string>{"physics.boundary=ghost", "physics.viscosity=laminar",
                                 "physics.noslip_extrapolation=quadratic", "physics.viscous_moments=normalised"},
        // Ghosts whose inviscid terms see Marrone et al.'s free-slip velocity
        // (physics.ghost_inviscid_velocity; the default is the wall's velocity).
        std::vector<std::string>{"physics.boundary=ghost", "physics.ghost_inviscid_velocity=free-slip"},
        // The corrector reusing the predictor's boundary values (physics.boundary_update).
        std::vector<std::string>{"physics.boundary=mdbc", "physics.boundary_update=predictor"},
        std::vector<std::string>{"physics.boundary=ghost", "physics.boundary_update=predictor"},
        // Cell culling in the neighbour query (run.cell_cull): on the CPU bitwise the whole
        // block (NeighbourCull tests), so here the GPU's culled walk against it; with ghost
        // nodes, whose queries sit at mirrored points, and the list off.
        std::vector<std::string>{"run.cell_cull=on", "run.neighbour_list=off", "physics.boundary=ghost"},
        std::vector<std::string>{"run.cell_cull=on", "run.neighbour_list=off", "physics.boundary=mdbc",
                                 "physics.viscosity=laminar+sps"},
        // Particle shifting (core/physics/shifting.h) with its free-surface test, Symplectic and
        // Verlet (the corrector's and the leapfrog's update).
        std::vector<std::string>{"physics.shifting=nofixed", "physics.shifting_free_surface=2.75"},
        std::vector<std::string>{"physics.shifting=full", "physics.integrator=verlet"},
        // The wall-shear model's two passes (boundaries/wall_shear), behind DBC walls (the rising
        // gate's velocity in the relative one), with the step's neighbour list; and behind mDBC
        // walls that slip in the viscous terms, with a viscous fluid (0.5 Pa s), where the model
        // is the walls' only friction and its effect is large: the same CPU run without it differs
        // by 0.018 m/s after the 200 steps (vmax 0.25 m/s), a hundred times the cases' spread.
        std::vector<std::string>{"physics.wall_shear=log-law"},
        std::vector<std::string>{"physics.wall_shear=log-law", "run.neighbour_list=on", "run.neighbour_list_steps=10"},
        std::vector<std::string>{"physics.wall_shear=log-law", "physics.boundary=mdbc", "physics.mdbc_slip=free-slip",
                                 "physics.viscosity=laminar", "material.0.viscosity=0.5"},
        // One neighbour list serving up to 10 steps (run.neighbour_list_steps): no sort between
        // builds, the drift check, mDBC's ghost-node queries on the unsorted grid.
        std::vector<std::string>{"run.neighbour_list=on", "run.neighbour_list_steps=10", "physics.boundary=mdbc"},
        std::vector<std::string>{"run.neighbour_list=on", "run.neighbour_list_steps=10",
                                 "run.neighbour_list_skin=0.1", "physics.integrator=verlet"}));

// Non-Newtonian: every law, both shear-rate estimators and both stress forms, on the 3D
// Carbopol gate scene with its [[material]] block replaced by the law's.
struct LawCase {
  const char* material;  // the TOML lines of the material after name/density
  std::vector<std::string> sets;
};
// Test names (ctest shows the printed value): the law's name and the overrides.
void PrintTo(const LawCase& c, std::ostream* os) {
  const std::string m = c.material;
  const auto q = m.find('"');
  *os << (q == std::string::npos ? m : m.substr(q + 1, m.find('"', q + 1) - q - 1));
  for (const auto& x : c.sets) *os << " " << x;
}

std::string with_material(const std::string& text, const std::string& material) {
  const auto b = text.find("[[material]]");
  const auto e = text.find("\n[[", b + 1);
  return text.substr(0, b) + "[[material]]\nname = \"carbopol\"\ndensity = 1000.0\n" + material + "\n" +
         text.substr(e);
}

class CpuGpuRheology : public ::testing::TestWithParam<LawCase> {
 protected:
  void SetUp() override {
    if (!cuda_available()) GTEST_SKIP() << "no CUDA device";
  }
};

TEST_P(CpuGpuRheology, FieldsAgreeAfter200Steps) {
  const std::string path = testing::case_path("gate3d_carbopol.toml");
  std::ifstream f(path);
  std::stringstream text;
  text << f.rdbuf();
  std::vector<std::string> sets = {"run.dp=0.02", "run.dt_fixed=1e-4", "output.snapshot_interval=0"};
  for (const auto& s : GetParam().sets) sets.push_back(s);
  run_both_scene(read_scene_string(with_material(text.str(), GetParam().material), path, sets), 200);
}

INSTANTIATE_TEST_SUITE_P(
    Laws, CpuGpuRheology,
    ::testing::Values(
        LawCase{"rheology = \"herschel-bulkley\"\ntau_y = 57.12\nK = 15.35\nn = 0.42\neta_max = 1000.0", {}},
        LawCase{"rheology = \"herschel-bulkley\"\ntau_y = 57.12\nK = 15.35\nn = 0.42\neta_max = 1000.0",
                {"physics.shear_rate=fda"}},
        LawCase{"rheology = \"herschel-bulkley\"\ntau_y = 57.12\nK = 15.35\nn = 0.42\neta_max = 1000.0",
                {"physics.viscous_form=constitutive"}},
        LawCase{"rheology = \"herschel-bulkley\"\ntau_y = 57.12\nK = 15.35\nn = 0.42\neta_max = 1000.0",
                {"physics.shear_rate=fda", "physics.viscous_form=constitutive", "physics.kernel=cubic"}},
        LawCase{"rheology = \"herschel-bulkley-papanastasiou\"\ntau_y = 57.12\nK = 15.35\nn = 0.42\nm = 10.0", {}},
        LawCase{"rheology = \"bi-viscosity\"\ntau_c = 57.12\nK = 15.35\nn = 0.42\nB = 0.005",
                {"physics.integrator=verlet"}},
        // The study's law with its walls at rest in the viscous terms (DualSPHysics' NN fork):
        // the rising gate's particles read from the zeroed viscous velocity field.
        LawCase{"rheology = \"bi-viscosity\"\ntau_c = 57.12\nK = 15.35\nn = 0.42\nB = 0.005",
                {"physics.integrator=verlet", "physics.wall_viscous_velocity=rest"}},
        LawCase{"rheology = \"bingham\"\ntau_y = 20.0\nmu_p = 5.0\neta_max = 500.0", {}},
        LawCase{"rheology = \"power-law\"\nK = 2.0\nn = 0.6\neta_max = 200.0", {"physics.shear_rate=fda"}},
        LawCase{"rheology = \"newtonian\"\nviscosity = 15.4", {}},
        // The Poiseuille channel's options behind DBC walls (issue 3's b/40 runs): normalised
        // kernel moments and the distance-weighted wall mirror, which reads the wall normals.
        LawCase{"rheology = \"herschel-bulkley\"\ntau_y = 57.12\nK = 15.35\nn = 0.42\neta_max = 1000.0",
                {"physics.viscous_moments=normalised", "physics.wall_mirror=distance"}},
        // The non-Newtonian law behind each boundary module (DBC above): mDBC, and ghost walls.
        LawCase{"rheology = \"herschel-bulkley\"\ntau_y = 57.12\nK = 15.35\nn = 0.42\neta_max = 1000.0",
                {"physics.boundary=mdbc", "physics.viscous_moments=normalised"}},
        LawCase{"rheology = \"herschel-bulkley\"\ntau_y = 57.12\nK = 15.35\nn = 0.42\neta_max = 1000.0",
                {"physics.boundary=ghost"}},
        LawCase{"rheology = \"herschel-bulkley\"\ntau_y = 57.12\nK = 15.35\nn = 0.42\neta_max = 1000.0",
                {"physics.boundary=mdbc", "run.neighbour_list=on", "run.neighbour_list_steps=10"}}));

// A scene and its --set overrides.
struct SceneCase {
  const char* scene;
  std::vector<std::string> sets;
};
void PrintTo(const SceneCase& c, std::ostream* os) {
  *os << c.scene;
  for (const auto& x : c.sets) *os << " " << x;
}

// Two CUDA engines of one scene (run.dp = 0.02 m plus the case's overrides) whose setups differ
// as `edit` makes the second one; 200 steps each, `between(k)` after step k of the first.
struct EnginePair {
  std::unique_ptr<EngineBase> a, b;
};
template <class Edit, class Between>
EnginePair run_pair(const SceneCase& c, Edit edit, Between between) {
  std::vector<std::string> sets = {"run.dp=0.02", "output.snapshot_interval=0"};
  for (const auto& s : c.sets) sets.push_back(s);
  const Scene scene = read_scene(testing::case_path(c.scene), sets);
  const ParticleSet ps = build_particles(scene);
  const SolverSetup first = make_setup(scene, ps);
  SolverSetup second = first;
  edit(second);
  EnginePair p{make_engine("cuda", first, ps), make_engine("cuda", second, ps)};
  for (int k = 0; k < 200; ++k) {
    p.a->step();
    p.b->step();
    between(k, *p.a);
  }
  return p;
}

class CudaScene : public ::testing::TestWithParam<SceneCase> {
 protected:
  void SetUp() override {
    if (!cuda_available()) GTEST_SKIP() << "no CUDA device";
  }
};

// run.step_overlap on the device: the next step's first force pass queued before the step's
// read of its limits (Engine::step) changes no bit of the run (StepOverlap.* on the CPU).
class CudaStepOverlap : public CudaScene {};

TEST_P(CudaStepOverlap, RunsAreBitwiseTheStepWithoutOverlap) {
  auto [a, b] = run_pair(GetParam(), [](SolverSetup& s) { s.step_overlap = false; }, [](int, EngineBase&) {});
  EXPECT_GT(a->overlapped_steps(), 50);
  EXPECT_EQ(b->overlapped_steps(), 0);
  std::printf("%lld of 200 steps overlapped, %lld redone\n", static_cast<long long>(a->overlapped_steps()),
              static_cast<long long>(a->overlap_misses()));
  testing::expect_same_state(*a, *b, GetParam().scene, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, CudaStepOverlap,
    ::testing::Values(SceneCase{"gate3d_water.toml", {"run.step_overlap=on"}},
                      SceneCase{"gate3d_water.toml", {"physics.boundary=ghost", "physics.viscosity=laminar", "run.step_overlap=on"}},
                      SceneCase{"gate3d_carbopol.toml", {"physics.boundary=mdbc", "run.step_overlap=on"}}));

// SolverSetup::fused_passes on the device: the pressures written by the kernels that write
// the densities are PressurePass's numbers, and the corrector's drift maxima DriftTerms', so
// whole runs agree bit for bit with the separate passes (FusedPasses.* on the CPU), with
// snapshots (the module's pass again) in the fused run.
class CudaFusedPasses : public CudaScene {};

TEST_P(CudaFusedPasses, RunsAreBitwiseTheSeparatePasses) {
  auto [a, b] = run_pair(GetParam(), [](SolverSetup& s) { s.fused_passes = false; },
                         [](int k, EngineBase& e) { if (k % 25 == 7) (void)e.snapshot(); });
  EXPECT_EQ(a->list_builds(), b->list_builds());
  testing::expect_same_state(*a, *b, GetParam().scene, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, CudaFusedPasses,
    ::testing::Values(SceneCase{"gate3d_water.toml", {}},
                      SceneCase{"gate3d_water.toml", {"physics.boundary=ghost", "physics.viscosity=laminar"}},
                      SceneCase{"gate3d_water.toml", {"physics.boundary=mdbc", "physics.integrator=verlet"}},
                      SceneCase{"gate3d_carbopol.toml", {"physics.boundary=mdbc"}},
                      SceneCase{"gate3d_carbopol.toml", {"physics.boundary=mdbc", "physics.boundary_update=predictor"}}));

// The 3D gate dam break over the whole run: the front position of the two backends agrees
// within 1 % at every probe time once the front has left the gate.
TEST(CpuGpuRun, GateFrontAgreesWithinOnePercent) {
  if (!cuda_available()) GTEST_SKIP() << "no CUDA device";
  std::vector<std::vector<double>> fronts;
  for (const char* backend : {"cpu", "cuda"}) {
    const Scene scene = read_scene(testing::case_path("gate3d_water.toml"),
                                   {"output.snapshot_interval=0", "run.t_end=0.8"});
    RunOptions opt;
    opt.out_dir = testing::temp_dir(backend);
    opt.backend = backend;
    opt.quiet = true;
    std::vector<double> f;
    const RunResult r = run_scene(scene, opt, validation::scene_probes());
    ASSERT_TRUE(r.completed) << r.error;
    const auto s = validation::read_series_csv(opt.out_dir + "/probes/front.csv");
    fronts.push_back(s.v);
    if (const char* keep = std::getenv("BREACH_TEST_OUT"))  // keep the series for the record
      std::filesystem::copy_file(opt.out_dir + "/probes/front.csv",
                                 std::string(keep) + "/gate_front_" + backend + ".csv",
                                 std::filesystem::copy_options::overwrite_existing);
  }
  const std::size_t n = std::min(fronts[0].size(), fronts[1].size());
  ASSERT_GT(n, 100u);
  double worst = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (fronts[0][k] < 0.36) continue;  // front still at the gate
    worst = std::max(worst, std::abs(fronts[0][k] - fronts[1][k]) / fronts[0][k]);
  }
  std::printf("gate front CPU vs GPU: worst relative difference %.4f over %zu probe times\n", worst, n);
  EXPECT_LT(worst, 0.01);
}

}  // namespace
}  // namespace breach
