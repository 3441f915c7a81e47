// Breach: libFuzzer target on the scene reader (core/scene/scene_reader.h). tests/README.md
// has the build and run commands; validation/results/fuzz-2026-12-13/README.md a run.
//
// Input: the bytes of a scene file, optionally followed by a line "#--set" and then one
// --set override per line (the marker is a TOML comment, so seeds stay valid scenes).
// SceneError is the reader's one documented exception for bad input and is expected; any
// other exception, a crash, a sanitizer report or a hang is a finding. A scene that reads
// must hold the ranges cases/README.md documents (broken_promise), and it must survive the
// round trip `breach run --resume` relies on: its effective TOML re-reads, from another
// folder, to the same scene and the same effective TOML. If not, the target aborts.
//
// Geometry is not built: particle counts follow from domain size / dp and are unbounded.
//
// Built twice: with clang and -fsanitize=fuzzer (BREACH_FUZZ=ON), and with the normal
// build plus BREACH_FUZZ_REPLAY_MAIN, a main that replays files (the seed corpus and
// tests/fuzz/regressions/) through the same function as a unit test.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/scene/scene_reader.h"

namespace {

using namespace breach;

constexpr std::string_view kSetMarker = "\n#--set\n";
constexpr std::size_t kMaxOverrides = 32;

// The scene is read as if from here, so that the mesh paths of the cases/ seeds resolve.
const std::string kName = std::string(BREACH_SOURCE_DIR) + "/cases/fuzz.toml";
const std::string kRereadName = "/nonexistent/run/scene.toml";

// Every field of a Scene except file, directory and effective_toml, exactly (hex floats).
std::string describe(const Scene& s) {
  std::ostringstream o;
  o << std::hexfloat;
  auto v = [&](const Vec3d& x) { o << "[" << x[0] << "," << x[1] << "," << x[2] << "]"; };
  auto shape = [&](const Shape& sh) {
    o << " shape " << int(sh.kind) << " ";
    v(sh.min);
    v(sh.max);
    o << " '" << sh.mesh_file << "' ";
    v(sh.mesh_offset);
    o << " " << sh.mesh_scale;
  };
  o << "'" << s.name << "' '" << s.description << "'\n";
  o << "domain " << s.domain.dim << " ";
  v(s.domain.min);
  v(s.domain.max);
  o << s.domain.periodic[0] << s.domain.periodic[1] << s.domain.periodic[2] << "\n";
  const auto& r = s.run;
  o << "run " << r.dp << " " << r.t_end << " " << r.dt_fixed.has_value() << r.dt_fixed.value_or(0)
    << " " << r.coef_dt_min << " " << r.max_steps.has_value() << r.max_steps.value_or(0) << " "
    << r.backend << " " << r.density_band << " " << r.max_out_fraction << " "
    << r.dt_collapse_steps << " " << r.checkpoint_interval << "\n";
  const auto& p = s.physics;
  o << "physics " << to_string(p.kernel) << " " << p.coefh << " " << p.hdp.has_value()
    << p.hdp.value_or(0) << " ";
  v(p.gravity);
  o << " " << p.coefsound << " " << p.speed_of_sound.has_value() << p.speed_of_sound.value_or(0)
    << " " << p.still_water_height.has_value() << p.still_water_height.value_or(0) << " "
    << p.gamma << " " << to_string(p.viscosity) << " " << p.artificial_alpha << " "
    << p.viscosity_bound_factor << " " << to_string(p.density_diffusion) << " "
    << p.density_diffusion_delta << " " << to_string(p.integrator) << " " << p.verlet_steps << " "
    << p.cfl << " " << p.boundary << " " << int(p.initial_density) << " " << to_string(p.shear_rate) << " "
    << to_string(p.viscous_form) << " " << p.viscous_dt_relaxation << " " << p.mdbc_slip << "\n";
  for (const auto& m : s.materials) {
    o << "material '" << m.name << "' " << m.density << " " << m.viscosity << " " << m.rheology << " "
      << m.eta_max.has_value() << m.eta_max.value_or(0);
    for (const auto& [k, x] : m.rheology_params) o << " " << k << "=" << x;
    o << "\n";
  }
  for (const auto& f : s.fluids) {
    o << "fluid '" << f.material << "'";
    shape(f.shape);
    o << "\n";
  }
  for (const auto& w : s.walls) {
    o << "wall " << w.layers << " " << w.side << " '" << w.body << "'";
    for (const auto& f : w.open_faces) o << " " << f;
    shape(w.shape);
    o << "\n";
  }
  for (const auto& b : s.bodies) {
    o << "body '" << b.name << "'";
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
    o << "probe " << to_string(q.kind) << " '" << q.name << "' ";
    v(q.start);
    v(q.end);
    v(q.point);
    o << " " << q.spacing << " " << q.threshold << " '" << q.body << "' " << q.component << "\n";
  }
  return o.str();
}

// The ranges cases/README.md promises for a scene that reads; "" when all hold, else the
// first that does not.
std::string broken_promise(const Scene& s) {
  std::vector<double> all;  // every number must be finite
  auto add = [&](std::initializer_list<double> xs) {
    for (double x : xs) all.push_back(x);
  };
  auto v = [&](const Vec3d& x) {
    add({x[0], x[1], x[2]});
    return x;
  };
  const int dim = s.domain.dim;
  auto flat = [&](const Vec3d& x) { return v(x)[1] == 0 || dim == 3; };
  if (dim != 2 && dim != 3) return "domain.dim is 2 or 3";
  if (!flat(s.domain.min) || !flat(s.domain.max)) return "domain: y = 0 in 2D";
  for (int i = 0; i < 3; ++i)
    if (!(i == 1 && dim == 2) && !(s.domain.max[i] > s.domain.min[i])) return "domain.max > min";
  const auto& r = s.run;
  add({r.dp, r.t_end, r.dt_fixed.value_or(1), r.coef_dt_min, r.density_band,
                         r.max_out_fraction, r.checkpoint_interval});
  if (!(r.dp > 0) || !(r.t_end > 0) || !(r.dt_fixed.value_or(1) > 0) || !(r.coef_dt_min > 0))
    return "run: dp, t_end, dt_fixed, coef_dt_min > 0";
  if (r.max_steps.value_or(1) < 1 || r.dt_collapse_steps < 1)
    return "run: max_steps, dt_collapse_steps >= 1";
  const auto& p = s.physics;
  add({p.coefh, p.hdp.value_or(1), p.coefsound, p.speed_of_sound.value_or(1),
                         p.still_water_height.value_or(1), p.gamma, p.artificial_alpha,
                         p.viscosity_bound_factor, p.density_diffusion_delta, p.cfl});
  if (!flat(p.gravity)) return "physics.gravity: y = 0 in 2D";
  if (!(p.coefh > 0) || !(p.cfl > 0 && p.cfl <= 1) || p.verlet_steps < 1)
    return "physics: coefh > 0, cfl in (0, 1], verlet_steps >= 1";
  if (s.materials.empty() || s.fluids.empty()) return "a material and a fluid block";
  auto shape_ok = [&](const Shape& sh) {
    all.push_back(sh.mesh_scale);
    if (sh.kind == ShapeKind::mesh) return flat(sh.mesh_offset) && sh.mesh_scale > 0;
    if (!flat(sh.min) || !flat(sh.max)) return false;
    for (int i = 0; i < 3; ++i)
      if (!(sh.max[i] >= sh.min[i])) return false;
    return true;
  };
  for (const auto& m : s.materials) {
    add({m.density, m.viscosity, m.eta_max.value_or(1)});
    for (const auto& [k, x] : m.rheology_params) add({x});
    if (m.eta_max && !(*m.eta_max > 0)) return "material eta_max > 0";
  }
  if (!(p.viscous_dt_relaxation > 0)) return "physics.viscous_dt_relaxation > 0";
  for (const auto& f : s.fluids) {
    if (!shape_ok(f.shape)) return "fluid shape: max >= min, y = 0 in 2D";
    bool known = false;
    for (const auto& m : s.materials) known = known || m.name == f.material;
    if (!known) return "fluid material defined";
  }
  for (const auto& w : s.walls) {
    if (!shape_ok(w.shape)) return "wall shape: max >= min, y = 0 in 2D";
    if (w.layers < 1) return "wall layers >= 1";
    bool known = w.body.empty();
    for (const auto& b : s.bodies) known = known || b.name == w.body;
    if (!known) return "wall body defined";
  }
  for (const auto& b : s.bodies)
    for (const auto& m : b.motion) {
      add({m.start, m.stop});
      if (!flat(m.velocity) || !(m.stop > m.start)) return "motion: stop > start, y = 0 in 2D";
    }
  add({s.output.snapshot_interval, s.output.probe_interval,
                         s.output.progress_interval});
  for (const auto& q : s.probes) {
    add({q.spacing, q.threshold});
    if (!flat(q.start) || !flat(q.end) || !flat(q.point)) return "probe: y = 0 in 2D";
    const bool line = q.kind == ProbeKind::front || q.kind == ProbeKind::height;
    if (line && q.start == q.end) return "line probe: end != start";
    if (q.kind == ProbeKind::force) {
      bool known = false;
      for (const auto& b : s.bodies) known = known || b.name == q.body;
      if (!known || q.component < 0 || q.component > 2) return "force probe: a defined body, component x|y|z";
    }
  }
  for (double x : all)
    if (!std::isfinite(x)) return "every number finite";
  return "";
}

[[noreturn]] void finding(const char* what, const std::string& a, const std::string& b) {
  std::fprintf(stderr, "fuzz_scene_reader: %s\n--- first:\n%s\n--- second:\n%s\n", what,
               a.c_str(), b.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::string text = input;
  std::vector<std::string> overrides;
  if (const auto m = input.find(kSetMarker); m != std::string::npos) {
    text = input.substr(0, m + 1);
    std::string_view rest = std::string_view(input).substr(m + kSetMarker.size());
    while (!rest.empty() && overrides.size() < kMaxOverrides) {
      const auto nl = rest.find('\n');
      overrides.emplace_back(rest.substr(0, nl));
      rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
    }
  }

  Scene a;
  try {
    a = read_scene_string(text, kName, overrides);
  } catch (const SceneError&) {
    return 0;  // bad input, reported as designed
  }

  if (const std::string broken = broken_promise(a); !broken.empty())
    finding("a scene read with a value out of its documented range", broken, describe(a));

  // The effective scene is what a run directory keeps and --resume reads back.
  Scene b;
  try {
    b = read_scene_string(a.effective_toml, kRereadName);
  } catch (const SceneError& e) {
    finding("the effective TOML of a valid scene does not re-read", a.effective_toml, e.what());
  }
  if (describe(a) != describe(b))
    finding("the effective TOML re-reads to another scene", describe(a), describe(b));
  if (a.effective_toml != b.effective_toml)
    finding("the effective TOML is not a fixed point", a.effective_toml, b.effective_toml);
  return 0;
}

#ifdef BREACH_FUZZ_REPLAY_MAIN
// Replays each file named on the command line, and each file of each folder named, once;
// a finding ends it through abort or an escaping exception, as under libFuzzer.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    if (fs::is_directory(argv[i])) {
      std::vector<fs::path> in_dir;
      for (const auto& e : fs::directory_iterator(argv[i]))
        if (e.is_regular_file()) in_dir.push_back(e.path());
      std::sort(in_dir.begin(), in_dir.end());
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else {
      files.emplace_back(argv[i]);
    }
  }
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "cannot read %s\n", f.c_str());
      return 2;
    }
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("replayed %zu inputs\n", files.size());
  return files.empty() ? 2 : 0;
}
#endif
