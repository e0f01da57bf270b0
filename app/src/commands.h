// The subcommands of the `skylit` command line. Each lives in its own cmd_*.cpp and
// registers itself on the root CLI11 app; its callback stores the exit code in `exitCode`.
// Conventions every command follows: bad user input throws skylit::InputError (main
// prints it and exits 2); usage errors are CLI11 errors (main exits 2 with the help hint);
// results go to stdout, progress and diagnostics to stderr.
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>

namespace skylit::app {

void registerBenchCommand(CLI::App& root, int& exitCode);       // cmd_bench.cpp
void registerSunCommand(CLI::App& root, int& exitCode);         // cmd_sun.cpp
void registerTrajectoryCommand(CLI::App& root, int& exitCode);  // cmd_trajectory.cpp
void registerRunCommand(CLI::App& root, int& exitCode);         // cmd_run.cpp: run and profile
void registerListenCommand(CLI::App& root, int& exitCode);      // cmd_listen.cpp
void registerViewCommand(CLI::App& root, int& exitCode);        // cmd_view.cpp: the GLFW window

// Where the embedded scene's models/ paths are resolved (cmd_run.cpp; `view` shares it).
std::filesystem::path embeddedBaseDir();

}  // namespace skylit::app
