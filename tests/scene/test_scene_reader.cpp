// Tests of the scene reader (core/scene/scene_reader.h): a valid scene with every section,
// defaults, 2D flattening, the malformed scenes of tests/scene/bad/ (one problem each),
// --set overrides and the round trip through Scene::effective_toml.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/scene/scene_reader.h"

namespace fs = std::filesystem;
using namespace breach;

namespace {

const fs::path kBad = fs::path(BREACH_SOURCE_DIR) / "tests" / "scene" / "bad";

// A folder of its own under the system temporary folder, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("breach_scene_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    std::ofstream(p) << text;
    return p;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// A 3D scene with every section; the mesh file is written next to it.
const char* kFullScene = R"(name = "dam"
description = "a 3D dam break with a rising gate"

[domain]
dim = 3
min = [-0.1, -0.1, -0.1]
max = [2.0, 0.6, 1.0]
periodic = ["y"]

[run]
dp = 0.01
t_end = 2.5
dt_fixed = 1e-5
coef_dt_min = 0.1
max_steps = 1000
backend = "cpu"

[physics]
kernel = "cubic"
hdp = 1.5
gravity = [0, 0, -9.8]
coefsound = 15
speed_of_sound = 40.0
still_water_height = 0.3
gamma = 7
viscosity = "laminar+sps"
artificial_alpha = 0.02
viscosity_bound_factor = 0.5
density_diffusion = "fourtakas-full"
density_diffusion_delta = 0.2
integrator = "verlet"
verlet_steps = 30
cfl = 0.25
boundary = "dbc"
initial_density = "uniform"

[[material]]
name = "carbopol"
density = 1010
viscosity = 0.05

[[material]]
name = "water"

[[fluid]]
min = [0, 0, 0]
max = [0.4, 0.5, 0.3]

[[fluid]]
material = "water"
min = [1, 0, 0]
max = [1.5, 0.5, 0.05]

[[wall]]
min = [0, 0, 0]
max = [1.9, 0.5, 0.8]
open_faces = ["+z"]

[[wall]]
shape = "mesh"
file = "meshes/gate.off"
offset = [0.4, 0, 0]
scale = 0.001
layers = 3
side = "solid"
body = "gate"

[[body]]
name = "gate"

[[body.motion]]
start = 0.1
stop = 2
velocity = [0, 0, 0.17]

[[body.motion]]
start = 2
velocity = [0, 0, 0]

[output]
snapshot_interval = 0.1
probe_interval = 0.01
progress_interval = 5

[[probe]]
kind = "front"
name = "front"
start = [0.4, 0.25, 0.005]
end = [1.9, 0.25, 0.005]
spacing = 0.002
threshold = 0.45

[[probe]]
kind = "height"
name = "H1"
start = [0.6, 0.25, 0]
end = [0.6, 0.25, 0.5]

[[probe]]
kind = "pressure"
name = "p-bed_1"
point = [0.2, 0.25, 0.01]
)";

// The smallest valid scene: a 2D box of fluid.
const char* kMinimal2D = R"(
[domain]
dim = 2
min = [0, 5, 0]
max = [1, 7, 1]

[run]
dp = 0.02
t_end = 1

[[fluid]]
min = [0, 3, 0]
max = [0.2, 9, 0.2]

[physics]
gravity = [0, -1, -9.81]
)";

fs::path write_full_scene(const TempDir& dir) {
  fs::create_directories(dir.path() / "meshes");
  dir.write("meshes/gate.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  return dir.write("dam.toml", kFullScene);
}

// Every field of a Scene except file, directory and effective_toml, for comparisons.
std::string describe(const Scene& s) {
  std::ostringstream o;
  o.precision(17);
  auto v = [&](const Vec3d& x) { o << "[" << x[0] << "," << x[1] << "," << x[2] << "]"; };
  auto shape = [&](const Shape& sh) {
    o << " shape " << int(sh.kind) << " ";
    v(sh.min);
    v(sh.max);
    o << " " << sh.mesh_file << " ";
    v(sh.mesh_offset);
    o << " " << sh.mesh_scale;
  };
  o << s.name << "|" << s.description << "\n";
  o << "domain " << s.domain.dim << " ";
  v(s.domain.min);
  v(s.domain.max);
  o << s.domain.periodic[0] << s.domain.periodic[1] << s.domain.periodic[2] << "\n";
  const auto& r = s.run;
  o << "run " << r.dp << " " << r.t_end << " " << r.dt_fixed.value_or(-1) << " " << r.coef_dt_min
    << " " << r.max_steps.value_or(-1) << " " << r.backend << "\n";
  const auto& p = s.physics;
  o << "physics " << to_string(p.kernel) << " " << p.coefh << " " << p.hdp.value_or(-1) << " ";
  v(p.gravity);
  o << " " << p.coefsound << " " << p.speed_of_sound.value_or(-1) << " "
    << p.still_water_height.value_or(-1) << " " << p.gamma << " " << to_string(p.viscosity) << " "
    << p.artificial_alpha << " " << p.viscosity_bound_factor << " "
    << to_string(p.density_diffusion) << " " << p.density_diffusion_delta << " "
    << to_string(p.integrator) << " " << p.verlet_steps << " " << p.cfl << " " << p.boundary << " "
    << int(p.initial_density) << "\n";
  for (const auto& m : s.materials)
    o << "material " << m.name << " " << m.density << " " << m.viscosity << " " << m.rheology << "\n";
  for (const auto& f : s.fluids) {
    o << "fluid " << f.material;
    shape(f.shape);
    o << "\n";
  }
  for (const auto& w : s.walls) {
    o << "wall " << w.layers << " " << w.side << " " << w.body;
    for (const auto& f : w.open_faces) o << " " << f;
    shape(w.shape);
    o << "\n";
  }
  for (const auto& b : s.bodies) {
    o << "body " << b.name;
    for (const auto& m : b.motion) {
      o << " (" << m.start << " " << m.stop << " ";
      v(m.velocity);
      o << ")";
    }
    o << "\n";
  }
  o << "output " << s.output.snapshot_interval << " " << s.output.probe_interval << " "
    << s.output.progress_interval << "\n";
  for (const auto& q : s.probes) {
    o << "probe " << to_string(q.kind) << " " << q.name << " ";
    v(q.start);
    v(q.end);
    v(q.point);
    o << " " << q.spacing << " " << q.threshold << "\n";
  }
  return o.str();
}

// Runs `f`, which must throw SceneError; returns it.
template <class F>
SceneError expect_error(F&& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "no SceneError was thrown";
  return SceneError("", 0, "", "none");
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Valid scenes
// ---------------------------------------------------------------------------------------

TEST(SceneReader, FullSceneValues) {
  TempDir dir;
  const fs::path path = write_full_scene(dir);
  const Scene s = read_scene(path.string());

  EXPECT_EQ(s.file, path.string());
  EXPECT_EQ(s.directory, dir.path().string());
  EXPECT_EQ(s.name, "dam");
  EXPECT_EQ(s.description, "a 3D dam break with a rising gate");

  EXPECT_EQ(s.domain.dim, 3);
  EXPECT_EQ(s.domain.min, (Vec3d{-0.1, -0.1, -0.1}));
  EXPECT_EQ(s.domain.max, (Vec3d{2.0, 0.6, 1.0}));
  EXPECT_EQ(s.domain.periodic, (std::array<bool, 3>{false, true, false}));

  EXPECT_DOUBLE_EQ(s.run.dp, 0.01);
  EXPECT_DOUBLE_EQ(s.run.t_end, 2.5);
  ASSERT_TRUE(s.run.dt_fixed);
  EXPECT_DOUBLE_EQ(*s.run.dt_fixed, 1e-5);
  EXPECT_DOUBLE_EQ(s.run.coef_dt_min, 0.1);
  EXPECT_EQ(s.run.max_steps, 1000);
  EXPECT_EQ(s.run.backend, "cpu");

  const PhysicsSpec& p = s.physics;
  EXPECT_EQ(p.kernel, KernelKind::cubic);
  ASSERT_TRUE(p.hdp);
  EXPECT_DOUBLE_EQ(*p.hdp, 1.5);
  EXPECT_DOUBLE_EQ(p.coefh, 1.5 / std::sqrt(3.0));  // the same h from either key
  EXPECT_EQ(p.gravity, (Vec3d{0, 0, -9.8}));
  EXPECT_DOUBLE_EQ(p.coefsound, 15);
  EXPECT_EQ(p.speed_of_sound, 40.0);
  EXPECT_EQ(p.still_water_height, 0.3);
  EXPECT_DOUBLE_EQ(p.gamma, 7);
  EXPECT_EQ(p.viscosity, ViscosityKind::laminar_sps);
  EXPECT_DOUBLE_EQ(p.artificial_alpha, 0.02);
  EXPECT_DOUBLE_EQ(p.viscosity_bound_factor, 0.5);
  EXPECT_EQ(p.density_diffusion, DensityDiffusionKind::fourtakas_full);
  EXPECT_DOUBLE_EQ(p.density_diffusion_delta, 0.2);
  EXPECT_EQ(p.integrator, IntegratorKind::verlet);
  EXPECT_EQ(p.verlet_steps, 30);
  EXPECT_DOUBLE_EQ(p.cfl, 0.25);
  EXPECT_EQ(p.boundary, "dbc");
  EXPECT_EQ(p.initial_density, InitialDensity::uniform);

  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[0].name, "carbopol");
  EXPECT_DOUBLE_EQ(s.materials[0].density, 1010);
  EXPECT_DOUBLE_EQ(s.materials[0].viscosity, 0.05);
  EXPECT_EQ(s.materials[0].rheology, "newtonian");
  EXPECT_EQ(s.materials[1].name, "water");
  EXPECT_DOUBLE_EQ(s.materials[1].density, 1000);  // defaults
  EXPECT_DOUBLE_EQ(s.materials[1].viscosity, 1e-3);
  EXPECT_DOUBLE_EQ(s.material("water").density, 1000);

  ASSERT_EQ(s.fluids.size(), 2u);
  EXPECT_EQ(s.fluids[0].material, "carbopol");  // default: the first material
  EXPECT_EQ(s.fluids[0].shape.kind, ShapeKind::box);
  EXPECT_EQ(s.fluids[0].shape.max, (Vec3d{0.4, 0.5, 0.3}));
  EXPECT_EQ(s.fluids[1].material, "water");

  ASSERT_EQ(s.walls.size(), 2u);
  const WallBlock& tank = s.walls[0];
  EXPECT_EQ(tank.layers, 2);
  EXPECT_EQ(tank.side, "outside");
  EXPECT_EQ(tank.open_faces, (std::vector<std::string>{"+z"}));
  EXPECT_EQ(tank.body, "");
  const WallBlock& gate = s.walls[1];
  EXPECT_EQ(gate.shape.kind, ShapeKind::mesh);
  EXPECT_EQ(fs::path(gate.shape.mesh_file), fs::absolute(dir.path() / "meshes" / "gate.off"));
  EXPECT_EQ(gate.shape.mesh_offset, (Vec3d{0.4, 0, 0}));
  EXPECT_DOUBLE_EQ(gate.shape.mesh_scale, 0.001);
  EXPECT_EQ(gate.layers, 3);
  EXPECT_EQ(gate.side, "solid");
  EXPECT_EQ(gate.body, "gate");

  ASSERT_EQ(s.bodies.size(), 1u);
  ASSERT_EQ(s.bodies[0].motion.size(), 2u);
  EXPECT_DOUBLE_EQ(s.bodies[0].motion[0].start, 0.1);
  EXPECT_DOUBLE_EQ(s.bodies[0].motion[0].stop, 2);
  EXPECT_EQ(s.bodies[0].motion[0].velocity, (Vec3d{0, 0, 0.17}));
  EXPECT_DOUBLE_EQ(s.bodies[0].motion[1].stop, 1e30);  // default: forever

  EXPECT_DOUBLE_EQ(s.output.snapshot_interval, 0.1);
  EXPECT_DOUBLE_EQ(s.output.probe_interval, 0.01);
  EXPECT_DOUBLE_EQ(s.output.progress_interval, 5);

  ASSERT_EQ(s.probes.size(), 3u);
  EXPECT_EQ(s.probes[0].kind, ProbeKind::front);
  EXPECT_DOUBLE_EQ(s.probes[0].spacing, 0.002);
  EXPECT_DOUBLE_EQ(s.probes[0].threshold, 0.45);
  EXPECT_EQ(s.probes[1].kind, ProbeKind::height);
  EXPECT_EQ(s.probes[1].name, "H1");
  EXPECT_EQ(s.probes[1].end, (Vec3d{0.6, 0.25, 0.5}));
  EXPECT_DOUBLE_EQ(s.probes[1].spacing, 0);  // default: dp/2, decided by the probe
  EXPECT_EQ(s.probes[2].kind, ProbeKind::pressure);
  EXPECT_EQ(s.probes[2].name, "p-bed_1");
  EXPECT_EQ(s.probes[2].point, (Vec3d{0.2, 0.25, 0.01}));
}

TEST(SceneReader, DefaultsAnd2DFlattening) {
  const Scene s = read_scene_string(kMinimal2D, "some/folder/tank2d.toml");
  EXPECT_EQ(s.name, "tank2d");  // the file stem
  EXPECT_EQ(s.directory, "some/folder");
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.domain.dim, 2);
  // Every y is 0 in 2D.
  EXPECT_EQ(s.domain.min, (Vec3d{0, 0, 0}));
  EXPECT_EQ(s.domain.max, (Vec3d{1, 0, 1}));
  EXPECT_EQ(s.fluids[0].shape.min, (Vec3d{0, 0, 0}));
  EXPECT_EQ(s.fluids[0].shape.max, (Vec3d{0.2, 0, 0.2}));
  EXPECT_EQ(s.physics.gravity, (Vec3d{0, 0, -9.81}));
  EXPECT_EQ(s.domain.periodic, (std::array<bool, 3>{false, false, false}));

  // Defaults of scene.h.
  const PhysicsSpec def;
  EXPECT_EQ(s.physics.kernel, KernelKind::wendland);
  EXPECT_DOUBLE_EQ(s.physics.coefh, def.coefh);
  EXPECT_FALSE(s.physics.hdp);
  EXPECT_DOUBLE_EQ(s.physics.coefsound, 20);
  EXPECT_FALSE(s.physics.speed_of_sound);
  EXPECT_FALSE(s.physics.still_water_height);
  EXPECT_EQ(s.physics.viscosity, ViscosityKind::artificial);
  EXPECT_DOUBLE_EQ(s.physics.artificial_alpha, def.artificial_alpha);
  EXPECT_EQ(s.physics.density_diffusion, DensityDiffusionKind::none);
  EXPECT_EQ(s.physics.integrator, IntegratorKind::symplectic);
  EXPECT_EQ(s.physics.verlet_steps, 40);
  EXPECT_DOUBLE_EQ(s.physics.cfl, 0.2);
  EXPECT_EQ(s.physics.boundary, "dbc");
  EXPECT_EQ(s.physics.initial_density, InitialDensity::hydrostatic);
  EXPECT_FALSE(s.run.dt_fixed);
  EXPECT_FALSE(s.run.max_steps);
  EXPECT_DOUBLE_EQ(s.run.coef_dt_min, 0.05);
  EXPECT_EQ(s.run.backend, "auto");
  EXPECT_DOUBLE_EQ(s.output.snapshot_interval, 0.05);
  EXPECT_DOUBLE_EQ(s.output.probe_interval, 0.005);
  EXPECT_DOUBLE_EQ(s.output.progress_interval, 2.0);

  // One default material, which the fluid uses.
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "water");
  EXPECT_DOUBLE_EQ(s.materials[0].density, 1000);
  EXPECT_DOUBLE_EQ(s.materials[0].viscosity, 1e-3);
  EXPECT_EQ(s.fluids[0].material, "water");
  EXPECT_TRUE(s.walls.empty());
  EXPECT_TRUE(s.bodies.empty());
  EXPECT_TRUE(s.probes.empty());
}

TEST(SceneReader, Names) {
  EXPECT_STREQ(to_string(KernelKind::wendland), "wendland");
  EXPECT_STREQ(to_string(KernelKind::cubic), "cubic");
  EXPECT_STREQ(to_string(ViscosityKind::artificial), "artificial");
  EXPECT_STREQ(to_string(ViscosityKind::laminar), "laminar");
  EXPECT_STREQ(to_string(ViscosityKind::laminar_sps), "laminar+sps");
  EXPECT_STREQ(to_string(DensityDiffusionKind::none), "none");
  EXPECT_STREQ(to_string(DensityDiffusionKind::molteni), "molteni");
  EXPECT_STREQ(to_string(DensityDiffusionKind::fourtakas), "fourtakas");
  EXPECT_STREQ(to_string(DensityDiffusionKind::fourtakas_full), "fourtakas-full");
  EXPECT_STREQ(to_string(IntegratorKind::verlet), "verlet");
  EXPECT_STREQ(to_string(IntegratorKind::symplectic), "symplectic");
  EXPECT_STREQ(to_string(ProbeKind::front), "front");
  EXPECT_STREQ(to_string(ProbeKind::height), "height");
  EXPECT_STREQ(to_string(ProbeKind::pressure), "pressure");
}

// ---------------------------------------------------------------------------------------
// Malformed scenes: one file each in tests/scene/bad/
// ---------------------------------------------------------------------------------------

struct BadCase {
  const char* file;                 // in tests/scene/bad/
  std::vector<std::string> set;     // --set overrides
  const char* error_file;           // nullptr: the scene file itself
  int line;                         // 0: none
  const char* key;
  const char* fragment;
};

const BadCase kBadCases[] = {
    {"unknown_key.toml", {}, nullptr, 6, "domain.periodc",
     "unknown key; allowed keys here: dim, min, max, periodic"},
    {"wrong_type.toml", {}, nullptr, 9, "run.t_end", "expected a positive number (s), got 'long'"},
    {"negative_dp.toml", {}, nullptr, 8, "run.dp", "expected a positive number (m), got -0.01"},
    {"bad_enum.toml", {}, nullptr, 16, "physics.kernel",
     "expected one of wendland, cubic, got 'wendlandd'"},
    {"coefh_and_hdp.toml", {}, nullptr, 17, "physics.hdp",
     "physics.coefh (set at line 16) and physics.hdp both given"},
    {"missing_required.toml", {}, nullptr, 7, "run.t_end", "missing required key 't_end' in [run]"},
    {"unknown_material.toml", {}, nullptr, 14, "fluid[0].material",
     "no [[material]] named 'honey'; defined: carbopol"},
    {"missing_mesh.toml", {}, nullptr, 17, "wall[0].file",
     "mesh file not found: " BREACH_SOURCE_DIR "/tests/scene/bad/no_such_gate.stl"},
    {"duplicate_probe.toml", {}, nullptr, 23, "probe[1].name",
     "duplicate probe name 'gauge1' (also probe[0])"},
    {"overlapping_motion.toml", {}, nullptr, 29, "body[0].motion[1]",
     "overlaps body[0].motion[0] (0 <= t < 1 s, line 24)"},
    {"syntax_error.toml", {}, nullptr, 5, "", "TOML syntax error"},
    {"bad_set.toml", {"wall.3.layers=2"}, "--set", 0, "wall.3.layers",
     "index 3 is out of range: 'wall' has 1 element"},
    {"ghost_with_mdbc_slip.toml", {}, nullptr, 17, "physics.mdbc_slip",
     "take their inviscid velocity from physics.ghost_inviscid_velocity"},
    {"probe_key_of_other_kind.toml", {}, nullptr, 20, "probe[0].point",
     "not used by a kind = 'front' probe; allowed keys here: kind, name, start, end, spacing, "
     "threshold"},
    {"periodic_y_2d.toml", {}, nullptr, 6, "domain.periodic", "periodic 'y' is not allowed in 2D"},
    {"rheology_missing_parameter.toml", {}, nullptr, 15, "material[0].n",
     "missing required key 'n' in material[0]"},
    {"rheology_other_laws_key.toml", {}, nullptr, 20, "material[0].m",
     "not used with rheology = 'bingham' (its parameters: tau_y [Pa], mu_p [Pa s])"},
    {"rheology_unknown_law.toml", {}, nullptr, 17, "material[0].rheology",
     "unknown rheology \"herschel-bulkly\"; expected one of: newtonian, power-law"},
    {"open_faces_on_mesh.toml", {}, nullptr, 18, "wall[0].open_faces",
     "not used with shape = 'mesh'; allowed keys here: shape, layers, side, body, file, offset, "
     "scale"},
    {"box_max_below_min.toml", {}, nullptr, 17, "fluid[1].max",
     "expected max >= min on every axis; on x: max = 0.4 < min = 0.5"},
    {"unknown_body.toml", {}, nullptr, 19, "wall[0].body", "no [[body]] named 'gate'; defined: none"},
    {"no_fluid.toml", {}, nullptr, 0, "fluid", "at least one [[fluid]] block is required"},
    {"wall_not_array.toml", {}, nullptr, 15, "wall",
     "expected an array of tables (write [[wall]]), got a table"},
    {"bad_dim.toml", {}, nullptr, 3, "domain.dim", "expected 2 or 3, got 4"},
    {"cfl_out_of_range.toml", {}, nullptr, 16, "physics.cfl", "expected a number in (0, 1], got 1.5"},
    {"bad_probe_name.toml", {}, nullptr, 17, "probe[0].name",
     "(it becomes a file name), got 'gauge 1'"},
    {"layers_not_integer.toml", {}, nullptr, 18, "wall[0].layers",
     "expected an integer >= 1, got 2.5"},
    {"mesh_file_with_nul.toml", {}, nullptr, 18, "wall[0].file",
     "expected a file name without NUL characters"},
    {"verlet_steps_too_large.toml", {}, nullptr, 14, "physics.verlet_steps",
     "expected an integer >= 1 and <= 2147483647, got 4294967296"},
    {"dbc_with_wall_contact.toml", {}, nullptr, 17, "physics.wall_contact",
     "'clamp' needs the wall normals of boundary = 'mdbc' or 'ghost'"},
    {"cell_reach_too_large.toml", {}, nullptr, 10, "run.cell_reach",
     "expected an integer >= 0 and <= 3, got 4"},
    {"wall_contact_distance_too_large.toml", {}, nullptr, 17, "physics.wall_contact_distance",
     "expected a distance in dp in (0, 0.5] (fluid rests 0.5 dp off a wall), got 0.7"},
    {"cuda_lanes_not_power_of_two.toml", {}, nullptr, 10, "run.cuda_lanes",
     "expected 0 (auto) or a power of two up to 32 (1, 2, 4, 8, 16, 32), got 3"},
    {"cuda_boundary_lanes_not_power_of_two.toml", {}, nullptr, 10, "run.cuda_boundary_lanes",
     "expected 0 (auto) or a power of two up to 32 (1, 2, 4, 8, 16, 32), got 6"},
    {"cuda_contact_lanes_not_power_of_two.toml", {}, nullptr, 10, "run.cuda_contact_lanes",
     "expected 0 (auto) or a power of two up to 32 (1, 2, 4, 8, 16, 32), got 12"},
    {"shifting_positive_coefficient.toml", {}, nullptr, 17, "physics.shifting_coefficient",
     "expected a negative number A in dr = A h |v| dt grad C"},
    {"shifting_free_surface_too_large.toml", {}, nullptr, 17, "physics.shifting_free_surface",
     "expected a threshold of div r in [0, 2)"},
    {"corrected_condition_below_one.toml", {}, nullptr, 17, "physics.corrected_condition_max",
     "expected a condition number >= 1 (1 is a full kernel support), got 0.5"},
    {"wall_mirror_with_mdbc.toml", {}, nullptr, 17, "physics.wall_mirror",
     "'distance' mirrors DBC wall velocities"},
    {"fda_rate_without_fda.toml", {}, nullptr, 17, "physics.fda_rate",
     "'dualsphysics-nn' changes the pairwise (FDA) shear rate; set physics.shear_rate = 'fda'"},
    {"probe_volume_flat_box.toml", {}, nullptr, 19, "probe[0].end",
     "expected end != start in z: a volume probe's box needs a size in every axis"},
    {"wall_viscous_rest_with_ghost.toml", {}, nullptr, 17, "physics.wall_viscous_velocity",
     "'rest' changes the mirrored wall velocity of the viscous terms (boundary 'dbc', or 'mdbc' with mdbc_slip = "
     "'density'); boundary 'ghost' takes its walls' viscous velocity from the fluid"},
    {"viscous_moments_constitutive.toml", {}, nullptr, 17, "physics.viscous_moments",
     "'normalised' applies to the Morris form"},
    {"noslip_quadratic_with_mdbc.toml", {}, nullptr, 18, "physics.noslip_extrapolation",
     "'quadratic' continues the ghosts' no-slip velocity (boundary = 'ghost'); got boundary = 'mdbc'"},
    {"noslip_quadratic_artificial.toml", {}, nullptr, 18, "physics.noslip_extrapolation",
     "artificial viscosity reads the free-slip one"},
    {"ghost_inviscid_with_mdbc.toml", {}, nullptr, 18, "physics.ghost_inviscid_velocity",
     "only used with boundary = 'ghost' (mDBC chooses its velocities with physics.mdbc_slip); got boundary = 'mdbc'"},
    {"boundary_update_with_dbc.toml", {}, nullptr, 17, "physics.boundary_update",
     "only used with boundary = 'mdbc' or 'ghost' (DBC walls have no boundary pass); got boundary = 'dbc'"},
    {"wall_shear_non_newtonian.toml", {}, nullptr, 17, "physics.wall_shear",
     "'log-law' is the law of the wall of a Newtonian turbulent flow; material 'gel' has rheology 'bingham'"},
    {"wall_shear_unknown.toml", {}, nullptr, 16, "physics.wall_shear", "'loglaw'"},
    {"boundary_update_with_verlet.toml", {}, nullptr, 18, "physics.boundary_update",
     "'predictor' skips the boundary pass of the Symplectic corrector; integrator = 'verlet' has one"},
};

TEST(SceneReader, MalformedScenes) {
  for (const BadCase& c : kBadCases) {
    SCOPED_TRACE(c.file);
    const std::string path = (kBad / c.file).string();
    ASSERT_TRUE(fs::exists(path));
    const SceneError e = expect_error([&] { read_scene(path, c.set); });
    const std::string msg = e.what();
    const std::string file = c.error_file ? c.error_file : path;
    EXPECT_EQ(e.file(), file) << msg;
    EXPECT_EQ(e.line(), c.line) << msg;
    EXPECT_EQ(e.key(), c.key) << msg;
    std::string head = file;
    if (c.line > 0) head += fmt::format(":{}", c.line);
    head += ": ";
    EXPECT_EQ(msg.rfind(head, 0), 0u) << msg;
    if (*c.key) {
      EXPECT_NE(msg.find(std::string("key '") + c.key + "'"), std::string::npos) << msg;
    }
    EXPECT_NE(msg.find(c.fragment), std::string::npos) << msg;
  }
}

TEST(SceneReader, EveryBadFileIsTested) {
  for (const auto& entry : fs::directory_iterator(kBad)) {
    const std::string name = entry.path().filename().string();
    bool found = false;
    for (const BadCase& c : kBadCases) found = found || name == c.file;
    EXPECT_TRUE(found) << name << " has no entry in kBadCases";
  }
}

TEST(SceneReader, MissingFile) {
  const SceneError e = expect_error([] { read_scene("/no/such/scene.toml"); });
  EXPECT_EQ(e.file(), "/no/such/scene.toml");
  EXPECT_NE(std::string(e.what()).find("no such scene file"), std::string::npos);
}

// ---------------------------------------------------------------------------------------
// --set overrides
// ---------------------------------------------------------------------------------------

TEST(SceneReader, OverrideScalarEnumAndArrayElements) {
  TempDir dir;
  const fs::path path = write_full_scene(dir);
  const Scene s = read_scene(path.string(), {"run.dp=0.005", "physics.kernel=wendland",
                                             "wall.1.layers=4", "fluid.0.max=[1,0.5,2]",
                                             "body.0.motion.0.velocity=[0,0,2]",
                                             "physics.viscosity = \"laminar\""});
  EXPECT_DOUBLE_EQ(s.run.dp, 0.005);
  EXPECT_EQ(s.physics.kernel, KernelKind::wendland);  // bare word taken as a string
  EXPECT_EQ(s.physics.viscosity, ViscosityKind::laminar);
  EXPECT_EQ(s.walls[1].layers, 4);
  EXPECT_EQ(s.walls[0].layers, 2);
  EXPECT_EQ(s.fluids[0].shape.max, (Vec3d{1, 0.5, 2}));
  EXPECT_EQ(s.bodies[0].motion[0].velocity, (Vec3d{0, 0, 2}));
  EXPECT_EQ(s.bodies[0].motion[1].velocity, (Vec3d{0, 0, 0}));
}

TEST(SceneReader, OverrideCreatesMissingKeys) {
  // No [output], no [[probe]], no [[wall]] in the file: overrides create them.
  const Scene s = read_scene_string(
      kMinimal2D, "tank2d.toml",
      {"output.probe_interval=0.02", "physics.hdp=1.3", "run.max_steps=10", "probe.0.kind=front",
       "probe.0.name=front", "probe.0.start=[0,0,0.01]", "probe.0.end=[1,0,0.01]",
       "wall.0.min=[0,0,0]", "wall.0.max=[1,0,1]", "wall.0.open_faces=[\"+z\"]"});
  EXPECT_DOUBLE_EQ(s.output.probe_interval, 0.02);
  EXPECT_DOUBLE_EQ(s.output.snapshot_interval, 0.05);
  ASSERT_TRUE(s.physics.hdp);
  EXPECT_DOUBLE_EQ(*s.physics.hdp, 1.3);
  EXPECT_EQ(s.run.max_steps, 10);
  ASSERT_EQ(s.probes.size(), 1u);
  EXPECT_EQ(s.probes[0].kind, ProbeKind::front);
  EXPECT_EQ(s.probes[0].end, (Vec3d{1, 0, 0.01}));
  ASSERT_EQ(s.walls.size(), 1u);
  EXPECT_EQ(s.walls[0].open_faces, (std::vector<std::string>{"+z"}));
}

TEST(SceneReader, OverrideErrors) {
  struct Case {
    std::string set, key, fragment;
  };
  const Case cases[] = {
      // Checked like file values, but located at "--set", line 0.
      {"run.dpp=0.1", "run.dpp", "unknown key; allowed keys here: dp, t_end"},
      {"run.dp=-1", "run.dp", "expected a positive number (m), got -1"},
      {"physics.kernel=wendlandd", "physics.kernel", "expected one of wendland, cubic, got 'wendlandd'"},
      {"physics.coefh=1.2", "physics.hdp", "physics.coefh (set at a --set override)"},
      // Syntax of the override itself.
      {"run.dp", "", "expected key=value"},
      {"=3", "", "the key is empty"},
      {"run.dp=", "run.dp", "the value is empty"},
      {"run..dp=1", "run..dp", "empty part in the dotted key"},
      {"run.d p=1", "run.d p", "'d p' is not a key part"},
      {"fluid.x.max=[1,0,1]", "fluid.x.max", "'fluid' is an array: address its elements by index"},
      {"fluid.5.max=[1,0,1]", "fluid.5.max", "index 5 is out of range: 'fluid' has 1 element"},
      {"run.dp.x=1", "run.dp.x", "'run.dp' is a value (0.02), not a table or an array"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.set);
    std::vector<std::string> sets{c.set};
    if (c.key == "physics.hdp") sets.insert(sets.begin(), "physics.hdp=1.5");
    const SceneError e = expect_error([&] { read_scene_string(kMinimal2D, "tank2d.toml", sets); });
    const std::string msg = e.what();
    EXPECT_EQ(e.file(), "--set") << msg;
    EXPECT_EQ(e.line(), 0) << msg;
    EXPECT_EQ(e.key(), c.key) << msg;
    EXPECT_EQ(msg.rfind("--set: ", 0), 0u) << msg;
    EXPECT_NE(msg.find(c.fragment), std::string::npos) << msg;
  }
}

// Integer keys stored in an int (layers, verlet_steps) take up to INT_MAX; one more used to
// wrap around silently (verlet_steps = 2^32 became 0).
TEST(SceneReader, IntKeysDoNotWrapAround) {
  const std::vector<std::string> wall{"wall.0.min=[0,0,0]", "wall.0.max=[1,0,1]"};
  auto with = [&](std::vector<std::string> sets, const std::string& more) {
    sets.push_back(more);
    return sets;
  };
  const Scene s = read_scene_string(
      kMinimal2D, "tank2d.toml",
      with(with(wall, "wall.0.layers=2147483647"), "physics.verlet_steps=2147483647"));
  EXPECT_EQ(s.walls[0].layers, 2147483647);
  EXPECT_EQ(s.physics.verlet_steps, 2147483647);
  for (const std::string key : {"wall[0].layers", "physics.verlet_steps"}) {
    SCOPED_TRACE(key);
    const std::string set = key == "wall[0].layers" ? "wall.0.layers=2147483648"
                                                    : "physics.verlet_steps=2147483648";
    const SceneError e =
        expect_error([&] { read_scene_string(kMinimal2D, "tank2d.toml", with(wall, set)); });
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected an integer >= 1 and <= 2147483647, got "
                                         "2147483648"),
              std::string::npos)
        << e.what();
  }
}

// toml++ 3.3.0 reaches __builtin_unreachable() when it asks whether a code point in
// U+00A1..U+0499, U+2C5E..U+2FFF, U+3001..U+3057 or U+FB26..U+FEFE is whitespace (found by
// tests/fuzz; upstream issues marzer/tomlplusplus#190 and #295). The library Breach links
// answers "no"; this pins that down for every such code point, where the parser asks: after
// a value, and at the top level. Inside strings they are ordinary characters.
TEST(SceneReader, NonAsciiWhereWhitespaceMayBeIsASyntaxError) {
  auto utf8 = [](char32_t c) {
    std::string s;
    if (c < 0x800) {
      s += static_cast<char>(0xC0 | (c >> 6));
    } else {
      s += static_cast<char>(0xE0 | (c >> 12));
      s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    }
    s += static_cast<char>(0x80 | (c & 0x3F));
    return s;
  };
  int checked = 0;
  const std::pair<char32_t, char32_t> ranges[] = {
      {0xA1, 0x499}, {0x2C5E, 0x2FFF}, {0x3001, 0x3057}, {0xFB26, 0xFEFE}};
  for (const auto& [lo, hi] : ranges) {
    for (char32_t c = lo; c <= hi; ++c) {
      const std::string u = utf8(c);
      for (const std::string& text :
           {std::string(kMinimal2D) + "gamma = 7 " + u + "\n", u + std::string(kMinimal2D)}) {
        try {
          read_scene_string(text, "tank2d.toml");
          ADD_FAILURE() << "U+" << std::hex << unsigned(c) << " accepted";
        } catch (const SceneError& e) {
          if (std::string(e.what()).find("TOML syntax error") == std::string::npos)
            ADD_FAILURE() << "U+" << std::hex << unsigned(c) << ": " << e.what();
        }
        ++checked;
      }
    }
    const Scene s = read_scene_string(
        std::string("description = \"\"\"\\\n") + utf8(lo) + utf8(hi) + "\"\"\"\n" + kMinimal2D,
        "tank2d.toml");
    EXPECT_EQ(s.description, utf8(lo) + utf8(hi));
  }
  EXPECT_EQ(checked, 2 * 3019);
}

// ---------------------------------------------------------------------------------------
// The effective scene
// ---------------------------------------------------------------------------------------

TEST(SceneReader, EffectiveTomlReparsesToTheSameScene) {
  TempDir dir;
  const fs::path path = write_full_scene(dir);
  const Scene a = read_scene(path.string(), {"run.dp=0.005", "physics.kernel=wendland",
                                             "body.0.motion.0.velocity=[0,0,0.2]"});
  EXPECT_NE(a.effective_toml.find("dp = 0.005"), std::string::npos) << a.effective_toml;
  // Read from another folder (a run directory): mesh paths in it are already resolved.
  const Scene b = read_scene_string(a.effective_toml, "/elsewhere/run/scene.toml");
  EXPECT_EQ(describe(a), describe(b));
  EXPECT_EQ(a.effective_toml, b.effective_toml);

  // A 2D scene whose name comes from the file stem keeps it.
  const Scene c = read_scene_string(kMinimal2D, "dir/tank2d.toml", {"physics.kernel=cubic"});
  const Scene d = read_scene_string(c.effective_toml, "other.toml");
  EXPECT_EQ(d.name, "tank2d");
  EXPECT_EQ(describe(c), describe(d));
}
