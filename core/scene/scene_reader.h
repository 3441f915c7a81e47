// Breach: read a scene file (TOML) into a checked Scene. cases/README.md is the reference
// of every key; this header is the whole public interface.
#pragma once

#include <string>
#include <vector>

#include "core/scene/scene.h"

namespace breach {

// Reads and checks the scene at `path`. `overrides` are `--set` strings "dotted.key=value"
// (for example "run.dp=0.005", "physics.kernel=cubic", "wall.0.layers=3"); they are applied
// to the TOML document, in order, before it is checked, so an override is checked exactly
// like a value in the file. Every problem (unreadable file, TOML syntax, unknown key, wrong
// type or range, missing key, bad override) throws SceneError naming the file, the 1-based
// line (0 when there is none, e.g. for an override: file "--set"), the full dotted key
// (e.g. "wall[1].layers") and what was expected.
Scene read_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// Same, from the text of a scene. `name_for_errors` stands for the file: it is used in error
// messages and Scene::file, its folder resolves mesh paths and its stem is the default name.
Scene read_scene_string(const std::string& text, const std::string& name_for_errors,
                        const std::vector<std::string>& overrides = {});

}  // namespace breach
