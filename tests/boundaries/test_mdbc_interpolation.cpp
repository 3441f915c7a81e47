// mDBC's ghost-node interpolation (boundaries/mdbc/mdbc_pass.h) on fields it must reproduce:
//  * a linear density field rho(x, z) is extrapolated exactly to every wall particle (the
//    first-order corrected system is consistent for linear fields), in 2D (3 x 3) and 3D (4 x 4);
//  * when the fluid around a ghost node lies on one line the system is singular and the
//    particle takes the Shepard value at the ghost node (no extrapolation); so does a node
//    that sees a thin film from one side only (ill-conditioned, though its determinant passes);
//  * a ghost node that sees no fluid leaves the particle at rho0 and the wall's velocity;
//  * the velocity modes: no-slip 2 v_wall - v_g, free-slip (normal component mirrored),
//    density-only v_wall; on a moving body v_wall is the body's velocity.
// Fluid fills z > 0 on a lattice; wall particles sit at z < 0 with ghost nodes mirrored
// across the wall surface z = 0 (what boundaries/normals computes for a flat wall).
// Tolerance of the exact cases: 0.01 kg/m^3 (1e-5 relative, float sums over ~200
// neighbours); a zeroth-order (Shepard) value would miss by |grad rho| |x_b - x_g| = 0.5 to
// 5 kg/m^3 here.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "boundaries/mdbc/mdbc_pass.h"
#include "core/exec/exec_cpu.h"
#include "core/kernels/wendland_c2.h"
#include "core/neighbours/cell_list.h"
#include "tests/support/sorted_particles.h"

namespace breach {
namespace {

constexpr double kDp = 0.02, kRho0 = 1000;

double rho_linear(double x, double y, double z, double dz = -50) { return 1020 + 30 * x + 10 * y + dz * z; }

struct WallCase {
  int dim = 2;
  int fluid_rows = 15;        // fluid layers above z = 0
  double wall_z_top = 0;      // wall particles at z = -(k + 0.5) dp, k = 0..2
  int slip = int(MdbcSlip::no_slip);
  code_t wall_code = kFixedWall;
  Vec3 body_velocity{0, 0, 0};
  Vec3 fluid_velocity{0.3f, 0.05f, 0.1f};
  bool far_ghosts = false;    // ghost nodes 1 m above the fluid (they see nothing)
  double rho_dz = -50;        // d rho / dz of the fluid's linear density, kg/m^4
};

struct Result {
  std::vector<Real4> pos, vel_rho, ghost, viscous_velocity;
};

Result run(const WallCase& s) {
  const double h = (s.dim == 2 ? std::sqrt(2.0) : std::sqrt(3.0)) * kDp;
  const int nx = 30, ny = s.dim == 3 ? 12 : 1;
  DomainSpec d;
  d.dim = s.dim;
  d.min = {0, 0, -0.1};
  d.max = {nx * kDp, s.dim == 3 ? ny * kDp : 0.0, 1.5};
  std::vector<Real4> pos, vr, ghost;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const double x = (i + 0.5) * kDp, y = s.dim == 3 ? (j + 0.5) * kDp : 0.0;
      for (int k = 0; k < s.fluid_rows; ++k) {
        const double z = (k + 0.5) * kDp;
        pos.push_back(Real4{real(x), real(y), real(z), code_as_real(kFluid)});
        const Vec3 v = s.fluid_velocity;
        vr.push_back(Real4{v.x, s.dim == 3 ? v.y : real(0), v.z, real(rho_linear(x, y, z, s.rho_dz))});
        ghost.push_back(Real4{0, 0, 0, 0});
      }
      for (int k = 0; k < 3; ++k) {
        const double z = -(k + 0.5) * kDp;
        pos.push_back(Real4{real(x), real(y), real(z), code_as_real(s.wall_code)});
        vr.push_back(Real4{0, 0, 0, real(kRho0)});
        ghost.push_back(Real4{0, 0, real(s.far_ghosts ? 1.0 : -2 * z), 0});
      }
    }
  testing::SortedParticles sp(d, 2 * h, pos, vr, ghost);
  const std::size_t n = sp.n;
  Buffer<CpuExec, Real4>& bpos = sp.pos;
  Buffer<CpuExec, Real4>& bvr = sp.vel_rho;
  Buffer<CpuExec, Real4>& bghost = sp.ghost;
  Buffer<CpuExec, Real4> bvisc;
  const CellList<CpuExec>& cells = sp.cells;
  BodyKinematics bodies;
  bodies.n = 1;
  bodies.velocity[0] = s.body_velocity;
  bodies.delta[0] = Vec3{0, 0, 0};
  const real mass = real(kRho0 * std::pow(kDp, s.dim));
  MdbcPass<WendlandC2> p{cells.view(), WendlandC2::make(h, s.dim), mass, real(kRho0), s.dim, s.slip, bodies,
                         bpos.data(), bghost.data(), bvr.data()};
  bvisc.resize(n);
  p.viscous_velocity = bvisc.data();
  CpuExec::for_each(n, p);
  return Result{bpos.download(), bvr.download(), bghost.download(), bvisc.download()};
}

// Wall particles whose ghost node has a complete fluid support in x (and y).
template <class F>
int for_each_interior_wall(const Result& r, int dim, F f) {
  int k = 0;
  const double lo = 0.1, hi_x = 30 * kDp - 0.1, hi_y = 12 * kDp - 0.1;
  for (std::size_t i = 0; i < r.pos.size(); ++i) {
    const Real4 p = r.pos[i];
    if (!is_boundary(code_of(p)) || p.x < lo || p.x > hi_x) continue;
    if (dim == 3 && (p.y < lo || p.y > hi_y)) continue;
    f(p, r.vel_rho[i]);
    ++k;
  }
  return k;
}

TEST(MdbcInterpolation, LinearDensityIsExtrapolatedExactly2D) {
  WallCase s;
  const Result r = run(s);
  const int n = for_each_interior_wall(r, 2, [](const Real4& p, const Real4& v) {
    EXPECT_NEAR(v.w, rho_linear(p.x, 0, p.z), 1e-2) << "wall particle at z = " << p.z;
  });
  EXPECT_EQ(n, 3 * 20);
}

TEST(MdbcInterpolation, LinearDensityIsExtrapolatedExactly3D) {
  WallCase s;
  s.dim = 3;
  s.fluid_rows = 10;
  const Result r = run(s);
  const int n = for_each_interior_wall(r, 3, [](const Real4& p, const Real4& v) {
    EXPECT_NEAR(v.w, rho_linear(p.x, p.y, p.z), 1e-2) << "wall particle at (" << p.x << ", " << p.y << ", " << p.z << ")";
  });
  EXPECT_EQ(n, 3 * 20 * 2);
}

TEST(MdbcInterpolation, FluidOnOneLineFallsBackToShepard) {
  // One fluid row at z = dp/2: the z-gradient column of the system vanishes (det = 0), so
  // each wall particle takes the Shepard value at its ghost node, whose z differs from the
  // row's: the density of the row at the ghost node's x, not an extrapolation in z. The
  // third layer's ghost node (2 dp above the row) has a Shepard sum below 0.1: dry, rho0.
  WallCase s;
  s.fluid_rows = 1;
  const Result r = run(s);
  const int n = for_each_interior_wall(r, 2, [](const Real4& p, const Real4& v) {
    if (p.z < -2 * kDp) {
      EXPECT_EQ(v.w, real(kRho0));
      return;
    }
    const double shepard = rho_linear(p.x, 0, 0.5 * kDp);  // symmetric lattice in x: exact
    const double extrapolated = rho_linear(p.x, 0, p.z);
    EXPECT_NEAR(v.w, shepard, 1e-2) << "wall particle at z = " << p.z;
    EXPECT_GT(std::fabs(v.w - extrapolated), 0.5);
  });
  EXPECT_GT(n, 0);
}

// The Shepard density sum V W rho / sum V W of the fluid at x, by brute force in double.
double shepard_density(const Result& r, int dim, double x, double y, double z) {
  const double h = (dim == 2 ? std::sqrt(2.0) : std::sqrt(3.0)) * kDp;
  const WendlandC2 k = WendlandC2::make(real(h), dim);
  double num = 0, den = 0;
  for (std::size_t j = 0; j < r.pos.size(); ++j) {
    if (code_of(r.pos[j]) != kFluid) continue;
    const double dx = r.pos[j].x - x, dy = r.pos[j].y - y, dz = r.pos[j].z - z;
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (d >= 2 * h) continue;
    const double vw = double(k.w(real(d))) / r.vel_rho[j].w;
    num += vw * r.vel_rho[j].w;
    den += vw;
  }
  return num / den;
}

TEST(MdbcInterpolation, IllConditionedGhostNodeFallsBackToShepard) {
  // Two fluid rows (a thin film): the third wall layer's ghost node, 2.5 dp above the bed, sees
  // the film from above only. Its system passes the determinant test (det 2e-3 >= 1e-3) but
  // has a condition number near 100 (validation/scripts/corrected_condition.py), so the
  // particle may not take more than the Shepard value at its node: here the extrapolation
  // (density rising downwards) is the larger, and the Shepard value is taken. The first two
  // layers' nodes (condition 6) keep the exact linear extrapolation. An extrapolation through
  // such a node took a wall particle to 1265 kg/m^3 under the thin front of the coarse gate
  // scene (tests/stability).
  WallCase s;
  s.fluid_rows = 2;
  const Result r = run(s);
  int shepard = 0, exact = 0;
  for_each_interior_wall(r, 2, [&](const Real4& p, const Real4& v) {
    const double extrapolated = rho_linear(p.x, 0, p.z);
    if (p.z < -2 * kDp) {
      const double sh = shepard_density(r, 2, p.x, 0, -p.z);
      EXPECT_NEAR(v.w, sh, 2e-2) << "wall particle at z = " << p.z;
      EXPECT_GT(std::fabs(v.w - extrapolated), 0.5);
      ++shepard;
    } else {
      EXPECT_NEAR(v.w, extrapolated, 1e-2) << "wall particle at z = " << p.z;
      ++exact;
    }
  });
  EXPECT_EQ(shepard, 20);
  EXPECT_EQ(exact, 40);
}

TEST(MdbcInterpolation, IllConditionedGhostNodeKeepsALowerExtrapolation) {
  // The same film with the density falling downwards: the third layer's extrapolation is
  // below its Shepard value, so it is kept (it only softens the wall; the floor at rho0 bounds
  // it). At a free surface this is what keeps a wall particle above the waterline at rho0,
  // where its Shepard value, from the particles below, would push.
  WallCase s;
  s.fluid_rows = 2;
  s.rho_dz = 50;
  const Result r = run(s);
  const int n = for_each_interior_wall(r, 2, [&](const Real4& p, const Real4& v) {
    EXPECT_NEAR(v.w, rho_linear(p.x, 0, p.z, s.rho_dz), 1e-2) << "wall particle at z = " << p.z;
  });
  EXPECT_EQ(n, 60);
}

TEST(CorrectedSystem, ConditionNumber) {
  // ||a|| ||a^-1|| in the infinity norm: 1 for the identity, the ratio of the extreme entries
  // for a diagonal matrix, the textbook value for a full 2 x 2 one, "infinite" when singular.
  real id[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  EXPECT_FLOAT_EQ(condition_inf(id, 4), 1);
  real dg[4][4] = {{2, 0, 0, 0}, {0, 0.01f, 0, 0}, {0, 0, 1, 0}};
  EXPECT_FLOAT_EQ(condition_inf(dg, 3), 200);
  real full[4][4] = {{4, 1}, {2, 3}};  // ||a|| = 5, a^-1 = [3 -1; -2 4] / 10, ||a^-1|| = 0.6
  EXPECT_NEAR(condition_inf(full, 2), 3.0, 1e-5);
  real sing[4][4] = {{1, 2}, {2, 4}};
  EXPECT_GT(condition_inf(sing, 2), 1e30);
}

TEST(MdbcInterpolation, DryGhostNodeKeepsRestDensityAndWallVelocity) {
  WallCase s;
  s.far_ghosts = true;
  s.wall_code = kBodyBase;
  s.body_velocity = Vec3{0, 0, 0.17f};
  const Result r = run(s);
  for_each_interior_wall(r, 2, [](const Real4&, const Real4& v) {
    EXPECT_EQ(v.w, real(kRho0));
    EXPECT_FLOAT_EQ(v.x, 0);
    EXPECT_FLOAT_EQ(v.z, 0.17f);
  });
}

TEST(MdbcInterpolation, VelocityModes) {
  // Uniform fluid velocity v_f: the Shepard value at the ghost node is v_f exactly; the wall
  // normal is +z. A body wall moving at v_w.
  const Vec3 vf{0.3f, 0, 0.1f}, vw{0, 0, 0.17f};
  for (int slip : {int(MdbcSlip::no_slip), int(MdbcSlip::free_slip), int(MdbcSlip::density),
                   int(MdbcSlip::no_slip_viscous), int(MdbcSlip::no_slip_wall)}) {
    WallCase s;
    s.slip = slip;
    s.wall_code = kBodyBase;
    s.body_velocity = vw;
    s.fluid_velocity = vf;
    const Result r = run(s);
    // The inviscid terms' velocity (the particle's), and the viscous terms' (the viscous
    // velocity field; the split modes only).
    const Vec3 no_slip{2 * vw.x - vf.x, 0, 2 * vw.z - vf.z}, free_slip{vf.x, 0, vf.z - 2 * (vf.z - vw.z)};
    Vec3 expect = vw;
    if (slip == int(MdbcSlip::no_slip)) expect = no_slip;
    if (slip == int(MdbcSlip::free_slip) || slip == int(MdbcSlip::no_slip_viscous)) expect = free_slip;
    const bool split = mdbc_viscous_field(slip);
    const int n = for_each_interior_wall(r, 2, [&](const Real4&, const Real4& v) {
      EXPECT_NEAR(v.x, expect.x, 1e-5) << "slip mode " << slip;
      EXPECT_NEAR(v.z, expect.z, 1e-5) << "slip mode " << slip;
    });
    EXPECT_GT(n, 0);
    if (!split) continue;
    for (std::size_t i = 0; i < r.pos.size(); ++i) {
      const Real4 p = r.pos[i];
      if (!is_boundary(code_of(p)) || p.x < 0.1 || p.x > 30 * kDp - 0.1) continue;
      EXPECT_NEAR(r.viscous_velocity[i].x, no_slip.x, 1e-5) << "slip mode " << slip;
      EXPECT_NEAR(r.viscous_velocity[i].z, no_slip.z, 1e-5) << "slip mode " << slip;
    }
  }
}

}  // namespace
}  // namespace breach
