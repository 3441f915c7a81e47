#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "core/scene/geometry.h"
#include "core/scene/scene_reader.h"
#include "core/solver/engine_base.h"
#include "core/solver/setup.h"
#include "tests/support/run_helpers.h"
#include "validation/probes.h"

namespace breach::validation {
namespace {

TEST(Probes, FirstCrossingInterpolates) {
  // Samples at 0, 0.25, 0.5, 0.75, 1: sum falls from 1 to 0 between 0.5 and 0.75.
  EXPECT_NEAR(first_crossing({1, 1, 0.8, 0.0, 0.0}, 0.4), 0.5 + 0.25 * 0.5, 1e-12);
  EXPECT_EQ(first_crossing({0.1, 1, 1}, 0.4), 0.0);   // dry at the start
  EXPECT_EQ(first_crossing({1, 1, 1}, 0.4), 1.0);     // wet to the end
  // The first crossing wins over a later wet patch (a detached splash ahead of the front).
  EXPECT_NEAR(first_crossing({1, 0.0, 1, 1, 0}, 0.5), 0.125, 1e-12);
  // Height probes: a dry start (the bed's half support) is skipped; the surface is the first
  // crossing after the first wet sample; a line with no wet sample reads its start.
  EXPECT_NEAR(first_crossing({0.45, 0.9, 1, 0.2, 0}, 0.5, true), (2 + 0.625) / 4, 1e-12);
  EXPECT_EQ(first_crossing({0.45, 0.9, 1, 0.2, 0}, 0.5), 0.0);
  EXPECT_EQ(first_crossing({0.1, 0.2, 0.3}, 0.5, true), 0.0);
  EXPECT_EQ(first_crossing({0.1, 1, 1}, 0.5, true), 1.0);
}

// A 3D tank at rest, 0.2 m of water: a height probe on a vertical line that starts inside the
// bed (2 dp down, where the fluid's kernel sum is far under the threshold) reads the water's
// depth behind every wall module, within one dp. Until session 32 a dry start was the surface
// (0 m): what made the 3D gate scenes' sensors, whose lines start on the bed, read 0 behind
// DBC walls, where the fluid across DBC's gap fills less than half the support.
TEST(Probes, HeightLineStartingDryReadsTheDepth3D) {
  for (const char* module : {"dbc", "mdbc", "ghost"}) {
    const std::vector<std::string> sets = {
        std::string("physics.boundary=") + module, "run.max_steps=1", "output.snapshot_interval=0",
        "probe.1.kind=height", "probe.1.name=depth", "probe.1.start=[0.15,0.15,-0.05]",
        "probe.1.end=[0.15,0.15,0.3]"};
    const Scene scene = read_scene(testing::case_path("hydrostatic3d.toml"), sets);
    RunOptions opt;
    opt.out_dir = testing::temp_dir(std::string("height_probe_") + module);
    opt.backend = "cpu";
    opt.quiet = true;
    const RunResult r = run_scene(scene, opt, scene_probes());
    ASSERT_TRUE(r.completed) << module;
    std::ifstream f(opt.out_dir + "/probes/depth.csv");
    std::string line, last;
    while (std::getline(f, line))
      if (!line.empty() && line[0] != '#') last = line;
    const double depth = std::stod(last.substr(last.find(',') + 1));
    EXPECT_NEAR(depth, 0.2, scene.run.dp) << module;
  }
}

// The tip probe on a lattice at dp = 0.01 m (x-z plane): a block 10 rows deep up to x = 0.5, a
// sheet one particle thick ahead of it to x = 0.8 (the thin layer behind a front), a droplet of
// two particles at x = 1.2, and a wall row under everything, which never counts. Within
// 1.9 dp (clear of the lattice's 2 dp ring) a sheet particle has 2 fluid neighbours, the
// sheet's end and each droplet particle 1, the sheet's first particle 3 (it touches the block's
// corner), a block particle 3 to 8 (5 on its front face, 6 on the face's second row).
TEST(Probes, TipIsTheFurthestFluidWithNeighbours) {
  const double dp = 0.01, r = 1.9 * dp;
  std::vector<Real4> pos;
  auto add = [&](double x, double z, code_t c) {
    pos.push_back(Real4{real(x), real(0), real(z), code_as_real(c)});
  };
  for (int i = 0; i <= 50; ++i)
    for (int k = 0; k < 10; ++k) add(i * dp, (k + 0.5) * dp, kFluid);
  for (int i = 51; i <= 80; ++i) add(i * dp, 0.5 * dp, kFluid);
  add(1.2, 0.5 * dp, kFluid);
  add(1.2 + dp, 0.5 * dp, kFluid);
  for (int i = 0; i <= 150; ++i) add(i * dp, -0.5 * dp, kFixedWall);
  const Vec3d start{0.0, -0.1, 0.0}, end{1.5, 0.1, 0.05};
  EXPECT_NEAR(tip_position(pos, start, end, r, 0), 1.21, 1e-6);  // no filter: the droplet
  EXPECT_NEAR(tip_position(pos, start, end, r, 2), 0.79, 1e-6);  // the sheet, one short of its end
  EXPECT_NEAR(tip_position(pos, start, end, r, 3), 0.51, 1e-6);  // the sheet's root
  EXPECT_NEAR(tip_position(pos, start, end, r, 6), 0.50, 1e-6);  // the block's face
  EXPECT_NEAR(tip_position(pos, start, end, r, 7), 0.49, 1e-6);  // behind it
  // Measured the other way (start at the far end) it finds the back of the block, x = 0.
  EXPECT_NEAR(tip_position(pos, end, start, r, 3), 0.0, 1e-6);
  // A box that holds no fluid reads its start.
  EXPECT_NEAR(tip_position(pos, Vec3d{0.9, -0.1, 0.0}, Vec3d{1.1, 0.1, 0.05}, r, 3), 0.9, 1e-6);
}

// The volume probe's count on the host: fluid positions with lo <= x < hi in each axis (in
// double), lo and hi the box's smaller and larger corners.
std::int64_t host_count_fluid(const std::vector<Real4>& pos, const Vec3d& a, const Vec3d& b) {
  std::int64_t n = 0;
  for (const Real4& p : pos) {
    if (!is_fluid(code_of(p))) continue;
    const double x[3] = {p.x, p.y, p.z};
    bool in = true;
    for (int k = 0; k < 3; ++k) in = in && x[k] >= std::min(a[k], b[k]) && x[k] < std::max(a[k], b[k]);
    n += in ? 1 : 0;
  }
  return n;
}

// Boxes that share a face through a column of the fill's lattice, at the start, when the
// particles sit on it: the column counts once, in the box above the face, on the backend as on
// the host; the two boxes hold the whole fill.
TEST(Probes, VolumeBoxesSharingAFaceCountALatticeColumnOnce) {
  const Scene scene = read_scene(testing::case_path("gate3d_carbopol_study.toml"),
                                 {"run.dp=0.02", "output.snapshot_interval=0"});
  const ParticleSet ps = build_particles(scene);
  auto engine = make_engine("cpu", make_setup(scene, ps), ps);
  const HostSnapshot snap = engine->snapshot();
  double face = 0;  // the lattice x of the fill's 8th column
  std::vector<double> xs;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (is_fluid(ps.code[i])) xs.push_back(ps.position[i][0]);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  ASSERT_GE(xs.size(), 10u);
  face = xs[7];
  const Vec3d lo = scene.domain.min, hi = scene.domain.max;
  const Vec3d below{face, hi[1], hi[2]}, above{face, lo[1], lo[2]}, column_end{face + 0.5 * scene.run.dp, hi[1], hi[2]};
  const std::int64_t n_below = engine->count_fluid(lo, below), n_above = engine->count_fluid(above, hi);
  const std::int64_t n_column = engine->count_fluid(above, column_end);
  EXPECT_EQ(n_below, host_count_fluid(snap.position, lo, below));
  EXPECT_EQ(n_above, host_count_fluid(snap.position, above, hi));
  EXPECT_EQ(n_column, host_count_fluid(snap.position, above, column_end));
  EXPECT_EQ(n_below + n_above, static_cast<std::int64_t>(ps.n_fluid));
  EXPECT_EQ(n_column, static_cast<std::int64_t>(ps.n_fluid) / 15);  // one of the fill's 15 columns in x
  EXPECT_EQ(n_below, 7 * n_column);
}

// The study scene at dp = 20 mm, 0.8 s after the gate starts to rise, the gel spreading into
// the channel: one engine for the tests of the backend's probe passes below.
class StudySceneAt0p8s : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = std::make_unique<Scene>(read_scene(testing::case_path("gate3d_carbopol_study.toml"),
                                                {"run.dp=0.02", "output.snapshot_interval=0"}));
    const ParticleSet ps = build_particles(*scene_);
    n_fluid_ = static_cast<std::int64_t>(ps.n_fluid);
    engine_ = make_engine("cpu", make_setup(*scene_, ps), ps);
    while (engine_->time() < 0.8) engine_->step();
  }
  static void TearDownTestSuite() {
    engine_.reset();
    scene_.reset();
  }
  static std::unique_ptr<Scene> scene_;
  static std::unique_ptr<EngineBase> engine_;
  static std::int64_t n_fluid_;
};
std::unique_ptr<Scene> StudySceneAt0p8s::scene_;
std::unique_ptr<EngineBase> StudySceneAt0p8s::engine_;
std::int64_t StudySceneAt0p8s::n_fluid_ = 0;

// The backend's tip (EngineBase::tip, one pass and a reduction) against the host search on the
// same state, for three boxes (the channel's lowest 5 cm, the whole tank, the channel measured
// from its far end) and three neighbour counts.
TEST_F(StudySceneAt0p8s, EngineTipMatchesTheHostSearch) {
  const Scene& scene = *scene_;
  EngineBase* engine = engine_.get();
  const HostSnapshot snap = engine->snapshot();
  const double r = 2 * scene.run.dp;
  const std::vector<std::pair<Vec3d, Vec3d>> boxes = {
      {{0.34, 0.0, 0.0}, {1.5, 0.3, 0.05}}, {{0.0, 0.0, 0.0}, {1.5, 0.3, 0.25}}, {{0.5, 0.3, 0.25}, {0.0, 0.0, 0.0}}};
  for (const auto& [a, b] : boxes)
    for (const int k : {0, 6, 12}) {
      const double host = tip_position(snap.position, a, b, r, k), dev = engine->tip(a, b, r, k);
      EXPECT_NEAR(dev, host, 1e-6) << "box from (" << a[0] << ", " << a[1] << ", " << a[2] << "), k = " << k;
    }
  const double edge = engine->tip(boxes[0].first, boxes[0].second, r, 6);
  std::printf("tip at %.2f s: %.4f m (channel box), %.4f m (from the far end)\n", engine->time(), edge,
              engine->tip(boxes[2].first, boxes[2].second, r, 6));
  EXPECT_GT(edge, 0.4);  // the gel is in the channel: the first box is not empty
  EXPECT_THROW(engine->tip(boxes[0].first, boxes[0].second, 10 * scene.run.dp, 6), std::invalid_argument);
}

// The volume probe's count (EngineBase::count_fluid, one pass and a reduction) against a count
// of the snapshot's fluid on the host, for boxes given corner-first and corner-last; and the
// reservoir's box and the channel's, sharing a face under the gate, add up to every fluid
// particle, none of which has left the domain.
TEST_F(StudySceneAt0p8s, EngineVolumeCountSplitsTheFluidExactly) {
  const Scene& scene = *scene_;
  EngineBase* engine = engine_.get();
  const HostSnapshot snap = engine->snapshot();
  const Vec3d lo = scene.domain.min, hi = scene.domain.max;
  // The reservoir's side and the channel's, sharing the face x = 0.3123 m (under the gate).
  const Vec3d up_hi{0.3123, hi[1], hi[2]}, down_lo{0.3123, lo[1], lo[2]};
  const std::int64_t up = engine->count_fluid(lo, up_hi), down = engine->count_fluid(hi, down_lo);
  EXPECT_EQ(up, host_count_fluid(snap.position, lo, up_hi));
  EXPECT_EQ(down, host_count_fluid(snap.position, down_lo, hi));
  const Vec3d a{0.34, 0.0, 0.0}, b{1.5, 0.3, 0.05};  // the tip probe's box
  EXPECT_EQ(engine->count_fluid(a, b), host_count_fluid(snap.position, a, b));
  EXPECT_EQ(engine->count_fluid(b, a), host_count_fluid(snap.position, a, b));
  EXPECT_EQ(engine->count_out(), 0);
  EXPECT_EQ(up + down, n_fluid_);
  EXPECT_EQ(engine->count_fluid(lo, hi), n_fluid_);
  std::printf("at %.2f s: %lld of %lld gel particles past x = 0.3123 m\n", engine->time(),
              static_cast<long long>(down), static_cast<long long>(n_fluid_));
  EXPECT_GT(down, n_fluid_ / 20);  // the gate is 0.14 m up: gel has passed under it
  EXPECT_LT(down, n_fluid_);
}

// Runs the 2D Koshizuka & Oka column on the CPU with the overrides `sets`, into a fresh
// temporary folder named `dir`; returns the folder.
std::string run_ko(const std::vector<std::string>& sets, const std::string& dir) {
  const Scene scene = read_scene(testing::case_path("dambreak2d_koshizuka.toml"), sets);
  RunOptions opt;
  opt.out_dir = testing::temp_dir(dir);
  opt.backend = "cpu";
  opt.quiet = true;
  const RunResult r = run_scene(scene, opt, scene_probes());
  EXPECT_TRUE(r.completed) << r.error;
  return opt.out_dir;
}

// The tip probe in a run: the 2D Koshizuka & Oka column at dp = 0.02 m after 0.3 s, a front
// many dp thick. There the edge particle and the front line's kernel-sum crossing (3 cm up,
// threshold 0.4, which lies about half a dp beyond the last particles) agree within 2 dp:
// 1.832 m against 1.843 m.
TEST(Probes, TipAgreesWithTheFrontLineOnAThickFront) {
  const std::vector<std::string> sets = {
      "run.dp=0.02", "run.t_end=0.3", "output.snapshot_interval=0",
      "probe.2.kind=tip", "probe.2.name=tip", "probe.2.start=[0.0,0.0,0.0]", "probe.2.end=[4.0,0.0,0.2]"};
  const std::string out = run_ko(sets, "tip_probe_ko");
  auto last = [&](const std::string& name) {
    std::ifstream f(out + "/probes/" + name + ".csv");
    std::string line, l;
    while (std::getline(f, line))
      if (!line.empty() && line[0] != '#') l = line;
    return std::stod(l.substr(l.find(',') + 1));
  };
  const double front = last("front"), tip = last("tip");
  std::printf("K&O at 0.3 s, dp 0.02 m: front line %.4f m, tip %.4f m\n", front, tip);
  EXPECT_NEAR(tip, front, 2 * 0.02);
}

// The volume probe in a run: the 2D Koshizuka & Oka column at dp = 0.04 m to 0.3 s. The box
// over the whole tank holds the column's 1 m x 2 m (m^2 per metre of depth, the particles'
// m / rho0 = dp^2 each) at every row, and the part beyond the column's initial face at
// x = 1 m, 0 at the start, grows as the front runs out.
TEST(Probes, VolumeProbeInARunHoldsTheColumnsArea) {
  const std::vector<std::string> sets = {
      "run.dp=0.04", "run.t_end=0.3", "output.snapshot_interval=0",
      "probe.2.kind=volume", "probe.2.name=tank", "probe.2.start=[0.0,0.0,0.0]", "probe.2.end=[4.0,0.0,3.0]",
      "probe.3.kind=volume", "probe.3.name=released", "probe.3.start=[1.01,0.0,0.0]", "probe.3.end=[4.0,0.0,3.0]"};
  const std::string out = run_ko(sets, "volume_probe_ko");
  auto series = [&](const std::string& name) {
    std::ifstream f(out + "/probes/" + name + ".csv");
    std::string line, header;
    std::vector<double> v;
    while (std::getline(f, line)) {
      if (line.empty() || line[0] == '#') continue;
      if (header.empty()) {
        header = line;
        continue;
      }
      v.push_back(std::stod(line.substr(line.find(',') + 1)));
    }
    EXPECT_EQ(header, "time_s,volume_m2") << name;
    return v;
  };
  const std::vector<double> tank = series("tank"), released = series("released");
  ASSERT_GE(tank.size(), 10u);
  ASSERT_EQ(released.size(), tank.size());
  for (const double v : tank) EXPECT_NEAR(v, 2.0, 1e-9);
  EXPECT_NEAR(released.front(), 0.0, 1e-12);
  std::printf("K&O at 0.3 s, dp 0.04 m: %.4f m^2 of 2 beyond x = 1.01 m\n", released.back());
  EXPECT_GT(released.back(), 0.1);
  EXPECT_LT(released.back(), 1.0);
}

}  // namespace
}  // namespace breach::validation
