#pragma once
// Shared helpers of the libFuzzer targets (tests/fuzz/fuzz_*.cpp).
//
//  * fuzz::input decodes the fuzzer's bytes into numbers. Every read is total: past the end of
//    the data it returns 0 (so a short input is a valid, small, "all defaults" problem), and
//    every size is read with an explicit bound, so one input runs in well under 10 ms.
//  * fuzz::input::number(lo, hi) is the value generator: mostly a value in [lo, hi] (quantised,
//    or on a coarse grid so that ties and exact boundary values are common), sometimes any
//    IEEE double (NaN, +-Inf, huge, tiny, denormal, -0).
//  * FUZZ_CHECK(cond, name) is an invariant: on failure it prints the name, the condition and
//    the notes of this input (fuzz::note) and aborts, which libFuzzer reports as a crash and
//    saves as crash-<sha1>. Names listed in the environment variable FUZZ_IGNORE (comma
//    separated) only end the input instead: that keeps a known, reported bug from hiding
//    others while it is being fixed.
//  * fuzz::run wraps a target's body: a pcaprm::error or any other exception that escapes the
//    body is a failure (the bodies catch the pcaprm::error they allow themselves). With the
//    environment variable FUZZ_VERBOSE set, the notes of every input are printed (to see what
//    a corpus exercises: ./fuzz_planner corpus/fuzz_planner/*).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

#include <pcaprm/error.hpp>

namespace fuzz {

class input {
public:
    input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    [[nodiscard]] std::size_t remaining() const noexcept { return size_ - pos_; }
    [[nodiscard]] bool empty() const noexcept { return pos_ == size_; }

    std::uint8_t byte() noexcept { return pos_ < size_ ? data_[pos_++] : 0; }
    // Multi-byte reads, little endian (each byte read in its own statement: the order of
    // evaluation of the operands of | is unspecified).
    std::uint16_t u16() noexcept {
        const unsigned lo = byte();
        return static_cast<std::uint16_t>(lo | unsigned{byte()} << 8);
    }
    std::uint32_t u32() noexcept {
        const std::uint32_t lo = u16();
        return lo | std::uint32_t{u16()} << 16;
    }
    std::uint64_t u64() noexcept {
        const std::uint64_t lo = u32();
        return lo | std::uint64_t{u32()} << 32;
    }
    bool flag() noexcept { return (byte() & 1u) != 0; }
    // true with probability about n / 256 (false once the data is exhausted).
    bool chance(unsigned n) noexcept { return byte() >= 256u - n; }

    // An integer in [lo, hi]; reads 1, 2, 4 or 8 bytes depending on the width of the range.
    template <class Int>
    Int in_range(Int lo, Int hi) noexcept {
        if (hi <= lo) return lo;
        const auto span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
        std::uint64_t x = span < 0xff          ? byte()
                          : span < 0xffff      ? u16()
                          : span < 0xffffffffu ? u32()
                                               : u64();
        if (span != std::numeric_limits<std::uint64_t>::max()) x %= span + 1;
        return static_cast<Int>(static_cast<std::uint64_t>(lo) + x);
    }

    // 8 bytes as an IEEE double: anything, including NaN, Inf, denormals and -0.
    double raw_double() noexcept {
        const std::uint64_t bits = u64();
        double x;
        std::memcpy(&x, &bits, sizeof x);
        return x;
    }
    // [0, 1] on a 16-bit grid (0 and 1 included).
    double unit() noexcept { return static_cast<double>(u16()) / 65535.0; }
    double real(double lo, double hi) noexcept { return lo + (hi - lo) * unit(); }

    // The value generator. The first byte picks the kind:
    //   0-127   real(lo, hi)                      (0 when exhausted: lo)
    //   128-175 lo + (hi - lo) k / 8, k = 0..8    (exact ties, exact bounds)
    //   176-191 an integer in [-8, 8]
    //   192-207 a special value (table below)
    //   208-223 +-m 2^e, m in [1, 2), e in [-1074, 1023]: every magnitude
    //   224-239 any IEEE double
    //   240-255 real(lo, hi) times a power of ten in [1e-20, 1e20]
    double number(double lo, double hi) noexcept {
        const std::uint8_t kind = byte();
        if (kind < 128) return real(lo, hi);
        if (kind < 176) return lo + (hi - lo) * static_cast<double>(byte() % 9) / 8.0;
        if (kind < 192) return static_cast<double>(static_cast<int>(byte() % 17) - 8);
        if (kind < 208) return special();
        if (kind < 224) {
            const double m = 1.0 + unit();
            const int e = in_range(-1074, 1023);
            const double x = std::ldexp(m, e);
            return flag() ? -x : x;
        }
        if (kind < 240) return raw_double();
        return real(lo, hi) * std::pow(10.0, static_cast<double>(in_range(-20, 20)));
    }
    // Like number(lo, hi) but only "special" with probability ~1/16: for parameters that should
    // mostly be valid so the code behind them runs.
    double mostly(double lo, double hi) noexcept {
        if (chance(16)) return number(lo, hi);
        return real(lo, hi);
    }

    double special() noexcept {
        constexpr double inf = std::numeric_limits<double>::infinity();
        constexpr double table[] = {0.0,
                                    -0.0,
                                    inf,
                                    -inf,
                                    std::numeric_limits<double>::quiet_NaN(),
                                    std::numeric_limits<double>::max(),
                                    -std::numeric_limits<double>::max(),
                                    std::numeric_limits<double>::min(),
                                    std::numeric_limits<double>::denorm_min(),
                                    std::numeric_limits<double>::epsilon(),
                                    1e-300,
                                    1e300,
                                    1e154,
                                    -1e154,
                                    1e-154,
                                    1e200,
                                    -1e200,
                                    1e16,
                                    1.0 + std::numeric_limits<double>::epsilon(),
                                    1.0 - std::numeric_limits<double>::epsilon() / 2,
                                    0.1,
                                    1.0 / 3.0};
        return table[byte() % (sizeof table / sizeof table[0])];
    }

    std::uint64_t seed() noexcept { return u64(); }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

// Notes of the current input, printed when a check fails.
inline std::string& notes() {
    static std::string s;
    return s;
}
template <class... T>
void note(const T&... parts) {
    std::ostringstream os;
    os.precision(17);
    (os << ... << parts);
    notes() += os.str();
    notes() += '\n';
}

struct ignored_failure {}; // a check listed in FUZZ_IGNORE failed: end this input quietly

inline bool ignored(std::string_view name) {
    static const std::string list = [] {
        const char* e = std::getenv("FUZZ_IGNORE");
        return e ? std::string(",") + e + "," : std::string();
    }();
    return !list.empty() &&
           list.find(std::string(",") + std::string(name) + ",") != std::string::npos;
}

[[noreturn]] inline void fail(const char* name, const char* file, int line, const char* what,
                              const std::string& detail = {}) {
    if (ignored(name)) throw ignored_failure{};
    std::fprintf(stderr, "\n==== fuzz invariant failed: %s\n     %s:%d: %s\n", name, file, line,
                 what);
    if (!detail.empty()) std::fprintf(stderr, "     %s\n", detail.c_str());
    std::fprintf(stderr, "---- input notes:\n%s----\n", notes().c_str());
    std::fflush(stderr);
    std::abort();
}

#define FUZZ_CHECK(cond, name)                                                                     \
    do {                                                                                           \
        if (!(cond)) ::fuzz::fail(name, __FILE__, __LINE__, #cond);                                \
    } while (0)
#define FUZZ_CHECK_MSG(cond, name, ...)                                                            \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            std::ostringstream fuzz_os_;                                                           \
            fuzz_os_.precision(17);                                                                \
            fuzz_os_ << __VA_ARGS__;                                                               \
            ::fuzz::fail(name, __FILE__, __LINE__, #cond, fuzz_os_.str());                         \
        }                                                                                          \
    } while (0)

// Runs f and returns the pcaprm::error it threw, if any. Any other exception escapes (and is
// reported by fuzz::run).
struct caught {
    pcaprm::errc code;
    std::string what;
};
template <class F>
std::optional<caught> catch_error(F&& f) {
    try {
        std::forward<F>(f)();
    } catch (const pcaprm::error& e) {
        return caught{e.code(), e.what()};
    }
    return std::nullopt;
}

template <class Body>
int run(const std::uint8_t* data, std::size_t size, Body&& body) {
    notes().clear();
    input in(data, size);
    const auto t0 = std::chrono::steady_clock::now();
    try {
        body(in);
    } catch (const ignored_failure&) {
    } catch (const pcaprm::error& e) {
        fail("unexpected_pcaprm_error", __FILE__, __LINE__, "a pcaprm::error escaped", e.what());
    } catch (const std::exception& e) {
        fail("unexpected_exception", __FILE__, __LINE__, "an exception that is not pcaprm::error",
             e.what());
    } catch (...) {
        fail("unexpected_exception", __FILE__, __LINE__, "a non-std exception");
    }
    static const bool verbose = std::getenv("FUZZ_VERBOSE") != nullptr;
    if (verbose) {
        const double us =
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0)
                .count();
        std::fprintf(stderr, "---- input notes:\n%s---- %.0f us\n", notes().c_str(), us);
    }
    return 0;
}

// Helpers on Eigen-free doubles.
[[nodiscard]] inline double ulp_tol(double scale, double factor) {
    return factor * std::numeric_limits<double>::epsilon() * scale +
           16 * std::numeric_limits<double>::denorm_min();
}

} // namespace fuzz
