// Breach: the `breach rheology` commands (issue 3), for the command line in core/app/main.cpp.
//   breach rheology fit FLOWCURVE.csv --law herschel-bulkley|bingham|power-law
//   breach rheology curve --law NAME --param tau_y=57.12 --param K=15.35 --param n=0.42
//                         [--param m=...] [--eta-max X] [--rate-min 1e-3] [--rate-max 1e3]
//                         [--points 200] --out DIR [--no-plot]
// Exit codes, written to exit_code by the subcommand's callback during app.parse(): 0 success,
// 1 failure (I/O, plotting), 2 bad input (flow-curve file, law or parameter). Wiring in main():
//   int rheology_exit = 0;
//   add_rheology_commands(app, rheology_exit);
//   CLI11_PARSE(app, argc, argv);
//   if (app.got_subcommand("rheology")) return rheology_exit;
#pragma once

#include <CLI/CLI.hpp>

namespace breach {

void add_rheology_commands(CLI::App& app, int& exit_code);

}  // namespace breach
