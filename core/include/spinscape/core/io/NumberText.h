#pragma once
// The one grammar for numbers in text a user writes (command-line values, CSV cells, table
// files): [+-]digits[.digits][(e|E)[+-]digits], or [+-].digits... - decimal only. No hex,
// no inf/nan, no surrounding spaces, no "5." cut short (a truncated "35,0.5" must not load).

#include <optional>
#include <string>
#include <string_view>

namespace spinscape::core {

/// The finite double the text spells in the grammar above, or nullopt.
std::optional<double> parseNumberText(std::string_view text);

/// text for an error message: at most max_chars, longer ones cut with "... (N characters)",
/// control characters shown as '?', so one message stays one short line.
std::string excerpt(std::string_view text, std::size_t max_chars = 60);

}  // namespace spinscape::core
