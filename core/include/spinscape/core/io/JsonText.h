#pragma once
// The text of a result document (branches, surfaces, basins): the outer levels are
// indented, one member per line, and everything deeper is written compactly, so a branch
// point is one line (fully indented, every number sat on its own line and the files were a
// third indentation). Doubles are written as the shortest text that reads back exactly.

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace spinscape::core {

/// `document` as text: containers at nesting depth < expanded_levels are indented by one
/// space per level, deeper ones are compact. Ends with a newline. Parses back to `document`;
/// non-finite numbers become null, as in nlohmann's dump.
std::string documentText(const nlohmann::json& document, int expanded_levels = 4);

/// Values of a document, by address, whose text is given instead of taken from the DOM: a
/// writer can put the bulk of a document (a branch's points) straight into text and leave
/// an empty placeholder in the DOM. The text must be what documentText would write there.
using PrerenderedValues = std::vector<std::pair<const nlohmann::json*, std::string>>;
std::string documentText(const nlohmann::json& document, const PrerenderedValues& prerendered,
                         int expanded_levels = 4);

/// The pieces documentText writes: a double as the shortest text that reads back exactly
/// (null when not finite), a string quoted and escaped.
void appendJsonNumber(double v, std::string& out);
void appendJsonString(const std::string& s, std::string& out);

}  // namespace spinscape::core
