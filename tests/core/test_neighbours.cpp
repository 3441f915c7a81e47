// Neighbour search: the cell list finds exactly the brute-force neighbour set, with and
// without periodic axes, in 2D and 3D, and the sort is a permutation.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include "core/exec/exec_cpu.h"
#include "core/neighbours/cell_list.h"

namespace breach {
namespace {

struct Case {
  int dim;
  std::array<bool, 3> periodic;
  int reach;
};

void check_against_brute_force(const Case& c) {
  DomainSpec d;
  d.dim = c.dim;
  d.min = {0, 0, 0};
  d.max = {1.0, c.dim == 3 ? 0.6 : 0.0, 0.5};
  d.periodic = c.periodic;
  const double support = 0.09;
  const int n = c.dim == 3 ? 4000 : 1500;
  std::mt19937 rng(42 + c.dim);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Real4> host(n);
  for (auto& p : host) {
    p = Real4{real(d.min[0] + u(rng) * (d.max[0] - d.min[0])),
              c.dim == 3 ? real(d.min[1] + u(rng) * (d.max[1] - d.min[1])) : real(0),
              real(d.min[2] + u(rng) * (d.max[2] - d.min[2])), code_as_real(kFluid)};
  }
  for (int i = 0; i < n; i += 5) host[i].w = code_as_real(kFixedWall);  // both sorted parts
  host[7].w = code_as_real(kOut);  // an out particle is never a neighbour
  Buffer<CpuExec, Real4> pos, tmp;
  pos.upload(host);
  CellList<CpuExec> cells(d, support, n, c.reach);
  cells.sort(pos.data(), n);
  cells.permute(pos, tmp);
  const auto sorted = pos.download();
  // A permutation of the input.
  std::vector<std::uint32_t> order(cells.order(), cells.order() + n);
  std::sort(order.begin(), order.end());
  for (int i = 0; i < n; ++i) ASSERT_EQ(order[i], std::uint32_t(i));

  const GridView g = cells.view();
  const double period[3] = {d.max[0] - d.min[0], d.max[1] - d.min[1], d.max[2] - d.min[2]};
  long pairs = 0;
  for (int i = 0; i < n; ++i) {
    if (code_of(sorted[i]) == kOut) continue;
    std::set<int> found;
    for_each_neighbour(g, sorted.data(), xyz(sorted[i]), [&](int j, Vec3 r, real r2) {
      EXPECT_NEAR(norm2(r), r2, 1e-7);
      found.insert(j);
    });
    std::set<int> expect;
    for (int j = 0; j < n; ++j) {
      if (code_of(sorted[j]) == kOut) continue;
      double dd[3] = {double(sorted[i].x) - sorted[j].x, double(sorted[i].y) - sorted[j].y,
                      double(sorted[i].z) - sorted[j].z};
      for (int a = 0; a < 3; ++a)
        if (d.periodic[a]) dd[a] -= period[a] * std::round(dd[a] / period[a]);
      const double r2 = dd[0] * dd[0] + dd[1] * dd[1] + dd[2] * dd[2];
      // Skip pairs within float rounding of the support edge.
      if (std::abs(r2 - support * support) < 1e-6) {
        if (found.count(j)) expect.insert(j);
        continue;
      }
      if (r2 <= support * support && r2 >= 1e-18) expect.insert(j);
    }
    ASSERT_EQ(found, expect) << "particle " << i;
    // The fluid part holds exactly the fluid neighbours.
    std::set<int> fluid_found;
    for_each_neighbour_in(g, NeighbourPart::fluid, sorted.data(), xyz(sorted[i]), [&](int j, Vec3, real) {
      EXPECT_TRUE(is_fluid(code_of(sorted[j])));
      fluid_found.insert(j);
    });
    for (int j : expect) {
      if (is_fluid(code_of(sorted[j]))) {
        EXPECT_TRUE(fluid_found.count(j)) << "fluid neighbour " << j << " missed";
      }
    }
    // The batched walk of CUDA kernels (cell_grid.h) makes the same calls in the same order,
    // for batches smaller than, about and larger than a neighbourhood.
    for (NeighbourPart part : {NeighbourPart::fluid, NeighbourPart::boundary}) {
      struct Call {
        int j;
        Vec3 r;
        real r2;
      };
      std::vector<Call> direct;
      for_each_neighbour_direct(g, part, sorted.data(), xyz(sorted[i]),
                                [&](int j, Vec3 r, real r2) { direct.push_back({j, r, r2}); });
      auto same_as_direct = [&](auto batched_walk, const char* what) {
        std::vector<Call> batched;
        batched_walk([&](int j, Vec3 r, real r2) { batched.push_back({j, r, r2}); });
        ASSERT_EQ(batched.size(), direct.size()) << what << ", particle " << i;
        for (std::size_t k = 0; k < direct.size(); ++k) {
          EXPECT_EQ(batched[k].j, direct[k].j) << what;
          EXPECT_EQ(batched[k].r2, direct[k].r2) << what;
          EXPECT_EQ(batched[k].r.x, direct[k].r.x) << what;
        }
      };
      std::uint32_t batch[2 * 64];
      same_as_direct([&](auto f) { for_each_neighbour_batched<3>(g, part, sorted.data(), xyz(sorted[i]), batch, 2, f); },
                     "batch of 3");
      same_as_direct([&](auto f) { for_each_neighbour_batched<16>(g, part, sorted.data(), xyz(sorted[i]), batch, 1, f); },
                     "batch of 16");
      same_as_direct([&](auto f) { for_each_neighbour_batched<64>(g, part, sorted.data(), xyz(sorted[i]), batch, 2, f); },
                     "batch of 64");
      // A walk split over lanes (Lanes, hd.h; the CUDA force pass of small scenes): every
      // lane's calls are a subsequence of the direct walk's, and together they are all of
      // them, each once.
      for (int count : {2, 4, 8}) {
        std::vector<int> seen(direct.size(), 0);
        for (int lane = 0; lane < count; ++lane) {
          Lanes ln;
          ln.lane = lane;
          ln.count = count;
          std::size_t at = 0;
          for_each_neighbour_direct(
              g, part, sorted.data(), xyz(sorted[i]),
              [&](int j, Vec3 r, real r2) {
                while (at < direct.size() && direct[at].j != j) ++at;
                ASSERT_LT(at, direct.size()) << "lane " << lane << " of " << count << ": call out of order";
                EXPECT_EQ(direct[at].r2, r2);
                EXPECT_EQ(direct[at].r.z, r.z);
                ++seen[at++];
              },
              ln);
        }
        for (std::size_t k = 0; k < direct.size(); ++k)
          ASSERT_EQ(seen[k], 1) << count << " lanes, neighbour " << direct[k].j << " of particle " << i;
      }
    }
    pairs += long(found.size());
  }
  EXPECT_GT(pairs, n);  // the test exercised real neighbour sets
}

// reach 1: cells of 2h (the GPU's grid); reach 2: cells of h (the CPU's grid).
TEST(Neighbours, CellListMatchesBruteForce3D) {
  for (int reach : {1, 2}) check_against_brute_force({3, {false, false, false}, reach});
}
TEST(Neighbours, CellListMatchesBruteForce2D) {
  for (int reach : {1, 2}) check_against_brute_force({2, {false, false, false}, reach});
}
TEST(Neighbours, PeriodicX3D) {
  for (int reach : {1, 2}) check_against_brute_force({3, {true, false, false}, reach});
}
TEST(Neighbours, PeriodicXZ2D) {
  for (int reach : {1, 2}) check_against_brute_force({2, {true, false, true}, reach});
}
TEST(Neighbours, PeriodicAll3D) {
  for (int reach : {1, 2}) check_against_brute_force({3, {true, true, true}, reach});
}

// OnBoundary (cell_list.h): after the sort, a wall pass launched over the scene's boundary
// particles visits each wall and body particle in the domain once, in sorted order, and no
// fluid particle or particle out of the domain (a body particle that left sorts among those).
struct VisitCounter {
  static constexpr int cuda_min_blocks_per_sm = 0;
  int* visits;
  BREACH_HD void operator()(int i, Lanes = {}) const { ++visits[i]; }
};
TEST(Neighbours, OnBoundaryVisitsEachBoundaryParticleOnce) {
  DomainSpec d;
  d.dim = 3;
  d.min = {0, 0, 0};
  d.max = {1.0, 0.6, 0.5};
  const int n = 3000;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Real4> host(n);
  std::size_t n_boundary = 0;
  for (int i = 0; i < n; ++i) {
    const code_t c = i % 3 == 0 ? kFixedWall : i % 7 == 0 ? code_t(kBodyBase + 1) : kFluid;
    if (is_boundary(c)) ++n_boundary;
    host[i] = Real4{real(u(rng)), real(0.6 * u(rng)), real(0.5 * u(rng)), code_as_real(c)};
  }
  // Out of the domain: two fluid particles and three body particles the scene counted.
  for (int i : {1, 2, 7, 14, 28}) host[i].w = code_as_real(kOut);
  Buffer<CpuExec, Real4> pos, tmp;
  pos.upload(host);
  CellList<CpuExec> cells(d, 0.09, n);
  cells.sort(pos.data(), n);
  cells.permute(pos, tmp);
  const auto sorted = pos.download();
  const GridView g = cells.view();
  std::vector<int> visits(n, 0);
  CpuExec::for_each_lanes(std::int64_t(n_boundary), 1,
                          passes::OnBoundary<VisitCounter>{VisitCounter{visits.data()}, g.cell_start + g.n_cells, g.n_cells});
  std::size_t seen = 0;
  for (int i = 0; i < n; ++i) {
    const code_t c = code_of(sorted[i]);
    EXPECT_EQ(visits[i], is_boundary(c) ? 1 : 0) << "sorted particle " << i << ", code " << c;
    seen += visits[i];
  }
  EXPECT_EQ(seen, n_boundary - 3);  // the three body particles out of the domain are not walls now
}

}  // namespace
}  // namespace breach
