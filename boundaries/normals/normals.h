// Breach: geometric wall normals, closest surface points and mDBC ghost nodes for every
// boundary particle, computed once at set-up on the host with CGAL (DESIGN.md "Boundary
// modules"; PHYSICS.md 7.2 "ghost node", 7.3 "normals and distances", 7.4 Marrone et al.
// 2011 mirrored interpolation nodes). What reaches the step loop is the plain arrays of
// WallNormals; CGAL stays in normals.cpp.
//
// Surfaces. A boundary particle belongs to the surface of all wall blocks with its particle
// code: all fixed walls together (kFixedWall), each moving body separately (kBodyBase + b).
// Every block gives triangles wound so that their normal points INTO THE FLUID, decided by
// the block's side and never by a mesh's winding:
//  * box, side "outside" (a tank): its faces except `open_faces`; fluid inside the box;
//  * box, side "inside" (an obstacle) or "solid" (a plate, the gate): the closed box surface
//    (minus open_faces for "inside"); fluid outside;
//  * mesh: the checked mesh (core/scene/mesh_geometry.h: closed, consistently oriented,
//    errors name the faces at fault), oriented to bound its volume, then flipped toward the
//    fluid by the side: "outside" inward, "inside"/"solid" outward.
// The scene's shapes are the surfaces whichever builder placed the particles: with
// build_particles (cell semantics) wall layers sit dp/2, 3dp/2, ... behind them; with
// build_particles_on_nodes the first layer lies on them.
//
// Contacts. A part of a block's surface that touches the wall material of ANOTHER block is
// removed, unless the contact can open during the run (different rigid groups, one of them
// moving): two touching fixed blocks are removed; the rising gate's underside, the bed under
// it and the side-wall strips it slides along are kept (wetted from the start). A moving
// block's face that a fixed block covers while the motion is tangential to it stays covered
// and is removed (the gate's sides against the side walls). The test is: the point pushed 1e-6 dp off the surface toward the fluid lies in the
// other block's wall material (box "outside": the shell of thickness layers*dp outside the
// box, not beyond an open face; "inside": slabs of that thickness inside the closed faces;
// "solid": the box; meshes likewise with the inside test and the distance). Box faces are
// split exactly along the other boxes' extents; mesh triangles are kept or removed whole
// (tested at the centroid).
//
// Rules (d = distance to the surface, c = the closest surface point, x_b the particle;
// ties and "on the surface" use tol = 1e-6 dp):
//  1. Face: c inside a face: n = the face normal (= (c - x_b)/d), ghost offset
//     g = 2 (c - x_b), the mirror across the face.
//  2. Edge or vertex (x_b out past an edge, e.g. the tank's bed/side-wall corner particles
//     with cell semantics, fluid in the inner angle): n = (c - x_b)/d, the direction to the
//     edge (the bisector (1,0,1)/sqrt2 at a right-angled edge, (1,1,1)/sqrt3 at a corner),
//     g = 2 (c - x_b): the ghost is the point mirror through the edge and lands on the
//     bisector inside the fluid, (dp/2, dp/2) from the edge for the first-layer corner.
//  3. On the surface (d < tol; node semantics): n = the normalised mean of the distinct
//     fluid normals of the faces within tol (the face normal; the bisector on an edge; a
//     side wall's top row by an open face keeps its horizontal normal, since an open face
//     has no surface), g = 2 (c - x_b) ~ 0.
//  4. Equidistant faces (several distinct closest points within tol, e.g. a particle in a
//     corner of a solid plate where the fluid sits in the outer angle, the gate's top
//     corners): when every closest point is a face projection, n = the normalised sum of
//     the directions u_k to them (the bisector) and the ghost goes through the nearest point
//     where that ray meets the faces' planes, t = d / max_k(n.u_k), closest = x_b + t n,
//     g = 2 t n: for a right-angled edge, the point mirror through the edge (Marrone,
//     PHYSICS.md 7.3). When the directions cancel (the mid-plane row of a plate with an odd
//     number of rows) or some closest point is an edge, the nearest of them is taken, as in
//     rules 1-2; among exact ties (within 1e-9 dp) the one smallest in (x, y, z) order
//     (deterministic, arbitrary).
//  With contacts removed, the gate's lower edge follows rule 1 on its wetted face: the
//  first-row particle at (x0 + dp/2, dp/2) by the upstream face x = x0 gets n = (-1,0,0)
//  and its ghost at (x0 - dp/2, dp/2), in the fluid next to the bed; the bed particles under
//  the gate point (rule 2) to the nearest edge of the wetted bed beside it. Rule 1 and 2
//  give closest = the true closest point and distance = |closest - x_b|; rule 4 gives the
//  true distance d and closest = the point the ghost mirrors through. Always
//  ghost_offset = 2 (closest - x_b) and x_ghost = x_b + ghost_offset.
//  A particle on the fluid side of its nearest face (only a malformed scene gives one) keeps
//  the mirror ghost, its normal is flipped into the fluid, and NormalsReport counts it.
//  5. Convex edges: convex_edge marks a particle whose closest point is an edge or vertex
//     with the fluid in the outer angle: rule 4's bisector (the gate's lower and top corners),
//     and rule 3 where a face through the particle lies behind another's plane. There the
//     surface is not the plane through `closest` with normal `normal`, which reaches into the
//     fluid in front of the faces. edge_axis is the edge's direction (unit; zero at a vertex of
//     three or more faces; (0, 1, 0) in 2D) and edge_cos = cos beta, beta the angle between
//     `normal` and each face's normal (1/sqrt2 at a right-angled edge). With these the
//     wall-contact clamp measures the distance to the two faces (boundaries/contact/clamp.h).
//     Rule 2's edges (fluid in the inner angle, the tank's corners) are concave and not
//     marked: there the plane lies behind both faces.
//
// 2D (domain.dim = 2): box sections and mesh sections by y = 0 are extruded over a large y
// range, so closest points stay at y = 0; normal, closest point and offset have y = 0.
//
// Moving bodies: Breach moves bodies by translation only (piecewise-constant velocity), so
// normal and ghost offset are invariant and are computed once, in the set-up position; the
// ghost node moves with its particle. Rotations are not supported. Contacts that open
// (the gate's underside, the bed under it) are wetted from the start.
//
// Cost: O(T log T) to build one AABB tree (T triangles) per code, then per particle one
// closest-point query and one small box query, O(N log T), OpenMP-parallel.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "core/scene/geometry.h"
#include "core/scene/scene.h"

namespace breach {

// Index = particle id (the order of ParticleSet); entries of fluid particles are zero.
struct WallNormals {
  std::vector<Vec3d> normal;        // unit, into the fluid
  std::vector<Vec3d> closest;       // closest surface point (rule 4: where the ghost mirrors), m
  std::vector<double> distance;     // distance to the surface, m, >= 0
  std::vector<Vec3d> ghost_offset;  // x_ghost - x_b = 2 (closest - x_b), m
  std::vector<unsigned char> convex_edge;  // 1: closest is a convex edge or vertex (rule 5)
  std::vector<Vec3d> edge_axis;            // rule 5: the edge's unit direction (0: a vertex)
  std::vector<double> edge_cos;            // rule 5: cos of the angle between normal and faces
};

// What the rules did, for logs and tests.
struct NormalsReport {
  std::size_t boundary = 0;    // boundary particles handled
  std::size_t face = 0;        // rule 1
  std::size_t edge = 0;        // rule 2
  std::size_t on_surface = 0;  // rule 3
  std::size_t bisector = 0;    // rule 4, bisector
  std::size_t picked = 0;      // rule 4, one of the equidistant points taken
  std::size_t fluid_side = 0;  // particles on the fluid side of their surface (scene problem)
  std::size_t no_surface = 0;  // particles whose code has no wetted surface at all (zeros)
  std::size_t convex_edge = 0; // rule 5: closest point on a convex edge or vertex
  std::size_t triangles = 0;   // wetted triangles, all codes
  double seconds = 0;          // wall time of compute_wall_normals
};

// The ghost offsets as the step loop takes them: xyz g_b, and w = k + 1 where the closest
// point lies on convex edge k of `edges`, 0 elsewhere; `edges` the distinct convex edges
// (unit axis, or 0 at a vertex; cos beta in [3]), read by the wall-contact clamp
// (boundaries/contact/clamp.h wall_distance).
void pack_ghost_offsets(const WallNormals& wn, std::vector<std::array<float, 4>>& ghost,
                        std::vector<std::array<float, 4>>& edges);

// Throws SceneError for an unreadable or invalid mesh (key "wall[k].file") or an unknown body.
WallNormals compute_wall_normals(const Scene& scene, const ParticleSet& particles);
WallNormals compute_wall_normals(const Scene& scene, const ParticleSet& particles, NormalsReport& report);

}  // namespace breach
