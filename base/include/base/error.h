// The one error type for bad user input, shared by every module (base is the bottom of the
// stack, so it lives here). It carries where the input was (file, line, column; 0 when
// unknown) and what was expected, and formats as "file:line:col: message". Loaders,
// parsers and every function that refuses its arguments throw it; the command line catches
// it, prints what() and exits with code 2, and the library API turns it into skylit::Error.
// Broken invariants are not input errors: they use SKYLIT_CHECK (base/check.h), which aborts.
// Input reaches the message (a file name, a quoted field), so the formatted text escapes
// control bytes: an escape sequence in a file must not reach the user's terminal.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace skylit {

// Control bytes (C0 but newline and tab, DEL, and the C1 range as UTF-8 encodes it,
// U+0080..U+009F, which terminals also obey) become \xNN; other bytes pass unchanged, so
// UTF-8 names stay readable.
inline std::string escapeControlBytes(std::string_view s) {
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto u = static_cast<unsigned char>(s[i]);
        const bool c1 = u == 0xC2 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) >= 0x80 &&
                        static_cast<unsigned char>(s[i + 1]) <= 0x9F;
        if ((u < 0x20 && u != '\n' && u != '\t') || u == 0x7F || c1) {
            const int n = c1 ? 2 : 1;
            for (int k = 0; k < n; ++k) {
                static constexpr char hex[] = "0123456789ABCDEF";
                const auto b = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
                out += "\\x";
                out += hex[b >> 4];
                out += hex[b & 15];
            }
            i += static_cast<std::size_t>(n - 1);
        } else {
            out += s[i];
        }
    }
    return out;
}

// A message that quotes a huge input (an 8 MB name, a 4 MB --set value) is cut in the
// middle, by default to its first 2 KiB and last 1 KiB, at UTF-8 character boundaries,
// with the count of what was left out. InputError cuts its location and its message
// separately, so the reason after a huge location, and the end of a message, both stay.
inline std::string cutLongMessage(const std::string& s, std::size_t headBytes = 2048, std::size_t tailBytes = 1024) {
    if (s.size() <= headBytes + tailBytes + 64) return s;
    const auto continuation = [&](std::size_t k) { return (static_cast<unsigned char>(s[k]) & 0xC0) == 0x80; };
    std::size_t head = headBytes, tail = s.size() - tailBytes;
    while (head > 0 && continuation(head)) --head;
    while (tail < s.size() && continuation(tail)) ++tail;
    std::string out = s.substr(0, head);
    out.append(" ... [").append(std::to_string(tail - head)).append(" bytes left out] ... ");
    out.append(s, tail, std::string::npos);
    return out;
}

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
    static std::string format(const std::string& file, long line, long column, const std::string& message) {
        // Built with append: GCC 12's -Wrestrict misfires on chains of operator+ here.
        std::string out = cutLongMessage(escapeControlBytes(file), 512, 256);
        if (line > 0) out.append(":").append(std::to_string(line));
        if (line > 0 && column > 0) out.append(":").append(std::to_string(column));
        if (!out.empty()) out.append(": ");
        out.append(cutLongMessage(escapeControlBytes(message)));
        return out;
    }
    std::string file_;
    long line_ = 0;
    long column_ = 0;
};

}  // namespace skylit
