// Wall normals, closest points and ghost nodes (boundaries/normals/normals.h). The checks
// are geometric: where a ghost node lands, which way a normal points for a particle at a
// known place, and that no ghost of any case lies in wall material.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "boundaries/normals/normals.h"
#include "core/scene/geometry.h"
#include "core/scene/scene_reader.h"
#include "tests/support/scene_builders.h"
#include "tests/support/temp_dir.h"

namespace breach {
namespace {

namespace fs = std::filesystem;
const double kS2 = 1.0 / std::sqrt(2.0), kS3 = 1.0 / std::sqrt(3.0);

std::string source_dir() {
  const char* e = std::getenv("BREACH_SOURCE_DIR");
  return e && *e ? std::string(e) : std::string(BREACH_SOURCE_DIR);
}

using testing::box;
using testing::wall;
Scene make_scene(int dim, double dp) { return testing::make_scene(dim, dp, -1, 3); }
Shape mesh(const std::string& file, Vec3d offset) { return testing::mesh(file, 1.0, offset); }

Vec3d plus(const Vec3d& a, const Vec3d& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
double dist(const Vec3d& a, const Vec3d& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}
double len(const Vec3d& a) { return dist(a, {0, 0, 0}); }

// Particle id at position p (within 1e-9), or -1.
long find(const ParticleSet& ps, const Vec3d& p) {
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (dist(ps.position[i], p) < 1e-9) return static_cast<long>(i);
  return -1;
}

// The wall block (index) whose wall material holds p by more than eps, or -1. Box blocks
// only, written from the particle placement rules of cases/README.md: a "solid" box is all
// wall; "outside" is the shell of thickness layers*dp outside the box, nothing beyond an
// open face; "inside" the same thickness inside the closed faces.
int wall_holding(const Scene& s, const Vec3d& p, double eps = 1e-9) {
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    const WallBlock& w = s.walls[k];
    EXPECT_EQ(w.shape.kind, ShapeKind::box) << "wall_holding knows boxes only";
    const double t = w.layers * s.run.dp;
    bool inside = true, within = true, beyond_open = false;
    double depth = 1e30;  // distance inside to the nearest closed face
    for (int a = 0; a < 3; ++a) {
      if (s.domain.dim == 2 && a == 1) continue;
      const double lo = w.shape.min[a], hi = w.shape.max[a];
      inside = inside && p[a] > lo + eps && p[a] < hi - eps;
      within = within && p[a] > lo - t + eps && p[a] < hi + t - eps;
      for (const std::string& f : w.open_faces) {
        if (f[1] - 'x' != a) continue;
        if (f[0] == '+' && p[a] > hi - eps) beyond_open = true;
        if (f[0] == '-' && p[a] < lo + eps) beyond_open = true;
      }
      const bool open_lo = std::find(w.open_faces.begin(), w.open_faces.end(), std::string("-") + char('x' + a)) !=
                           w.open_faces.end();
      const bool open_hi = std::find(w.open_faces.begin(), w.open_faces.end(), std::string("+") + char('x' + a)) !=
                           w.open_faces.end();
      if (!open_lo) depth = std::min(depth, p[a] - lo);
      if (!open_hi) depth = std::min(depth, hi - p[a]);
    }
    if (w.side == "solid" && inside) return static_cast<int>(k);
    if (w.side == "outside" && !inside && within && !beyond_open) {
      // Not inside the box: the point is outside it by more than eps on some axis (or on
      // its surface, which is not wall material).
      bool out = false;
      for (int a = 0; a < 3; ++a) {
        if (s.domain.dim == 2 && a == 1) continue;
        out = out || p[a] < w.shape.min[a] - eps || p[a] > w.shape.max[a] + eps;
      }
      if (out) return static_cast<int>(k);
    }
    if (w.side == "inside" && inside && depth < t - eps) return static_cast<int>(k);
  }
  return -1;
}

void expect_vec(const Vec3d& got, const Vec3d& want, double tol, const std::string& what) {
  EXPECT_LT(dist(got, want), tol) << what << ": got (" << got[0] << ", " << got[1] << ", " << got[2]
                                  << "), want (" << want[0] << ", " << want[1] << ", " << want[2] << ")";
}

// The basic invariants of every boundary entry.
void expect_consistent(const ParticleSet& ps, const WallNormals& wn) {
  ASSERT_EQ(wn.normal.size(), ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!is_boundary(ps.code[i])) {
      EXPECT_EQ(len(wn.normal[i]), 0.0);
      continue;
    }
    EXPECT_NEAR(len(wn.normal[i]), 1.0, 1e-12) << "particle " << i;
    EXPECT_GE(wn.distance[i], 0.0);
    const Vec3d g{2 * (wn.closest[i][0] - ps.position[i][0]), 2 * (wn.closest[i][1] - ps.position[i][1]),
                  2 * (wn.closest[i][2] - ps.position[i][2])};
    EXPECT_LT(dist(g, wn.ghost_offset[i]), 1e-12) << "particle " << i;
  }
}

// A 3D tank [0,1] x [0,0.8] x [0,0.6], 2 layers, open top, dp 0.1 (cell semantics).
Scene tank3d() {
  Scene s = make_scene(3, 0.1);
  s.fluids.push_back({box({0, 0, 0}, {0.5, 0.8, 0.4})});
  s.walls.push_back(wall(box({0, 0, 0}, {1, 0.8, 0.6}), 2, "outside", {"+z"}));
  return s;
}

TEST(WallNormals, TankBedFirstAndSecondLayer) {
  const Scene s = tank3d();
  const ParticleSet ps = build_particles(s);
  NormalsReport r;
  const WallNormals wn = compute_wall_normals(s, ps, r);
  expect_consistent(ps, wn);
  EXPECT_EQ(r.boundary, ps.n_wall);
  EXPECT_EQ(r.fluid_side, 0u);
  EXPECT_EQ(r.no_surface, 0u);
  const double dp = 0.1;
  int checked = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vec3d& x = ps.position[i];
    if (ps.code[i] != kFixedWall || x[2] > 0) continue;
    if (x[0] < dp || x[0] > 1 - dp || x[1] < dp || x[1] > 0.8 - dp) continue;  // far from side walls
    const bool first = std::abs(x[2] + dp / 2) < 1e-9;
    ASSERT_TRUE(first || std::abs(x[2] + 1.5 * dp) < 1e-9) << x[2];
    expect_vec(wn.normal[i], {0, 0, 1}, 1e-12, "bed normal");
    EXPECT_NEAR(wn.distance[i], first ? dp / 2 : 1.5 * dp, 1e-12);
    const Vec3d ghost = plus(x, wn.ghost_offset[i]);
    // The ghost node mirrors the particle across the bed: dp/2 (first layer) or 3dp/2 above.
    expect_vec(ghost, {x[0], x[1], first ? dp / 2 : 1.5 * dp}, 1e-12, "bed ghost");
    EXPECT_EQ(wall_holding(s, ghost), -1);
    ++checked;
  }
  EXPECT_EQ(checked, 2 * 8 * 6);
}

TEST(WallNormals, TankEdgesAndCornersPointDiagonallyIntoTheFluid) {
  const Scene s = tank3d();
  const ParticleSet ps = build_particles(s);
  const WallNormals wn = compute_wall_normals(s, ps);
  const double h = 0.05;  // dp/2
  struct Case {
    Vec3d x, n, ghost;
  };
  const std::vector<Case> cases = {
      // bed / side-wall edges (first layer, mid-length)
      {{-h, 0.45, -h}, {kS2, 0, kS2}, {h, 0.45, h}},
      {{1 + h, 0.45, -h}, {-kS2, 0, kS2}, {1 - h, 0.45, h}},
      {{0.55, -h, -h}, {0, kS2, kS2}, {0.55, h, h}},
      {{0.55, 0.8 + h, -h}, {0, -kS2, kS2}, {0.55, 0.8 - h, h}},
      // vertical edge between two side walls
      {{-h, -h, 0.35}, {kS2, kS2, 0}, {h, h, 0.35}},
      // the four 3-face corners
      {{-h, -h, -h}, {kS3, kS3, kS3}, {h, h, h}},
      {{1 + h, -h, -h}, {-kS3, kS3, kS3}, {1 - h, h, h}},
      {{-h, 0.8 + h, -h}, {kS3, -kS3, kS3}, {h, 0.8 - h, h}},
      {{1 + h, 0.8 + h, -h}, {-kS3, -kS3, kS3}, {1 - h, 0.8 - h, h}},
      // second layer at the corner: mirror through the vertex, still inside the fluid
      {{-3 * h, -3 * h, -3 * h}, {kS3, kS3, kS3}, {3 * h, 3 * h, 3 * h}},
      {{-3 * h, 0.45, -h}, {3 / std::sqrt(10.0), 0, 1 / std::sqrt(10.0)}, {3 * h, 0.45, h}},
  };
  for (const Case& c : cases) {
    const long i = find(ps, c.x);
    ASSERT_GE(i, 0) << c.x[0] << " " << c.x[1] << " " << c.x[2];
    expect_vec(wn.normal[i], c.n, 1e-12, "corner normal");
    const Vec3d ghost = plus(c.x, wn.ghost_offset[i]);
    expect_vec(ghost, c.ghost, 1e-12, "corner ghost");
    EXPECT_EQ(wall_holding(s, ghost), -1);
    // The ghost lies inside the fluid region (the tank's interior).
    EXPECT_GT(ghost[0], 0);
    EXPECT_LT(ghost[0], 1);
    EXPECT_GT(ghost[1], 0);
    EXPECT_LT(ghost[1], 0.8);
    EXPECT_GT(ghost[2], 0);
  }
  // The corner particle is sqrt(3) dp/2 from the vertex.
  EXPECT_NEAR(wn.distance[find(ps, {-h, -h, -h})], std::sqrt(3.0) * h, 1e-12);
}

TEST(WallNormals, OpenTopHasNoSurface) {
  const Scene s = tank3d();
  const ParticleSet ps = build_particles(s);
  const WallNormals wn = compute_wall_normals(s, ps);
  const double h = 0.05;
  // The side walls end at the rim (z = 0.6): the top row (z = 0.55) still points
  // horizontally, with its closest point on the side wall at the same height.
  for (const double y : {0.15, 0.45, 0.75}) {
    for (const double x : {-h, -3 * h}) {
      const long i = find(ps, {x, y, 0.55});
      ASSERT_GE(i, 0);
      expect_vec(wn.normal[i], {1, 0, 0}, 1e-12, "side wall under the open top");
      expect_vec(wn.closest[i], {0, y, 0.55}, 1e-12, "closest on the side wall");
    }
  }
  // No particle has a normal pointing down (there is no lid).
  for (std::size_t i = ps.n_fluid; i < ps.size(); ++i) EXPECT_GE(wn.normal[i][2], -1e-12);
}

// 2D tank [0,1.5] x [0,0.3] (open top, 3 layers) with a solid gate [0.3,0.34] x [0,0.3]
// resting on the bed (a moving body), dp 0.01; in 3D the gate spans the tank's width.
Scene gate_scene(int dim) {
  Scene s = make_scene(dim, 0.01);
  const double w = dim == 3 ? 0.2 : 0;
  s.fluids.push_back({box({0, 0, 0}, {0.3, w, 0.25})});
  s.walls.push_back(wall(box({0, 0, 0}, {1.5, w, 0.3}), 3, "outside", {"+z"}));
  s.walls.push_back(wall(box({0.3, 0, 0}, {0.34, w, 0.3}), 1, "solid", {}, "gate"));
  s.bodies.push_back({"gate", {}});
  return s;
}

void check_gate(int dim) {
  const Scene s = gate_scene(dim);
  const ParticleSet ps = build_particles(s);
  NormalsReport r;
  const WallNormals wn = compute_wall_normals(s, ps, r);
  expect_consistent(ps, wn);
  EXPECT_EQ(r.fluid_side, 0u);
  const double y = dim == 3 ? 0.005 : 0;  // 3D: the gate row against the tank's side wall
  struct Case {
    Vec3d x, n, ghost;
    code_t code;
  };
  const code_t gate = kBodyBase;
  const std::vector<Case> cases = {
      // Gate's lower upstream edge: the underside touches the bed (no surface there), so the
      // particle mirrors across the upstream face, into the fluid next to the bed.
      {{0.305, y, 0.005}, {-1, 0, 0}, {0.295, y, 0.005}, gate},
      {{0.335, y, 0.005}, {1, 0, 0}, {0.345, y, 0.005}, gate},
      // Gate's bottom row inside: the nearest wetted face (upstream, 1.5 dp away).
      {{0.315, y, 0.005}, {-1, 0, 0}, {0.285, y, 0.005}, gate},
      // Gate's top corners (the gate top is at the tank rim): the bisector, ghost through
      // the edge.
      {{0.305, y, 0.295}, {-kS2, 0, kS2}, {0.295, y, 0.305}, gate},
      {{0.335, y, 0.295}, {kS2, 0, kS2}, {0.345, y, 0.305}, gate},
      // Bed particles beside the gate: the bed normal.
      {{0.295, y, -0.005}, {0, 0, 1}, {0.295, y, 0.005}, kFixedWall},
      {{0.345, y, -0.005}, {0, 0, 1}, {0.345, y, 0.005}, kFixedWall},
      // Bed under the gate: toward the edge of the wetted bed beside it.
      {{0.305, y, -0.005}, {-kS2, 0, kS2}, {0.295, y, 0.005}, kFixedWall},
      {{0.335, y, -0.005}, {kS2, 0, kS2}, {0.345, y, 0.005}, kFixedWall},
  };
  for (const Case& c : cases) {
    const long i = find(ps, c.x);
    ASSERT_GE(i, 0) << c.x[0] << " " << c.x[1] << " " << c.x[2];
    EXPECT_EQ(ps.code[i], c.code);
    expect_vec(wn.normal[i], c.n, 1e-9, "gate normal");
    const Vec3d ghost = plus(c.x, wn.ghost_offset[i]);
    expect_vec(ghost, c.ghost, 1e-9, "gate ghost");
    EXPECT_EQ(wall_holding(s, ghost), -1);
  }
  EXPECT_NEAR(wn.distance[find(ps, {0.305, y, 0.295})], 0.005, 1e-9);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!is_boundary(ps.code[i])) continue;
    const Vec3d ghost = plus(ps.position[i], wn.ghost_offset[i]);
    EXPECT_EQ(wall_holding(s, ghost), -1) << "particle " << i << " at " << ps.position[i][0] << " "
                                          << ps.position[i][1] << " " << ps.position[i][2];
    if (dim == 2) {
      EXPECT_EQ(wn.normal[i][1], 0.0);
      EXPECT_EQ(wn.ghost_offset[i][1], 0.0);
    }
  }
}

TEST(WallNormals, GateLowerEdge2D) { check_gate(2); }

// A rising gate (velocity along the underside's normal): the underside and the bed under
// it are wetted from the start, since the gap opens as the gate rises; so are (3D) the
// side-wall strips it slides along, which its lower edge uncovers, but not the gate's own
// sides, which the side walls keep covered.
TEST(WallNormals, RisingGateUndersideIsWetted) {
  for (int dim : {2, 3}) {
    Scene s = gate_scene(dim);
    MotionSegment up;
    up.velocity = {0, 0, 0.17};
    s.bodies[0].motion.push_back(up);
    const ParticleSet ps = build_particles(s);
    const WallNormals wn = compute_wall_normals(s, ps);
    const double y = dim == 3 ? 0.105 : 0;
    const long bottom = find(ps, {0.315, y, 0.005}), bed = find(ps, {0.315, y, -0.005});
    ASSERT_GE(bottom, 0);
    ASSERT_GE(bed, 0);
    expect_vec(wn.normal[bottom], {0, 0, -1}, 1e-9, "gate underside");
    expect_vec(plus(ps.position[bottom], wn.ghost_offset[bottom]), {0.315, y, -0.005}, 1e-9, "underside ghost");
    expect_vec(wn.normal[bed], {0, 0, 1}, 1e-9, "bed under the gate");
    // The gate's lower edge: equidistant from the upstream face and the underside.
    expect_vec(wn.normal[find(ps, {0.305, y, 0.005})], {-kS2, 0, -kS2}, 1e-9, "gate lower edge");
    if (dim == 3) {
      // A gate particle against the side wall: the gate slides along the side wall, which keeps
      // the gate's side covered (no surface there), so the particle faces the fluid through
      // the upstream face. The side wall behind it is uncovered as the gate rises: wetted.
      const long side = find(ps, {0.315, 0.005, 0.155}), tank = find(ps, {0.315, -0.005, 0.155});
      ASSERT_GE(side, 0);
      ASSERT_GE(tank, 0);
      expect_vec(wn.normal[side], {-1, 0, 0}, 1e-9, "gate particle against the side wall");
      expect_vec(wn.normal[tank], {0, 1, 0}, 1e-9, "side wall behind the gate");
      for (std::size_t i = 0; i < ps.size(); ++i)  // no gate normal points into a side wall
        if (is_body(ps.code[i])) {
          EXPECT_NEAR(wn.normal[i][1], 0.0, 1e-12) << "gate particle " << i << " at " << ps.position[i][0] << ", "
                                          << ps.position[i][1] << ", " << ps.position[i][2];
        }
    }
  }
}
TEST(WallNormals, GateLowerEdge3D) { check_gate(3); }

TEST(WallNormals, TwoDimensionalResultsLieInTheXZPlane) {
  Scene s = make_scene(2, 0.02);
  s.fluids.push_back({box({0, 0, 0}, {0.4, 0, 0.3})});
  s.walls.push_back(wall(box({0, 0, 0}, {1.0, 0, 0.6}), 3, "outside", {"+z"}));
  s.walls.push_back(wall(box({0.6, 0, 0.2}, {0.7, 0, 0.3}), 2, "inside"));  // a fixed obstacle
  const ParticleSet ps = build_particles(s);
  NormalsReport r;
  const WallNormals wn = compute_wall_normals(s, ps, r);
  expect_consistent(ps, wn);
  EXPECT_EQ(r.fluid_side, 0u);
  for (std::size_t i = ps.n_fluid; i < ps.size(); ++i) {
    EXPECT_EQ(wn.normal[i][1], 0.0);
    EXPECT_EQ(wn.ghost_offset[i][1], 0.0);
    EXPECT_EQ(wn.closest[i][1], 0.0);
    EXPECT_EQ(wall_holding(s, plus(ps.position[i], wn.ghost_offset[i])), -1);
  }
  expect_vec(wn.normal[find(ps, {-0.01, 0, -0.01})], {kS2, 0, kS2}, 1e-12, "2D corner");
  expect_vec(wn.normal[find(ps, {0.31, 0, -0.01})], {0, 0, 1}, 1e-12, "2D bed");
  // The obstacle's faces: fluid outside it.
  expect_vec(wn.normal[find(ps, {0.61, 0, 0.25})], {-1, 0, 0}, 1e-12, "obstacle left face");
  expect_vec(wn.normal[find(ps, {0.65, 0, 0.21})], {0, 0, -1}, 1e-12, "obstacle underside");
  expect_vec(wn.normal[find(ps, {0.69, 0, 0.29})], {kS2, 0, kS2}, 1e-12, "obstacle corner (bisector)");
  EXPECT_NEAR(wn.distance[find(ps, {0.69, 0, 0.29})], 0.01, 1e-12);
}

// The cube mesh of cases/geometry, and the same cube wound inward: normals follow the
// block's side, not the winding, and agree with the equivalent box.
TEST(WallNormals, MeshWallMatchesTheBoxEquivalent) {
  testing::TempDir tmp;
  std::string flipped;
  {
    std::ifstream in(source_dir() + "/cases/geometry/obstacle_box.off");
    std::string line, text;
    int faces_left = -1, vertices_left = -1;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#' || line == "OFF") {
        text += line + "\n";
        continue;
      }
      if (vertices_left < 0) {
        vertices_left = std::stoi(line);
        faces_left = std::stoi(line.substr(line.find(' ')));
        text += line + "\n";
        continue;
      }
      if (vertices_left > 0) {
        --vertices_left;
        text += line + "\n";
        continue;
      }
      if (faces_left-- > 0) {  // "4 a b c d" -> "4 d c b a"
        int n, a, b, c, d;
        std::sscanf(line.c_str(), "%d %d %d %d %d", &n, &a, &b, &c, &d);
        text += "4 " + std::to_string(d) + " " + std::to_string(c) + " " + std::to_string(b) + " " +
                std::to_string(a) + "\n";
      }
    }
    flipped = tmp.write("inward_box.off", text);
  }
  for (const int dim : {3, 2}) {
    for (const std::string side : {"solid", "inside", "outside"}) {
      for (const std::string& file : {source_dir() + "/cases/geometry/obstacle_box.off", flipped}) {
        Scene sm = make_scene(dim, 0.02);
        sm.domain.min = {0, 0, 0};
        // 2D: the section y = 0 through the middle of the cube.
        sm.walls.push_back(wall(mesh(file, {0.2, dim == 2 ? -0.05 : 0.2, 0.2}), 2, side));
        Scene sb = sm;
        sb.walls[0] = wall(box({0.2, 0.2, 0.2}, {0.3, 0.3, 0.3}), 2, side);
        const ParticleSet pm = build_particles(sm), pb = build_particles(sb);
        NormalsReport rm;
        const WallNormals wm = compute_wall_normals(sm, pm, rm), wb = compute_wall_normals(sb, pb);
        expect_consistent(pm, wm);
        EXPECT_EQ(rm.fluid_side, 0u);
        int matched = 0;
        for (std::size_t i = 0; i < pm.size(); ++i) {
          const long j = find(pb, pm.position[i]);
          if (j < 0) continue;  // outside shells: the mesh drops the far corner nodes
          ++matched;
          const std::string what = "dim " + std::to_string(dim) + " " + side + " " + fs::path(file).filename().string();
          expect_vec(wm.normal[i], wb.normal[j], 1e-9, what + " normal");
          expect_vec(wm.ghost_offset[i], wb.ghost_offset[j], 1e-9, what + " ghost");
          EXPECT_NEAR(wm.distance[i], wb.distance[j], 1e-9);
        }
        EXPECT_GE(matched, dim == 3 ? (side == "outside" ? 300 : 98) : (side == "outside" ? 40 : 16))
            << dim << " " << side;
      }
    }
  }
}

// A UV sphere of radius r (nu x nv quads, outward), written as OFF.
std::string write_sphere(const testing::TempDir& tmp, double r, int nu, int nv) {
  std::string v, f;
  int nvert = 0, nface = 0;
  const auto vertex = [&](double x, double y, double z) {
    v += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
    return nvert++;
  };
  const int top = vertex(0, 0, r);
  std::vector<std::vector<int>> ring(nv);
  for (int j = 1; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double th = M_PI * j / nv, ph = 2 * M_PI * i / nu;
      ring[j].push_back(vertex(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th)));
    }
  const int bottom = vertex(0, 0, -r);
  const auto tri = [&](int a, int b, int c) {
    f += "3 " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + "\n";
    ++nface;
  };
  for (int i = 0; i < nu; ++i) {
    const int i1 = (i + 1) % nu;
    tri(top, ring[1][i], ring[1][i1]);
    for (int j = 1; j + 1 < nv; ++j) {
      tri(ring[j][i], ring[j + 1][i], ring[j + 1][i1]);
      tri(ring[j][i], ring[j + 1][i1], ring[j][i1]);
    }
    tri(bottom, ring[nv - 1][i1], ring[nv - 1][i]);
  }
  return tmp.write("sphere.off", "OFF\n" + std::to_string(nvert) + " " + std::to_string(nface) + " 0\n" + v + f);
}

// A curved mesh: a spherical tank (fluid inside) and a ball (fluid outside), 3D and 2D (the
// section is a circle). Normals point to / away from the centre, ghosts land on the fluid
// side, distances are |x| - r up to the facets' sagitta.
TEST(WallNormals, CurvedMeshNormalsFollowTheSphere) {
  testing::TempDir tmp;
  const double r = 0.3, dp = 0.02;
  const int nu = 64, nv = 32;
  const std::string file = write_sphere(tmp, r, nu, nv);
  const double sagitta = r * (1 - std::cos(M_PI / nv)) + 1e-9;  // facet-to-sphere gap bound
  for (const int dim : {3, 2}) {
    for (const std::string side : {"outside", "solid"}) {
      Scene s = make_scene(dim, dp);
      s.domain.min = {-0.5, -0.5, -0.5};
      s.walls.push_back(wall(mesh(file, {0, 0, 0}), 2, side));
      const ParticleSet ps = build_particles(s);
      NormalsReport rep;
      const WallNormals wn = compute_wall_normals(s, ps, rep);
      expect_consistent(ps, wn);
      EXPECT_EQ(rep.fluid_side, 0u);
      ASSERT_GT(ps.n_wall, 100u);
      const double in = side == "outside" ? 1.0 : -1.0;  // fluid toward (+) or away from (-) the centre
      for (std::size_t i = 0; i < ps.size(); ++i) {
        const Vec3d& x = ps.position[i];
        const double rx = len(x);
        if (rx < 1e-9) continue;
        const double cosine = -in * (wn.normal[i][0] * x[0] + wn.normal[i][1] * x[1] + wn.normal[i][2] * x[2]) / rx;
        EXPECT_GT(cosine, std::cos(2 * M_PI / nu)) << dim << " " << side << " particle " << i;
        EXPECT_NEAR(wn.distance[i], std::abs(rx - r), sagitta + 1e-9) << dim << " " << side;
        const double rg = len(plus(x, wn.ghost_offset[i]));
        EXPECT_LT(in * (rg - r), sagitta) << "ghost on the wall side: " << dim << " " << side << " particle " << i;
        if (dim == 2) {
          EXPECT_EQ(wn.normal[i][1], 0.0);
        }
      }
    }
  }
}

TEST(WallNormals, NodeSemanticsFirstLayerOnTheSurface) {
  Scene s = make_scene(3, 0.1);
  s.walls.push_back(wall(box({0, 0, 0}, {1, 0.8, 0.6}), 2, "outside", {"+z"}));
  const ParticleSet ps = build_particles_on_nodes(s);
  NormalsReport r;
  const WallNormals wn = compute_wall_normals(s, ps, r);
  expect_consistent(ps, wn);
  const double dp = 0.1, tol = 1e-6 * dp;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vec3d& x = ps.position[i];
    if (x[0] < dp / 2 || x[0] > 1 - dp / 2 || x[1] < dp / 2 || x[1] > 0.8 - dp / 2 || x[2] > 0) continue;
    expect_vec(wn.normal[i], {0, 0, 1}, 1e-12, "bed normal (nodes)");
    if (x[2] > -dp / 2) {  // first layer, on the bed
      EXPECT_LT(wn.distance[i], tol);
      EXPECT_LT(len(wn.ghost_offset[i]), 2 * tol);
    } else {
      EXPECT_NEAR(wn.distance[i], dp, 1e-12);
      expect_vec(plus(x, wn.ghost_offset[i]), {x[0], x[1], dp}, 1e-12, "second layer ghost");
    }
  }
  // On an edge and at a corner: the mean of the incident faces' normals.
  expect_vec(wn.normal[find(ps, {0, 0.4, 0})], {kS2, 0, kS2}, 1e-12, "edge node");
  expect_vec(wn.normal[find(ps, {0, 0, 0})], {kS3, kS3, kS3}, 1e-12, "corner node");
  // The side walls' top row lies on the open face's plane: only the side face is there.
  expect_vec(wn.normal[find(ps, {0, 0.4, 0.6})], {1, 0, 0}, 1e-12, "rim node");
  expect_vec(wn.normal[find(ps, {0, 0, 0.6})], {kS2, kS2, 0}, 1e-12, "rim corner node");
  EXPECT_GT(r.on_surface, 0u);
}

TEST(WallNormals, TranslatedBodyKeepsItsOffsets) {
  // A free plate inside a tank (no contact), moved by whole lattice steps: every offset of
  // the body is unchanged (bodies only translate, so set-up offsets stay valid).
  const auto build = [](Vec3d shift) {
    Scene s = make_scene(3, 0.05);
    s.walls.push_back(wall(box({0, 0, 0}, {1, 1, 1}), 2, "outside"));
    s.walls.push_back(wall(box(plus({0.3, 0.3, 0.3}, shift), plus({0.4, 0.6, 0.5}, shift)), 1, "solid", {}, "plate"));
    s.bodies.push_back({"plate", {}});
    return s;
  };
  const Scene a = build({0, 0, 0}), b = build({0.1, 0.05, 0.2});
  const ParticleSet pa = build_particles(a), pb = build_particles(b);
  const WallNormals wa = compute_wall_normals(a, pa), wb = compute_wall_normals(b, pb);
  int n = 0;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    if (pa.code[i] != kBodyBase) continue;
    const long j = find(pb, plus(pa.position[i], {0.1, 0.05, 0.2}));
    ASSERT_GE(j, 0);
    expect_vec(wa.ghost_offset[i], wb.ghost_offset[j], 1e-9, "translated offset");
    expect_vec(wa.normal[i], wb.normal[j], 1e-9, "translated normal");
    ++n;
  }
  EXPECT_EQ(n, 2 * 6 * 4);
}

TEST(WallNormals, BrokenMeshNamesTheFaces) {
  testing::TempDir tmp;
  const std::string v = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
  const std::string open = tmp.write("open.off", "OFF\n8 5 0\n" + v +
                                                     "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 3 7 6 2\n4 0 4 7 3\n");
  const std::string flipped = tmp.write("flipped.off", "OFF\n8 6 0\n" + v +
                                                           "4 0 3 2 1\n4 7 6 5 4\n4 0 1 5 4\n4 3 7 6 2\n4 0 4 7 3\n"
                                                           "4 1 2 6 5\n");
  Scene s = make_scene(3, 0.1);
  s.walls.push_back(wall(mesh(open, {0, 0, 0}), 1, "solid"));
  try {
    compute_wall_normals(s, ParticleSet{});
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.key(), "wall[0].file");
    EXPECT_NE(m.find("not closed: 4 border edges"), std::string::npos) << m;
    // The missing face is x = 1: its four neighbours border the hole.
    for (const char* f : {"face 0 ", "face 1 ", "face 2 ", "face 3 "}) EXPECT_NE(m.find(f), std::string::npos) << m;
    EXPECT_EQ(m.find("face 4 "), std::string::npos) << m;
  }
  s.walls[0] = wall(mesh(flipped, {0, 0, 0}), 1, "solid");
  try {
    compute_wall_normals(s, ParticleSet{});
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("consistently oriented"), std::string::npos) << m;
    // The flipped face (the top, face 1) comes first: all 4 of its edges disagree.
    EXPECT_NE(m.find("most suspect first): face 1 (4 of 4 edges"), std::string::npos) << m;
  }
}

// Every case in cases/: each ghost node lies out of all wall material, and the normal
// points to the ghost's side.
TEST(WallNormals, CasesGhostsOnTheFluidSide) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(source_dir() + "/cases"))
    if (e.path().extension() == ".toml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 5u);
  for (const std::string& f : files) {
    const Scene s = read_scene(f);
    const ParticleSet ps = build_particles(s);
    NormalsReport r;
    const WallNormals wn = compute_wall_normals(s, ps, r);
    expect_consistent(ps, wn);
    EXPECT_EQ(r.boundary, ps.n_wall + ps.n_body) << f;
    // A moving body resting on a wall (the rising gate on the bed): the contact opens, so its
    // surfaces are wetted from the start and ghosts there lie in the other block until the
    // gap opens (see normals.h, "Contacts").
    bool moving = false;
    for (const auto& b : s.bodies)
      for (const auto& m : b.motion) moving = moving || m.velocity[0] != 0 || m.velocity[1] != 0 || m.velocity[2] != 0;
    if (!moving) EXPECT_EQ(r.fluid_side, 0u) << f;
    else EXPECT_LE(r.fluid_side, 8u) << f;
    EXPECT_EQ(r.no_surface, 0u) << f;
    std::size_t bad = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!is_boundary(ps.code[i])) continue;
      const Vec3d ghost = plus(ps.position[i], wn.ghost_offset[i]);
      const double along = wn.normal[i][0] * wn.ghost_offset[i][0] + wn.normal[i][1] * wn.ghost_offset[i][1] +
                           wn.normal[i][2] * wn.ghost_offset[i][2];
      const int holder = wall_holding(s, ghost);
      const std::string own_body = is_body(ps.code[i]) ? s.bodies[ps.code[i] - kBodyBase].name : std::string();
      const bool opens = moving && holder >= 0 && s.walls[holder].body != own_body;
      if ((holder >= 0 && !opens) || along <= 0 || wn.distance[i] <= 0) {
        if (++bad <= 5)
          ADD_FAILURE() << f << ": particle " << i << " at (" << ps.position[i][0] << ", " << ps.position[i][1] << ", "
                        << ps.position[i][2] << ") ghost (" << ghost[0] << ", " << ghost[1] << ", " << ghost[2]
                        << ") in wall " << wall_holding(s, ghost);
      }
      if (s.domain.dim == 2) {
        EXPECT_EQ(wn.ghost_offset[i][1], 0.0);
      }
    }
    EXPECT_EQ(bad, 0u) << f;
    std::printf("[ info ] %s: %zu boundary particles, %.3f s (face %zu, edge %zu, bisector %zu, picked %zu)\n",
                fs::path(f).filename().string().c_str(), r.boundary, r.seconds, r.face, r.edge, r.bisector, r.picked);
  }
}

}  // namespace
}  // namespace breach
