// The law of the wall of the wall-shear model (boundaries/wall_shear/wall_shear.h): Spalding's
// formula inverted for u+ at a given Re_y = U y / nu, against the formula itself evaluated in
// double precision, and its two limits (the viscous sublayer's tau_w = mu U / y, the log law
// u+ = ln(y+) / kappa + B). The discretisation: both passes once over a flat bed under fluid
// on a square lattice moving along it (periodic in x), where the bed's force on the fluid must be
// the law's stress on the bed's area: exactly, for a film one particle thick; between the law's
// stresses at the first and the last fluid row within reach, for a deep layer; zero relative to
// a wall that moves with the fluid. And on a flow: the Nusselt film on a slipping bed
// (tests/validation/test_film.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "boundaries/wall_shear/wall_shear.h"
#include "core/exec/exec_cpu.h"
#include "core/kernels/wendland_c2.h"
#include "core/neighbours/cell_list.h"
#include "tests/support/sorted_particles.h"

namespace breach {
namespace {

double spalding_yplus_exact(double up) {
  const double k = 0.41, b = 5.2, x = k * up;
  return up + std::exp(-k * b) * (std::exp(x) - 1 - x - x * x / 2 - x * x * x / 6);
}

// The inverse recovers u+ from Re_y = u+ y+(u+) over u+ = 0.001 .. 50 (Re_y 1e-6 .. 4e10).
TEST(WallShear, SpaldingInverseRecoversUplus) {
  double worst = 0;
  for (int k = 0; k <= 400; ++k) {
    const double up = 1e-3 * std::pow(5e4, k / 400.0);
    const double re = up * spalding_yplus_exact(up);
    const double got = spalding_uplus(real(re));
    worst = std::max(worst, std::abs(got / up - 1));
  }
  std::printf("Spalding inverse: worst relative error in u+ %.2e\n", worst);
  EXPECT_LT(worst, 2e-5);
}

// Deep in the sublayer the wall stress is the laminar one, nu U / y (y+ = u+ to 1e-5 at u+ = 0.1).
TEST(WallShear, SublayerIsLaminarStress) {
  const real U = real(0.002), y = real(5e-4), nu = real(1e-3);  // the Nusselt film's first layer: Re_y = 1e-3
  const double laminar = double(nu) * double(U) / double(y);
  EXPECT_NEAR(wall_shear_utau2(U, y, nu) / laminar, 1.0, 1e-4);
}

// In the log layer (y+ = 1e3 to 1e5) Spalding's formula is the log law: u+ = ln(y+)/kappa + B
// to 0.1 %; at 1 m scale (U = 3 m/s, y = 1 cm, water) u_tau = 0.132 m/s, y+ = 1320, u+ = 22.7.
TEST(WallShear, LogLayerIsLogLaw) {
  for (double yplus : {1e3, 1e4, 1e5}) {
    const double up = std::log(yplus) / 0.41 + 5.2;
    const double re = up * yplus;
    EXPECT_NEAR(spalding_uplus(real(re)) / up, 1.0, 1e-3) << "y+ = " << yplus;
  }
  const real ut2 = wall_shear_utau2(real(3), real(0.01), real(1e-6));
  const double ut = std::sqrt(double(ut2));
  EXPECT_NEAR(3.0 / ut, std::log(0.01 * ut / 1e-6) / 0.41 + 5.2, 0.05);
  EXPECT_NEAR(ut, 0.132, 0.001);
}

TEST(WallShear, NoVelocityNoStress) {
  EXPECT_EQ(wall_shear_utau2(real(0), real(0.01), real(1e-6)), real(0));
}

// Only the first layer of wall particles stands for the surface (depth |g| / 2 below dp).
TEST(WallShear, PatchesAreTheFirstLayer) {
  const real dp = real(0.01);
  EXPECT_TRUE(is_shear_patch(Real4{0, 0, dp, 0}, dp));            // depth dp / 2
  EXPECT_FALSE(is_shear_patch(Real4{0, 0, real(3) * dp, 0}, dp));  // depth 1.5 dp: second layer
  EXPECT_FALSE(is_shear_patch(Real4{0, 0, 0, 0}, dp));             // no wetted surface
}

constexpr double kDp = 0.01, kL = 0.4, kW = 0.1, kNu = 1e-6, kRho = 1000;

// The bed's force on the fluid per unit of bed area (Pa; x and z) from one evaluation of both
// passes: three wall layers at z = -(k + 1/2) dp (ghost offsets across the surface z = 0, as
// boundaries/normals computes them for a flat wall) under `rows` rows of fluid at z = (j + 1/2) dp
// moving at u in x, periodic in x (and y in 3D: a bed kL x kW); h = sqrt(dim) dp, the scenes'
// default. The wall has code `wall` and, a body, moves at wall_velocity.
Vec3 bed_force(int dim, int rows, Vec3 u, code_t wall, Vec3 wall_velocity, int column_every = 1) {
  const double h = std::sqrt(double(dim)) * kDp;
  DomainSpec d;
  d.dim = dim;
  d.min = {0, 0, -0.1};
  d.max = {kL, dim == 3 ? kW : 0.0, 0.2};
  d.periodic = {true, dim == 3, false};
  std::vector<Real4> pos, vr, ghost;
  const int nx = int(std::lround(kL / kDp)), ny = dim == 3 ? int(std::lround(kW / kDp)) : 1;
  for (int i = 0; i < nx; ++i)
    for (int jy = 0; jy < ny; ++jy) {
      const real y = dim == 3 ? real((jy + 0.5) * kDp) : real(0);
      for (int k = 0; k < 3; ++k) {
        const double z = -(k + 0.5) * kDp;
        pos.push_back(Real4{real((i + 0.5) * kDp), y, real(z), code_as_real(wall)});
        vr.push_back(Real4{wall_velocity.x, 0, wall_velocity.z, real(kRho)});
        ghost.push_back(Real4{0, 0, real(-2 * z), 0});
      }
      for (int j = 0; j < rows && i % column_every == 0; ++j) {
        pos.push_back(Real4{real((i + 0.5) * kDp), y, real((j + 0.5) * kDp), code_as_real(kFluid)});
        vr.push_back(Real4{u.x, u.y, u.z, real(kRho)});
        ghost.push_back(Real4{0, 0, 0, 0});
      }
    }
  testing::SortedParticles sp(d, 2 * h, pos, vr, ghost);
  const std::size_t n = sp.n;
  Buffer<CpuExec, Real4>& bpos = sp.pos;
  Buffer<CpuExec, Real4> ace;
  const GridView cells = sp.cells.view();
  ace.upload(std::vector<Real4>(n, Real4{0, 0, 0, 0}));
  Buffer<CpuExec, real> share(n);
  const WendlandC2 k = WendlandC2::make(h, dim);
  const real mass = real(kRho * std::pow(kDp, dim));
  CpuExec::for_each(n, WallShearNodePass<WendlandC2>{cells, k, mass, real(kDp), bpos.data(), sp.vel_rho.data(),
                                                     sp.ghost.data(), share.data()});
  BodyKinematics bodies;
  bodies.n = 1;
  bodies.velocity[0] = wall_velocity;
  bodies.delta[0] = Vec3{0, 0, 0};
  CpuExec::for_each(n, WallShearPass<WendlandC2>{cells, NeighbourListView{}, k, real(kDp),
                                                 real(std::pow(kDp, dim - 1)), real(kNu),
                                                 bodies, bpos.data(), sp.vel_rho.data(), sp.ghost.data(), share.data(),
                                                 wall_shear_full_share(k, kDp, dim), ace.data()});
  const std::vector<Real4> a = ace.download(), p = bpos.download();
  double fx = 0, fz = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_fluid(code_of(p[i]))) {
      EXPECT_EQ(a[i].x, 0) << "a wall particle got a force";
      continue;
    }
    fx += double(mass) * a[i].x;
    fz += double(mass) * a[i].z;
  }
  const double area = dim == 3 ? kL * kW : kL;
  return Vec3{real(fx / area), 0, real(fz / area)};
}

// A film one particle thick: every patch's force goes to the one row, whole, so the bed's force
// is the law's stress at y = dp / 2 on the bed's area, to float rounding; in 2D and 3D, and with
// the fluid also approaching the bed (only the velocity along it counts).
TEST(WallShear, ThinFilmCarriesThePatchesWholeStress) {
  const real u = real(1.0);
  const double expected = -kRho * double(wall_shear_utau2(u, real(0.5 * kDp), real(kNu)));
  for (int dim : {2, 3})
    for (const Vec3 v : {Vec3{u, 0, 0}, Vec3{u, 0, real(-0.3)}}) {
      const Vec3 f = bed_force(dim, 1, v, kFixedWall, Vec3{0, 0, 0});
      std::printf("thin film, %dD, v_z = %g: bed stress %.6f Pa, the law's %.6f Pa\n", dim, double(v.z), double(f.x),
                  expected);
      EXPECT_NEAR(f.x / expected, 1.0, 1e-4) << dim << "D";
      EXPECT_NEAR(f.z, 0.0, 1e-6 * std::fabs(expected)) << dim << "D";
    }
}

// Fluid that covers the bed in part (one row, a column every 2 or 3 dp) takes the wetted
// fraction of the stress: the patch sums S_k add up to one full share per fluid particle, so
// the bed's stress is exactly the wetted columns' fraction of the film's (20 and 14 of 40), not
// the whole of it at each column.
TEST(WallShear, PartlyWettedBedTakesItsWettedFraction) {
  const real u = real(1.0);
  const double film = -kRho * double(wall_shear_utau2(u, real(0.5 * kDp), real(kNu)));
  for (int dim : {2, 3})
    for (int every : {2, 3}) {
      const Vec3 f = bed_force(dim, 1, Vec3{u, 0, 0}, kFixedWall, Vec3{0, 0, 0}, every);
      std::printf("a column every %d dp, %dD: bed stress %.6f of the film's\n", every, dim, double(f.x) / film);
      const int nx = int(std::lround(kL / kDp)), wet = (nx + every - 1) / every;  // columns i % every == 0
      EXPECT_NEAR(f.x / film, double(wet) / nx, 1e-4) << dim << "D, every " << every;
    }
}

// A deep layer: the fluid rows within a kernel support of the first wall layer (y = dp/2 and
// 3 dp/2 in 2D, also 5 dp/2 in 3D) share it, each at its own y, so the stress lies between the
// law's at the first row and at the last (u_tau^2 falls by 21 % from dp/2 to 3 dp/2 at U = 1 m/s;
// an error of 2 in the share would leave the interval).
TEST(WallShear, DeepLayerForceLiesBetweenTheLawsStressesOfItsRows) {
  const real u = real(1.0);
  for (int dim : {2, 3}) {
    const Vec3 f = bed_force(dim, 10, Vec3{u, 0, 0}, kFixedWall, Vec3{0, 0, 0});
    const double hi = kRho * double(wall_shear_utau2(u, real(0.5 * kDp), real(kNu)));
    const double lo = kRho * double(wall_shear_utau2(u, real((dim == 3 ? 2.5 : 1.5) * kDp), real(kNu)));
    std::printf("deep layer, %dD: bed stress %.6f Pa, the law's between %.6f and %.6f Pa\n", dim, double(f.x), -hi,
                -lo);
    EXPECT_LT(-f.x, hi) << dim << "D";
    EXPECT_GT(-f.x, lo) << dim << "D";
    EXPECT_LT(lo / hi, 0.85);
  }
}

// Relative to the wall: a bed (a body) moving with the fluid takes nothing; one moving at twice its
// speed pushes it forward as the fixed bed holds it back.
TEST(WallShear, ForceFollowsTheVelocityRelativeToTheWall) {
  const Vec3 u{1, 0, 0};
  const Vec3 fixed = bed_force(2, 10, u, kFixedWall, Vec3{0, 0, 0});
  const Vec3 along = bed_force(2, 10, u, kBodyBase, u);
  const Vec3 ahead = bed_force(2, 10, u, kBodyBase, Vec3{2, 0, 0});
  EXPECT_EQ(along.x, 0);
  EXPECT_NEAR(ahead.x / -fixed.x, 1.0, 1e-5);
}

}  // namespace
}  // namespace breach
