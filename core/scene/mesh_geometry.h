// Breach: lattice nodes selected by a closed triangle mesh (STL/OFF). The implementation
// uses CGAL and lives in mesh_geometry.cpp only; this header is CGAL-free. Semantics are
// documented in geometry.h.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "core/scene/scene.h"

namespace breach::detail {

enum class MeshRegion {
  inside,         // every node inside or on the surface (fluid, solid walls)
  shell_outside,  // nodes outside or on the surface with distance <= (layers - 0.5)*dp
  shell_inside,   // nodes inside or on the surface with distance <= (layers - 0.5)*dp
};

// The mesh file path of `shape`, resolved against scene.directory when relative.
std::string resolve_mesh_path(const Scene& scene, const std::string& file);

// A checked mesh as plain arrays: the mesh of `shape` read, repaired, checked (closed,
// consistently oriented 2-manifold, no self-intersection; errors as SceneError on `key`,
// naming the faces at fault), triangulated, scaled and offset like for the lattice fill, and
// oriented so that every closed component bounds its volume (outward normals, by the
// counter-clockwise rule; a component nested inside another is oriented inward).
struct TriangleMesh {
  std::vector<Vec3d> points;                         // m
  std::vector<std::array<std::size_t, 3>> triangles;  // indices into points
};
TriangleMesh load_triangle_mesh(const Scene& scene, const Shape& shape, const std::string& key);

// Nodes domain.min + (i,j,k)*dp (j = 0 and y = 0 in 2D) selected by `region`, ordered by
// (k, j, i) lexicographically. `key` names the block's file key in errors.
std::vector<Vec3d> mesh_lattice_nodes(const Scene& scene, const Shape& shape, MeshRegion region,
                                      int layers, const std::string& key);

}  // namespace breach::detail
