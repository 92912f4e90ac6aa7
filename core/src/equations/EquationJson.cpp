#include "spinscape/core/equations/EquationJson.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/JsonInput.h"
#include "spinscape/core/equations/EquationSpec.h"

namespace spinscape::core {

nlohmann::json parseJsonDocument(std::string_view text, const std::string& source) {
    return parseJsonText(text, source);  // one JSON reading for every file (core/io/JsonInput.h)
}

void JsonFieldReader::fail(const std::string& path, const std::string& problem) const {
    throw InputError(source_ + ": " + (path.empty() ? "/" : path) + ": " + problem);
}

std::string JsonFieldReader::describe(const nlohmann::json& value) {
    switch (value.type()) {
        case nlohmann::json::value_t::object:
            return "an object";
        case nlohmann::json::value_t::array:
            return "an array";
        case nlohmann::json::value_t::string:
            return "a string";
        case nlohmann::json::value_t::boolean:
            return "a boolean";
        case nlohmann::json::value_t::null:
            return "null";
        default:
            return value.is_number() ? "a number"
                                     : "a value of type " + std::string(value.type_name());
    }
}

const nlohmann::json& JsonFieldReader::member(const nlohmann::json& object, const std::string& path,
                                              const std::string& key) const {
    auto it = object.find(key);
    if (it == object.end()) fail(path, "missing required key \"" + key + "\"");
    return *it;
}

void JsonFieldReader::requireObject(const nlohmann::json& value, const std::string& path) const {
    if (!value.is_object()) fail(path, "expected an object, got " + describe(value));
}

void JsonFieldReader::requireArray(const nlohmann::json& value, const std::string& path) const {
    if (!value.is_array()) fail(path, "expected an array, got " + describe(value));
}

std::string JsonFieldReader::string(const nlohmann::json& value, const std::string& path) const {
    if (!value.is_string()) fail(path, "expected a string, got " + describe(value));
    return value.get<std::string>();
}

double JsonFieldReader::number(const nlohmann::json& value, const std::string& path) const {
    if (!value.is_number()) fail(path, "expected a number, got " + describe(value));
    const double d = value.get<double>();
    if (!std::isfinite(d)) fail(path, "number is not finite (" + value.dump() + ")");
    return d;
}

void JsonFieldReader::checkIdentifier(const std::string& name, const std::string& path) const {
    const auto is_start = [](char c) {
        return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
    };
    const auto is_char = [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    };
    if (name.empty() || !is_start(name[0]) || !std::all_of(name.begin(), name.end(), is_char)) {
        fail(path,
             "'" + name +
                 "' is not a valid name (letters, digits and '_', not starting with a digit)");
    }
    if (isReservedExpressionName(name)) {
        fail(path, "'" + name +
                       "' clashes with a built-in function or constant of the expression language");
    }
}

void JsonFieldReader::warnUnknownKeys(const nlohmann::json& object, const std::string& path,
                                      std::initializer_list<const char*> known) const {
    for (const auto& [key, value] : object.items()) {
        const bool is_known =
            std::any_of(known.begin(), known.end(), [&](const char* k) { return key == k; });
        if (!is_known) {
            warnings_.push_back(source_ + ": " + (path.empty() ? "" : path) + "/" + key +
                                ": unknown key ignored");
        }
    }
}

}  // namespace spinscape::core
