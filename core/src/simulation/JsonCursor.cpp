#include "spinscape/core/simulation/JsonCursor.h"

#include <cmath>
#include <fstream>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/JsonInput.h"

namespace spinscape::core {

void JsonCursor::fail(const std::string& message) const {
    throw InputError(file_ + ": " + (path_.empty() ? "/" : path_) + ": " + message);
}

bool JsonCursor::has(const std::string& key) const {
    return value_->is_object() && value_->contains(key);
}

JsonCursor JsonCursor::child(const std::string& key) const {
    if (!value_->is_object()) fail("expected an object");
    auto it = value_->find(key);
    if (it == value_->end()) fail("missing key '" + key + "'");
    return JsonCursor(*it, file_, path_ + "/" + key);
}

JsonCursor JsonCursor::at(size_t index) const {
    if (!value_->is_array()) fail("expected an array");
    if (index >= value_->size()) fail("index " + std::to_string(index) + " out of range");
    return JsonCursor((*value_)[index], file_, path_ + "/" + std::to_string(index));
}

size_t JsonCursor::size() const {
    if (!value_->is_array()) fail("expected an array");
    return value_->size();
}

std::vector<std::string> JsonCursor::keys() const {
    if (!value_->is_object()) fail("expected an object");
    std::vector<std::string> out;
    for (auto it = value_->begin(); it != value_->end(); ++it) out.push_back(it.key());
    return out;
}

double JsonCursor::number() const {
    if (!value_->is_number()) fail("expected a number, got " + value_->dump());
    const double v = value_->get<double>();
    if (!std::isfinite(v)) fail("number is not finite");
    return v;
}

std::string JsonCursor::string() const {
    if (!value_->is_string()) fail("expected a string, got " + value_->dump());
    return value_->get<std::string>();
}

bool JsonCursor::boolean() const {
    if (!value_->is_boolean()) fail("expected true or false, got " + value_->dump());
    return value_->get<bool>();
}

double JsonCursor::number(const std::string& key, double fallback) const {
    return has(key) ? child(key).number() : fallback;
}

std::optional<double> JsonCursor::optionalNumber(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    return child(key).number();
}

std::string JsonCursor::string(const std::string& key, const std::string& fallback) const {
    return has(key) ? child(key).string() : fallback;
}

bool JsonCursor::boolean(const std::string& key, bool fallback) const {
    return has(key) ? child(key).boolean() : fallback;
}

void JsonCursor::allowOnly(std::initializer_list<const char*> allowed) const {
    for (const auto& key : keys()) {
        bool ok = false;
        std::string list;
        for (const char* a : allowed) {
            ok = ok || key == a;
            list += (list.empty() ? "" : ", ") + std::string(a);
        }
        if (!ok) child(key).fail("unknown key '" + key + "' (allowed: " + list + ")");
    }
}

nlohmann::json readJsonFile(const std::string& path) { return readJsonInput(path, "the file"); }

}  // namespace spinscape::core
