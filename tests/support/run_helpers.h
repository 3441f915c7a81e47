// Helpers for tests that run whole scenes: read a case with overrides, run it into a
// temporary directory, and watch it through an observer.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <unistd.h>
#include <functional>
#include <string>
#include <vector>

#include "core/scene/scene_reader.h"
#include "core/solver/run.h"
#include "validation/probes.h"

namespace breach::testing {

// The source tree: $BREACH_SOURCE_DIR when set (a build run from another checkout, e.g. on
// the GPU machine), else the tree this binary was configured from.
inline std::string source_dir() {
  const char* e = std::getenv("BREACH_SOURCE_DIR");
  return e && *e ? std::string(e) : std::string(BREACH_SOURCE_DIR);
}
inline std::string case_path(const std::string& name) { return source_dir() + "/cases/" + name; }

inline std::string temp_dir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto d = std::filesystem::temp_directory_path() /
           ("breach_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + tag + "_" +
            std::to_string(::getpid()));  // the pid: two builds' suites may run at once
  std::filesystem::remove_all(d);
  return d.string();
}

// Kinetic energy of the fluid, J (per metre in 2D).
inline double kinetic_energy(const HostSnapshot& s, double mass) {
  double e = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.code[i] == kFluid) {
      const auto& v = s.velocity_density[i];
      e += 0.5 * mass * (double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z);
    }
  return e;
}

// An observer that calls a function at every observation (and so at the end of the run).
class Watch final : public Observer {
 public:
  explicit Watch(std::function<void(EngineBase&)> f) : f_(std::move(f)) {}
  void observe(EngineBase& e) override { f_(e); }
  std::string name() const override { return "test-watch"; }

 private:
  std::function<void(EngineBase&)> f_;
};

// Scene probes plus a Watch.
inline ObserverFactory probes_and(std::function<void(EngineBase&, const SolverSetup&)> f) {
  return [f](const Scene& sc, const SolverSetup& s, const std::string& dir, double resume_time) {
    auto v = validation::scene_probes()(sc, s, dir, resume_time);
    v.push_back(std::make_unique<Watch>([f, s](EngineBase& e) { f(e, s); }));
    return v;
  };
}

// Runs a case on the CPU into a temporary directory, quietly, with its probes and no snapshots
// (a set may override that), and calls at_end(snapshot, setup) once, when the run reaches t_end.
// The scene read is stored in *scene when given.
inline RunResult run_case_to_end(const std::string& file, std::vector<std::string> sets,
                                 const std::function<void(const HostSnapshot&, const SolverSetup&)>& at_end,
                                 Scene* scene = nullptr) {
  sets.insert(sets.begin(), "output.snapshot_interval=0");
  const Scene sc = read_scene(case_path(file), sets);
  if (scene) *scene = sc;
  RunOptions opt;
  opt.out_dir = temp_dir("run");
  opt.backend = "cpu";
  opt.quiet = true;
  return run_scene(sc, opt, probes_and([&](EngineBase& e, const SolverSetup& s) {
    if (e.time() < s.t_end - 1e-9) return;
    at_end(e.snapshot(), s);
  }));
}

// Two engines that should be in the same state bit for bit (the same scene run two ways for
// the same steps): their ids and times match, no particle's position, velocity or density
// differs, and the flow moved (the largest |u| + |v| + |w| of `a` above v_moved, m/s), so that
// the comparison is not of two states at rest.
inline void expect_same_state(EngineBase& a, EngineBase& b, const std::string& what, double v_moved) {
  const EngineState x = a.save_state(), y = b.save_state();
  ASSERT_EQ(x.id, y.id) << what;
  ASSERT_EQ(x.position.size(), y.position.size()) << what;
  std::size_t differ = 0;
  double vmax = 0;
  for (std::size_t k = 0; k < x.position.size(); ++k) {
    const Real4 p = x.position[k], q = y.position[k], v = x.velocity_density[k], w = y.velocity_density[k];
    if (p.x != q.x || p.y != q.y || p.z != q.z || v.x != w.x || v.y != w.y || v.z != w.z || v.w != w.w) ++differ;
    vmax = std::max(vmax, double(std::fabs(v.x) + std::fabs(v.y) + std::fabs(v.z)));
  }
  EXPECT_EQ(differ, 0u) << what;
  EXPECT_EQ(x.time, y.time) << what;
  EXPECT_GT(vmax, v_moved) << what << ": the flow moved";
}

}  // namespace breach::testing
