// The one error type for bad user input, shared by every module (sim is the bottom of the
// stack, so it lives here). It carries where the input was (file, line, column; 0 when
// unknown) and what was expected, and formats as "file:line:col: message". Loaders and
// parsers throw it; the command line catches it, prints what() and exits with code 2.
// Broken invariants are not input errors: they use SKYLIT_CHECK, which aborts.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace skylit {

class InputError : public std::runtime_error {
public:
    InputError(std::string file, long line, long column, const std::string& message)
        : std::runtime_error(format(file, line, column, message)),
          file_(std::move(file)),
          line_(line),
          column_(column) {}
    explicit InputError(const std::string& message) : InputError("", 0, 0, message) {}

    const std::string& file() const { return file_; }
    long line() const { return line_; }
    long column() const { return column_; }

private:
    static std::string format(const std::string& file, long line, long column,
                              const std::string& message) {
        // Built with append: GCC 12's -Wrestrict misfires on chains of operator+ here.
        std::string out;
        out.append(file);
        if (line > 0) out.append(":").append(std::to_string(line));
        if (line > 0 && column > 0) out.append(":").append(std::to_string(column));
        if (!out.empty()) out.append(": ");
        out.append(message);
        return out;
    }
    std::string file_;
    long line_ = 0;
    long column_ = 0;
};

}  // namespace skylit

// A broken invariant: always on, prints the condition and location, then aborts.
#define SKYLIT_CHECK(cond)                                                               \
    do {                                                                                 \
        if (!(cond)) {                                                                   \
            std::fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
            std::abort();                                                                \
        }                                                                                \
    } while (0)
