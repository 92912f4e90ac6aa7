#pragma once
// JSON documents a user writes, parsed one way everywhere: syntax errors as
// "FILE:LINE:COLUMN: malformed JSON: ...", and a key given twice in one object is an error
// (nlohmann keeps the last silently, so `"unit": "deg", ..., "unit": "rad"` hid a typo).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace spinscape::core {

/// Parses text; InputError naming source (and line:column, or the JSON pointer of a
/// duplicate key) on failure.
nlohmann::json parseJsonText(std::string_view text, const std::string& source);

/// readInputFile (regular file, size limit) then parseJsonText; `what` names the kind of
/// file in errors ("model file", "scenario file").
nlohmann::json readJsonInput(const std::filesystem::path& path, const std::string& what);

}  // namespace spinscape::core
