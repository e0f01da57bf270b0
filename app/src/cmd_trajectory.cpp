// Placeholder registration for 'skylit trajectory' until its issue lands; it says so when run.
#include <cstdio>

#include "commands.h"

namespace skylit::app {

void registerTrajectoryCommand(CLI::App& root, int& exitCode) {
    auto* sub = root.add_subcommand("trajectory", "(not built yet)");
    sub->allow_extras();
    sub->callback([&exitCode] {
        std::fprintf(stderr, "skylit trajectory: not built yet\n");
        exitCode = 1;
    });
}

}  // namespace skylit::app
