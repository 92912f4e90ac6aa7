#include "spinscape/core/equations/ExpressionLint.h"

#include <cctype>

namespace spinscape::core {
namespace {

bool isNameStart(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool isNameChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
bool isDigit(char c) {
    return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

void skipSpaces(const std::string& s, std::size_t& i) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
}

// From an opening '(' at i, past its matching ')'; to the end if unbalanced.
void skipGroup(const std::string& s, std::size_t& i) {
    int depth = 0;
    for (; i < s.size(); ++i) {
        if (s[i] == '(') ++depth;
        if (s[i] == ')' && --depth == 0) {
            ++i;
            return;
        }
    }
}

// One primary: number (1, 1.5, .5, 2e-3), name, name(...) or (...).
void skipPrimary(const std::string& s, std::size_t& i) {
    skipSpaces(s, i);
    while (i < s.size() && (s[i] == '-' || s[i] == '+')) {
        ++i;
        skipSpaces(s, i);
    }
    if (i >= s.size()) return;
    if (s[i] == '(') {
        skipGroup(s, i);
    } else if (isNameStart(s[i])) {
        while (i < s.size() && isNameChar(s[i])) ++i;
        std::size_t j = i;
        skipSpaces(s, j);
        if (j < s.size() && s[j] == '(') {
            i = j;
            skipGroup(s, i);
        }
    } else if (isDigit(s[i]) || s[i] == '.') {
        while (i < s.size() && (isDigit(s[i]) || s[i] == '.')) ++i;
        if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
            std::size_t j = i + 1;
            if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
            if (j < s.size() && isDigit(s[j])) {
                i = j;
                while (i < s.size() && isDigit(s[i])) ++i;
            }
        }
    }
}

}  // namespace

std::size_t findAssignment(const std::string& expr) {
    for (std::size_t i = 0; i < expr.size(); ++i) {
        if (expr[i] != '=') continue;
        const char before = i > 0 ? expr[i - 1] : '\0';
        const char after = i + 1 < expr.size() ? expr[i + 1] : '\0';
        if (before == '<' || before == '>' || before == '!' || before == '=') continue;
        if (after == '=') {
            ++i;  // "==": skip its second character
            continue;
        }
        return i;
    }
    return std::string::npos;
}

std::vector<std::string> denominators(const std::string& expr) {
    std::vector<std::string> result;
    for (std::size_t slash = 0; slash < expr.size(); ++slash) {
        if (expr[slash] != '/') continue;
        std::size_t i = slash + 1;
        skipPrimary(expr, i);
        // '^' is right-associative and binds tighter than '/': a/b^c^d divides by b^c^d.
        for (;;) {
            std::size_t j = i;
            skipSpaces(expr, j);
            if (j >= expr.size() || expr[j] != '^') break;
            i = j + 1;
            skipPrimary(expr, i);
        }
        std::size_t begin = slash + 1;
        skipSpaces(expr, begin);
        std::size_t end = i;
        while (end > begin && std::isspace(static_cast<unsigned char>(expr[end - 1]))) --end;
        if (end > begin) result.push_back(expr.substr(begin, end - begin));
    }
    return result;
}

}  // namespace spinscape::core
