#include "spinscape/core/io/JsonText.h"

#include <charconv>
#include <cmath>

namespace spinscape::core {

namespace {

/// Printable ASCII without quote or backslash: written as it is, like nlohmann's dump.
bool plainText(const std::string& s) {
    for (unsigned char c : s)
        if (c < 0x20 || c >= 0x7f || c == '"' || c == '\\') return false;
    return true;
}

}  // namespace

void appendJsonString(const std::string& s, std::string& out) {
    if (!plainText(s)) {
        out += nlohmann::json(s).dump();  // escapes, and refuses invalid UTF-8
        return;
    }
    out += '"';
    out += s;
    out += '"';
}

/// The shortest text that reads back as the same double (std::to_chars, Ryu in libstdc++:
/// a third of nlohmann's Grisu output cost, and numbers are most of a result document).
void appendJsonNumber(double v, std::string& out) {
    if (!std::isfinite(v)) {
        out += "null";  // what nlohmann's dump writes for NaN and infinity
        return;
    }
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
    out.append(buffer, end);
    bool integral_looking = true;
    for (const char* c = buffer; c != end; ++c)
        if (*c == '.' || *c == 'e') integral_looking = false;
    if (integral_looking) out += ".0";  // stays a floating-point number when read back
}

namespace {

void append(const nlohmann::json& j, int depth, int expanded_levels, const PrerenderedValues* prerendered,
            std::string& out) {
    switch (j.type()) {
        case nlohmann::json::value_t::number_float: appendJsonNumber(j.get<double>(), out); return;
        case nlohmann::json::value_t::string: appendJsonString(j.get_ref<const std::string&>(), out); return;
        case nlohmann::json::value_t::object:
        case nlohmann::json::value_t::array: break;
        default: out += j.dump(); return;  // integers, booleans, null
    }
    if (prerendered)
        for (const auto& [value, text] : *prerendered)
            if (value == &j) {
                out += text;
                return;
            }
    const bool object = j.is_object();
    const bool expanded = depth < expanded_levels && !j.empty();
    out += object ? '{' : '[';
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
        if (!first) out += ',';
        first = false;
        if (expanded) {
            out += '\n';
            out.append(static_cast<std::size_t>(depth + 1), ' ');
        }
        if (object) {
            appendJsonString(it.key(), out);
            out += expanded ? ": " : ":";
        }
        append(*it, depth + 1, expanded_levels, prerendered, out);
    }
    if (expanded) {
        out += '\n';
        out.append(static_cast<std::size_t>(depth), ' ');
    }
    out += object ? '}' : ']';
}

}  // namespace

std::string documentText(const nlohmann::json& document, int expanded_levels) {
    std::string out;
    append(document, 0, expanded_levels, nullptr, out);
    out += '\n';
    return out;
}

std::string documentText(const nlohmann::json& document, const PrerenderedValues& prerendered,
                         int expanded_levels) {
    std::string out;
    append(document, 0, expanded_levels, &prerendered, out);
    out += '\n';
    return out;
}

}  // namespace spinscape::core
