// Scene pieces built in code for geometry and normals tests: boxes, meshes, wall blocks and
// an empty scene (the TOML reader is tested on its own).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/scene/scene.h"

namespace breach::testing {

// An empty scene of dimension dim and spacing dp, domain [lo, hi]^3.
inline Scene make_scene(int dim, double dp, double lo = -1, double hi = 2) {
  Scene s;
  s.file = "test.toml";
  s.domain.dim = dim;
  s.domain.min = {lo, lo, lo};
  s.domain.max = {hi, hi, hi};
  s.run.dp = dp;
  return s;
}

inline Shape box(Vec3d mn, Vec3d mx) {
  Shape s;
  s.kind = ShapeKind::box;
  s.min = mn;
  s.max = mx;
  return s;
}

inline Shape mesh(const std::string& file, double scale = 1.0, Vec3d offset = {0, 0, 0}) {
  Shape s;
  s.kind = ShapeKind::mesh;
  s.mesh_file = file;
  s.mesh_scale = scale;
  s.mesh_offset = offset;
  return s;
}

inline WallBlock wall(Shape shape, int layers, std::string side, std::vector<std::string> open = {},
                      std::string body = "") {
  WallBlock w;
  w.shape = shape;
  w.layers = layers;
  w.side = std::move(side);
  w.open_faces = std::move(open);
  w.body = std::move(body);
  return w;
}

}  // namespace breach::testing
