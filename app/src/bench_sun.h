// `skylit bench sun`: accuracy and speed of each sun tier in one run (see bench_sun.cpp).
#pragma once

#include <CLI/CLI.hpp>

namespace skylit::app {

// Adds the `sun` subcommand to `skylit bench`; its callback stores the exit code.
void addBenchSunSubcommand(CLI::App& bench, int& exitCode);

}  // namespace skylit::app
