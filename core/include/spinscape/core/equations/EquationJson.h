#pragma once
// Typed access to JSON members with errors that name the file and the JSON pointer, and
// JSON text parsing whose errors carry line:column (nlohmann reports a byte offset).

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace spinscape::core {

/// Parses JSON text. Throws InputError "source:line:column: malformed JSON: ..." on a
/// syntax error, the position converted from nlohmann's byte offset (1-based).
nlohmann::json parseJsonDocument(std::string_view text, const std::string& source);

/// Reads members of one document; every failure throws InputError "source: /path: problem".
class JsonFieldReader {
  public:
    JsonFieldReader(std::string source, std::vector<std::string>& warnings)
        : source_(std::move(source)), warnings_(warnings) {}

    [[noreturn]] void fail(const std::string& path, const std::string& problem) const;
    /// "a string", "an array", ... for messages.
    static std::string describe(const nlohmann::json& value);

    const nlohmann::json& member(const nlohmann::json& object, const std::string& path,
                                 const std::string& key) const;
    void requireObject(const nlohmann::json& value, const std::string& path) const;
    void requireArray(const nlohmann::json& value, const std::string& path) const;
    std::string string(const nlohmann::json& value, const std::string& path) const;
    /// A finite number (JSON overflow such as 1e400 is rejected as not finite).
    double number(const nlohmann::json& value, const std::string& path) const;
    /// An identifier usable in expressions: [A-Za-z_][A-Za-z0-9_]*, not a built-in name.
    void checkIdentifier(const std::string& name, const std::string& path) const;
    /// Adds a warning for each key of object not in known (house style: warn, don't fail).
    void warnUnknownKeys(const nlohmann::json& object, const std::string& path,
                         std::initializer_list<const char*> known) const;

  private:
    std::string source_;
    std::vector<std::string>& warnings_;
};

}  // namespace spinscape::core
