#pragma once
// Text-level checks on muparser expressions that the parser itself does not make:
// assignments (muparser's '=' would write into a state) and the operands of '/', so that a
// division by a constant zero can be reported at load time instead of producing inf.

#include <cstddef>
#include <string>
#include <vector>

namespace spinscape::core {

/// Position (0-based) of the first assignment '=' in expr, i.e. an '=' that is not part of
/// "<=", ">=", "==" or "!="; std::string::npos when there is none.
std::size_t findAssignment(const std::string& expr);

/// The right operand of every '/' in expr, as text: an optional sign, a primary (number,
/// name, function call or parenthesised group) and any '^' chain, since '^' binds tighter
/// than '/' in muparser. "x/(a-1)^2/2" gives {"(a-1)^2", "2"}. Unbalanced text yields the
/// rest of the string (the parser reports the syntax error itself).
std::vector<std::string> denominators(const std::string& expr);

}  // namespace spinscape::core
