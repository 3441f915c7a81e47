// Breach: wall normals, closest points and ghost nodes with CGAL (rules in normals.h).
// CGAL stays in this file: no header that CUDA code includes sees it.
#include "boundaries/normals/normals.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include "core/scene/mesh_geometry.h"

namespace breach {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
using Side = CGAL::Side_of_triangle_mesh<Mesh, K>;
using SideTree = Side::AABB_tree;

// ---------------------------------------------------------------------------
// Small vector algebra on Vec3d.
// ---------------------------------------------------------------------------
Vec3d operator+(const Vec3d& a, const Vec3d& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3d operator-(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3d operator*(double s, const Vec3d& a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3d& a) { return std::sqrt(dot(a, a)); }
Point to_point(const Vec3d& a) { return Point(a[0], a[1], a[2]); }
bool lex_less(const Vec3d& a, const Vec3d& b) { return a < b; }

// Closest point of triangle (a, b, c) to p, by the Voronoi regions of its vertices, edges
// and face (Ericson, Real-Time Collision Detection, 2005, sec. 5.1.5).
Vec3d closest_on_triangle(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  const Vec3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3d bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3d cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double s = 1.0 / (va + vb + vc);
  return a + (vb * s) * ab + (vc * s) * ac;
}

[[noreturn]] void fail(const Scene& scene, const std::string& key, const std::string& what) {
  throw SceneError(scene.file, 0, key, what);
}

// A wetted triangle, wound so that its unit normal n points into the fluid.
struct Tri {
  Vec3d a, b, c, n;
};

// Adds triangle (a, b, c) wound so that its normal agrees with `fluid` (any length); drops
// degenerate ones.
void add_triangle(std::vector<Tri>& out, const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& fluid) {
  Vec3d n = cross(b - a, c - a);
  const double len = norm(n);
  if (!(len > 0)) return;
  n = (1.0 / len) * n;
  if (dot(n, fluid) >= 0) out.push_back({a, b, c, n});
  else out.push_back({a, c, b, -1.0 * n});
}

// ---------------------------------------------------------------------------
// Wall material of a block (for contact tests): where its particles are.
// ---------------------------------------------------------------------------
struct Aabb {
  Vec3d lo, hi;
};

class Material {
 public:
  // Box block: a union of axis-aligned boxes; `dim` 2 ignores y.
  Material(std::vector<Aabb> boxes, int dim) : boxes_(std::move(boxes)), dim_(dim) {}
  // Mesh block (outward oriented).
  Material(const detail::TriangleMesh& tm, const std::string& side, double thickness)
      : dim_(3), side_(side), thickness_(thickness) {
    std::vector<Point> pts;
    for (const Vec3d& p : tm.points) pts.push_back(to_point(p));
    std::vector<std::vector<std::size_t>> polys;
    for (const auto& t : tm.triangles) polys.push_back({t[0], t[1], t[2]});
    mesh_ = std::make_unique<Mesh>();
    PMP::polygon_soup_to_polygon_mesh(pts, polys, *mesh_);
    tree_ = std::make_unique<SideTree>(faces(*mesh_).first, faces(*mesh_).second, *mesh_);
    tree_->build();
    tree_->accelerate_distance_queries();
    inside_ = std::make_unique<Side>(*tree_);
  }

  bool contains(const Vec3d& p) const {
    if (!mesh_) {
      for (const Aabb& b : boxes_) {
        bool in = true;
        for (int a = 0; a < 3 && in; ++a) {
          if (dim_ == 2 && a == 1) continue;
          in = b.lo[a] <= p[a] && p[a] <= b.hi[a];
        }
        if (in) return true;
      }
      return false;
    }
    const Point q = to_point(p);
    const CGAL::Bounded_side s = (*inside_)(q);
    if (side_ == "solid") return s != CGAL::ON_UNBOUNDED_SIDE;
    if (std::sqrt(tree_->squared_distance(q)) > thickness_) return false;
    return side_ == "outside" ? s != CGAL::ON_BOUNDED_SIDE : s != CGAL::ON_UNBOUNDED_SIDE;
  }

  // Box extents along axis a (breakpoints that split box faces exactly).
  void breakpoints(int a, std::vector<double>& out) const {
    for (const Aabb& b : boxes_) {
      out.push_back(b.lo[a]);
      out.push_back(b.hi[a]);
    }
  }

 private:
  std::vector<Aabb> boxes_;
  int dim_;
  std::string side_;
  double thickness_ = 0;
  std::unique_ptr<Mesh> mesh_;
  std::unique_ptr<SideTree> tree_;
  std::unique_ptr<Side> inside_;
};

struct OpenFaces {
  bool open[3][2] = {{false, false}, {false, false}, {false, false}};  // [axis][0: -, 1: +]
};

OpenFaces open_faces_of(const Scene& scene, const WallBlock& w, const std::string& key) {
  OpenFaces o;
  for (const std::string& f : w.open_faces) {
    if (f.size() != 2 || (f[0] != '+' && f[0] != '-') || f[1] < 'x' || f[1] > 'z')
      fail(scene, key, "unknown face '" + f + "' (expected one of +x -x +y -y +z -z)");
    o.open[f[1] - 'x'][f[0] == '+' ? 1 : 0] = true;
  }
  return o;
}

bool active(int dim, int a) { return !(dim == 2 && a == 1); }

// The wall material of a box block: "solid" the box; "outside" a shell of thickness t
// outside every closed face (edges and corners included, nothing beyond an open face);
// "inside" slabs of thickness t inside every closed face.
std::vector<Aabb> box_material(const WallBlock& w, const OpenFaces& o, double t, int dim) {
  const Shape& s = w.shape;
  std::vector<Aabb> out;
  if (w.side == "solid") return {{s.min, s.max}};
  for (int a = 0; a < 3; ++a) {
    if (!active(dim, a)) continue;
    for (int side = 0; side < 2; ++side) {
      if (o.open[a][side]) continue;
      Aabb b{s.min, s.max};
      if (w.side == "outside") {
        for (int c = 0; c < 3; ++c) {
          if (c == a || !active(dim, c)) continue;
          if (!o.open[c][0]) b.lo[c] -= t;
          if (!o.open[c][1]) b.hi[c] += t;
        }
        b.lo[a] = side == 0 ? s.min[a] - t : s.max[a];
        b.hi[a] = side == 0 ? s.min[a] : s.max[a] + t;
      } else {  // inside
        if (side == 0) b.hi[a] = std::min(s.max[a], s.min[a] + t);
        else b.lo[a] = std::max(s.min[a], s.max[a] - t);
      }
      out.push_back(b);
    }
  }
  return out;
}

// Whether a contact between walls of codes a and b can open during the run, for the face of
// block a with fluid normal n that touches block b: they belong to different rigid groups
// and one of them moves, except where a moves and b does not and a's every velocity is
// tangential to n: then b's material slides along a's face and keeps it covered (the rising
// gate's sides against the tank's side walls). The rising gate's underside and the bed under
// it separate at once; the strips of the tank's side walls that the gate slides along are
// uncovered as its lower edge passes. Such surfaces are wetted from the start (their ghost
// nodes lie in the other block until the gap opens, where mDBC's submerged check leaves the
// particle a plain wall particle). Before session 31 the gate's sides were kept as well: they
// made its upstream face's outer columns convex edges and vertices against a face no fluid
// reaches, whose cone put the wall-contact clamp's distance 3 mm off for fluid 1.7 mm from
// the gate's lower edge next to a side wall.
bool moves(const Scene& scene, code_t c) {
  if (c < kBodyBase) return false;
  const std::size_t i = static_cast<std::size_t>(c - kBodyBase);
  if (i >= scene.bodies.size()) return false;
  for (const MotionSegment& m : scene.bodies[i].motion)
    if (m.velocity[0] != 0 || m.velocity[1] != 0 || m.velocity[2] != 0) return true;
  return false;
}

bool separates(const Scene& scene, code_t a, code_t b, const Vec3d& n) {
  if (a == b) return false;
  if (!moves(scene, a) && !moves(scene, b)) return false;
  if (moves(scene, a) && !moves(scene, b)) {
    bool tangential = true;
    for (const MotionSegment& m : scene.bodies[static_cast<std::size_t>(a - kBodyBase)].motion) {
      const double along = m.velocity[0] * n[0] + m.velocity[1] * n[1] + m.velocity[2] * n[2];
      tangential = tangential && std::abs(along) <= 1e-12 * (norm(m.velocity) + 1e-300);
    }
    if (tangential) return false;
  }
  return true;
}

struct Block {
  code_t code;
  std::vector<Tri> tris;  // before contact removal
  std::unique_ptr<Material> material;
};

// The faces of a box block, split along the other blocks' box extents so that contact
// removal is exact for boxes. Each piece is a rectangle (two triangles).
void box_faces(const WallBlock& w, const OpenFaces& o, int dim, double half_y,
               const std::vector<std::vector<double>>& breaks, std::vector<Tri>& out) {
  const Shape& s = w.shape;
  const double inward = w.side == "outside" ? -1.0 : 1.0;  // fluid normal = inward * outward normal
  for (int a = 0; a < 3; ++a) {
    if (!active(dim, a)) continue;
    for (int side = 0; side < 2; ++side) {
      if (o.open[a][side]) continue;
      const int u = (a + 1) % 3, v = (a + 2) % 3;
      const double plane = side == 0 ? s.min[a] : s.max[a];
      Vec3d fluid{0, 0, 0};
      fluid[a] = inward * (side == 0 ? -1.0 : 1.0);
      const auto range = [&](int axis) -> std::pair<double, double> {
        if (!active(dim, axis)) return {-half_y, half_y};
        return {s.min[axis], s.max[axis]};
      };
      const auto cuts = [&](int axis) {
        const auto [lo, hi] = range(axis);
        std::vector<double> c{lo, hi};
        if (active(dim, axis))
          for (double x : breaks[axis])
            if (x > lo && x < hi) c.push_back(x);
        std::sort(c.begin(), c.end());
        c.erase(std::unique(c.begin(), c.end()), c.end());
        return c;
      };
      const std::vector<double> cu = cuts(u), cv = cuts(v);
      for (std::size_t i = 0; i + 1 < cu.size(); ++i)
        for (std::size_t j = 0; j + 1 < cv.size(); ++j) {
          Vec3d p00{}, p10{}, p11{}, p01{};
          p00[a] = p10[a] = p11[a] = p01[a] = plane;
          p00[u] = p01[u] = cu[i];
          p10[u] = p11[u] = cu[i + 1];
          p00[v] = p10[v] = cv[j];
          p01[v] = p11[v] = cv[j + 1];
          add_triangle(out, p00, p10, p11, fluid);
          add_triangle(out, p00, p11, p01, fluid);
        }
    }
  }
}

// The section of a closed, outward-oriented mesh by y = 0, as segments with the outward
// direction of their face projected on x-z, extruded over |y| <= half_y.
void mesh_section_faces(const detail::TriangleMesh& tm, double inward, double half_y, std::vector<Tri>& out) {
  for (const auto& t : tm.triangles) {
    const Vec3d v[3] = {tm.points[t[0]], tm.points[t[1]], tm.points[t[2]]};
    const Vec3d n_out = cross(v[1] - v[0], v[2] - v[0]);
    Vec3d m{n_out[0], 0.0, n_out[2]};
    if (!(norm(m) > 1e-12 * norm(n_out))) continue;  // face (nearly) parallel to y = 0
    std::vector<Vec3d> cut;
    for (int k = 0; k < 3; ++k) {
      const Vec3d& p = v[k];
      const Vec3d& q = v[(k + 1) % 3];
      if (p[1] == 0) cut.push_back(p);
      else if ((p[1] < 0 && q[1] > 0) || (p[1] > 0 && q[1] < 0)) {
        const double s = p[1] / (p[1] - q[1]);
        cut.push_back({p[0] + s * (q[0] - p[0]), 0.0, p[2] + s * (q[2] - p[2])});
      }
    }
    if (cut.size() != 2 || cut[0] == cut[1]) continue;
    const Vec3d a0{cut[0][0], -half_y, cut[0][2]}, b0{cut[1][0], -half_y, cut[1][2]};
    const Vec3d a1{cut[0][0], half_y, cut[0][2]}, b1{cut[1][0], half_y, cut[1][2]};
    const Vec3d fluid = inward * m;
    add_triangle(out, a0, b0, b1, fluid);
    add_triangle(out, a0, b1, a1, fluid);
  }
}

// One AABB tree per particle code over its wetted triangles (each triangle its own
// component of the face graph: no manifold requirement across blocks).
struct Surface {
  std::vector<Tri> tris;
  Mesh mesh;
  std::unique_ptr<Tree> tree;
};

struct Candidate {
  Vec3d c;
  double d;
  bool projection;   // c is the projection of x_b on the triangle's plane (face interior)
  double alignment;  // u . n_triangle (> 0: particle on the wall side)
};

}  // namespace

WallNormals compute_wall_normals(const Scene& scene, const ParticleSet& ps) {
  NormalsReport r;
  return compute_wall_normals(scene, ps, r);
}

WallNormals compute_wall_normals(const Scene& scene, const ParticleSet& ps, NormalsReport& report) {
  const auto t0 = std::chrono::steady_clock::now();
  report = NormalsReport{};
  const double dp = scene.run.dp;
  const int dim = scene.domain.dim;
  if (!(dp > 0) || !std::isfinite(dp)) fail(scene, "run.dp", "dp must be a positive number");
  if (dim != 2 && dim != 3) fail(scene, "domain.dim", "dim must be 2 or 3");
  const double tol = 1e-6 * dp;
  double extent = 1.0;
  for (int a = 0; a < 3; ++a) extent = std::max(extent, std::abs(scene.domain.max[a] - scene.domain.min[a]));
  const double half_y = 10.0 * extent;  // 2D extrusion

  // Blocks: code, wall material, surface triangles (box faces split at every box extent).
  std::vector<Block> blocks(scene.walls.size());
  std::vector<OpenFaces> open(scene.walls.size());
  std::vector<detail::TriangleMesh> meshes(scene.walls.size());
  std::vector<std::vector<double>> breaks(3);
  for (std::size_t k = 0; k < scene.walls.size(); ++k) {
    const WallBlock& w = scene.walls[k];
    const std::string prefix = "wall[" + std::to_string(k) + "]";
    if (w.side != "outside" && w.side != "inside" && w.side != "solid")
      fail(scene, prefix + ".side", "side must be \"outside\", \"inside\" or \"solid\", not '" + w.side + "'");
    Block& b = blocks[k];
    b.code = kFixedWall;
    if (!w.body.empty()) {
      std::size_t i = 0;
      while (i < scene.bodies.size() && scene.bodies[i].name != w.body) ++i;
      if (i == scene.bodies.size()) fail(scene, prefix + ".body", "no [[body]] named '" + w.body + "'");
      b.code = kBodyBase + static_cast<code_t>(i);
    }
    const double thickness = std::max(1, w.layers) * dp;
    if (w.shape.kind == ShapeKind::box) {
      open[k] = open_faces_of(scene, w, prefix + ".open_faces");
      b.material = std::make_unique<Material>(box_material(w, open[k], thickness, dim), dim);
      for (int a = 0; a < 3; ++a) b.material->breakpoints(a, breaks[a]);
    } else {
      meshes[k] = detail::load_triangle_mesh(scene, w.shape, prefix + ".file");
      b.material = std::make_unique<Material>(meshes[k], w.side, thickness);
    }
  }
  for (std::size_t k = 0; k < scene.walls.size(); ++k) {
    const WallBlock& w = scene.walls[k];
    Block& b = blocks[k];
    const double inward = w.side == "outside" ? -1.0 : 1.0;
    if (w.shape.kind == ShapeKind::box) {
      box_faces(w, open[k], dim, half_y, breaks, b.tris);
    } else if (dim == 2) {
      mesh_section_faces(meshes[k], inward, half_y, b.tris);
    } else {
      const auto& tm = meshes[k];
      for (const auto& t : tm.triangles) {
        const Vec3d& p = tm.points[t[0]];
        const Vec3d& q = tm.points[t[1]];
        const Vec3d& s = tm.points[t[2]];
        add_triangle(b.tris, p, q, s, inward * cross(q - p, s - p));
      }
    }
  }

  // Contacts: drop the pieces whose fluid side lies in another block's wall material.
  std::map<code_t, Surface> surfaces;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    Surface& s = surfaces[blocks[k].code];
    for (const Tri& t : blocks[k].tris) {
      const Vec3d centre = (1.0 / 3.0) * (t.a + t.b + t.c);
      Vec3d probe = centre + tol * t.n;
      if (dim == 2) probe[1] = 0;
      bool covered = false;
      for (std::size_t j = 0; j < blocks.size() && !covered; ++j)
        if (j != k && blocks[j].material->contains(probe))
          covered = !separates(scene, blocks[k].code, blocks[j].code, t.n);
      if (!covered) s.tris.push_back(t);
    }
  }
  for (auto& [code, s] : surfaces) {
    report.triangles += s.tris.size();
    if (s.tris.empty()) continue;
    for (const Tri& t : s.tris) {
      const auto a = s.mesh.add_vertex(to_point(t.a));
      const auto b = s.mesh.add_vertex(to_point(t.b));
      const auto c = s.mesh.add_vertex(to_point(t.c));
      s.mesh.add_face(a, b, c);
    }
    s.tree = std::make_unique<Tree>(faces(s.mesh).first, faces(s.mesh).second, s.mesh);
    s.tree->build();
    s.tree->accelerate_distance_queries();
    (void)s.tree->closest_point_and_primitive(to_point(s.tris[0].a));  // build lazy parts now
  }

  const std::size_t n = ps.size();
  WallNormals out;
  out.normal.assign(n, {0, 0, 0});
  out.closest.assign(n, {0, 0, 0});
  out.distance.assign(n, 0.0);
  out.ghost_offset.assign(n, {0, 0, 0});
  out.convex_edge.assign(n, 0);
  out.edge_axis.assign(n, {0, 0, 0});
  out.edge_cos.assign(n, 0.0);

  std::size_t c_face = 0, c_edge = 0, c_on = 0, c_bis = 0, c_pick = 0, c_fluid = 0, c_none = 0, c_bound = 0,
              c_convex = 0;
  const long nn = static_cast<long>(n);
#pragma omp parallel for schedule(dynamic, 256) \
    reduction(+ : c_face, c_edge, c_on, c_bis, c_pick, c_fluid, c_none, c_bound, c_convex)
  for (long i = 0; i < nn; ++i) {
    const code_t code = ps.code[i];
    if (!is_boundary(code)) continue;
    ++c_bound;
    const auto it = surfaces.find(code);
    if (it == surfaces.end() || !it->second.tree) {
      ++c_none;
      continue;
    }
    const Surface& s = it->second;
    const Vec3d x = ps.position[i];
    const Point px = to_point(x);

    // Every triangle within the nearest distance (+ tol): exact closest points per triangle.
    const auto nearest = s.tree->closest_point_and_primitive(px);
    const double d0 = std::sqrt(CGAL::squared_distance(px, nearest.first));
    const double radius = d0 + 2 * tol;
    std::vector<Mesh::Face_index> ids;
    // A box query (cheaper than a sphere); the exact distances below filter it.
    const CGAL::Bbox_3 ball(x[0] - radius, x[1] - radius, x[2] - radius, x[0] + radius, x[1] + radius,
                            x[2] + radius);
    s.tree->all_intersected_primitives(ball, std::back_inserter(ids));
    ids.push_back(nearest.second);
    std::vector<Candidate> cand;
    double d = std::numeric_limits<double>::infinity();
    for (const auto f : ids) {
      const Tri& t = s.tris[static_cast<std::size_t>(f.idx())];
      const Vec3d c = closest_on_triangle(x, t.a, t.b, t.c);
      const Vec3d cx = c - x;
      const double dc = norm(cx);
      Candidate k{c, dc, false, 0.0};
      if (dc > tol) {
        const double along = dot(cx, t.n) / dc;
        k.projection = std::abs(along) > 1 - 1e-9;
        k.alignment = along;
      }
      cand.push_back(k);
      d = std::min(d, dc);
    }
    Vec3d nrm{0, 0, 0}, closest{0, 0, 0};
    bool convex = false;
    std::vector<Vec3d> edge_faces;  // a convex edge's distinct face normals (into the fluid)
    if (d <= tol) {
      // Rule 3: on the surface, the mean of the distinct fluid normals of the faces here.
      std::vector<Vec3d> normals;
      std::vector<std::size_t> here;  // the triangles through the particle
      for (std::size_t k = 0; k < cand.size(); ++k) {
        if (cand[k].d > tol) continue;
        here.push_back(static_cast<std::size_t>(ids[k].idx()));
        const Vec3d& tn = s.tris[here.back()].n;
        bool seen = false;
        for (const Vec3d& m : normals) seen = seen || norm(m - tn) < 1e-9;
        if (!seen) normals.push_back(tn);
        if (cand[k].d <= d) closest = cand[k].c;
      }
      Vec3d sum{0, 0, 0};
      for (const Vec3d& m : normals) sum = sum + m;
      nrm = norm(sum) > 1e-9 ? (1.0 / norm(sum)) * sum : normals.front();
      // A convex edge (fluid in the outer angle): some face through the particle lies behind
      // another's plane. At a concave one (the tank's inner corner) each lies in front.
      for (std::size_t a : here)
        for (std::size_t b : here) {
          const Tri& ta = s.tris[a];
          const Tri& tb = s.tris[b];
          if (norm(ta.n - tb.n) < 1e-9) continue;
          convex = convex || dot(ta.n, (1.0 / 3.0) * (tb.a + tb.b + tb.c) - closest) < -tol;
        }
      if (convex) edge_faces = normals;
      ++c_on;
    } else {
      // Distinct closest points at distance d (within tol).
      struct Near {
        Vec3d c;
        double d;
        bool projection;
        double alignment;
      };
      std::vector<Near> near;
      for (const Candidate& k : cand) {
        if (k.d > d + tol) continue;
        bool merged = false;
        for (Near& m : near)
          if (norm(m.c - k.c) <= tol) {
            m.d = std::min(m.d, k.d);
            m.projection = m.projection || k.projection;
            m.alignment = std::max(m.alignment, k.alignment);
            merged = true;
            break;
          }
        if (!merged) near.push_back({k.c, k.d, k.projection, k.alignment});
      }
      // The one taken when no bisector applies: the nearest; among exact ties (1e-9 dp, the
      // rounding of lattice coordinates) the smallest in (x, y, z) order.
      std::sort(near.begin(), near.end(), [](const Near& a, const Near& b) { return lex_less(a.c, b.c); });
      const Near* chosen = &near.front();
      for (const Near& m : near)
        if (m.d < chosen->d - 1e-9 * dp) chosen = &m;
      bool bisector = false;
      if (near.size() > 1) {
        Vec3d sum{0, 0, 0};
        bool all_projections = true;
        for (const Near& m : near) {
          sum = sum + (1.0 / norm(m.c - x)) * (m.c - x);
          all_projections = all_projections && m.projection;
        }
        if (all_projections && norm(sum) > 1e-6) {
          // Rule 4: bisector; the ghost through the nearest crossing of the faces' planes.
          const Vec3d dir = (1.0 / norm(sum)) * sum;
          double cos_max = 0;
          for (const Near& m : near) cos_max = std::max(cos_max, dot(dir, (1.0 / norm(m.c - x)) * (m.c - x)));
          nrm = dir;
          closest = x + (d / cos_max) * dir;
          bisector = true;
          convex = true;  // inside the wall, equidistant from faces' interiors: a convex edge
          for (const Near& m : near) {
            const Vec3d u = (1.0 / norm(m.c - x)) * (m.c - x);
            bool seen = false;
            for (const Vec3d& f : edge_faces) seen = seen || norm(f - u) < 1e-9;
            if (!seen) edge_faces.push_back(u);
          }
          ++c_bis;
        } else {
          ++c_pick;
        }
      }
      if (!bisector) {
        // Rules 1 and 2: toward the closest point.
        closest = chosen->c;
        nrm = (1.0 / norm(chosen->c - x)) * (chosen->c - x);
        if (near.size() == 1) {
          if (chosen->projection) ++c_face;
          else ++c_edge;
        }
      }
      double alignment = -1;
      for (const Near& m : near) alignment = std::max(alignment, m.alignment);
      if (alignment < -1e-9) {  // on the fluid side of its surface: normal into the fluid
        nrm = -1.0 * nrm;
        ++c_fluid;
      }
    }
    if (dim == 2) {
      nrm[1] = 0;
      closest[1] = 0;
      const double len = norm(nrm);
      if (len > 0) nrm = (1.0 / len) * nrm;
    }
    out.normal[i] = nrm;
    out.closest[i] = closest;
    out.distance[i] = d;
    out.ghost_offset[i] = 2.0 * (closest - x);
    if (dim == 2) out.ghost_offset[i][1] = 0;
    if (convex && edge_faces.size() >= 2) {
      // Rule 5: the edge's axis (two faces) or none (a vertex), and cos beta = n . u_k.
      double cos_beta = 1;
      for (const Vec3d& f : edge_faces) cos_beta = std::min(cos_beta, dot(nrm, f));
      Vec3d axis{0, 0, 0};
      if (edge_faces.size() == 2) {
        axis = cross(edge_faces[0], edge_faces[1]);
        axis = (1.0 / norm(axis)) * axis;
        for (int a = 0; a < 3; ++a)  // the rounding of the lattice's coordinates: box edges stay on axes
          if (std::abs(axis[a]) < 1e-9) axis[a] = 0;
        axis = (1.0 / norm(axis)) * axis;
      }
      if (dim == 2) axis = {0, 1, 0};
      out.convex_edge[i] = 1;
      out.edge_axis[i] = axis;
      out.edge_cos[i] = cos_beta;
      ++c_convex;
    }
  }
  report.boundary = c_bound;
  report.face = c_face;
  report.edge = c_edge;
  report.on_surface = c_on;
  report.bisector = c_bis;
  report.picked = c_pick;
  report.fluid_side = c_fluid;
  report.no_surface = c_none;
  report.convex_edge = c_convex;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void pack_ghost_offsets(const WallNormals& wn, std::vector<std::array<float, 4>>& ghost,
                        std::vector<std::array<float, 4>>& edges) {
  ghost.assign(wn.ghost_offset.size(), {0, 0, 0, 0});
  edges.clear();
  std::map<std::array<float, 4>, std::size_t> index;
  for (std::size_t i = 0; i < ghost.size(); ++i) {
    for (int a = 0; a < 3; ++a) ghost[i][a] = float(wn.ghost_offset[i][a]);
    if (i >= wn.convex_edge.size() || !wn.convex_edge[i]) continue;
    // One entry per distinct edge (axis up to its sign, angle): a few per scene.
    std::array<float, 4> e{float(wn.edge_axis[i][0]), float(wn.edge_axis[i][1]), float(wn.edge_axis[i][2]),
                           float(wn.edge_cos[i])};
    for (int a = 0; a < 3; ++a) e[a] = std::abs(e[a]) < 1e-6f ? 0.0f : e[a];  // rounding; no -0
    for (int a = 0; a < 3; ++a) {  // the sign: first nonzero component positive
      if (e[a] == 0.0f) continue;
      if (e[a] < 0.0f)
        for (int b = 0; b < 3; ++b) e[b] = e[b] == 0.0f ? 0.0f : -e[b];
      break;
    }
    const auto [it, fresh] = index.emplace(e, edges.size());
    if (fresh) edges.push_back(e);
    ghost[i][3] = float(it->second + 1);
  }
}

}  // namespace breach
