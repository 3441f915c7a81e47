// Breach: geometry blocks -> particles (semantics in geometry.h).
#include "core/scene/geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/scene/mesh_geometry.h"

namespace breach {
namespace {

constexpr double kRel = 1e-6;  // relative tolerance, in units of dp

[[noreturn]] void fail(const Scene& scene, const std::string& key, const std::string& what) {
  throw SceneError(scene.file, 0, key, what);
}

// Nodes min + i*dp, i = 0..floor((max-min)/dp + 1e-6), along one axis.
std::vector<double> lattice_axis(double mn, double mx, double dp) {
  const double n = std::floor((mx - mn) / dp + kRel);
  std::vector<double> v;
  for (long i = 0; i <= static_cast<long>(n); ++i) v.push_back(mn + i * dp);
  return v;
}

// Wall coordinates along one axis of a box: the lattice min + i*dp, with the last row moved
// onto max (or a row added on max when the gap is >= dp/2) so that rows lie on both faces.
std::vector<double> face_axis(double mn, double mx, double dp) {
  std::vector<double> v = lattice_axis(mn, mx, dp);
  if (v.empty()) return v;
  const double gap = mx - v.back();
  if (gap > kRel * dp) {
    if (gap >= 0.5 * dp) v.push_back(mx);
    else if (v.size() > 1) v.back() = mx;
  }
  return v;
}

struct AxisNode {
  double x;
  bool below = false, on_min = false, interior = false, on_max = false, above = false;
};

// Coordinates of an outside shell along one active axis.
std::vector<AxisNode> outside_axis(double mn, double mx, double dp, int layers) {
  std::vector<AxisNode> out;
  const std::vector<double> in = face_axis(mn, mx, dp);
  for (int l = layers - 1; l >= 1; --l) out.push_back({mn - l * dp, true});
  for (std::size_t i = 0; i < in.size(); ++i) {
    AxisNode n{in[i]};
    n.on_min = i == 0;
    n.on_max = i + 1 == in.size();
    n.interior = !n.on_min && !n.on_max;
    out.push_back(n);
  }
  const double top = in.back();
  for (int l = 1; l <= layers - 1; ++l) {
    AxisNode n{top + l * dp};
    n.above = true;
    out.push_back(n);
  }
  return out;
}

struct OpenFace {
  int axis;
  int sign;  // +1 or -1
};

std::vector<OpenFace> parse_open_faces(const Scene& scene, const WallBlock& w, const std::string& key) {
  std::vector<OpenFace> faces;
  for (const std::string& f : w.open_faces) {
    if (f.size() != 2 || (f[0] != '+' && f[0] != '-') || f[1] < 'x' || f[1] > 'z')
      fail(scene, key, "unknown face '" + f + "' (expected one of +x -x +y -y +z -z)");
    const int axis = f[1] - 'x';
    if (scene.domain.dim == 2 && axis == 1) continue;  // y faces ignored in 2D
    faces.push_back({axis, f[0] == '+' ? 1 : -1});
  }
  return faces;
}

void check_box(const Scene& scene, const Shape& s, const std::string& prefix) {
  for (int a = 0; a < 3; ++a) {
    if (scene.domain.dim == 2 && a == 1) continue;
    if (!(s.max[a] >= s.min[a]))
      fail(scene, prefix + ".max", "box max must be >= min on every axis");
  }
}

// Every lattice node min + i*dp of a box (fluid boxes, solid walls).
std::vector<Vec3d> box_nodes(const Shape& s, double dp, int dim) {
  const std::vector<double> xs = lattice_axis(s.min[0], s.max[0], dp);
  const std::vector<double> ys = dim == 2 ? std::vector<double>{0.0} : lattice_axis(s.min[1], s.max[1], dp);
  const std::vector<double> zs = lattice_axis(s.min[2], s.max[2], dp);
  std::vector<Vec3d> out;
  out.reserve(xs.size() * ys.size() * zs.size());
  for (double z : zs)
    for (double y : ys)
      for (double x : xs) out.push_back({x, y, z});
  return out;
}

std::vector<Vec3d> box_shell_outside(const Shape& s, double dp, int dim, int layers,
                                     const std::vector<OpenFace>& open) {
  std::array<std::vector<AxisNode>, 3> ax;
  for (int a = 0; a < 3; ++a) {
    if (dim == 2 && a == 1) {
      AxisNode n{0.0};
      n.interior = true;  // inactive axis: never decides anything
      ax[a] = {n};
    } else {
      ax[a] = outside_axis(s.min[a], s.max[a], dp, layers);
    }
  }
  std::vector<Vec3d> out;
  for (const AxisNode& nz : ax[2])
    for (const AxisNode& ny : ax[1])
      for (const AxisNode& nx : ax[0]) {
        const AxisNode* n[3] = {&nx, &ny, &nz};
        if (nx.interior && ny.interior && nz.interior) continue;  // strictly inside the box
        bool keep = true;
        // Along another axis a node counts as "inside" the open face when it is interior, or
        // on a plane that is itself open: where two open faces meet (a channel open at both
        // ends and on top) their common edge carries no wall.
        const auto inside_or_open = [&](int b) {
          const AxisNode& c = *n[b];
          if (c.interior) return true;
          for (const OpenFace& g : open)
            if (g.axis == b && ((g.sign > 0 && c.on_max) || (g.sign < 0 && c.on_min))) return true;
          return false;
        };
        for (const OpenFace& f : open) {
          const AxisNode& c = *n[f.axis];
          const bool beyond = f.sign > 0 ? c.above : c.below;
          const bool on_plane = f.sign > 0 ? c.on_max : c.on_min;
          const bool others_inside = inside_or_open((f.axis + 1) % 3) && inside_or_open((f.axis + 2) % 3);
          if (beyond || (on_plane && others_inside)) {
            keep = false;
            break;
          }
        }
        if (keep) out.push_back({nx.x, ny.x, nz.x});
      }
  return out;
}

std::vector<Vec3d> box_shell_inside(const Shape& s, double dp, int dim, int layers,
                                    const std::vector<OpenFace>& open) {
  std::array<std::vector<double>, 3> ax;
  for (int a = 0; a < 3; ++a)
    ax[a] = (dim == 2 && a == 1) ? std::vector<double>{0.0} : face_axis(s.min[a], s.max[a], dp);
  const double band = (layers - 1) * dp + kRel * dp;
  bool closed[3][2];  // [axis][0: min face, 1: max face]
  for (int a = 0; a < 3; ++a) closed[a][0] = closed[a][1] = !(dim == 2 && a == 1);
  for (const OpenFace& f : open) closed[f.axis][f.sign > 0 ? 1 : 0] = false;
  std::vector<Vec3d> out;
  for (double z : ax[2])
    for (double y : ax[1])
      for (double x : ax[0]) {
        const double p[3] = {x, y, z};
        bool keep = false;
        for (int a = 0; a < 3 && !keep; ++a) {
          if (closed[a][0] && p[a] - s.min[a] <= band) keep = true;
          if (closed[a][1] && s.max[a] - p[a] <= band) keep = true;
        }
        if (keep) out.push_back({x, y, z});
      }
  return out;
}

// Hash grid of points with cubic cells: candidates near a point, O(1) per query.
class CellHash {
 public:
  CellHash(const std::vector<Vec3d>& pts, double cell, const Vec3d& origin)
      : pts_(pts), cell_(cell), origin_(origin) {
    entries_.reserve(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Vec3d& p = pts[i];
      entries_.push_back({key(index(p[0], 0), index(p[1], 1), index(p[2], 2)),
                          static_cast<std::uint32_t>(i)});
    }
    std::sort(entries_.begin(), entries_.end());
    start_.reserve(entries_.size());
    for (std::size_t e = 0; e < entries_.size(); ++e)
      if (e == 0 || entries_[e].first != entries_[e - 1].first)
        start_.emplace(entries_[e].first, static_cast<std::uint32_t>(e));
  }

  // Calls f(j) for every point j whose cell the ball (p, radius) touches; radius <= cell.
  template <class F>
  void for_candidates(const Vec3d& p, double radius, F&& f) const {
    long lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = index(p[a] - radius, a);
      hi[a] = index(p[a] + radius, a);
    }
    for (long k = lo[2]; k <= hi[2]; ++k)
      for (long j = lo[1]; j <= hi[1]; ++j)
        for (long i = lo[0]; i <= hi[0]; ++i) {
          const std::uint64_t kk = key(i, j, k);
          auto it = start_.find(kk);
          if (it == start_.end()) continue;
          for (std::size_t e = it->second; e < entries_.size() && entries_[e].first == kk; ++e)
            f(entries_[e].second);
        }
  }

  const Vec3d& point(std::uint32_t j) const { return pts_[j]; }

 private:
  long index(double x, int a) const { return static_cast<long>(std::floor((x - origin_[a]) / cell_)); }
  static std::uint64_t key(long i, long j, long k) {
    // 21 bits per axis; wrapped cells only merge candidate lists (distances are checked).
    const std::uint64_t m = (1u << 21) - 1;
    return ((static_cast<std::uint64_t>(i) & m) << 42) | ((static_cast<std::uint64_t>(j) & m) << 21) |
           (static_cast<std::uint64_t>(k) & m);
  }
  const std::vector<Vec3d>& pts_;
  double cell_;
  Vec3d origin_;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> entries_;
  std::unordered_map<std::uint64_t, std::uint32_t> start_;
};

double dist2(const Vec3d& a, const Vec3d& b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

// keep[i] = false when point i coincides (within tol) with a kept point j < i.
std::vector<char> first_of_coincident(const std::vector<Vec3d>& pts, double dp, const Vec3d& origin) {
  std::vector<char> keep(pts.size(), 1);
  if (pts.size() < 2) return keep;
  const CellHash grid(pts, dp, origin);
  const double tol = kRel * dp, tol2 = tol * tol;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    grid.for_candidates(pts[i], tol, [&](std::uint32_t j) {
      if (j < i && keep[j] && dist2(pts[i], pts[j]) <= tol2) keep[i] = 0;
    });
  }
  return keep;
}

}  // namespace

namespace {
// Boxes in a scene are surfaces (cell semantics, see geometry.h); the generators below work
// on node boxes. Grow (d > 0) or shrink (d < 0) a box by d on every active axis.
Shape grown(const Shape& s, double d, int dim) {
  Shape g = s;
  for (int a = 0; a < 3; ++a) {
    if (dim == 2 && a == 1) continue;
    g.min[a] -= d;
    g.max[a] += d;
  }
  return g;
}
}  // namespace

ParticleSet build_particles(const Scene& scene_in) {
  // Cell semantics: the lattice of mesh nodes is anchored half a spacing inside the domain.
  Scene scene = scene_in;
  for (int a = 0; a < 3; ++a)
    if (!(scene.domain.dim == 2 && a == 1)) scene.domain.min[a] += 0.5 * scene.run.dp;
  for (auto& f : scene.fluids)
    if (f.shape.kind == ShapeKind::box) f.shape = grown(f.shape, -0.5 * scene.run.dp, scene.domain.dim);
  for (auto& w : scene.walls) {
    if (w.shape.kind != ShapeKind::box) continue;
    w.shape = grown(w.shape, (w.side == "outside" ? 0.5 : -0.5) * scene.run.dp, scene.domain.dim);
    if (w.side != "outside") continue;
    // An open face of an outside shell ends at the last cell centre inside the box (dp/2
    // in from the face), not dp/2 beyond it: the side walls of an open-top tank stop at its
    // rim, and a channel open at both ends tiles a periodic axis exactly.
    for (const auto& f : w.open_faces) {
      if (f.size() != 2) continue;  // malformed names are reported by the node builder
      const int a = f[1] - 'x';
      if (a < 0 || a > 2 || (scene.domain.dim == 2 && a == 1)) continue;
      if (f[0] == '+') w.shape.max[a] -= scene.run.dp;
      else if (f[0] == '-') w.shape.min[a] += scene.run.dp;
    }
  }
  return build_particles_on_nodes(scene);
}

ParticleSet build_particles_on_nodes(const Scene& scene) {
  const double dp = scene.run.dp;
  const int dim = scene.domain.dim;
  if (!(dp > 0) || !std::isfinite(dp)) fail(scene, "run.dp", "dp must be a positive number");
  if (dim != 2 && dim != 3) fail(scene, "domain.dim", "dim must be 2 or 3");
  const Vec3d origin = scene.domain.min;

  ParticleSet ps;
  for (const BodySpec& b : scene.bodies) ps.body_names.push_back(b.name);

  // Fluid blocks.
  std::vector<Vec3d> fluid;
  for (std::size_t k = 0; k < scene.fluids.size(); ++k) {
    const Shape& s = scene.fluids[k].shape;
    const std::string prefix = "fluid[" + std::to_string(k) + "]";
    std::vector<Vec3d> nodes;
    if (s.kind == ShapeKind::box) {
      check_box(scene, s, prefix);
      nodes = box_nodes(s, dp, dim);
    } else {
      nodes = detail::mesh_lattice_nodes(scene, s, detail::MeshRegion::inside, 1, prefix + ".file");
    }
    fluid.insert(fluid.end(), nodes.begin(), nodes.end());
  }

  // Wall blocks.
  std::vector<Vec3d> wall;
  std::vector<code_t> wall_code;
  for (std::size_t k = 0; k < scene.walls.size(); ++k) {
    const WallBlock& w = scene.walls[k];
    const std::string prefix = "wall[" + std::to_string(k) + "]";
    if (w.layers < 1) fail(scene, prefix + ".layers", "layers must be >= 1");
    if (w.side != "outside" && w.side != "inside" && w.side != "solid")
      fail(scene, prefix + ".side", "side must be \"outside\", \"inside\" or \"solid\", not '" + w.side + "'");
    code_t code = kFixedWall;
    if (!w.body.empty()) {
      auto it = std::find(ps.body_names.begin(), ps.body_names.end(), w.body);
      if (it == ps.body_names.end()) fail(scene, prefix + ".body", "no [[body]] named '" + w.body + "'");
      code = kBodyBase + static_cast<code_t>(it - ps.body_names.begin());
    }
    const std::vector<OpenFace> open = parse_open_faces(scene, w, prefix + ".open_faces");
    if (!w.open_faces.empty() && (w.shape.kind != ShapeKind::box || w.side == "solid"))
      fail(scene, prefix + ".open_faces", "open_faces applies only to box walls with side outside or inside");

    std::vector<Vec3d> nodes;
    if (w.shape.kind == ShapeKind::box) {
      check_box(scene, w.shape, prefix);
      if (w.side == "outside") nodes = box_shell_outside(w.shape, dp, dim, w.layers, open);
      else if (w.side == "inside") nodes = box_shell_inside(w.shape, dp, dim, w.layers, open);
      else nodes = box_nodes(w.shape, dp, dim);
    } else {
      const detail::MeshRegion region = w.side == "outside"  ? detail::MeshRegion::shell_outside
                                        : w.side == "inside" ? detail::MeshRegion::shell_inside
                                                             : detail::MeshRegion::inside;
      nodes = detail::mesh_lattice_nodes(scene, w.shape, region, w.layers, prefix + ".file");
    }
    wall.insert(wall.end(), nodes.begin(), nodes.end());
    wall_code.insert(wall_code.end(), nodes.size(), code);
  }

  // Deduplicate walls (keep the first), then fluid when several blocks may overlap.
  const std::vector<char> wall_keep = first_of_coincident(wall, dp, origin);
  std::vector<Vec3d> wall_pos;
  std::vector<code_t> wall_codes;
  wall_pos.reserve(wall.size());
  wall_codes.reserve(wall.size());
  for (std::size_t i = 0; i < wall.size(); ++i)
    if (wall_keep[i]) {
      wall_pos.push_back(wall[i]);
      wall_codes.push_back(wall_code[i]);
    }
  std::vector<char> fluid_keep(fluid.size(), 1);
  if (scene.fluids.size() > 1) fluid_keep = first_of_coincident(fluid, dp, origin);

  // Walls win: drop fluid closer than dp/2 to any wall particle.
  if (!wall_pos.empty() && !fluid.empty()) {
    const CellHash grid(wall_pos, dp, origin);
    const double r = 0.5 * dp, r2 = r * r * (1 - 2 * kRel);
    const long n = static_cast<long>(fluid.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      if (!fluid_keep[i]) continue;
      bool hit = false;
      grid.for_candidates(fluid[i], r, [&](std::uint32_t j) {
        if (!hit && dist2(fluid[i], grid.point(j)) < r2) hit = true;
      });
      if (hit) fluid_keep[i] = 0;
    }
  }

  for (std::size_t i = 0; i < fluid.size(); ++i)
    if (fluid_keep[i]) {
      ps.position.push_back(fluid[i]);
      ps.code.push_back(kFluid);
    }
  ps.n_fluid = ps.position.size();
  for (std::size_t i = 0; i < wall_pos.size(); ++i) {
    ps.position.push_back(wall_pos[i]);
    ps.code.push_back(wall_codes[i]);
    if (is_body(wall_codes[i])) ++ps.n_body;
    else ++ps.n_wall;
  }
  return ps;
}

}  // namespace breach
