// Geometry builder: lattice fill of fluid and wall blocks (semantics in core/scene/geometry.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/scene/geometry.h"
#include "tests/support/scene_builders.h"

namespace breach {
namespace {

namespace fs = std::filesystem;

using testing::box;
using testing::mesh;
using testing::wall;
Scene make_scene(int dim = 3, double dp = 0.1) { return testing::make_scene(dim, dp); }

std::vector<Vec3d> of_code(const ParticleSet& ps, bool fluid) {
  std::vector<Vec3d> out;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if ((ps.code[i] == kFluid) == fluid) out.push_back(ps.position[i]);
  return out;
}

// Lattice-rounded copy, sorted, so node sets can be compared exactly.
std::vector<std::array<long, 3>> keys(const std::vector<Vec3d>& pts, double dp) {
  std::vector<std::array<long, 3>> k;
  for (const Vec3d& p : pts)
    k.push_back({std::lround(p[0] / dp), std::lround(p[1] / dp), std::lround(p[2] / dp)});
  std::sort(k.begin(), k.end());
  return k;
}

bool has_node(const std::vector<Vec3d>& pts, Vec3d q, double tol = 1e-9) {
  for (const Vec3d& p : pts)
    if (std::abs(p[0] - q[0]) < tol && std::abs(p[1] - q[1]) < tol && std::abs(p[2] - q[2]) < tol)
      return true;
  return false;
}

// Unique temp folder holding the test meshes.
fs::path temp_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::path(::testing::TempDir()) /
                 ("breach_geometry_" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// Unit cube [0,1]^3, outward oriented.
const double kCubeV[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                             {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const int kCubeQuads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                              {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}};

std::string write_cube_off(const std::string& name, int n_faces = 6) {
  const fs::path p = temp_dir() / name;
  std::ofstream f(p);
  f << "OFF\n8 " << n_faces << " 0\n";
  for (const auto& v : kCubeV) f << v[0] << " " << v[1] << " " << v[2] << "\n";
  for (int i = 0; i < n_faces; ++i)
    f << "4 " << kCubeQuads[i][0] << " " << kCubeQuads[i][1] << " " << kCubeQuads[i][2] << " "
      << kCubeQuads[i][3] << "\n";
  return p.string();
}

std::vector<std::array<int, 3>> cube_triangles() {
  std::vector<std::array<int, 3>> t;
  for (const auto& q : kCubeQuads) {
    t.push_back({q[0], q[1], q[2]});
    t.push_back({q[0], q[2], q[3]});
  }
  return t;
}

std::string write_cube_stl_ascii(const std::string& name) {
  const fs::path p = temp_dir() / name;
  std::ofstream f(p);
  f << "solid cube\n";
  for (const auto& t : cube_triangles()) {
    f << " facet normal 0 0 0\n  outer loop\n";
    for (int v : t) f << "   vertex " << kCubeV[v][0] << " " << kCubeV[v][1] << " " << kCubeV[v][2] << "\n";
    f << "  endloop\n endfacet\n";
  }
  f << "endsolid cube\n";
  return p.string();
}

std::string write_cube_stl_binary(const std::string& name) {
  const fs::path p = temp_dir() / name;
  std::ofstream f(p, std::ios::binary);
  char header[80] = {};
  std::strncpy(header, "binary cube", sizeof header);
  f.write(header, 80);
  const auto tris = cube_triangles();
  const std::uint32_t n = static_cast<std::uint32_t>(tris.size());
  f.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    float data[12] = {};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) data[3 + 3 * k + a] = static_cast<float>(kCubeV[t[k]][a]);
    f.write(reinterpret_cast<const char*>(data), sizeof data);
    const std::uint16_t attr = 0;
    f.write(reinterpret_cast<const char*>(&attr), 2);
  }
  return p.string();
}

// Chebyshev distance from p to the box (0 inside or on it).
double box_distance_inf(const Vec3d& p, const Shape& b) {
  double d = 0;
  for (int a = 0; a < 3; ++a) d = std::max({d, b.min[a] - p[a], p[a] - b.max[a]});
  return d;
}

bool strictly_inside(const Vec3d& p, const Shape& b, double eps, int dim = 3) {
  for (int a = 0; a < 3; ++a) {
    if (dim == 2 && a == 1) continue;
    if (!(p[a] > b.min[a] + eps && p[a] < b.max[a] - eps)) return false;
  }
  return true;
}

// ---------------------------------------------------------------------------

TEST(Geometry, FluidBox3D) {
  Scene s = make_scene(3, 0.1);
  s.fluids.push_back({box({0, 0, 0}, {1, 0.5, 0.5})});
  const ParticleSet ps = build_particles_on_nodes(s);
  // 11 x 6 x 6 nodes.
  EXPECT_EQ(ps.size(), 396u);
  EXPECT_EQ(ps.n_fluid, 396u);
  EXPECT_EQ(ps.n_wall, 0u);
  EXPECT_EQ(ps.n_body, 0u);
  EXPECT_TRUE(has_node(ps.position, {1, 0.5, 0.5}));
  for (code_t c : ps.code) EXPECT_EQ(c, kFluid);
}

TEST(Geometry, FluidBoxNotMultipleOfDp) {
  Scene s = make_scene(3, 0.1);
  s.fluids.push_back({box({0, 0, 0}, {0.25, 0.1, 0.1})});
  // floor(2.5 + 1e-6) + 1 = 3 nodes in x, 2 in y and z.
  EXPECT_EQ(build_particles_on_nodes(s).n_fluid, 12u);
}

TEST(Geometry, FluidBox2D) {
  Scene s = make_scene(2, 0.1);
  s.fluids.push_back({box({0, 7, 0}, {1, 9, 0.5})});  // y ignored in 2D
  const ParticleSet ps = build_particles_on_nodes(s);
  // 11 x 6 nodes in the x-z plane.
  EXPECT_EQ(ps.n_fluid, 66u);
  for (const Vec3d& p : ps.position) EXPECT_EQ(p[1], 0.0);
}

// A bed alone: a 2D box open at both ends and on top keeps only the rows under it. The
// node where two open planes meet (the open end's edge at the open top) carries no wall:
// it stood inside the gap of a Couette channel and was dragged through the fluid by the lid.
TEST(Geometry, BedOnlyBoxHasNoStrayEdgeNodes) {
  Scene s = make_scene(2, 0.001);
  s.walls.push_back(wall(box({0, 0, 0}, {0.01, 0, 0.02}), 3, "outside", {"-x", "+x", "+z"}));
  const ParticleSet ps = build_particles(s);  // cell semantics: 10 columns x 3 layers
  EXPECT_EQ(ps.size(), 30u);
  for (const Vec3d& p : ps.position) EXPECT_LT(p[2], 0.0) << "wall node above the bed surface at x = " << p[0];
}

TEST(Geometry, OpenTopTankTwoLayers) {
  // Box 0..1 x 0..0.5 x 0..0.5, dp 0.1, layers 2, open +z.
  // Lattice -0.1..1.1 x -0.1..0.6 x -0.1..0.6: 13 x 8 x 8 = 832 nodes; strictly inside the
  // box 9 x 4 x 4 = 144 -> closed shell 688. Open top: drop the plane z = 0.6 (13 x 8 = 104)
  // and the lid z = 0.5 with x, y strictly inside (9 x 4 = 36): 688 - 104 - 36 = 548.
  // Check by rows: bottom z = -0.1, 0: 2 x 104 = 208; z = 0.1..0.5: 5 rings of
  // 104 - 36 = 68 -> 340; 208 + 340 = 548.
  Scene s = make_scene(3, 0.1);
  const Shape b = box({0, 0, 0}, {1, 0.5, 0.5});
  s.walls.push_back(wall(b, 2, "outside", {"+z"}));
  const ParticleSet ps = build_particles_on_nodes(s);
  EXPECT_EQ(ps.size(), 548u);
  EXPECT_EQ(ps.n_wall, 548u);
  EXPECT_EQ(ps.n_fluid, 0u);
  const double eps = 1e-9;
  for (const Vec3d& p : ps.position) {
    EXPECT_LE(p[2], 0.5 + eps) << "particle above the open top";
    const bool lid = std::abs(p[2] - 0.5) < eps && p[0] > eps && p[0] < 1 - eps && p[1] > eps &&
                     p[1] < 0.5 - eps;
    EXPECT_FALSE(lid) << "particle on the lid plane inside the box";
    EXPECT_FALSE(strictly_inside(p, b, eps));
    EXPECT_LE(box_distance_inf(p, b), 0.1 + eps);
  }
  // The side walls keep their top edge row, outer layer included.
  EXPECT_TRUE(has_node(ps.position, {0, 0.2, 0.5}));
  EXPECT_TRUE(has_node(ps.position, {-0.1, 0.2, 0.5}));
  EXPECT_TRUE(has_node(ps.position, {1.1, 0.6, 0.5}));
  // Bottom corners filled.
  EXPECT_TRUE(has_node(ps.position, {-0.1, -0.1, -0.1}));
  EXPECT_TRUE(has_node(ps.position, {1.1, 0.6, -0.1}));
}

TEST(Geometry, OpenTopTankThreeLayers) {
  // Lattice -0.2..1.2 x -0.2..0.7 x -0.2..0.7: 15 x 10 x 10 = 1500; minus 144 strictly
  // inside = 1356; open top: planes z = 0.6, 0.7 (2 x 150 = 300) and the lid (36):
  // 1356 - 336 = 1020. By rows: 3 x 150 (bottom) + 5 x (150 - 36) = 450 + 570 = 1020.
  Scene s = make_scene(3, 0.1);
  const Shape b = box({0, 0, 0}, {1, 0.5, 0.5});
  s.walls.push_back(wall(b, 3, "outside", {"+z"}));
  const ParticleSet ps = build_particles_on_nodes(s);
  EXPECT_EQ(ps.n_wall, 1020u);
  for (const Vec3d& p : ps.position) {
    EXPECT_FALSE(strictly_inside(p, b, 1e-9));
    EXPECT_LE(box_distance_inf(p, b), 0.2 + 1e-9);
    EXPECT_LE(p[2], 0.5 + 1e-9);
  }
}

TEST(Geometry, OpenTopTank2D) {
  // 2D, box x 0..1, z 0..0.5, 2 layers, open +z: lattice 13 x 8 = 104, interior 9 x 4 = 36
  // -> 68; top row z = 0.6 (13) and lid (9) dropped: 46. By rows: 2 x 13 + 5 x 4 = 46.
  Scene s = make_scene(2, 0.1);
  s.walls.push_back(wall(box({0, 0, 0}, {1, 0, 0.5}), 2, "outside", {"+z", "+y"}));
  const ParticleSet ps = build_particles_on_nodes(s);
  EXPECT_EQ(ps.n_wall, 46u);
  for (const Vec3d& p : ps.position) EXPECT_EQ(p[1], 0.0);
}

TEST(Geometry, ClosedShellCornersFilled) {
  Scene s = make_scene(3, 0.1);
  const Shape b = box({0, 0, 0}, {0.3, 0.3, 0.3});
  s.walls.push_back(wall(b, 2, "outside"));
  const ParticleSet ps = build_particles_on_nodes(s);
  // 6^3 lattice minus 2^3 strictly inside.
  EXPECT_EQ(ps.n_wall, 216u - 8u);
  for (double x : {-0.1, 0.4})
    for (double y : {-0.1, 0.4})
      for (double z : {-0.1, 0.4}) EXPECT_TRUE(has_node(ps.position, {x, y, z}));
  EXPECT_TRUE(has_node(ps.position, {0.3, 0.3, 0.3}));
  EXPECT_TRUE(has_node(ps.position, {-0.1, 0.4, 0.0}));
}

TEST(Geometry, InsideAndSolidBoxWalls) {
  Scene s = make_scene(3, 0.1);
  // 5^3 nodes; inside 2 layers keeps all but the centre node.
  s.walls.push_back(wall(box({0, 0, 0}, {0.4, 0.4, 0.4}), 2, "inside"));
  EXPECT_EQ(build_particles_on_nodes(s).n_wall, 124u);
  s.walls[0].layers = 1;
  EXPECT_EQ(build_particles_on_nodes(s).n_wall, 125u - 27u);
  s.walls[0].side = "solid";
  EXPECT_EQ(build_particles_on_nodes(s).n_wall, 125u);
  // Inside, open top: the top-face rows that are not near another face disappear.
  s.walls[0].side = "inside";
  s.walls[0].open_faces = {"+z"};
  EXPECT_EQ(build_particles_on_nodes(s).n_wall, 125u - 27u - 9u);
}

TEST(Geometry, WallsWinOverFluid) {
  Scene s = make_scene(3, 0.1);
  s.fluids.push_back({box({0, 0, 0}, {1, 0.5, 0.5})});
  s.walls.push_back(wall(box({0, 0, 0}, {1, 0.5, 0.5}), 2, "outside", {"+z"}));
  const ParticleSet ps = build_particles_on_nodes(s);
  // Fluid nodes on the bottom and side faces coincide with wall nodes and go; the top row
  // (no lid) stays: 9 x 4 x 5 = 180.
  EXPECT_EQ(ps.n_fluid, 180u);
  EXPECT_EQ(ps.n_wall, 548u);
  // Fluid first.
  for (std::size_t i = 0; i < ps.size(); ++i) EXPECT_EQ(ps.code[i] == kFluid, i < ps.n_fluid);
  const auto fluid = of_code(ps, true), walls = of_code(ps, false);
  for (const Vec3d& f : fluid)
    for (const Vec3d& w : walls) {
      const double d = std::sqrt((f[0] - w[0]) * (f[0] - w[0]) + (f[1] - w[1]) * (f[1] - w[1]) +
                                 (f[2] - w[2]) * (f[2] - w[2]));
      ASSERT_GE(d, 0.05 - 1e-9);
    }
}

TEST(Geometry, WallsWinOffsetLattice) {
  Scene s = make_scene(3, 0.1);
  // Fluid lattice shifted by 0.02 from the wall lattice: a fluid node with a coordinate
  // 0.02 lies sqrt(3) * 0.02 = 0.035 < dp/2 from the nearest wall node of the face and
  // goes; nodes with all coordinates in {0.12, 0.22, 0.32} stay: 3^3.
  s.fluids.push_back({box({0.02, 0.02, 0.02}, {0.32, 0.32, 0.32})});
  s.walls.push_back(wall(box({0, 0, 0}, {1, 1, 1}), 1, "outside"));
  const ParticleSet ps = build_particles_on_nodes(s);
  EXPECT_EQ(ps.n_fluid, 3u * 3u * 3u);
  for (const Vec3d& p : of_code(ps, true)) EXPECT_GT(p[0], 0.1);
  // Shifted by 0.03 (distance sqrt(3) * 0.03 = 0.052 > dp/2) nothing goes: walls win by
  // particle distance, not by distance to the wall plane.
  s.fluids[0] = {box({0.03, 0.03, 0.03}, {0.33, 0.33, 0.33})};
  EXPECT_EQ(build_particles_on_nodes(s).n_fluid, 4u * 4u * 4u);
}

TEST(Geometry, DuplicateWallsRemoved) {
  Scene s = make_scene(3, 0.1);
  // Two solid plates sharing the plane x = 0.2: 3 + 3 x-rows, one shared -> 5 x 2 x 2.
  s.walls.push_back(wall(box({0, 0, 0}, {0.2, 0.1, 0.1}), 1, "solid"));
  s.walls.push_back(wall(box({0.2, 0, 0}, {0.4, 0.1, 0.1}), 1, "solid", {}, "gate"));
  s.bodies.push_back({"gate", {}});
  const ParticleSet ps = build_particles_on_nodes(s);
  EXPECT_EQ(ps.size(), 20u);
  EXPECT_EQ(ps.n_wall, 12u);  // the first block keeps the shared plane
  EXPECT_EQ(ps.n_body, 8u);
  // Two identical fluid blocks give one set of nodes.
  s.walls.clear();
  s.bodies.clear();
  s.fluids.push_back({box({0, 0, 0}, {0.2, 0.1, 0.1})});
  s.fluids.push_back({box({0, 0, 0}, {0.2, 0.1, 0.1})});
  EXPECT_EQ(build_particles_on_nodes(s).n_fluid, 12u);
}

TEST(Geometry, BodyCodes) {
  Scene s = make_scene(3, 0.1);
  s.bodies.push_back({"gate", {}});
  s.bodies.push_back({"paddle", {}});
  s.walls.push_back(wall(box({0, 0, 0}, {0.1, 0.1, 0.1}), 1, "solid"));
  s.walls.push_back(wall(box({1, 1, 1}, {1.1, 1.1, 1.1}), 1, "solid", {}, "paddle"));
  s.walls.push_back(wall(box({-0.5, -0.5, -0.5}, {-0.4, -0.4, -0.4}), 1, "solid", {}, "gate"));
  const ParticleSet ps = build_particles_on_nodes(s);
  ASSERT_EQ(ps.body_names.size(), 2u);
  EXPECT_EQ(ps.body_names[0], "gate");
  EXPECT_EQ(ps.body_names[1], "paddle");
  EXPECT_EQ(ps.n_wall, 8u);
  EXPECT_EQ(ps.n_body, 16u);
  ASSERT_EQ(ps.size(), 24u);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(ps.code[i], kFixedWall);
  for (std::size_t i = 8; i < 16; ++i) EXPECT_EQ(ps.code[i], kBodyBase + 1);
  for (std::size_t i = 16; i < 24; ++i) EXPECT_EQ(ps.code[i], kBodyBase + 0);

  s.walls[0].body = "nope";
  try {
    build_particles_on_nodes(s);
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key(), "wall[0].body");
  }
}

TEST(Geometry, BadWallSettings) {
  Scene s = make_scene(3, 0.1);
  s.walls.push_back(wall(box({0, 0, 0}, {1, 1, 1}), 0, "outside"));
  EXPECT_THROW(build_particles_on_nodes(s), SceneError);
  s.walls[0].layers = 2;
  s.walls[0].side = "around";
  EXPECT_THROW(build_particles_on_nodes(s), SceneError);
  s.walls[0].side = "outside";
  s.walls[0].open_faces = {"top"};
  EXPECT_THROW(build_particles_on_nodes(s), SceneError);
  s.walls[0].open_faces = {"-x"};
  EXPECT_NO_THROW(build_particles_on_nodes(s));
}

void expect_mesh_fluid_equals_box(const std::string& file) {
  Scene s = make_scene(3, 0.1);
  s.domain.min = {-0.3, -0.3, -0.3};  // box corners 0.2, 0.6 are on this lattice
  s.fluids.push_back({mesh(file, 0.4, {0.2, 0.2, 0.2})});
  const ParticleSet pm = build_particles_on_nodes(s);
  s.fluids[0] = {box({0.2, 0.2, 0.2}, {0.6, 0.6, 0.6})};
  const ParticleSet pb = build_particles_on_nodes(s);
  EXPECT_EQ(pb.n_fluid, 125u);
  EXPECT_EQ(pm.n_fluid, pb.n_fluid) << file;
  EXPECT_EQ(keys(pm.position, 0.1), keys(pb.position, 0.1)) << file;
}

TEST(Geometry, CubeMeshOffEqualsBox) { expect_mesh_fluid_equals_box(write_cube_off("cube.off")); }
TEST(Geometry, CubeMeshAsciiStlEqualsBox) {
  expect_mesh_fluid_equals_box(write_cube_stl_ascii("cube_ascii.stl"));
}
TEST(Geometry, CubeMeshBinaryStlEqualsBox) {
  expect_mesh_fluid_equals_box(write_cube_stl_binary("cube_binary.stl"));
}

TEST(Geometry, MeshPathRelativeToSceneDirectory) {
  write_cube_off("rel_cube.off");
  Scene s = make_scene(3, 0.1);
  s.directory = temp_dir().string();
  s.fluids.push_back({mesh("rel_cube.off", 0.4, {0.2, 0.2, 0.2})});
  EXPECT_EQ(build_particles_on_nodes(s).n_fluid, 125u);
}

TEST(Geometry, CubeMesh2DSection) {
  Scene s = make_scene(2, 0.1);
  s.fluids.push_back({mesh(write_cube_off("cube2d.off"), 0.4, {0.2, -0.2, 0.2})});
  const ParticleSet pm = build_particles_on_nodes(s);
  s.fluids[0] = {box({0.2, 0, 0.2}, {0.6, 0, 0.6})};
  const ParticleSet pb = build_particles_on_nodes(s);
  EXPECT_EQ(pb.n_fluid, 25u);
  EXPECT_EQ(keys(pm.position, 0.1), keys(pb.position, 0.1));
  for (const Vec3d& p : pm.position) EXPECT_EQ(p[1], 0.0);
}

TEST(Geometry, MeshWalls) {
  const std::string file = write_cube_off("cube_wall.off");
  Scene s = make_scene(3, 0.1);
  s.walls.push_back(wall(mesh(file, 0.4, {0.2, 0.2, 0.2}), 2, "outside"));
  const ParticleSet out = build_particles_on_nodes(s);
  // Like the closed 2-layer box shell (7^3 - 3^3 = 316) but without the 8 outer corner
  // nodes, which lie sqrt(3) dp > 1.5 dp from the surface.
  EXPECT_EQ(out.n_wall, 316u - 8u);
  EXPECT_FALSE(has_node(out.position, {0.1, 0.1, 0.1}, 1e-6));
  EXPECT_TRUE(has_node(out.position, {0.1, 0.1, 0.2}, 1e-6));
  s.walls[0].side = "inside";
  EXPECT_EQ(build_particles_on_nodes(s).n_wall, 124u);
  s.walls[0].side = "solid";
  EXPECT_EQ(build_particles_on_nodes(s).n_wall, 125u);
  s.walls[0].open_faces = {"+z"};
  EXPECT_THROW(build_particles_on_nodes(s), SceneError);
}

TEST(Geometry, OpenMeshIsAnError) {
  Scene s = make_scene(3, 0.1);
  s.fluids.push_back({mesh(write_cube_off("open_cube.off", 5))});  // last face missing
  try {
    build_particles_on_nodes(s);
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("4 border edges"), std::string::npos) << e.what();
    EXPECT_EQ(e.key(), "fluid[0].file");
  }
  s.fluids.clear();
  s.walls.push_back(wall(mesh(write_cube_off("open_cube2.off", 5)), 2, "outside"));
  try {
    build_particles_on_nodes(s);
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
    EXPECT_EQ(e.key(), "wall[0].file");
  }
}

TEST(Geometry, InconsistentOrientationIsAnError) {
  const fs::path p = temp_dir() / "flipped.off";
  {
    std::ofstream f(p);
    f << "OFF\n8 6 0\n";
    for (const auto& v : kCubeV) f << v[0] << " " << v[1] << " " << v[2] << "\n";
    for (int i = 0; i < 6; ++i) {
      const int* q = kCubeQuads[i];
      if (i == 1) f << "4 " << q[3] << " " << q[2] << " " << q[1] << " " << q[0] << "\n";  // flipped
      else f << "4 " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << "\n";
    }
  }
  Scene s = make_scene(3, 0.1);
  s.fluids.push_back({mesh(p.string())});
  try {
    build_particles_on_nodes(s);
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("consistently oriented"), std::string::npos) << e.what();
  }
}

TEST(Geometry, MissingOrUnreadableMeshIsAnError) {
  Scene s = make_scene(3, 0.1);
  s.fluids.push_back({mesh((temp_dir() / "no_such_file.stl").string())});
  EXPECT_THROW(build_particles_on_nodes(s), SceneError);
  const fs::path junk = temp_dir() / "junk.off";
  std::ofstream(junk) << "this is not a mesh\n";
  s.fluids[0] = {mesh(junk.string())};
  EXPECT_THROW(build_particles_on_nodes(s), SceneError);
}

TEST(Geometry, ExampleObstacleMesh) {
  // cases/geometry/obstacle_box.off: a 0.1 m cube; at dp 0.02 on a lattice through its
  // corner: 6^3 nodes inside or on it.
  Scene s = make_scene(3, 0.02);
  s.domain.min = {0, 0, 0};
  s.directory = std::string(BREACH_SOURCE_DIR) + "/cases/geometry";
  s.fluids.push_back({mesh("obstacle_box.off", 1.0, {0.2, 0.2, 0.2})});
  EXPECT_EQ(build_particles_on_nodes(s).n_fluid, 216u);
  s.fluids.clear();
  s.walls.push_back(wall(mesh("obstacle_box.off", 1.0, {0.2, 0.2, 0.2}), 1, "inside"));
  EXPECT_EQ(build_particles_on_nodes(s).n_wall, 216u - 64u);
}

// Correct counts at two million nodes (the walls-win and dedup passes at scale). Speed is
// printed for information; it is not asserted (speed belongs to benchmarks).
TEST(Geometry, TwoMillionNodes) {
  Scene s = make_scene(3, 0.01);
  s.domain.min = {0, 0, 0};
  // 1.3 x 1.2 x 1.3 m at dp 0.01: 131 x 121 x 131 ~ 2.08 M fluid nodes, in a tank.
  s.fluids.push_back({box({0, 0, 0}, {1.3, 1.2, 1.3})});
  s.walls.push_back(wall(box({0, 0, 0}, {1.3, 1.2, 1.3}), 2, "outside", {"+z"}));
  auto t0 = std::chrono::steady_clock::now();
  const ParticleSet ps = build_particles_on_nodes(s);
  const double t_box = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(ps.n_fluid, 129u * 119u * 130u);
  // The same fluid from a cube mesh.
  s.walls.clear();
  s.fluids[0] = {mesh(write_cube_off("big_cube.off"), 1.3)};
  t0 = std::chrono::steady_clock::now();
  const ParticleSet pm = build_particles_on_nodes(s);
  const double t_mesh = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(pm.n_fluid, 131u * 131u * 131u);
  std::printf("box+tank %.2f s (%zu particles), mesh %.2f s (%zu particles)\n", t_box, ps.size(),
              t_mesh, pm.size());
}

}  // namespace
}  // namespace breach
