// Checks for broken invariants: a failed one prints where and what, then aborts (bad input is
// never a check; it throws InputError, base/error.h). SKYLIT_CHECK(cond) prints the
// condition; the comparison forms SKYLIT_CHECK_EQ/NE/LT/LE/GT/GE(a, b) also print both
// operands, "file.cpp:12: CHECK failed: n < cap (300 vs 256)", because the values are what
// a report from a user's machine needs. Each operand is evaluated exactly once. Integers
// compare by value whatever their signedness (std::cmp_less), so CHECK_LT(i, v.size()) needs
// no cast and means what it says. The SKYLIT_DCHECK family is for hot loops: the same checks
// where NDEBUG is not defined when this header is first included; with NDEBUG nothing is
// evaluated, but the operands are still compiled, so a debug-only check cannot rot.
// The header stays cheap for every file that checks something: operands are formatted only
// on failure, builtins with snprintf; other types print through their operator<<, which
// needs <sstream> where such a check is written.
#pragma once

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <iosfwd>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "base/error.h"

namespace skylit::check_detail {

[[noreturn, gnu::cold, gnu::noinline]] inline void fail(const char* file, int line, const char* expr) {
    std::fprintf(stderr, "%s:%d: CHECK failed: %s\n", file, line, expr);
    std::abort();
}

[[noreturn, gnu::cold, gnu::noinline]] inline void failOp(const char* file, int line, const char* expr,
                                                          const std::string& a, const std::string& b) {
    std::fprintf(stderr, "%s:%d: CHECK failed: %s (%s vs %s)\n", file, line, expr, a.c_str(), b.c_str());
    std::abort();
}

// The stream is named through T, so <sstream> need only be complete where a class operand is
// printed: a compile error here ("incomplete type", "undefined template") asks for <sstream>.
template <class T, class U>
struct Dependent {
    using type = U;
};

template <class T>
std::string streamed(const T& v) {
    typename Dependent<T, std::ostringstream>::type os;
    os << v;
    return os.str();
}

template <class V>
std::string printed(const char* format, V v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

template <class T>
std::string operandText(const T& v) {
    if constexpr (std::is_same_v<T, bool>) {
        return v ? "true" : "false";
    } else if constexpr (std::is_same_v<T, std::nullptr_t>) {
        return "nullptr";
    } else if constexpr (std::is_enum_v<T>) {
        return operandText(static_cast<std::underlying_type_t<T>>(v));
    } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
        return printed("%lld", static_cast<long long>(v));
    } else if constexpr (std::is_integral_v<T>) {
        return printed("%llu", static_cast<unsigned long long>(v));
    } else if constexpr (std::is_same_v<T, long double>) {
        return printed("%.21Lg", v);
    } else if constexpr (std::is_floating_point_v<T>) {
        return printed("%.17g", static_cast<double>(v));  // enough digits to round-trip a double
    } else if constexpr (std::is_pointer_v<T>) {
        // char pointers too: a check compares their addresses, so the address is what it prints.
        return printed("%p", const_cast<const void*>(reinterpret_cast<const volatile void*>(v)));
    } else if constexpr (std::is_convertible_v<const T&, std::string_view>) {
        // Strings may hold input: escaped and cut as InputError's messages are. Built with
        // append: GCC 12's -Wrestrict misfires on "..." + std::string.
        std::string out = "\"";
        out.append(cutLongMessage(escapeControlBytes(std::string_view(v)), 256, 128)).append("\"");
        return out;
    } else if constexpr (requires(std::ostream & os) { os << v; }) {
        return streamed(v);
    } else {
        return "(no operator<<)";
    }
}

enum class Op { eq, ne, lt, le, gt, ge };

template <class T>
constexpr bool kValueInteger = std::is_integral_v<T> && !std::is_same_v<T, bool> && !std::is_same_v<T, char> &&
                               !std::is_same_v<T, wchar_t> && !std::is_same_v<T, char8_t> &&
                               !std::is_same_v<T, char16_t> && !std::is_same_v<T, char32_t>;

template <Op op, class A, class B>
constexpr bool holds(const A& a, const B& b) {
    if constexpr (kValueInteger<A> && kValueInteger<B>) {
        if constexpr (op == Op::eq) return std::cmp_equal(a, b);
        if constexpr (op == Op::ne) return std::cmp_not_equal(a, b);
        if constexpr (op == Op::lt) return std::cmp_less(a, b);
        if constexpr (op == Op::le) return std::cmp_less_equal(a, b);
        if constexpr (op == Op::gt) return std::cmp_greater(a, b);
        if constexpr (op == Op::ge) return std::cmp_greater_equal(a, b);
    } else {
        if constexpr (op == Op::eq) return a == b;
        if constexpr (op == Op::ne) return a != b;
        if constexpr (op == Op::lt) return a < b;
        if constexpr (op == Op::le) return a <= b;
        if constexpr (op == Op::gt) return a > b;
        if constexpr (op == Op::ge) return a >= b;
    }
}

// A function, not a macro body: the operands are bound once, as arguments.
template <Op op, class A, class B>
constexpr void checkOp(const A& a, const B& b, const char* file, int line, const char* expr) {
    if (!holds<op>(a, b)) [[unlikely]]
        failOp(file, line, expr, operandText(a), operandText(b));
}

}  // namespace skylit::check_detail

#define SKYLIT_CHECK(cond)                                           \
    do {                                                             \
        if (!(cond)) [[unlikely]]                                    \
            ::skylit::check_detail::fail(__FILE__, __LINE__, #cond); \
    } while (0)

#define SKYLIT_CHECK_OP_(op, sym, a, b) \
    ::skylit::check_detail::checkOp<::skylit::check_detail::Op::op>((a), (b), __FILE__, __LINE__, #a " " sym " " #b)
#define SKYLIT_CHECK_EQ(a, b) SKYLIT_CHECK_OP_(eq, "==", a, b)
#define SKYLIT_CHECK_NE(a, b) SKYLIT_CHECK_OP_(ne, "!=", a, b)
#define SKYLIT_CHECK_LT(a, b) SKYLIT_CHECK_OP_(lt, "<", a, b)
#define SKYLIT_CHECK_LE(a, b) SKYLIT_CHECK_OP_(le, "<=", a, b)
#define SKYLIT_CHECK_GT(a, b) SKYLIT_CHECK_OP_(gt, ">", a, b)
#define SKYLIT_CHECK_GE(a, b) SKYLIT_CHECK_OP_(ge, ">=", a, b)

#ifdef NDEBUG
// Discarded, not preprocessed away: the operands must still compile.
#define SKYLIT_DCHECK_OFF_(check) \
    do {                          \
        if constexpr (false) {    \
            check;                \
        }                         \
    } while (0)
#define SKYLIT_DCHECK(cond) SKYLIT_DCHECK_OFF_(SKYLIT_CHECK(cond))
#define SKYLIT_DCHECK_EQ(a, b) SKYLIT_DCHECK_OFF_(SKYLIT_CHECK_EQ(a, b))
#define SKYLIT_DCHECK_NE(a, b) SKYLIT_DCHECK_OFF_(SKYLIT_CHECK_NE(a, b))
#define SKYLIT_DCHECK_LT(a, b) SKYLIT_DCHECK_OFF_(SKYLIT_CHECK_LT(a, b))
#define SKYLIT_DCHECK_LE(a, b) SKYLIT_DCHECK_OFF_(SKYLIT_CHECK_LE(a, b))
#define SKYLIT_DCHECK_GT(a, b) SKYLIT_DCHECK_OFF_(SKYLIT_CHECK_GT(a, b))
#define SKYLIT_DCHECK_GE(a, b) SKYLIT_DCHECK_OFF_(SKYLIT_CHECK_GE(a, b))
#else
#define SKYLIT_DCHECK(cond) SKYLIT_CHECK(cond)
#define SKYLIT_DCHECK_EQ(a, b) SKYLIT_CHECK_EQ(a, b)
#define SKYLIT_DCHECK_NE(a, b) SKYLIT_CHECK_NE(a, b)
#define SKYLIT_DCHECK_LT(a, b) SKYLIT_CHECK_LT(a, b)
#define SKYLIT_DCHECK_LE(a, b) SKYLIT_CHECK_LE(a, b)
#define SKYLIT_DCHECK_GT(a, b) SKYLIT_CHECK_GT(a, b)
#define SKYLIT_DCHECK_GE(a, b) SKYLIT_CHECK_GE(a, b)
#endif
