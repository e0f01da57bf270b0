// The hostile corpus end to end: tests/data/hostile/make_corpus.py writes files that once
// crashed, hung, wrapped or exhausted skylit (one per class of fault), and this test runs
// the built `skylit` on each, as a user would, under a 2 GiB address-space limit and a
// 20 s timeout. Every case must end with its expected exit code (0: loaded, with what was
// dropped counted; 2: refused; 3: `profile` missed its frame budget), never a signal, a
// timeout or exit 1 ("internal error"), and its output must hold the case's token: the file
// and line, the limit, or the --set option that was at fault.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "shell.h"

namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
// A sanitizer reserves terabytes of address space for its shadow, so the address-space
// limit cannot apply; its own allocator limit stands in. It also runs about 3x slower.
constexpr bool kSanitized = true;
constexpr int kTimeoutS = 60;
#else
constexpr bool kSanitized = false;
constexpr int kTimeoutS = 20;
#endif
constexpr rlim_t kAddressSpaceBytes = rlim_t{2} << 30;

struct Outcome {
    int exitCode = -1;  // -1: a signal or the timeout ended it
    int signal = 0;
    bool timedOut = false;
    std::string output;
};

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
    for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
        s.replace(p, from.size(), to);
    return s;
}

Outcome runLimited(const std::vector<std::string>& args, const std::filesystem::path& log) {
    Outcome o;
    const pid_t pid = ::fork();
    if (pid == 0) {
        if (!kSanitized) {
            const rlimit as{kAddressSpaceBytes, kAddressSpaceBytes};
            ::setrlimit(RLIMIT_AS, &as);
        }
        const rlimit core{0, 0};
        ::setrlimit(RLIMIT_CORE, &core);
        std::FILE* f = std::fopen(log.c_str(), "w");
        if (!f) ::_exit(126);
        ::dup2(::fileno(f), 1);
        ::dup2(::fileno(f), 2);
        std::vector<char*> argv;
        std::string bin = SKYLIT_BIN;
        argv.push_back(bin.data());
        std::vector<std::string> copy = args;
        for (auto& a : copy) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(bin.c_str(), argv.data());
        ::_exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kTimeoutS);
    int status = 0;
    while (true) {
        const pid_t r = ::waitpid(pid, &status, WNOHANG);
        if (r == pid) break;
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            o.timedOut = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (!o.timedOut && WIFEXITED(status)) o.exitCode = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
    std::ifstream in(log, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    o.output = ss.str();
    return o;
}

}  // namespace

TEST(HostileCorpus, EveryCaseExitsCleanlyWithItsLocation) {
    const auto dir = std::filesystem::temp_directory_path() / ("skylit-hostile-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto gen = skylit::testing::shell("python3 " SKYLIT_TEST_DATA "/hostile/make_corpus.py " + dir.string());
    ASSERT_EQ(gen.exitCode, 0) << gen.output;
    std::ifstream cases(dir / "cases.tsv");
    ASSERT_TRUE(cases);
    std::string line;
    int n = 0;
    while (std::getline(cases, line)) {
        if (line.empty()) continue;
        std::vector<std::string> f;
        std::stringstream ls(line);
        for (std::string cell; std::getline(ls, cell, '\t');) f.push_back(cell);
        ASSERT_GE(f.size(), 4u) << line;
        const std::string& name = f[0];
        const std::string& expect = f[1];  // "0", "2", "0|2" or "0|2|3"
        const std::string& token = f[2];
        std::vector<std::string> args;
        for (std::size_t i = 3; i < f.size(); ++i)
            args.push_back(replaceAll(replaceAll(f[i], "{dir}", dir.string()), "{src}", SKYLIT_SOURCE_DIR));
        SCOPED_TRACE("case " + name);
        const Outcome o = runLimited(args, dir / (name + ".log"));
        ++n;
        EXPECT_FALSE(o.timedOut) << "ran past " << kTimeoutS << " s";
        EXPECT_EQ(o.signal, 0) << "killed by signal " << o.signal << "\n" << o.output.substr(0, 2000);
        EXPECT_NE(expect.find(std::to_string(o.exitCode)), std::string::npos)
            << "exit " << o.exitCode << ", expected " << expect << "\n"
            << o.output.substr(0, 2000);
        if (o.exitCode == 2) {
            EXPECT_NE(o.output.find("skylit: error: "), std::string::npos) << o.output.substr(0, 2000);
            EXPECT_EQ(o.output.find("internal error"), std::string::npos) << o.output.substr(0, 2000);
        }
        if (!token.empty()) {
            EXPECT_NE(o.output.find(token), std::string::npos) << "no '" << token << "' in:\n"
                                                               << o.output.substr(0, 2000);
        }
        // No raw escape byte from a file reaches the terminal.
        EXPECT_EQ(o.output.find('\x1b'), std::string::npos) << name;
    }
    EXPECT_GE(n, 20);
    std::filesystem::remove_all(dir);
}
