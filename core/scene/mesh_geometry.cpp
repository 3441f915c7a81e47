// Breach: lattice nodes selected by a closed triangle mesh, with CGAL (semantics in
// geometry.h). CGAL stays in this file: no header that CUDA code includes sees it.
#include "core/scene/mesh_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

namespace breach::detail {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Segment = K::Segment_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Side = CGAL::Side_of_triangle_mesh<Mesh, K>;
using FaceTree = Side::AABB_tree;
using SegIt = std::vector<Segment>::const_iterator;
using SegTree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_segment_primitive<K, SegIt>>>;
using Index3 = std::array<long, 3>;

[[noreturn]] void fail(const Scene& scene, const std::string& key, const std::string& what) {
  throw SceneError(scene.file, 0, key, what);
}

// Edge-by-edge check of a polygon soup, naming faces (0-based, in file order after the repair
// dropped degenerate or duplicate faces) so that a user can find them in the file.
struct EdgeReport {
  std::string bad_orientation;  // faces with an edge used by > 2 faces or twice in one direction
  std::string border;           // faces with an edge used once (next to a hole)
  std::size_t n_border = 0;
};

EdgeReport check_edges(const std::vector<Point>& points, const std::vector<std::vector<std::size_t>>& polygons) {
  struct Use { std::size_t face; bool forward; };
  std::map<std::pair<std::size_t, std::size_t>, std::vector<Use>> edges;
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& poly = polygons[f];
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const std::size_t a = poly[i], b = poly[(i + 1) % poly.size()];
      edges[{std::min(a, b), std::max(a, b)}].push_back({f, a < b});
    }
  }
  std::map<std::size_t, std::size_t> bad, open;  // face -> number of such edges
  EdgeReport r;
  for (const auto& [e, uses] : edges) {
    if (uses.size() == 1) {
      ++r.n_border;
      ++open[uses[0].face];
    } else if (uses.size() > 2 || uses[0].forward == uses[1].forward) {
      for (const Use& u : uses) ++bad[u.face];
    }
  }
  const auto describe = [&](const std::map<std::size_t, std::size_t>& faces) {
    std::vector<std::pair<std::size_t, std::size_t>> v(faces.begin(), faces.end());
    // A face flipped by mistake has all its edges in conflict: most conflicting edges first.
    std::stable_sort(v.begin(), v.end(), [&](const auto& x, const auto& y) {
      return double(x.second) / polygons[x.first].size() > double(y.second) / polygons[y.first].size();
    });
    std::string s;
    const std::size_t shown = std::min<std::size_t>(v.size(), 6);
    for (std::size_t k = 0; k < shown; ++k) {
      const auto& poly = polygons[v[k].first];
      s += (k ? "; " : "") + std::string("face ") + std::to_string(v[k].first) + " (" + std::to_string(v[k].second) +
           " of " + std::to_string(poly.size()) + " edges, vertices";
      for (std::size_t i : poly) {
        const Point& p = points[i];
        std::ostringstream o;
        o << " (" << p.x() << ", " << p.y() << ", " << p.z() << ")";
        s += o.str();
      }
      s += ")";
    }
    if (v.size() > shown) s += "; and " + std::to_string(v.size() - shown) + " more";
    return s;
  };
  r.bad_orientation = bad.empty() ? "" : describe(bad);
  r.border = open.empty() ? "" : describe(open);
  return r;
}

Mesh load_mesh(const Scene& scene, const Shape& shape, const std::string& key) {
  const std::string path = resolve_mesh_path(scene, shape.mesh_file);
  if (shape.mesh_file.empty()) fail(scene, key, "a mesh shape needs a mesh file");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    fail(scene, key, "mesh '" + path + "' does not exist or is not a file");

  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  try {
    ok = CGAL::IO::read_polygon_soup(path, points, polygons);
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok || polygons.empty())
    fail(scene, key, "cannot read mesh '" + path + "' (ASCII/binary STL or OFF expected)");

  PMP::repair_polygon_soup(points, polygons);
  if (polygons.empty()) fail(scene, key, "mesh '" + path + "' has no valid face");
  const EdgeReport edges = check_edges(points, polygons);
  if (!edges.bad_orientation.empty() || !PMP::is_polygon_soup_a_polygon_mesh(polygons))
    fail(scene, key,
         "mesh '" + path +
             "' is not a consistently oriented 2-manifold (an edge is shared by more than two "
             "faces or by two faces with the same orientation)" +
             (edges.bad_orientation.empty() ? std::string("; every edge is fine, so a vertex is non-manifold")
                                            : "; faces with such edges (most suspect first): " +
                                                  edges.bad_orientation));
  if (!edges.border.empty())
    fail(scene, key,
         "mesh '" + path + "' is not closed: " + std::to_string(edges.n_border) +
             " border edges; faces along the holes: " + edges.border);

  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if (!CGAL::is_triangle_mesh(mesh)) PMP::triangulate_faces(mesh);

  std::size_t border = 0;
  for (auto h : mesh.halfedges())
    if (mesh.is_border(h)) ++border;
  if (border > 0)
    fail(scene, key,
         "mesh '" + path + "' is not closed: " + std::to_string(border) + " border edges");

  const double s = shape.mesh_scale;
  const Vec3d& o = shape.mesh_offset;
  if (!(s > 0)) fail(scene, key, "mesh_scale must be > 0");
  for (auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    mesh.point(v) = Point(s * p.x() + o[0], s * p.y() + o[1], s * p.z() + o[2]);
  }
  if (PMP::does_self_intersect(mesh))
    fail(scene, key, "mesh '" + path + "' self-intersects");
  return mesh;
}

// Segments of the section of the mesh by the plane y = 0 (2D distances).
std::vector<Segment> section_y0(const Mesh& mesh) {
  std::vector<Segment> segs;
  for (auto f : mesh.faces()) {
    std::array<Point, 3> v;
    int n = 0;
    for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      if (n < 3) v[n] = mesh.point(mesh.target(h));
      ++n;
    }
    if (n != 3) continue;
    std::vector<Point> cut;
    int on = 0;
    for (int a = 0; a < 3; ++a) {
      const Point& p = v[a];
      const Point& q = v[(a + 1) % 3];
      if (p.y() == 0) {
        cut.push_back(p);
        ++on;
      } else if ((p.y() < 0 && q.y() > 0) || (p.y() > 0 && q.y() < 0)) {
        const double t = p.y() / (p.y() - q.y());
        cut.emplace_back(p.x() + t * (q.x() - p.x()), 0.0, p.z() + t * (q.z() - p.z()));
      }
    }
    if (on == 3) {  // face lying in the plane: its edges
      for (int a = 0; a < 3; ++a) segs.emplace_back(v[a], v[(a + 1) % 3]);
    } else if (cut.size() == 2 && cut[0] != cut[1]) {
      segs.emplace_back(cut[0], cut[1]);
    }
  }
  return segs;
}

}  // namespace

std::string resolve_mesh_path(const Scene& scene, const std::string& file) {
  std::filesystem::path p(file);
  if (p.is_relative() && !scene.directory.empty()) p = std::filesystem::path(scene.directory) / p;
  return p.lexically_normal().string();
}

TriangleMesh load_triangle_mesh(const Scene& scene, const Shape& shape, const std::string& key) {
  Mesh mesh = load_mesh(scene, shape, key);
  PMP::orient_to_bound_a_volume(mesh);  // every closed component outward (nested ones inward)
  TriangleMesh out;
  std::vector<std::size_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 0);
  for (auto v : mesh.vertices()) {
    index[v.idx()] = out.points.size();
    const Point& p = mesh.point(v);
    out.points.push_back({p.x(), p.y(), p.z()});
  }
  for (auto f : mesh.faces()) {
    std::array<std::size_t, 3> t{};
    int n = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      if (n < 3) t[n++] = index[v.idx()];
    out.triangles.push_back(t);
  }
  return out;
}

std::vector<Vec3d> mesh_lattice_nodes(const Scene& scene, const Shape& shape, MeshRegion region,
                                      int layers, const std::string& key) {
  const Mesh mesh = load_mesh(scene, shape, key);
  const double dp = scene.run.dp;
  const bool two_d = scene.domain.dim == 2;
  const double tol = 1e-6 * dp;
  const double band = region == MeshRegion::inside ? 0.0 : (layers - 0.5) * dp;
  const Vec3d& o = scene.domain.min;

  FaceTree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.build();
  tree.accelerate_distance_queries();
  const Side side(tree);

  std::vector<Segment> segs;
  SegTree seg_tree;
  if (two_d) {
    segs = section_y0(mesh);
    if (!segs.empty()) {
      seg_tree.insert(segs.begin(), segs.end());
      seg_tree.build();
      seg_tree.accelerate_distance_queries();
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  auto distance = [&](const Point& p) -> double {
    if (two_d) return segs.empty() ? inf : std::sqrt(seg_tree.squared_distance(p));
    return std::sqrt(tree.squared_distance(p));
  };
  // Warm up lazily built structures before the parallel loop.
  {
    const Point p(o[0], 0, o[2]);
    (void)distance(p);
    (void)side(p);
  }

  // Node index ranges covering the mesh bounding box, widened by the band.
  const CGAL::Bbox_3 bb = PMP::bbox(mesh);
  const double bmin[3] = {bb.xmin() - band, bb.ymin() - band, bb.zmin() - band};
  const double bmax[3] = {bb.xmax() + band, bb.ymax() + band, bb.zmax() + band};
  long lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = static_cast<long>(std::ceil((bmin[a] - o[a]) / dp - 1e-6));
    hi[a] = static_cast<long>(std::floor((bmax[a] - o[a]) / dp + 1e-6));
  }
  if (two_d) {
    if (bb.ymin() > 0 || bb.ymax() < 0) return {};
    lo[1] = hi[1] = 0;
  }
  for (int a = 0; a < 3; ++a)
    if (hi[a] < lo[a]) return {};

  auto coord = [&](int a, long i) { return (two_d && a == 1) ? 0.0 : o[a] + i * dp; };
  auto node = [&](long i, long j, long k) { return Point(coord(0, i), coord(1, j), coord(2, k)); };

  constexpr long B = 8;
  long nb[3];
  for (int a = 0; a < 3; ++a) nb[a] = (hi[a] - lo[a]) / B + 1;
  const long n_blocks = nb[0] * nb[1] * nb[2];
  std::vector<std::vector<Index3>> found(static_cast<std::size_t>(n_blocks));

#pragma omp parallel for schedule(dynamic, 4)
  for (long b = 0; b < n_blocks; ++b) {
    const long bi = b % nb[0], bj = (b / nb[0]) % nb[1], bk = b / (nb[0] * nb[1]);
    const long i0 = lo[0] + bi * B, i1 = std::min(hi[0], i0 + B - 1);
    const long j0 = lo[1] + bj * B, j1 = std::min(hi[1], j0 + B - 1);
    const long k0 = lo[2] + bk * B, k1 = std::min(hi[2], k0 + B - 1);
    const Point c((coord(0, i0) + coord(0, i1)) / 2, (coord(1, j0) + coord(1, j1)) / 2,
                  (coord(2, k0) + coord(2, k1)) / 2);
    const double r = 0.5 * dp *
                     std::sqrt(double((i1 - i0) * (i1 - i0) + (j1 - j0) * (j1 - j0) +
                                      (k1 - k0) * (k1 - k0))) + tol;
    const double dc = distance(c);
    auto& out = found[static_cast<std::size_t>(b)];
    if (region == MeshRegion::inside) {
      if (dc > r + tol) {  // the whole block lies on one side of the surface
        if (side(c) == CGAL::ON_UNBOUNDED_SIDE) continue;
        for (long k = k0; k <= k1; ++k)
          for (long j = j0; j <= j1; ++j)
            for (long i = i0; i <= i1; ++i) out.push_back({i, j, k});
        continue;
      }
      for (long k = k0; k <= k1; ++k)
        for (long j = j0; j <= j1; ++j)
          for (long i = i0; i <= i1; ++i) {
            const Point p = node(i, j, k);
            if (side(p) != CGAL::ON_UNBOUNDED_SIDE || distance(p) <= tol) out.push_back({i, j, k});
          }
      continue;
    }
    if (dc - r > band) continue;  // no node of the block is within the band
    for (long k = k0; k <= k1; ++k)
      for (long j = j0; j <= j1; ++j)
        for (long i = i0; i <= i1; ++i) {
          const Point p = node(i, j, k);
          const double d = distance(p);
          if (d > band) continue;
          bool keep = d <= tol;
          if (!keep) {
            const bool outside = side(p) == CGAL::ON_UNBOUNDED_SIDE;
            keep = (region == MeshRegion::shell_outside) == outside;
          }
          if (keep) out.push_back({i, j, k});
        }
  }

  std::vector<Index3> all;
  for (auto& f : found) all.insert(all.end(), f.begin(), f.end());
  std::sort(all.begin(), all.end(), [](const Index3& a, const Index3& b) {
    if (a[2] != b[2]) return a[2] < b[2];
    if (a[1] != b[1]) return a[1] < b[1];
    return a[0] < b[0];
  });
  std::vector<Vec3d> nodes;
  nodes.reserve(all.size());
  for (const auto& n : all) nodes.push_back({coord(0, n[0]), coord(1, n[1]), coord(2, n[2])});
  return nodes;
}

}  // namespace breach::detail
