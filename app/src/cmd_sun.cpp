// Placeholder registration for 'skylit sun' until its issue lands; it says so when run.
#include <cstdio>

#include "commands.h"

namespace skylit::app {

void registerSunCommand(CLI::App& root, int& exitCode) {
    auto* sub = root.add_subcommand("sun", "(not built yet)");
    sub->allow_extras();
    sub->callback([&exitCode] {
        std::fprintf(stderr, "skylit sun: not built yet\n");
        exitCode = 1;
    });
}

}  // namespace skylit::app
