#pragma once
// A position in a parsed JSON document that knows its file and JSON path, so every error
// names both ("scenario.json: /controls/delta_a/inputs/0/type: unknown input type 'stpe'").

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace spinscape::core {

class JsonCursor {
public:
    JsonCursor(const nlohmann::json& value, std::string file, std::string path = "")
        : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

    const nlohmann::json& value() const { return *value_; }
    const std::string& path() const { return path_; }
    bool has(const std::string& key) const;
    JsonCursor child(const std::string& key) const;  ///< error when missing
    JsonCursor at(size_t index) const;
    size_t size() const;  ///< elements of an array (error if not an array)
    std::vector<std::string> keys() const;  ///< keys of an object (error if not an object)

    double number() const;  ///< finite number, else error
    std::string string() const;
    bool boolean() const;
    double number(const std::string& key, double fallback) const;
    std::optional<double> optionalNumber(const std::string& key) const;
    std::string string(const std::string& key, const std::string& fallback) const;
    bool boolean(const std::string& key, bool fallback) const;

    /// Error when the object has a key outside `allowed` (catches misspelt keys).
    void allowOnly(std::initializer_list<const char*> allowed) const;
    /// Throws InputError "<file>: <path>: <message>".
    [[noreturn]] void fail(const std::string& message) const;

private:
    const nlohmann::json* value_;
    std::string file_;
    std::string path_;
};

/// Parses a JSON file; InputError names the file and the line/column of a syntax error.
nlohmann::json readJsonFile(const std::string& path);

}  // namespace spinscape::core
