// Breach: turn the geometry blocks of a checked scene into particles on a lattice.
//
// Scene boxes are SURFACES, with cell semantics: a particle stands for a cell of edge dp.
//  * A fluid box [min, max] (or a solid wall box) is filled with the cell centres
//    min + (i + 1/2) dp: a box of length k dp holds k particles per axis.
//  * A wall box with side "outside" has its first layer dp/2 outside the box faces and
//    further layers dp apart outward; side "inside" the first layer dp/2 inside.
//  So the wall surface lies midway between the first wall layer and the first fluid layer,
//  fluid and wall particles are dp apart, and a scene keeps its geometry when dp changes
//  (--set run.dp=...). The mesh lattice is anchored at domain.min + dp/2.
// build_particles converts these surfaces to node boxes and calls build_particles_on_nodes,
// whose semantics (on node boxes) follow:
//
// Semantics of build_particles_on_nodes (dp = scene.run.dp, dim = scene.domain.dim, eps = 1e-6*dp):
//
//  * 2D: every particle has y = 0; boxes are treated as their x-z section (y ignored),
//    meshes are cut by the plane y = 0 (inside tests are done in 3D on that plane,
//    distances are measured to the section curve).
//  * Fluid box: nodes min + (i,j,k)*dp, i = 0..floor((max-min)/dp + 1e-6) per axis
//    (j = 0 only in 2D). A box smaller than dp along an axis still gets one node row.
//  * Fluid mesh: nodes domain.min + (i,j,k)*dp inside the closed mesh (scaled by
//    mesh_scale, then translated by mesh_offset). A node on the surface (within eps)
//    counts as inside.
//  * Wall box, side "outside": `layers` rows, the first ON the box faces, the others
//    outward at dp spacing; the shell is closed (edges and corners filled) except at the
//    `open_faces` ("+z" etc.; "+y"/"-y" are ignored in 2D). At an open face the nodes
//    beyond the face plane and the lid (nodes on the plane strictly inside the box in the
//    other axes) are dropped, so the side walls keep their top edge row. Along each axis
//    the in-box coordinates are min + i*dp; when max-min is not a multiple of dp the last
//    row is moved onto max (or added on max when the gap is >= dp/2), so rows always lie
//    on the faces.
//  * Wall box, side "inside": same coordinates, rows on the faces and (layers-1) rows
//    inward (nodes within (layers-1)*dp + eps of a face that is not open).
//  * Wall box, side "solid": every node min + i*dp of the box, like a fluid box.
//  * Wall mesh (lattice anchored at domain.min): side "outside" keeps nodes outside or on
//    the surface with distance d <= (layers - 0.5)*dp; side "inside" the same inside;
//    side "solid" every node inside or on the surface. open_faces is an error for meshes
//    and for side "solid".
//  * Meshes: STL (ASCII or binary) or OFF (also whatever CGAL::IO::read_polygon_soup reads
//    by extension: OBJ, PLY). Relative paths are resolved against scene.directory. The
//    mesh must be a consistently oriented, closed (no border edge), non-self-intersecting
//    2-manifold; polygons are triangulated. Either global orientation is accepted (the
//    inside test counts ray crossings). Otherwise a SceneError with key "fluid[k].file" or
//    "wall[k].file" (k 0-based) is thrown; an unreadable or missing file likewise.
//  * Codes: fluid kFluid; wall with `body` -> kBodyBase + index of the body in
//    scene.bodies (body_names mirrors scene.bodies); other walls kFixedWall.
//  * Dedup: a wall particle coinciding (within eps) with an earlier wall particle (same or
//    earlier block) is dropped; the same among fluid particles.
//  * Walls win: a fluid node closer than 0.5*dp to any wall particle is dropped.
//  * Order: all fluid (block order) first, then walls in block order.
//  * Errors (SceneError): dp <= 0 ("run.dp"), layers < 1 ("wall[k].layers"), unknown side
//    ("wall[k].side"), unknown open face ("wall[k].open_faces"), unknown body
//    ("wall[k].body"), dim not 2 or 3 ("domain.dim").
//  * Cost: O(N) hashing; mesh inside tests only near the surface (blocks of 8^3 nodes far
//    from it share one test), OpenMP-parallel.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/exec/hd.h"
#include "core/scene/scene.h"

namespace breach {

// Host-side particle set produced once at set-up. Index = particle id.
struct ParticleSet {
  std::vector<Vec3d> position;        // m
  std::vector<code_t> code;           // kFluid, kFixedWall or kBodyBase + body index
  std::vector<std::string> body_names;  // body index -> scene [[body]] name
  std::size_t n_fluid = 0, n_wall = 0, n_body = 0;
  std::size_t size() const { return position.size(); }
};

// Builds the particles of every [[fluid]] and [[wall]] block (boxes and STL/OFF meshes).
// Lattice nodes of a block are min + i*dp (boxes) or nodes of the dp lattice anchored at the
// domain minimum (meshes). A node claimed by a wall is never also fluid (walls win).
// Throws SceneError for a missing or unreadable mesh, naming the file and the block.
ParticleSet build_particles(const Scene& scene);
// The same on node boxes (the lattice semantics below); tests and tools that place nodes
// exactly use it.
ParticleSet build_particles_on_nodes(const Scene& scene);

}  // namespace breach
