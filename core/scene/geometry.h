// Breach: turn the geometry blocks of a checked scene into particles on a lattice.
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

}  // namespace breach
