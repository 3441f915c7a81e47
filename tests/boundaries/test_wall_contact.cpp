// The wall-contact clamp of mDBC and ghost walls (boundaries/contact/wall_contact.h) on a
// flat bed: three wall layers at z = -(k + 1/2) dp with ghost offsets mirrored across the
// surface z = 0 (what boundaries/normals computes for a flat wall), and single fluid
// particles at chosen heights and velocities, each at its own x (how the test finds it
// again after the cell sort):
//  * resting at 0.5 dp, or above s_min while approaching: untouched;
//  * below s_min and approaching: moved to s_min, normal velocity removed, tangential kept;
//  * inside the wall (less than 1 dp deep) and leaving: moved out, velocity kept;
//  * deeper than depth_max (1 dp): untouched (it came from the dry side);
//  * on a body moving at v_wall: the relative approach velocity goes, so the particle ends
//    with the wall's normal velocity;
//  * on Verlet's second velocity level, the same rule;
//  * the Symplectic route: the corrector's kernel clamps x^(n+1) against the wall that the
//    force pass handed it (SymplecticCorrector::contact), a body's wall moved by its step.
// And at a convex edge, the rising gate's lower edge with the normals boundaries/normals
// computes (2D and 3D): the clamp measures the distance to the gate's faces, not to the plane
// through the edge with its diagonal normal (ConvexEdge* below).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "boundaries/contact/wall_contact.h"
#include "boundaries/normals/normals.h"
#include "core/exec/exec_cpu.h"
#include "core/neighbours/cell_list.h"
#include "core/scene/geometry.h"
#include "core/time/integrators.h"
#include "tests/support/scene_builders.h"

namespace breach {
namespace {

constexpr double kDp = 0.01;

struct Probe {
  double x, z;
  Vec3 v;
};

struct Out {
  std::vector<Real4> pos, vel, prev;
  std::int64_t contacts = 0;
};

// The clamp's own pass (WallContactPass) once over the particles given (dp = kDp), after the
// cell sort; the body (code kBodyBase) moves at wall_velocity. Returned in the sorted order.
Out clamp_pass(const DomainSpec& d, double support, const std::vector<Real4>& pos, const std::vector<Real4>& vr,
               const std::vector<Real4>& ghost, const Real4* edges, Vec3 wall_velocity, bool verlet) {
  const std::size_t n = pos.size();
  Buffer<CpuExec, Real4> bpos, bvr, bprev, bghost, tmp;
  bpos.upload(pos);
  bvr.upload(vr);
  bprev.upload(vr);
  bghost.upload(ghost);
  CellList<CpuExec> cells(d, support, n);
  cells.sort(bpos.data(), n);
  cells.permute(bpos, tmp);
  cells.permute(bvr, tmp);
  cells.permute(bprev, tmp);
  cells.permute(bghost, tmp);
  Buffer<CpuExec, std::int32_t> count(n);
  CpuExec::fill_bytes(count.data(), 0, count.bytes());
  BodyKinematics bodies;
  bodies.n = 1;
  bodies.velocity[0] = wall_velocity;
  bodies.delta[0] = Vec3{0, 0, 0};
  WallContactPass pass{cells.view(), NeighbourListView{}, real(0.25 * kDp), real(kDp), bodies, bghost.data(), edges,
                       bpos.data(), bvr.data(), verlet ? bprev.data() : nullptr, count.data()};
  CpuExec::for_each(n, pass);
  Out o{bpos.download(), bvr.download(), bprev.download(), 0};
  CpuExec::ReduceScratch scratch;
  o.contacts = CpuExec::reduce_sum(count.data(), std::int64_t(n), scratch);
  return o;
}

Out run(const std::vector<Probe>& probes, code_t wall_code, Vec3 wall_velocity, bool verlet = false) {
  const double h = std::sqrt(2.0) * kDp;
  DomainSpec d;
  d.dim = 2;
  d.min = {0, 0, -0.1};
  d.max = {0.4, 0, 0.2};
  std::vector<Real4> pos, vr, ghost;
  for (int i = 0; i < 40; ++i)
    for (int k = 0; k < 3; ++k) {
      const double z = -(k + 0.5) * kDp;
      pos.push_back(Real4{real((i + 0.5) * kDp), 0, real(z), code_as_real(wall_code)});
      vr.push_back(Real4{wall_velocity.x, 0, wall_velocity.z, 1000});
      ghost.push_back(Real4{0, 0, real(-2 * z), 0});
    }
  for (const Probe& p : probes) {
    pos.push_back(Real4{real(p.x), 0, real(p.z), code_as_real(kFluid)});
    vr.push_back(Real4{p.v.x, 0, p.v.z, 1000});
    ghost.push_back(Real4{0, 0, 0, 0});
  }
  return clamp_pass(d, 2 * h, pos, vr, ghost, nullptr, wall_velocity, verlet);
}

// The fluid particle placed at x (the clamp moves along the bed's normal, z, only).
std::size_t find(const Out& o, double x) {
  for (std::size_t i = 0; i < o.pos.size(); ++i)
    if (is_fluid(code_of(o.pos[i])) && std::fabs(o.pos[i].x - x) < 1e-6) return i;
  ADD_FAILURE() << "no fluid particle at x = " << x;
  return 0;
}

TEST(WallContact, FlatBedFixedWall) {
  const std::vector<Probe> probes = {
      {0.105, 0.5 * kDp, {0.3f, 0, -1.0f}},   // at rest distance, approaching: untouched
      {0.155, 0.3 * kDp, {0.3f, 0, -1.0f}},   // above s_min: untouched
      {0.205, 0.1 * kDp, {0.3f, 0, -1.0f}},   // below s_min, approaching
      {0.255, -0.3 * kDp, {0.1f, 0, 0.2f}},   // inside the wall, leaving
      {0.305, -1.4 * kDp, {0.0f, 0, -0.5f}},  // deeper than 1 dp: from the dry side
  };
  const Out o = run(probes, kFixedWall, Vec3{0, 0, 0});
  auto at = [&](double x) { return find(o, x); };
  EXPECT_FLOAT_EQ(o.pos[at(0.105)].z, real(0.5 * kDp));
  EXPECT_FLOAT_EQ(o.vel[at(0.105)].z, -1.0f);
  EXPECT_FLOAT_EQ(o.pos[at(0.155)].z, real(0.3 * kDp));
  EXPECT_FLOAT_EQ(o.vel[at(0.155)].z, -1.0f);
  EXPECT_NEAR(o.pos[at(0.205)].z, 0.25 * kDp, 1e-7);
  EXPECT_FLOAT_EQ(o.vel[at(0.205)].z, 0.0f);
  EXPECT_FLOAT_EQ(o.vel[at(0.205)].x, 0.3f);
  EXPECT_NEAR(o.pos[at(0.255)].z, 0.25 * kDp, 1e-7);
  EXPECT_FLOAT_EQ(o.vel[at(0.255)].z, 0.2f);
  EXPECT_FLOAT_EQ(o.vel[at(0.255)].x, 0.1f);
  EXPECT_FLOAT_EQ(o.pos[at(0.305)].z, real(-1.4 * kDp));
  EXPECT_FLOAT_EQ(o.vel[at(0.305)].z, -0.5f);
  EXPECT_EQ(o.contacts, 2);
}

TEST(WallContact, MovingBodyKeepsTheWallsNormalVelocity) {
  // The bed rises at 0.17 m/s; a particle 0.1 dp above it rising at 0.05 m/s approaches it
  // (relative -0.12 m/s) and ends with the wall's 0.17 m/s; one rising at 0.3 m/s leaves it.
  const std::vector<Probe> probes = {{0.105, 0.1 * kDp, {0.2f, 0, 0.05f}}, {0.205, 0.1 * kDp, {0, 0, 0.3f}}};
  const Out o = run(probes, kBodyBase, Vec3{0, 0, 0.17f});
  EXPECT_NEAR(o.vel[find(o, 0.105)].z, 0.17, 1e-6);
  EXPECT_FLOAT_EQ(o.vel[find(o, 0.105)].x, 0.2f);
  EXPECT_FLOAT_EQ(o.vel[find(o, 0.205)].z, 0.3f);
  EXPECT_NEAR(o.pos[find(o, 0.205)].z, 0.25 * kDp, 1e-7);
  EXPECT_EQ(o.contacts, 2);
}

TEST(WallContact, VerletSecondLevelLosesItsApproachToo) {
  const Out o = run({{0.205, 0.1 * kDp, {0.3f, 0, -1.0f}}}, kFixedWall, Vec3{0, 0, 0}, true);
  const std::size_t i = find(o, 0.205);
  EXPECT_FLOAT_EQ(o.vel[i].z, 0.0f);
  EXPECT_FLOAT_EQ(o.prev[i].z, 0.0f);
  EXPECT_FLOAT_EQ(o.prev[i].x, 0.3f);
}

// The corrector's clamp on its own: wall particle 0 half a dp under the bed's surface z = 0
// (ghost offset dp upwards), fluid particles above it falling at 1 m/s with no force, a step
// of dt = 0.2 dp / (1 m/s), so that a particle starting 0.3 dp above the surface ends 0.1 dp
// above it, below s_min.
struct CorrectorCase {
  std::vector<Real4> pos0, vel0, pos, vel;
  std::vector<std::int32_t> wall, count;
};
CorrectorCase corrector_step(code_t wall_code, Vec3 wall_delta, Vec3 wall_velocity, std::vector<std::int32_t> wall_of) {
  CorrectorCase c;
  const real dp = real(kDp);
  c.pos0 = {Real4{0.1f, 0, -0.5f * dp, code_as_real(wall_code)}, Real4{0.1f, 0, 0.3f * dp, code_as_real(kFluid)},
            Real4{0.2f, 0, 0.3f * dp, code_as_real(kFluid)}};
  c.vel0 = {Real4{wall_velocity.x, 0, wall_velocity.z, 1000}, Real4{0.3f, 0, -1.0f, 1000}, Real4{0.3f, 0, -1.0f, 1000}};
  c.pos = c.pos0;
  c.vel = c.vel0;
  c.wall = std::move(wall_of);
  c.count.assign(3, 0);
  const std::vector<Real4> ace(3, Real4{0, 0, 0, 0}), ghost = {Real4{0, 0, dp, 0}, Real4{}, Real4{}};
  StepCoefficients k{};
  k.dt = real(0.2 * kDp);
  k.gravity = Vec3{0, 0, 0};
  k.rho0 = 1000;
  k.domain.lo = Vec3{-1, -1, -1};
  k.domain.hi = Vec3{1, 1, 1};
  k.bodies.n = 1;
  k.bodies.delta[0] = wall_delta;
  k.bodies.velocity[0] = wall_velocity;
  SymplecticCorrector cor{k, c.pos0.data(), c.vel0.data(), ace.data(), c.pos.data(), c.vel.data()};
  cor.contact_wall = c.wall.data();
  cor.contact_ghost = ghost.data();
  cor.contact_s_min = real(0.25 * kDp);
  cor.contact_depth_max = real(kDp);
  cor.contact_count = c.count.data();
  for (int i = 0; i < 3; ++i) cor(i);
  return c;
}

TEST(WallContact, SymplecticCorrectorClampsAgainstTheWallItIsGiven) {
  // Particle 1 has the wall, particle 2 none (-1: its force pass met no wall surface point).
  const CorrectorCase c = corrector_step(kFixedWall, Vec3{0, 0, 0}, Vec3{0, 0, 0}, {-1, 0, -1});
  EXPECT_NEAR(c.pos[1].z, 0.25 * kDp, 1e-7);
  EXPECT_FLOAT_EQ(c.vel[1].z, 0.0f);
  EXPECT_FLOAT_EQ(c.vel[1].x, 0.3f);
  EXPECT_NEAR(c.pos[2].z, 0.1 * kDp, 1e-7);  // unclamped: the corrector's own update
  EXPECT_FLOAT_EQ(c.vel[2].z, -1.0f);
  EXPECT_EQ(c.count[1], 1);
  EXPECT_EQ(c.count[2], 0);
}

TEST(WallContact, SymplecticCorrectorMovesABodysWallWithItsStep) {
  // The bed is a body rising 0.1 dp over the step at 0.17 m/s: its surface ends at z = 0.1 dp,
  // the particle (at 0.1 dp) is 0 above it, and goes back to 0.35 dp with the wall's velocity.
  const CorrectorCase c = corrector_step(kBodyBase, Vec3{0, 0, real(0.1 * kDp)}, Vec3{0, 0, 0.17f}, {-1, 0, -1});
  EXPECT_NEAR(c.pos[1].z, 0.35 * kDp, 1e-7);
  EXPECT_NEAR(c.vel[1].z, 0.17, 1e-6);
  EXPECT_NEAR(c.pos[0].z, -0.4 * kDp, 1e-7);  // the wall particle itself moved by its body
  EXPECT_EQ(c.count[1], 1);
}


// The rising gate's lower edge. The tank (dp = 10 mm, bed z = 0) and a solid gate
// 0.30 <= x <= 0.34 that has risen 2 mm: its upstream face is x = 0.30, its underside
// z = 0.002, and the edge's surface point (0.30, 0.002) belongs to the first-row particle at
// (0.305, 0.007), whose normal is the bisector (-1, 0, -1)/sqrt2 (normals.h rule 4). s_min
// = 2.5 mm. Probes (x, z), approaching the gate at (0.5, 0, -0.3) m/s, each tagged by its
// density so the test finds it after it moved:
//  A (0.2960, 0.0044): 4 mm in front of the face, just above the edge: untouched. The plane
//    through the edge with the diagonal normal read 1.13 mm and pushed it 1.37 mm back and
//    down (session 30's kick);
//  B (0.2990, 0.0060): 1 mm in front of the face: back to 2.5 mm from it along -x, its
//    approach along x removed, z and the vertical velocity kept;
//  C (0.2988, 0.0010): in the wedge below and before the edge, 1.56 mm from it: out along the
//    same direction to 2.5 mm from the edge;
//  D (0.3008, 0.0040): 0.8 mm inside the gate through its face: out through the face;
//  E (0.2970, 0.0500): 3 mm in front of the face, far from the edge: untouched.
// In 3D the probes sit at y = 0.1, midway between two particle rows along the edge: the
// nearest edge surface point is 5 mm along the edge from each probe, which the distance to
// the edge must ignore.
// The tank (3 layers, open top) and the solid gate 0.30 <= x <= 0.34 rising at 0.17 m/s
// (its underside wetted from the start), dp = kDp; 3D: 0.2 m wide.
Scene rising_gate_scene(int dim) {
  Scene s = testing::make_scene(dim, kDp, -1, 3);
  const double w = dim == 3 ? 0.2 : 0;
  s.walls.push_back(testing::wall(testing::box({0, 0, 0}, {1.5, w, 0.3}), 3, "outside", {"+z"}));
  s.walls.push_back(testing::wall(testing::box({0.3, 0, 0}, {0.34, w, 0.3}), 1, "solid", {}, "gate"));
  MotionSegment up;
  up.velocity = {0, 0, 0.17};
  s.bodies.push_back({"gate", {up}});
  return s;
}

struct EdgeProbe {
  double x, z;
  float tag;
};

std::vector<Real4> clamp_at_gate_edge(int dim, const std::vector<EdgeProbe>& probes, std::int64_t* contacts) {
  const double dp = kDp, lift = 0.002, y = dim == 3 ? 0.1 : 0;
  const Scene s = rising_gate_scene(dim);
  const ParticleSet ps = build_particles(s);
  const WallNormals wn = compute_wall_normals(s, ps);
  std::vector<std::array<float, 4>> g4, edges4;
  pack_ghost_offsets(wn, g4, edges4);
  EXPECT_FALSE(edges4.empty());
  std::vector<Real4> pos, vr, ghost, edges;
  for (const auto& e : edges4) edges.push_back(Real4{e[0], e[1], e[2], e[3]});
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!is_boundary(ps.code[i])) continue;
    const double dz = is_body(ps.code[i]) ? lift : 0.0;  // the gate has risen
    pos.push_back(Real4{real(ps.position[i][0]), real(ps.position[i][1]), real(ps.position[i][2] + dz),
                        code_as_real(ps.code[i])});
    vr.push_back(Real4{0, 0, is_body(ps.code[i]) ? 0.17f : 0.0f, 1000});
    ghost.push_back(Real4{g4[i][0], g4[i][1], g4[i][2], g4[i][3]});
  }
  for (const EdgeProbe& p : probes) {
    pos.push_back(Real4{real(p.x), real(y), real(p.z), code_as_real(kFluid)});
    vr.push_back(Real4{0.5f, 0, -0.3f, p.tag});
    ghost.push_back(Real4{});
  }
  DomainSpec d;
  d.dim = dim;
  d.min = {-0.05, dim == 3 ? -0.05 : 0.0, -0.05};
  d.max = {1.55, dim == 3 ? 0.25 : 0.0, 0.35};
  const Out o = clamp_pass(d, 2 * std::sqrt(2.0) * dp, pos, vr, ghost, edges.data(), Vec3{0, 0, 0.17f}, false);
  *contacts = o.contacts;
  // Each probe's position and velocity, in the order given.
  std::vector<Real4> out;
  for (const EdgeProbe& q : probes)
    for (std::size_t i = 0; i < o.pos.size(); ++i)
      if (is_fluid(code_of(o.pos[i])) && o.vel[i].w == q.tag) {
        out.push_back(o.pos[i]);
        out.push_back(o.vel[i]);
      }
  EXPECT_EQ(out.size(), 2 * probes.size());
  return out;
}

void check_gate_edge(int dim) {
  const std::vector<EdgeProbe> probes = {{0.2960, 0.0044, 1001}, {0.2990, 0.0060, 1002}, {0.2988, 0.0010, 1003},
                                         {0.3008, 0.0040, 1004}, {0.2970, 0.0500, 1005}};
  std::int64_t contacts = 0;
  const std::vector<Real4> o = clamp_at_gate_edge(dim, probes, &contacts);
  ASSERT_EQ(o.size(), 10u);
  const double y = dim == 3 ? 0.1 : 0;
  auto pos = [&](int k) { return o[2 * k]; };
  auto vel = [&](int k) { return o[2 * k + 1]; };
  // A: untouched.
  EXPECT_FLOAT_EQ(pos(0).x, real(0.2960));
  EXPECT_FLOAT_EQ(pos(0).z, real(0.0044));
  EXPECT_FLOAT_EQ(vel(0).x, 0.5f);
  // B: 2.5 mm in front of the face, along x only.
  EXPECT_NEAR(pos(1).x, 0.2975, 2e-7);
  EXPECT_NEAR(pos(1).z, 0.0060, 2e-7);
  EXPECT_NEAR(vel(1).x, 0.0, 1e-6);
  EXPECT_NEAR(vel(1).z, -0.3, 1e-6);
  // C: 2.5 mm from the edge, on the line it came along.
  const double cx = 0.2988 - 0.30, cz = 0.0010 - 0.002, cl = std::hypot(cx, cz);
  EXPECT_NEAR(pos(2).x, 0.30 + 0.0025 * cx / cl, 2e-7);
  EXPECT_NEAR(pos(2).z, 0.002 + 0.0025 * cz / cl, 2e-7);
  // D: out through the face.
  EXPECT_NEAR(pos(3).x, 0.2975, 2e-7);
  EXPECT_NEAR(pos(3).z, 0.0040, 2e-7);
  // E: untouched.
  EXPECT_FLOAT_EQ(pos(4).x, real(0.2970));
  for (int k = 0; k < 5; ++k) EXPECT_FLOAT_EQ(pos(k).y, real(y)) << "probe " << k;
  EXPECT_EQ(contacts, 3);
}

TEST(WallContact, ConvexEdgeMeasuresTheFaces2D) { check_gate_edge(2); }
TEST(WallContact, ConvexEdgeMeasuresTheFaces3D) { check_gate_edge(3); }

// The normals mark the gate's lower and top corners as convex edges, never the tank's
// concave corners, and the packed table holds few edges (one per distinct axis and angle).
TEST(WallContact, ConvexEdgesAreTheGatesCornersOnly) {
  for (int dim : {2, 3}) {
    const Scene s = rising_gate_scene(dim);
    const ParticleSet ps = build_particles(s);
    NormalsReport r;
    const WallNormals wn = compute_wall_normals(s, ps, r);
    std::size_t marked = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!wn.convex_edge[i]) continue;
      ++marked;
      EXPECT_TRUE(is_body(ps.code[i])) << "a tank particle marked convex at " << ps.position[i][0] << ", "
                                       << ps.position[i][2];
      EXPECT_NEAR(wn.edge_cos[i], 1 / std::sqrt(2.0), 1e-9);
      EXPECT_NEAR(std::fabs(wn.edge_axis[i][1]), 1.0, 1e-9);
    }
    EXPECT_EQ(marked, r.convex_edge);
    // The gate's four corners (its edges along y in 3D), two particles each across the edge
    // (the first row's and the second's on the diagonal), 20 rows along y in 3D. Its sides
    // against the side walls are no surface (they stay covered as it slides), so it has no
    // vertices and no edges along x or z.
    EXPECT_EQ(marked, dim == 2 ? 8u : 160u);
    std::vector<std::array<float, 4>> g4, e4;
    pack_ghost_offsets(wn, g4, e4);
    // One edge: the axis y at 45 degrees.
    EXPECT_EQ(e4.size(), 1u);
  }
}

}  // namespace
}  // namespace breach
