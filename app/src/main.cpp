// The `skylit` command line: parses the subcommand and maps errors to exit codes
// (0 success, 1 a failed check or internal error, 2 bad input or bad usage).
#include <cstdio>
#include <exception>

#include "base/error.h"
#include "commands.h"

int main(int argc, char** argv) {
    CLI::App root{
        "skylit: a scene module for flight and VR simulation.\n"
        "A CPU light-texture renderer, the sun from geodetic position and UTC, and replay of\n"
        "recorded flights. Run 'skylit SUBCOMMAND --help' for each command's options."};
    root.require_subcommand(1);
    // Usage errors read like every other error: "skylit: error: <option>: <what>".
    root.failure_message([](const CLI::App* app, const CLI::Error& e) {
        return "skylit: error: " + CLI::FailureMessage::simple(app, e);
    });
    root.set_version_flag("--version", "skylit 0.1.0");
    int exitCode = 0;
    skylit::app::registerBenchCommand(root, exitCode);
    skylit::app::registerSunCommand(root, exitCode);
    skylit::app::registerTrajectoryCommand(root, exitCode);
    skylit::app::registerRunCommand(root, exitCode);
    skylit::app::registerListenCommand(root, exitCode);
    skylit::app::registerViewCommand(root, exitCode);
    try {
        root.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return root.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return root.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return root.exit(e);
    } catch (const CLI::ParseError& e) {
        root.exit(e);
        return 2;
    } catch (const skylit::InputError& e) {
        std::fprintf(stderr, "skylit: error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "skylit: internal error: %s\n", e.what());
        return 1;
    }
    return exitCode;
}
