#include "spinscape/core/io/NumberText.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace spinscape::core {

namespace {
// Digits from position i; returns how many.
std::size_t digits(std::string_view t, std::size_t& i) {
    const std::size_t start = i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
    return i - start;
}
}  // namespace

std::optional<double> parseNumberText(std::string_view t) {
    std::size_t i = 0;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    const std::size_t whole = digits(t, i);
    std::size_t fraction = 0;
    if (i < t.size() && t[i] == '.') {
        ++i;
        fraction = digits(t, i);
        if (fraction == 0) return std::nullopt;  // "5." or "." : cut short
    }
    if (whole == 0 && fraction == 0) return std::nullopt;
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
        ++i;
        if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
        if (digits(t, i) == 0) return std::nullopt;
    }
    if (i != t.size()) return std::nullopt;
    const std::string copy(t);  // strtod needs a terminated string
    errno = 0;
    const double v = std::strtod(copy.c_str(), nullptr);
    if (errno == ERANGE && std::abs(v) > 1.0) return std::nullopt;  // overflow; underflow -> 0 is fine
    if (!std::isfinite(v)) return std::nullopt;
    return v;
}

std::string excerpt(std::string_view text, std::size_t max_chars) {
    std::string out;
    const std::size_t n = std::min(text.size(), max_chars);
    out.reserve(n + 32);
    for (std::size_t i = 0; i < n; ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        out.push_back(c < 0x20 || c == 0x7f ? '?' : static_cast<char>(c));
    }
    if (text.size() > max_chars) out += "... (" + std::to_string(text.size()) + " characters)";
    return out;
}

}  // namespace spinscape::core
