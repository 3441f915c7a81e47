// Breach: `breach bench` (see bench_command.h).
//
// The benchmark scenes (names are stable: CSV files from different runs compare row by row):
//   dsph_107k, dsph_1m        the DualSPHysics 3D dam break of issue 5 (cases/dambreak3d_dsph.toml)
//                             at dp 0.011 m and 0.0047 m, DBC; *_mdbc the same with mDBC, *_ghost
//                             with ghost walls, *_mdbc_predictor with mDBC updated once per step
//                             (before the predictor, DualSPHysics' default)
//   carbopol_gate_300k_mdbc   the 3D Carbopol dam break with the rising gate (cases/
//                             gate3d_carbopol.toml, Herschel-Bulkley, SPH shear rate, Morris,
//                             Symplectic) at dp 0.0045 m with mDBC walls
//   water_gate_300k_mdbc      the same scene with water (cases/gate3d_water.toml): what the
//                             rheology costs per step, in one run
//   carbopol_poiseuille_3k    the 2D Carbopol Poiseuille channel of issue 3 at b/40 (3440
//                             particles, DBC): a small scene, bound by latency, not bandwidth,
//                             whose runs need ~2 M viscous-limited steps
//   scaling_<N>               the DualSPHysics case at dp chosen for N = 0.1 M .. 10 M particles
//   effect_<name>             the cost of each effect: dsph_107k with one option changed
//                             (effect_base is dsph_107k itself, effect_base_again measures it
//                             twice in one run, so the table shows the timing noise)
// `--only scaling` and `--only effects` pick a whole group; neither is in the default set.
#include "core/app/bench_command.h"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/scene/geometry.h"
#include "core/scene/scene_reader.h"
#include "core/solver/engine_base.h"
#include "core/solver/setup.h"

namespace breach {
namespace {

struct Bench {
  std::string name, scene;
  std::vector<std::string> sets;
};

std::vector<Bench> benches() {
  std::vector<Bench> b = {
      {"dsph_107k", "dambreak3d_dsph.toml", {"run.dp=0.011"}},
      {"dsph_107k_mdbc", "dambreak3d_dsph.toml", {"run.dp=0.011", "physics.boundary=mdbc"}},
      {"dsph_1m", "dambreak3d_dsph.toml", {"run.dp=0.0047"}},
      {"dsph_1m_mdbc", "dambreak3d_dsph.toml", {"run.dp=0.0047", "physics.boundary=mdbc"}},
      // mDBC as DualSPHysics 5.4 runs it by default (MDBCCorrector = 0): the boundary values
      // taken once per step, before the predictor's force pass (physics.boundary_update).
      {"dsph_107k_mdbc_predictor", "dambreak3d_dsph.toml",
       {"run.dp=0.011", "physics.boundary=mdbc", "physics.boundary_update=predictor"}},
      {"dsph_1m_mdbc_predictor", "dambreak3d_dsph.toml",
       {"run.dp=0.0047", "physics.boundary=mdbc", "physics.boundary_update=predictor"}},
      {"dsph_107k_ghost", "dambreak3d_dsph.toml", {"run.dp=0.011", "physics.boundary=ghost"}},
      {"dsph_1m_ghost", "dambreak3d_dsph.toml", {"run.dp=0.0047", "physics.boundary=ghost"}},
      {"carbopol_gate_300k_mdbc", "gate3d_carbopol.toml", {"run.dp=0.0045", "physics.boundary=mdbc"}},
      {"water_gate_300k_mdbc", "gate3d_water.toml", {"run.dp=0.0045", "physics.boundary=mdbc"}},
      {"carbopol_poiseuille_3k", "poiseuille2d_carbopol.toml", {"run.dp=0.00125"}},
  };
  // One option at a time on dsph_107k (DBC, artificial viscosity, no DDT, Symplectic). The
  // disabled effects cost no instruction by construction (`if constexpr` in the passes, no
  // buffer allocated), except shifting, whose pair terms sit behind one branch on a pointer
  // that is uniform across the pass: effect_base against effect_base_again bounds what "off"
  // can cost.
  const std::vector<std::string> hb = {"physics.viscosity=laminar", "material.0.rheology=herschel-bulkley",
                                       "material.0.tau_y=57.12", "material.0.K=15.35", "material.0.n=0.42",
                                       "material.0.eta_max=1000"};
  auto with = [](std::vector<std::string> a, const std::vector<std::string>& more) {
    a.insert(a.end(), more.begin(), more.end());
    return a;
  };
  const std::vector<Bench> effects = {
      {"effect_base", "dambreak3d_dsph.toml", {"run.dp=0.011"}},
      {"effect_base_again", "dambreak3d_dsph.toml", {"run.dp=0.011"}},
      {"effect_ddt_molteni", "dambreak3d_dsph.toml", {"run.dp=0.011", "physics.density_diffusion=molteni"}},
      {"effect_ddt_fourtakas", "dambreak3d_dsph.toml", {"run.dp=0.011", "physics.density_diffusion=fourtakas"}},
      {"effect_laminar", "dambreak3d_dsph.toml", {"run.dp=0.011", "physics.viscosity=laminar"}},
      {"effect_laminar_sps", "dambreak3d_dsph.toml", {"run.dp=0.011", "physics.viscosity=laminar+sps"}},
      {"effect_hb_sph_rate", "dambreak3d_dsph.toml", with({"run.dp=0.011"}, hb)},
      {"effect_hb_fda_rate", "dambreak3d_dsph.toml", with({"run.dp=0.011", "physics.shear_rate=fda"}, hb)},
      {"effect_hb_constitutive", "dambreak3d_dsph.toml",
       with({"run.dp=0.011", "physics.viscous_form=constitutive"}, hb)},
      {"effect_verlet", "dambreak3d_dsph.toml", {"run.dp=0.011", "physics.integrator=verlet"}},
      {"effect_cubic_kernel", "dambreak3d_dsph.toml", {"run.dp=0.011", "physics.kernel=cubic"}},
      {"effect_mdbc", "dambreak3d_dsph.toml", {"run.dp=0.011", "physics.boundary=mdbc"}},
      {"effect_mdbc_contact_off", "dambreak3d_dsph.toml",
       {"run.dp=0.011", "physics.boundary=mdbc", "physics.wall_contact=none"}},
      {"effect_mdbc_nsv", "dambreak3d_dsph.toml",
       {"run.dp=0.011", "physics.boundary=mdbc", "physics.mdbc_slip=no-slip-viscous"}},
      {"effect_ghost", "dambreak3d_dsph.toml", {"run.dp=0.011", "physics.boundary=ghost"}},
      {"effect_mdbc_predictor_update", "dambreak3d_dsph.toml",
       {"run.dp=0.011", "physics.boundary=mdbc", "physics.boundary_update=predictor"}},
      {"effect_ghost_predictor_update", "dambreak3d_dsph.toml",
       {"run.dp=0.011", "physics.boundary=ghost", "physics.boundary_update=predictor"}},
      {"effect_plain_positions", "dambreak3d_dsph.toml", {"run.dp=0.011", "run.position_update=plain"}},
      {"effect_shifting", "dambreak3d_dsph.toml",
       {"run.dp=0.011", "physics.shifting=nofixed", "physics.shifting_free_surface=2.75"}},
  };
  b.insert(b.end(), effects.begin(), effects.end());
  // N ~ dp^-3 on the DualSPHysics case, anchored at dsph_1m (1,027,126 particles at
  // dp = 0.0047 m; the walls make N grow more slowly than dp^-3, so the names are nominal:
  // the table gives the actual count).
  for (const double n : {0.1e6, 0.3e6, 1e6, 3e6, 10e6}) {
    const double dp = 0.0047 * std::cbrt(1.027126e6 / n);
    b.push_back({fmt::format("scaling_{:g}m", n / 1e6), "dambreak3d_dsph.toml", {fmt::format("run.dp={:.6g}", dp)}});
  }
  for (auto& x : b) x.sets.push_back("output.snapshot_interval=0");
  return b;
}

std::string source_dir() {
  if (const char* s = std::getenv("BREACH_SOURCE_DIR")) return s;
  return BREACH_SOURCE_DIR;
}

bool in_group(const std::string& bench, const std::string& group) {
  return bench.rfind(group + "_", 0) == 0;
}

int run_bench(const std::string& backend, long steps, long warmup, const std::string& only, const std::string& csv,
              bool list, int cell_reach, const std::string& nlist, const std::vector<std::string>& extra_sets) {
  std::vector<Bench> all = benches();
  if (list) {
    for (const auto& b : all) {
      std::string s;
      for (const auto& x : b.sets) s += " --set " + x;
      fmt::print("{:<26} cases/{}{}\n", b.name, b.scene, s);
    }
    return 0;
  }
  std::vector<Bench> chosen;
  if (only.empty()) {
    for (const auto& b : all)
      if (!in_group(b.name, "scaling") && !in_group(b.name, "effect")) chosen.push_back(b);  // groups on request
  } else {
    std::stringstream ss(only);
    std::string name;
    while (std::getline(ss, name, ',')) {
      bool found = false;
      for (const auto& b : all)
        if (b.name == name || (name == "scaling" && in_group(b.name, "scaling")) ||
            (name == "effects" && in_group(b.name, "effect"))) {
          chosen.push_back(b);
          found = true;
        }
      if (!found) {
        fmt::print(stderr, "error: unknown benchmark '{}'; `breach bench --list` names them\n", name);
        return 2;
      }
    }
  }
  std::ofstream out(csv);
  if (!out) {
    fmt::print(stderr, "error: cannot write '{}'\n", csv);
    return 1;
  }
  out << "benchmark,particles,steps,wall_s,particle_steps_per_s,ms_per_step,bytes_per_particle,list_overflows,backend,"
         "device,error,list_builds\n";
  fmt::print("{:<26} {:>10} {:>6} {:>9} {:>14} {:>9} {:>8}  {}\n", "benchmark", "particles", "steps", "wall s",
             "particle-st/s", "ms/step", "B/part", "device");
  int failures = 0;
  for (const auto& b : chosen) {
    try {
      std::vector<std::string> sets = b.sets;
      sets.insert(sets.end(), extra_sets.begin(), extra_sets.end());
      const Scene scene = read_scene(source_dir() + "/cases/" + b.scene, sets);
      const ParticleSet ps = build_particles(scene);
      SolverSetup setup = make_setup(scene, ps);
      if (cell_reach > 0) setup.cell_reach = cell_reach;
      if (nlist == "on") setup.neighbour_list = NeighbourListMode::on;
      if (nlist == "off") setup.neighbour_list = NeighbourListMode::off;
      auto engine = make_engine(backend.empty() ? scene.run.backend : backend, setup, ps);
      for (long k = 0; k < warmup; ++k) engine->step();
      engine->time();  // every step ends with a host read (dt), so the device is idle here
      const std::int64_t builds0 = engine->list_builds();
      const auto t0 = std::chrono::steady_clock::now();
      for (long k = 0; k < steps; ++k) engine->step();
      (void)engine->count_out();  // a device-to-host read: all timed work has finished
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double pss = double(ps.size()) * double(steps) / wall;
      const double ms = 1000.0 * wall / double(steps);
      const std::int64_t over = engine->list_overflows();
      const std::int64_t builds = engine->list_builds() - builds0;  // list builds in the timed steps
      fmt::print("{:<26} {:>10} {:>6} {:>9.3f} {:>14.4g} {:>9.3f} {:>8}  {} ({}){}{}\n", b.name, ps.size(), steps, wall,
                 pss, ms, engine->bytes_per_particle(), engine->device_name(), engine->backend(),
                 over > 0 ? fmt::format(", {} list overflows", over) : std::string(),
                 builds > 0 ? fmt::format(", {} list builds", builds) : std::string());
      out << fmt::format("{},{},{},{:.6f},{:.6g},{:.6f},{},{},{},\"{}\",,{}\n", b.name, ps.size(), steps, wall, pss,
                         ms, engine->bytes_per_particle(), over, engine->backend(), engine->device_name(), builds);
    } catch (const std::exception& e) {
      // One failing scene (a blow-up, a refused combination) is a row, not the end of the table.
      ++failures;
      std::string what = e.what();
      for (auto& c : what)
        if (c == '"' || c == '\n') c = '\'';
      fmt::print("{:<26} error: {}\n", b.name, what);
      out << fmt::format("{},,,,,,,,,,\"{}\",\n", b.name, what);
    }
    out.flush();
  }
  fmt::print("{}\n", csv);
  return failures ? 1 : 0;
}

}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
  auto* bench = app.add_subcommand("bench", "Throughput of named benchmark scenes (table and CSV)");
  auto backend = std::make_shared<std::string>();
  auto steps = std::make_shared<long>(100), warmup = std::make_shared<long>(10);
  auto only = std::make_shared<std::string>(), csv = std::make_shared<std::string>("bench.csv");
  auto list = std::make_shared<bool>(false);
  auto cell_reach = std::make_shared<int>(0);
  auto nlist = std::make_shared<std::string>("auto");
  auto sets = std::make_shared<std::vector<std::string>>();
  bench->add_option("--backend", *backend, "auto | cpu | cuda (default: each scene's run.backend)")
      ->check(CLI::IsMember({"auto", "cpu", "cuda"}));
  bench->add_option("--steps", *steps, "Timed steps per benchmark")->check(CLI::PositiveNumber);
  bench->add_option("--warmup", *warmup, "Untimed steps before timing")->check(CLI::NonNegativeNumber);
  bench->add_option("--only", *only, "Comma-separated benchmark names ('scaling' for the whole series)");
  bench->add_option("--csv", *csv, "CSV file for the table");
  bench->add_option("--cell-reach", *cell_reach,
                    "Neighbour-grid cells per kernel support (0: the backend's default, 2 on both)")
      ->check(CLI::Range(0, 3));
  bench->add_option("--neighbour-list", *nlist,
                    "auto (the backend's rule, cases/README.md run.neighbour_list) | on | off")
      ->check(CLI::IsMember({"auto", "on", "off"}));
  bench->add_option("--set", *sets, "key=value applied to every chosen benchmark's scene (after its own)");
  bench->add_flag("--list", *list, "List the benchmarks and their scenes");
  bench->callback([=, &exit_code] {
    try {
      exit_code = run_bench(*backend, *steps, *warmup, *only, *csv, *list, *cell_reach, *nlist, *sets);
    } catch (const SceneError& e) {
      fmt::print(stderr, "error: {}\n", e.what());
      exit_code = 2;
    } catch (const std::exception& e) {
      fmt::print(stderr, "error: {}\n", e.what());
      exit_code = 1;
    }
  });
}

}  // namespace breach
