// Breach: `breach bench` (issue 5), the throughput table of named benchmark scenes.
//   breach bench [--backend auto|cpu|cuda] [--steps N] [--warmup W] [--only a,b,...]
//                [--csv FILE] [--list]
// Each benchmark builds its scene (set-up not timed), runs W warm-up steps, then N timed
// steps, and reports particles, steps, wall seconds, particle-steps per second
// (particles x steps / wall seconds), ms per step, bytes per particle and the device.
// The table goes to stdout, the same rows to FILE as CSV (default bench.csv).
// Exit codes (in exit_code, set by the callback): 0 success, 1 failure, 2 bad input.
#pragma once

#include <CLI/CLI.hpp>

namespace breach {

void add_bench_command(CLI::App& app, int& exit_code);

}  // namespace breach
