// Marrone ghost particles (boundaries/ghost/ghost_pass.h) on fields they must reproduce:
//  * a linear pressure field p(x) in the fluid: every ghost gets p(x_g) + rho(x_g) (g - a_wall)
//    . (x_b - x_g) (the first-order corrected interpolation is exact for linear fields; the
//    Neumann condition dp/dn = rho (g - a_wall) . n carries it to the ghost), in 2D (3 x 3)
//    and 3D (4 x 4); below a bed the ghost's pressure is above its node's (the hydrostatic
//    continuation), behind a side wall it equals it (g . n = 0);
//  * the ghost's density is the inverse EOS of that pressure, floored at 0.8 rho0;
//  * velocities from the node's Shepard velocity v_g (recomputed here by brute force):
//    free-slip v_g - 2 ((v_g - v_wall) . n) n in the particle's velocity, no-slip 2 v_wall - v_g
//    in the viscous velocity field, for a linear field on a bed and a side wall; on a moving,
//    accelerating body (uniform fluid velocity: v_g exact) v_wall and a_wall are the body's;
//  * fluid on one line (singular system): the Shepard values at the node, the pressure with
//    each neighbour's value carried hydrostatically to the node;
//  * a node that sees no fluid, and a particle without a node: rho0 and the wall velocity;
//  * the quadratic no-slip continuation on a shear profile with curvature, against the
//    profile itself behind the wall (where the mirror is off by twice the curvature term).
// Fluid fills the half-space s > 0 on a lattice (s = z for a bed, s = x for a side wall);
// wall particles sit at s = -(k + 1/2) dp, k = 0..2, with nodes mirrored across s = 0 (what
// boundaries/normals computes for a flat wall). Tolerances: 0.5 Pa on pressures of 2-4 kPa
// (float sums over ~200 neighbours, and rho rounded to float: c0^2 x 6e-5 kg/m^3 = 0.02 Pa),
// against a hydrostatic correction of rho g 2 d = 196 to 980 Pa here; 1e-5 m/s on velocities.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "boundaries/ghost/ghost_pass.h"
#include "core/exec/exec_cpu.h"
#include "core/kernels/wendland_c2.h"
#include "core/neighbours/cell_list.h"

namespace breach {
namespace {

constexpr double kDp = 0.02, kRho0 = 1000, kC0 = 20;
const TaitEos kEos = TaitEos::make(kRho0, kC0, 7);
const Vec3 kGravity{0, 0, -9.81f};

double p_linear(double x, double y, double z) { return 2500 + 500 * x + 300 * y - 9000 * z; }
Vec3 v_linear(double x, double, double z) { return Vec3{real(0.3 + 2 * z), real(0.05), real(0.1 + 0.5 * x + 1.5 * z)}; }

struct GhostCase {
  int dim = 2;
  char wall = 'z';            // 'z': a bed below z = 0; 'x': a side wall left of x = 0
  int fluid_rows = 15;        // fluid layers on the fluid side
  code_t wall_code = kFixedWall;
  Vec3 body_velocity{0, 0, 0}, body_acceleration{0, 0, 0};
  bool far_ghosts = false;    // nodes 1 m into the fluid side, beyond the fluid (they see nothing)
  bool no_ghosts = false;     // g = 0: no wetted surface
  bool viscous_field = true;  // pass a viscous velocity field (null otherwise)
  bool quadratic = false;     // physics.noslip_extrapolation = "quadratic"
  bool wall_inviscid = false; // physics.ghost_inviscid_velocity = "wall"
  std::function<double(double, double, double)> pressure = p_linear;
  std::function<Vec3(double, double, double)> velocity = v_linear;
};

double kernel_h(int dim) { return (dim == 2 ? std::sqrt(2.0) : std::sqrt(3.0)) * kDp; }

struct Result {
  std::vector<Real4> pos, vel_rho, ghost, visc;
};

Result run(const GhostCase& s) {
  const double h = kernel_h(s.dim);
  const int nt = 30, ny = s.dim == 3 ? 12 : 1;
  // (t, y, s): t tangential, s normal; x = t, z = s for a bed, x = s, z = t for a side wall
  auto place = [&](double t, double y, double n) {
    return s.wall == 'z' ? Vec3{real(t), real(y), real(n)} : Vec3{real(n), real(y), real(t)};
  };
  DomainSpec d;
  d.dim = s.dim;
  const Vec3 lo = place(0, 0, -0.1), hi = place(nt * kDp, s.dim == 3 ? ny * kDp : 0.0, 1.5);
  d.min = {lo.x, lo.y, lo.z};
  d.max = {hi.x, hi.y, hi.z};
  std::vector<Real4> pos, vr, ghost;
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < ny; ++j) {
      const double t = (i + 0.5) * kDp, y = s.dim == 3 ? (j + 0.5) * kDp : 0.0;
      for (int k = 0; k < s.fluid_rows; ++k) {
        const Vec3 x = place(t, y, (k + 0.5) * kDp);
        pos.push_back(Real4{x.x, x.y, x.z, code_as_real(kFluid)});
        Vec3 v = s.velocity(x.x, x.y, x.z);
        if (s.dim == 2) v.y = 0;
        vr.push_back(Real4{v.x, v.y, v.z, kEos.density(real(s.pressure(x.x, x.y, x.z)))});
        ghost.push_back(Real4{0, 0, 0, 0});
      }
      for (int k = 0; k < 3; ++k) {
        const double n = -(k + 0.5) * kDp;
        const Vec3 x = place(t, y, n);
        pos.push_back(Real4{x.x, x.y, x.z, code_as_real(s.wall_code)});
        vr.push_back(Real4{-7, -7, -7, real(1234)});  // overwritten by the pass
        const Vec3 g = s.no_ghosts ? Vec3{0, 0, 0} : place(0, 0, s.far_ghosts ? 1.0 : -2 * n);
        ghost.push_back(Real4{g.x, g.y, g.z, 0});
      }
    }
  const std::size_t n = pos.size();
  Buffer<CpuExec, Real4> bpos, bvr, bghost, bvisc, tmp;
  bpos.upload(pos);
  bvr.upload(vr);
  bghost.upload(ghost);
  bvisc.upload(std::vector<Real4>(n, Real4{-9, -9, -9, -9}));
  CellList<CpuExec> cells(d, 2 * h, n);
  cells.sort(bpos.data(), n);
  cells.permute(bpos, tmp);
  cells.permute(bvr, tmp);
  cells.permute(bghost, tmp);
  BodyKinematics bodies;
  bodies.n = 1;
  bodies.velocity[0] = s.body_velocity;
  bodies.delta[0] = Vec3{0, 0, 0};
  BodyAccelerations acc{};
  acc.value[0] = s.body_acceleration;
  const real mass = real(kRho0 * std::pow(kDp, s.dim));
  GhostPass<WendlandC2> p{cells.view(), WendlandC2::make(h, s.dim), kEos, mass, s.dim, kGravity, bodies, acc,
                          bpos.data(), bghost.data(), bvr.data(), s.viscous_field ? bvisc.data() : nullptr,
                          kCorrectedConditionMax, s.quadratic, s.wall_inviscid};
  CpuExec::for_each(n, p);
  return Result{bpos.download(), bvr.download(), bghost.download(), bvisc.download()};
}

// The Shepard velocity sum V W v / sum V W of the fluid at x, by brute force in double.
Vec3 shepard_velocity(const Result& r, int dim, const Vec3& x) {
  const double h = kernel_h(dim);
  const WendlandC2 k = WendlandC2::make(h, dim);
  double s = 0, v[3] = {0, 0, 0};
  for (std::size_t j = 0; j < r.pos.size(); ++j) {
    const Real4 p = r.pos[j];
    if (!is_fluid(code_of(p))) continue;
    const double dx = x.x - p.x, dy = x.y - p.y, dz = x.z - p.z, d = std::sqrt(dx * dx + dy * dy + dz * dz);
    // As the grid query (for_each_neighbour_in): within 2h, and not at the point itself. On
    // this lattice some nodes fall on a fluid particle, which the query leaves out.
    if (d >= 2 * h || float(d * d) < 1e-18f) continue;
    const Real4 u = r.vel_rho[j];
    const double vw = std::pow(kDp, dim) * kRho0 / u.w * k.w(real(d));
    s += vw;
    v[0] += vw * u.x;
    v[1] += vw * u.y;
    v[2] += vw * u.z;
  }
  return Vec3{real(v[0] / s), real(v[1] / s), real(v[2] / s)};
}

// Wall particles whose node has a complete fluid support along the wall; f(position, node,
// vel_rho, viscous velocity).
template <class F>
int for_each_interior_wall(const Result& r, const GhostCase& s, F f) {
  int k = 0;
  const double lo = 0.1, hi_t = 30 * kDp - 0.1, hi_y = 12 * kDp - 0.1;
  for (std::size_t i = 0; i < r.pos.size(); ++i) {
    const Real4 p = r.pos[i];
    if (!is_boundary(code_of(p))) continue;
    const double t = s.wall == 'z' ? p.x : p.z;
    if (t < lo || t > hi_t) continue;
    if (s.dim == 3 && (p.y < lo || p.y > hi_y)) continue;
    const Vec3 node = xyz(p) + xyz(r.ghost[i]);
    f(p, node, r.vel_rho[i], r.visc[i]);
    ++k;
  }
  return k;
}

// p(x_g) + rho(x_g) (g - a) . (x_b - x_g)
double expected_pressure(const GhostCase& s, const Real4& xb, const Vec3& xg) {
  const double pg = s.pressure(xg.x, xg.y, xg.z);
  const double rhog = kEos.density(real(pg));
  const Vec3 ga = kGravity - s.body_acceleration;
  return pg + rhog * (double(ga.x) * (xb.x - xg.x) + double(ga.y) * (xb.y - xg.y) + double(ga.z) * (xb.z - xg.z));
}

void expect_linear_pressure(const GhostCase& s, int expected_count) {
  const Result r = run(s);
  const int n = for_each_interior_wall(r, s, [&](const Real4& xb, const Vec3& xg, const Real4& v, const Real4&) {
    const double expect = expected_pressure(s, xb, xg);
    EXPECT_NEAR(kEos.pressure(v.w), expect, 0.5) << "ghost at (" << xb.x << ", " << xb.y << ", " << xb.z << ")";
    EXPECT_NEAR(v.w, kEos.density(real(expect)), 2e-3);
  });
  EXPECT_EQ(n, expected_count);
}

TEST(GhostPass, LinearPressureWithHydrostaticCorrection2D) { expect_linear_pressure(GhostCase{}, 3 * 20); }

TEST(GhostPass, LinearPressureWithHydrostaticCorrection3D) {
  GhostCase s;
  s.dim = 3;
  s.fluid_rows = 10;
  expect_linear_pressure(s, 3 * 20 * 2);
}

TEST(GhostPass, BedGhostIsAboveItsNodeSideWallGhostEqualsIt) {
  // The sign of the Neumann term on a hydrostatic column: below the bed, p_b = p_g + rho g
  // 2 d > p_g (for the third layer, 2 d = 5 dp: +981 Pa); behind a vertical wall g . n = 0.
  GhostCase bed;
  const Result rb = run(bed);
  for_each_interior_wall(rb, bed, [&](const Real4& xb, const Vec3& xg, const Real4& v, const Real4&) {
    const double pg = p_linear(xg.x, xg.y, xg.z), d2 = xg.z - xb.z;
    EXPECT_GT(kEos.pressure(v.w), pg + 0.99 * kRho0 * 9.81 * d2);
  });
  GhostCase side;
  side.wall = 'x';
  const Result rs = run(side);
  const int n = for_each_interior_wall(rs, side, [&](const Real4&, const Vec3& xg, const Real4& v, const Real4&) {
    EXPECT_NEAR(kEos.pressure(v.w), p_linear(xg.x, xg.y, xg.z), 0.5);
  });
  EXPECT_EQ(n, 3 * 20);
}

TEST(GhostPass, DensityFlooredAtEightTenthsOfRestDensity) {
  // Fluid in strong tension (p = -0.9 B, below the floor B (0.8^7 - 1) = -0.79 B).
  GhostCase s;
  s.pressure = [](double, double, double) { return -0.9 * double(kEos.b); };
  const Result r = run(s);
  const int n = for_each_interior_wall(r, s, [](const Real4&, const Vec3&, const Real4& v, const Real4&) {
    EXPECT_NEAR(v.w, 0.8 * kRho0, 1e-2);
  });
  EXPECT_GT(n, 0);
}

TEST(GhostPass, FreeSlipAndNoSlipVelocities) {
  // Fixed walls, a linear velocity field: free-slip mirrors the normal component of the
  // node's Shepard velocity, no-slip reverses it.
  for (char wall : {'z', 'x'}) {
    GhostCase s;
    s.wall = wall;
    const Result r = run(s);
    const int n = for_each_interior_wall(r, s, [&](const Real4& xb, const Vec3& xg, const Real4& v, const Real4& vv) {
      const Vec3 vg = shepard_velocity(r, s.dim, xg);
      const Vec3 slip = wall == 'z' ? Vec3{vg.x, 0, -vg.z} : Vec3{-vg.x, 0, vg.z};
      EXPECT_NEAR(v.x, slip.x, 1e-5) << wall << " wall, ghost at (" << xb.x << ", " << xb.z << ")";
      EXPECT_NEAR(v.z, slip.z, 1e-5) << wall << " wall, ghost at (" << xb.x << ", " << xb.z << ")";
      EXPECT_NEAR(vv.x, -vg.x, 1e-5);
      EXPECT_NEAR(vv.z, -vg.z, 1e-5);
    });
    EXPECT_EQ(n, 3 * 20);
  }
}

// A bed that is a body moving at v_w (3D, so that y counts too).
GhostCase moving_bed_3d() {
  GhostCase s;
  s.dim = 3;
  s.fluid_rows = 10;
  s.wall_code = kBodyBase;
  s.body_velocity = Vec3{0.1f, -0.05f, 0.17f};
  return s;
}

TEST(GhostPass, MovingAcceleratingBody) {
  // The moving bed, accelerating at a_w too; uniform fluid velocity v_f, so that v_g = v_f
  // exactly.
  GhostCase s = moving_bed_3d();
  s.body_acceleration = Vec3{0, 0, 3.0f};
  const Vec3 vf{0.3f, 0.05f, 0.1f};
  s.velocity = [vf](double, double, double) { return vf; };
  const Result r = run(s);
  const Vec3 vw = s.body_velocity;
  const int n = for_each_interior_wall(r, s, [&](const Real4& xb, const Vec3& xg, const Real4& v, const Real4& vv) {
    const Vec3 vg = vf;
    const Vec3 slip{vg.x, vg.y, vg.z - 2 * (vg.z - vw.z)};
    EXPECT_NEAR(kEos.pressure(v.w), expected_pressure(s, xb, xg), 0.5);
    EXPECT_NEAR(v.x, slip.x, 1e-5);
    EXPECT_NEAR(v.y, slip.y, 1e-5);
    EXPECT_NEAR(v.z, slip.z, 1e-5);
    EXPECT_NEAR(vv.x, 2 * vw.x - vg.x, 1e-5);
    EXPECT_NEAR(vv.y, 2 * vw.y - vg.y, 1e-5);
    EXPECT_NEAR(vv.z, 2 * vw.z - vg.z, 1e-5);
  });
  EXPECT_EQ(n, 3 * 20 * 2);
}

TEST(GhostPass, WallInviscidVelocityIsTheBodyVelocity) {
  // physics.ghost_inviscid_velocity = "wall" (the scene default): the particle's (inviscid)
  // velocity is the body's own v_w; pressure, density and the no-slip field are those of the
  // free-slip rule (GhostPass's own default, false).
  GhostCase s = moving_bed_3d();
  const Result ref = run(s);
  s.wall_inviscid = true;
  const Result r = run(s);
  const Vec3 vw = s.body_velocity;
  int n = 0;
  for (std::size_t i = 0; i < r.pos.size(); ++i) {
    if (!is_boundary(code_of(r.pos[i]))) continue;
    ++n;
    EXPECT_NEAR(r.vel_rho[i].x, vw.x, 1e-7);
    EXPECT_NEAR(r.vel_rho[i].y, vw.y, 1e-7);
    EXPECT_NEAR(r.vel_rho[i].z, vw.z, 1e-7);
    EXPECT_EQ(r.vel_rho[i].w, ref.vel_rho[i].w);
    EXPECT_EQ(r.visc[i].x, ref.visc[i].x);
    EXPECT_EQ(r.visc[i].z, ref.visc[i].z);
  }
  EXPECT_EQ(n, 3 * 30 * 12);
  // and the free-slip default is not the wall velocity here (the test can fail)
  EXPECT_GT(std::fabs(ref.vel_rho[r.pos.size() - 1].x - vw.x) + std::fabs(ref.vel_rho[r.pos.size() - 1].z - vw.z), 0.01);
}

TEST(GhostPass, FluidOnOneLineFallsBackToShepard) {
  // One fluid row at z = dp/2: singular system; the first two layers take the row's values
  // at the node's x (Shepard; exact here by symmetry in x), the pressure carried from the row
  // to the node by -rho g (z_g - dp/2): p_b = p(x, dp/2) + rho g (2 d - (z_g - dp/2)); for the
  // second layer (node at 3 dp/2) not the extrapolation of the field's own gradient (-3000
  // Pa/m here, so that the two differ by (rho g - 3000) dp = 136 Pa); the third layer's node
  // (2 dp above the row) is dry.
  GhostCase s;
  s.fluid_rows = 1;
  s.pressure = [](double x, double y, double z) { return 2500 + 500 * x + 300 * y - 3000 * z; };
  const Result r = run(s);
  const int n = for_each_interior_wall(r, s, [&](const Real4& xb, const Vec3& xg, const Real4& v, const Real4& vv) {
    if (xb.z < -2 * kDp) {
      EXPECT_EQ(v.w, real(kRho0));
      EXPECT_EQ(vv.x, 0);
      return;
    }
    const double pr = s.pressure(xg.x, 0, 0.5 * kDp);
    const double expect = pr + kEos.density(real(pr)) * 9.81 * ((xg.z - xb.z) - (xg.z - 0.5 * kDp));
    EXPECT_NEAR(kEos.pressure(v.w), expect, 0.5);
    if (xg.z > kDp) {  // the second layer's node, dp above the row: 9000 Pa/m x dp = 180 Pa off
      EXPECT_GT(std::fabs(kEos.pressure(v.w) - expected_pressure(s, xb, xg)), 100.0);
    }
    EXPECT_NEAR(vv.x, -v_linear(xg.x, 0, 0.5 * kDp).x, 1e-5);
  });
  EXPECT_GT(n, 0);
}

TEST(GhostPass, DryNodeAndMissingNodeGivePlainWallParticles) {
  for (bool far : {true, false}) {
    GhostCase s;
    s.far_ghosts = far;
    s.no_ghosts = !far;
    s.wall_code = kBodyBase;
    s.body_velocity = Vec3{0, 0, 0.17f};
    const Result r = run(s);
    const int n = for_each_interior_wall(r, s, [](const Real4&, const Vec3&, const Real4& v, const Real4& vv) {
      EXPECT_EQ(v.w, real(kRho0));
      EXPECT_FLOAT_EQ(v.x, 0);
      EXPECT_FLOAT_EQ(v.z, 0.17f);
      EXPECT_FLOAT_EQ(vv.x, 0);
      EXPECT_FLOAT_EQ(vv.z, 0.17f);
    });
    EXPECT_EQ(n, 3 * 20);
  }
}

TEST(GhostPass, WithoutViscousFieldTheParticleValuesAreTheSame) {
  GhostCase a, b;
  b.viscous_field = false;
  const Result ra = run(a), rb = run(b);
  ASSERT_EQ(ra.vel_rho.size(), rb.vel_rho.size());
  for (std::size_t i = 0; i < ra.vel_rho.size(); ++i) {
    EXPECT_EQ(ra.vel_rho[i].x, rb.vel_rho[i].x);
    EXPECT_EQ(ra.vel_rho[i].z, rb.vel_rho[i].z);
    EXPECT_EQ(ra.vel_rho[i].w, rb.vel_rho[i].w);
  }
  for (const Real4& v : rb.visc) EXPECT_EQ(v.x, -9);  // untouched
}

}  // namespace
}  // namespace breach

namespace breach {
namespace {

// A wall-parallel velocity u(s) = a s + c s^2 (s the distance from the wall into the fluid,
// the wall at rest), the near-wall part of a film flowing under gravity. The mirror gives the
// ghost at s_b < 0 the value -u(-s_b) = a s_b - c s_b^2, off by 2 c s_b^2 from the profile's
// continuation u(s_b); the quadratic rule continues the profile. Compared layer by layer
// (worst ghost with a complete support along the wall), on a bed and on a side wall, in 2D
// and 3D. Measured (dp = 20 mm, a = 3 1/s, c = -20 1/(m s); errors in m/s; 2D, 3D):
//   ghost depth       0.5 dp          1.5 dp          2.5 dp
//   mirror            0.018, 0.017    0.040, 0.039    0.106, 0.107
//   quadratic         0.014, 0.017    0.011, 0.005    0.018, 0.020
// In the first layer both are limited by the node's one-sided support (the mirror by the
// Shepard value's lean into the fluid, the quadratic rule by the corrected gradient's O(c h)
// error for a quadratic field); deeper, where the nodes see a full support, the quadratic
// rule removes most of the mirror's curvature error.
TEST(GhostPass, QuadraticNoSlipContinuesACurvedShearProfile) {
  constexpr double a = 3.0, c = -20.0;  // 1/s, 1/(m s): u'' = 2c
  for (int dim : {2, 3})
    for (char wall : {'z', 'x'}) {
      GhostCase s;
      s.dim = dim;
      s.wall = wall;
      s.velocity = [wall](double x, double, double z) {
        const double n = wall == 'z' ? z : x;
        const real u = real(a * n + c * n * n);
        return wall == 'z' ? Vec3{u, 0, 0} : Vec3{0, 0, u};
      };
      double worst[2][3] = {};  // [mirror, quadratic][layer]
      for (int quadratic : {0, 1}) {
        s.quadratic = quadratic == 1;
        const Result r = run(s);
        for_each_interior_wall(r, s, [&](const Real4& xb, const Vec3&, const Real4&, const Real4& vv) {
          const double sb = wall == 'z' ? xb.z : xb.x;
          const int layer = int(std::lround(-sb / kDp - 0.5));
          ASSERT_GE(layer, 0);
          ASSERT_LE(layer, 2);
          const double got = wall == 'z' ? vv.x : vv.z;
          worst[quadratic][layer] = std::max(worst[quadratic][layer], std::abs(got - (a * sb + c * sb * sb)));
          EXPECT_NEAR(wall == 'z' ? vv.z : vv.x, 0.0, 1e-4) << "no normal velocity from a tangential flow";
        });
      }
      for (int layer = 0; layer < 3; ++layer) {
        const double flaw = std::abs(2 * c * std::pow((layer + 0.5) * kDp, 2));
        std::printf("%dD %c wall, ghost %.1f dp deep: error mirror %.4f, quadratic %.4f m/s (mirror's curvature "
                    "term %.4f)\n",
                    dim, wall, layer + 0.5, worst[0][layer], worst[1][layer], flaw);
        // The first layer: no worse than the mirror (3D: 0.0170 against 0.0173 m/s).
        EXPECT_LT(worst[1][layer], 1.05 * worst[0][layer]) << dim << "D, " << wall << " wall, layer " << layer;
        if (layer > 0) {  // nodes with a (nearly) full support: most of the curvature term removed
          EXPECT_GT(worst[0][layer], 0.9 * flaw) << dim << "D, " << wall << " wall, layer " << layer;
          EXPECT_LT(worst[1][layer], 0.35 * flaw) << dim << "D, " << wall << " wall, layer " << layer;
        }
      }
    }
}

}  // namespace
}  // namespace breach
