// Runs a shell command line for the end-to-end tests of the `skylit` binary and collects
// what it printed (stdout and stderr together) and its exit code (128 + the signal when a
// signal ended it, -1 when it could not be started). Header-only.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace skylit::testing {

struct ShellResult {
    int exitCode = -1;
    std::string output;  // stdout and stderr together
};

inline ShellResult shell(const std::string& command) {
    ShellResult r;
    std::FILE* p = popen((command + " 2>&1").c_str(), "r");
    if (!p) return r;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
    const int status = pclose(p);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return r;
}

}  // namespace skylit::testing
