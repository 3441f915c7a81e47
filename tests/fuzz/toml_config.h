// Breach: toml++ configuration of fuzz_scene_reader, forced into each of its sources
// (tests/fuzz/CMakeLists.txt). Header-only, so that the parser is instrumented (the Debian
// package's shared library is not). TOML_ASSERT is a no-op, as in the library Breach links:
// that one is built with NDEBUG by GCC, which has no __builtin_assume, so its internal
// assertions neither check nor assume anything. Clang with NDEBUG would turn them into
// __builtin_assume, and toml++ 3.3.0 has one that does not hold (parse_key() reached on
// "[(": upstream marzer/tomlplusplus PR #301); the fuzz target is built without NDEBUG
// and this definition instead.
#pragma once
#define TOML_HEADER_ONLY 1
#define TOML_ASSERT(expr) static_cast<void>(0)
