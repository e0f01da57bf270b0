// The message tail for a limit that was hit (the values live in sim/input_limits.h).
#include "sim/input_limits.h"

namespace skylit::limits {

std::string limitMessage(std::string_view name, std::uint64_t value, std::string_view raise) {
    std::string out = "limit ";
    out.append(name).append(" = ").append(std::to_string(value)).append(" (docs/limits.md)");
    if (raise.empty()) {
        out.append("; it cannot be raised at run time");
    } else {
        out.append("; ").append(raise);
    }
    return out;
}

}  // namespace skylit::limits
