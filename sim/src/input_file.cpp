// Bounded whole-file reads for outside input: stat first, refuse what is not a regular
// file or is over its limit, then read at most the stated size.
#include "sim/input_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "base/error.h"
#include "sim/input_limits.h"

namespace skylit::sim {
namespace {

struct stat statOrThrow(const std::filesystem::path& path, std::string_view what) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        const int e = errno;
        throw InputError(path.string(), 0, 0,
                         std::string("cannot open: ") + std::strerror(e) + "; expected " + std::string(what));
    }
    if (!S_ISREG(st.st_mode)) {
        const char* kind = S_ISDIR(st.st_mode)    ? "a directory"
                           : S_ISCHR(st.st_mode)  ? "a character device"
                           : S_ISBLK(st.st_mode)  ? "a block device"
                           : S_ISFIFO(st.st_mode) ? "a FIFO"
                           : S_ISSOCK(st.st_mode) ? "a socket"
                                                  : "not a regular file";
        throw InputError(path.string(), 0, 0,
                         std::string("is ") + kind + ", not a regular file; expected " + std::string(what));
    }
    return st;
}

}  // namespace

void requireRegularFile(const std::filesystem::path& path, std::string_view what) {
    statOrThrow(path, what);
}

std::string readInputFile(const std::filesystem::path& path, std::uint64_t maxBytes, std::string_view limitName,
                          std::string_view what) {
    const struct stat st = statOrThrow(path, what);
    const auto size = static_cast<std::uint64_t>(st.st_size);
    if (size > maxBytes) {
        throw InputError(path.string(), 0, 0,
                         "is " + std::to_string(size) + " bytes, over the " +
                             limits::limitMessage(limitName, maxBytes));
    }
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!f) {
        const int e = errno;
        throw InputError(path.string(), 0, 0, std::string("cannot open: ") + std::strerror(e));
    }
    // Read what stat reported; a file that grew meanwhile is cut at that size, so the
    // limit holds whatever happens to the file.
    std::string bytes(static_cast<std::size_t>(size), '\0');
    std::size_t got = 0;
    while (got < bytes.size()) {
        const std::size_t n = std::fread(bytes.data() + got, 1, bytes.size() - got, f.get());
        if (n == 0) break;
        got += n;
    }
    if (std::ferror(f.get())) throw InputError(path.string(), 0, 0, "read error");
    bytes.resize(got);  // the file shrank while it was read: keep what was there
    return bytes;
}

}  // namespace skylit::sim
