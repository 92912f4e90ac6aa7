#include "spinscape/core/aircraft/ModelFileReader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "spinscape/core/Error.h"
#include "spinscape/core/Variable.h"
#include "spinscape/core/io/JsonInput.h"

namespace spinscape::core {

using nlohmann::json;

void JsonReader::fail(const std::string& path, const std::string& problem) const {
    throw InputError(file_ + ": " + (path.empty() ? "/" : path) + ": " + problem);
}

void JsonReader::checkKeys(const json& obj, const std::string& path,
                           std::initializer_list<const char*> allowed) const {
    if (!obj.is_object()) fail(path, "expected an object");
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        const std::string& key = it.key();
        if (!key.empty() && key[0] == '_') continue;
        const bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; });
        if (!known) {
            std::string list;
            for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
            warnings_.push_back(file_ + ": " + path + "/" + key + ": unknown key '" + key + "' ignored (allowed here: " +
                                list + "; prefix a key with '_' to make it a comment)");
        }
    }
}

const json* JsonReader::optionalMember(const json& parent, const char* key) const {
    if (!parent.is_object()) return nullptr;
    const auto it = parent.find(key);
    return it == parent.end() ? nullptr : &*it;
}

const json& JsonReader::object(const json& parent, const std::string& path, const char* key) const {
    const json* v = optionalMember(parent, key);
    if (!v) fail(path, std::string("missing required key '") + key + "'");
    if (!v->is_object()) fail(path + "/" + key, "expected an object");
    return *v;
}

double JsonReader::numberValue(const json& value, const std::string& path) const {
    if (!value.is_number()) fail(path, "expected a number, found " + value.dump());
    const double v = value.get<double>();
    if (!std::isfinite(v)) fail(path, "not a finite number");
    return v;
}

double JsonReader::number(const json& parent, const std::string& path, const char* key) const {
    const json* v = optionalMember(parent, key);
    if (!v) fail(path, std::string("missing required key '") + key + "'");
    return numberValue(*v, path + "/" + key);
}

std::optional<double> JsonReader::optionalNumber(const json& parent, const std::string& path, const char* key) const {
    const json* v = optionalMember(parent, key);
    if (!v) return std::nullopt;
    return numberValue(*v, path + "/" + key);
}

std::string JsonReader::string(const json& parent, const std::string& path, const char* key) const {
    const auto v = optionalString(parent, path, key);
    if (!v) fail(path, std::string("missing required key '") + key + "'");
    return *v;
}

std::optional<std::string> JsonReader::optionalString(const json& parent, const std::string& path, const char* key) const {
    const json* v = optionalMember(parent, key);
    if (!v) return std::nullopt;
    if (!v->is_string()) fail(path + "/" + key, "expected a string, found " + v->dump());
    return v->get<std::string>();
}

bool JsonReader::boolean(const json& parent, const std::string& path, const char* key, bool fallback) const {
    const json* v = optionalMember(parent, key);
    if (!v) return fallback;
    if (!v->is_boolean()) fail(path + "/" + key, "expected true or false, found " + v->dump());
    return v->get<bool>();
}

std::pair<double, double> JsonReader::range(const json& parent, const std::string& path, const char* key) const {
    const json* v = optionalMember(parent, key);
    const std::string p = path + "/" + key;
    if (!v) fail(path, std::string("missing required key '") + key + "'");
    if (!v->is_array() || v->size() != 2) fail(p, "expected [low, high]");
    const double lo = numberValue((*v)[0], p + "/0"), hi = numberValue((*v)[1], p + "/1");
    if (lo > hi) fail(p, "low is above high");
    return {lo, hi};
}

json readJsonFile(const std::filesystem::path& path) {
    // Regular files within the size limit, duplicate keys refused (core/io/JsonInput.h).
    return readJsonInput(path, "the model file");
}

std::optional<double> angleUnitToRad(const std::string& unit) {
    if (unit == "deg") return 1.0 / kDegPerRad;
    if (unit == "rad") return 1.0;
    return std::nullopt;
}

UnitSystem parseUnitSystem(const json& root, const JsonReader& r) {
    const json& u = r.object(root, "", "units");
    r.checkKeys(u, "/units", {"length", "mass", "force", "angle"});
    UnitSystem s;
    auto pick = [&](const char* key, std::initializer_list<std::pair<const char*, double>> known,
                    std::string& name, double& factor) {
        name = r.string(u, "/units", key);
        for (const auto& [n, f] : known) {
            if (name == n) {
                factor = f;
                return;
            }
        }
        std::string list;
        for (const auto& k : known) list += std::string(list.empty() ? "" : ", ") + k.first;
        r.fail(std::string("/units/") + key, "unknown unit '" + name + "' (expected " + list + ")");
    };
    pick("length", {{"m", 1.0}, {"ft", kMetresPerFoot}}, s.length_unit, s.length_m);
    pick("mass", {{"kg", 1.0}, {"slug", 14.59390293720636}}, s.mass_unit, s.mass_kg);
    pick("force", {{"N", 1.0}, {"lbf", 4.4482216152605}}, s.force_unit, s.force_N);
    pick("angle", {{"deg", 1.0 / kDegPerRad}, {"rad", 1.0}}, s.angle_unit, s.angle_rad);
    return s;
}

}  // namespace spinscape::core
