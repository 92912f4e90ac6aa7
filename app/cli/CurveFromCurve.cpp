#include "cli/CurveFromCurve.h"

#include <fstream>
#include <sstream>

namespace spinscape::app {

using nlohmann::json;
namespace cont = core::continuation;

std::optional<CurveOfPoint> curveOfSpecialPoint(const json& file, const std::string& where) {
    const std::string prefix = "/special_points/";
    if (where.rfind(prefix, 0) != 0) return std::nullopt;
    std::size_t k = 0;
    try {
        k = std::stoul(where.substr(prefix.size()));
    } catch (const std::exception&) {
        return std::nullopt;
    }
    auto count = [](const json& g) { return g.is_object() ? g.value("special_points", json::array()).size() : 0; };
    for (const auto& b : file.value("branches", json::array())) {
        if (k < count(b)) return std::nullopt;
        k -= count(b);
    }
    const json curves = file.value("curves", json::array());
    for (std::size_t c = 0; c < curves.size(); ++c) {
        if (k >= count(curves[c])) {
            k -= count(curves[c]);
            continue;
        }
        const json& g = curves[c];
        const json idx = g.value("free_parameter_indices", json::array());
        if (!idx.is_array() || idx.size() != 2 || !idx[0].is_number_integer() || !idx[1].is_number_integer())
            return std::nullopt;
        CurveOfPoint out;
        out.type = g.value("type", std::string()) == toString(cont::CurveType::Hopf) ? cont::CurveType::Hopf
                                                                                     : cont::CurveType::Fold;
        out.free_parameters = {idx[0].get<Eigen::Index>(), idx[1].get<Eigen::Index>()};
        out.curve = c;
        return out;
    }
    return std::nullopt;
}

std::optional<std::string> recordedFreeRange(const json& run) {
    if (!run.is_object() || !run.contains("free") || !run["free"].is_object()) return std::nullopt;
    const json& fr = run["free"];
    if (!fr.contains("name") || !fr["name"].is_string() || !fr.contains("min") || !fr["min"].is_number() ||
        !fr.contains("max") || !fr["max"].is_number())
        return std::nullopt;
    std::ostringstream t;
    t.precision(17);
    t << fr["name"].get<std::string>() << '=' << fr["min"].get<double>() << ':' << fr["max"].get<double>();
    return t.str();
}

std::optional<std::string> recordedRange(const json& run, const std::string& name) {
    if (!run.is_object()) return std::nullopt;
    const json args = run.value("args", json::array());
    for (std::size_t i = 0; i + 1 < args.size(); ++i) {
        if ((args[i] != "--free" && args[i] != "--first") || !args[i + 1].is_string()) continue;
        const std::string value = args[i + 1].get<std::string>();
        if (value.rfind(name + "=", 0) == 0) return value;
    }
    // A curve's first parameter: the range of the branch run it started from.
    const std::string from = run.contains("start") && run["start"].is_object()
                                 ? run["start"].value("file", std::string())
                                 : std::string();
    if (from.empty()) return std::nullopt;
    std::ifstream in(from);
    if (!in) return std::nullopt;
    const json source = json::parse(in, nullptr, false);
    if (source.is_discarded()) return std::nullopt;
    const auto range = recordedFreeRange(source.value("run", json()));
    if (!range || range->rfind(name + "=", 0) != 0) return std::nullopt;
    return range;
}

}  // namespace spinscape::app
