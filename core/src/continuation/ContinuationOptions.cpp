#include "spinscape/core/continuation/ContinuationOptions.h"

#include <cmath>
#include <sstream>

#include "spinscape/core/Error.h"

namespace spinscape::core::continuation {

namespace {
void require(bool condition, const std::string& what) {
    if (!condition) throw InputError("continuation options: " + what);
}
std::string num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}
bool finitePositive(double v) { return std::isfinite(v) && v > 0.0; }
}  // namespace

void ContinuationOptions::validate() const {
    require(finitePositive(ds_min), "ds_min must be a positive number, got " + num(ds_min));
    require(finitePositive(ds_max), "ds_max must be a positive number, got " + num(ds_max));
    require(ds_min <= ds_max, "ds_min (" + num(ds_min) + ") exceeds ds_max (" + num(ds_max) + ")");
    require(finitePositive(ds) && ds >= ds_min && ds <= ds_max,
            "ds (" + num(ds) + ") must lie in [ds_min, ds_max] = [" + num(ds_min) + ", " +
                num(ds_max) + "]");
    require(std::isfinite(step_growth) && step_growth > 1.0 && step_growth <= 4.0,
            "step_growth must lie in (1, 4], got " + num(step_growth));
    require(std::isfinite(max_angle_rad) && max_angle_rad > 0.0 && max_angle_rad < 1.6,
            "max_angle_rad must lie in (0, 1.6), got " + num(max_angle_rad));
    require(finitePositive(newton_tolerance) && newton_tolerance < 1e-2,
            "newton_tolerance must lie in (0, 1e-2), got " + num(newton_tolerance));
    require(newton_max_iterations >= 1 && newton_max_iterations <= 100,
            "newton_max_iterations must lie in [1, 100], got " +
                std::to_string(newton_max_iterations));
    require(max_steps >= 1, "max_steps must be at least 1, got " + std::to_string(max_steps));
    require(finitePositive(locate_tolerance) && locate_tolerance < 1e-2,
            "locate_tolerance must lie in (0, 1e-2), got " + num(locate_tolerance));
    require(locate_max_iterations >= 1 && locate_max_iterations <= 1000,
            "locate_max_iterations must lie in [1, 1000], got " +
                std::to_string(locate_max_iterations));
    for (size_t i = 0; i < state_scale.size(); ++i) {
        require(finitePositive(state_scale[i]), "state_scale[" + std::to_string(i) +
                                                    "] must be positive, got " +
                                                    num(state_scale[i]));
    }
    for (size_t i = 0; i < parameter_scale.size(); ++i) {
        require(finitePositive(parameter_scale[i]), "parameter_scale[" + std::to_string(i) +
                                                        "] must be positive, got " +
                                                        num(parameter_scale[i]));
    }
}

std::string_view toString(ContinuationMethod method) {
    return method == ContinuationMethod::Kubicek ? "kubicek" : "pseudo-arclength";
}
std::string_view toString(DetectionLevel level) {
    switch (level) {
        case DetectionLevel::Off: return "off";
        case DetectionLevel::Eigenvalues: return "eigenvalues";
        case DetectionLevel::Detect: return "detect";
        case DetectionLevel::Locate: return "locate";
    }
    return "locate";
}
std::string_view toString(ScalingMode mode) {
    switch (mode) {
        case ScalingMode::Internal: return "internal";
        case ScalingMode::Display: return "display";
        case ScalingMode::Custom: return "custom";
    }
    return "internal";
}

ContinuationMethod parseContinuationMethod(std::string_view text, std::string_view where) {
    if (text == "pseudo-arclength" || text == "pal") return ContinuationMethod::PseudoArclength;
    if (text == "kubicek") return ContinuationMethod::Kubicek;
    throw InputError(std::string(where) + ": unknown continuation method '" + std::string(text) +
                     "' (choices: pseudo-arclength, pal, kubicek)");
}
DetectionLevel parseDetectionLevel(std::string_view text, std::string_view where) {
    for (auto level : {DetectionLevel::Off, DetectionLevel::Eigenvalues, DetectionLevel::Detect,
                       DetectionLevel::Locate}) {
        if (text == toString(level)) return level;
    }
    throw InputError(std::string(where) + ": unknown detection level '" + std::string(text) +
                     "' (choices: off, eigenvalues, detect, locate)");
}
ScalingMode parseScalingMode(std::string_view text, std::string_view where) {
    for (auto mode : {ScalingMode::Internal, ScalingMode::Display, ScalingMode::Custom}) {
        if (text == toString(mode)) return mode;
    }
    throw InputError(std::string(where) + ": unknown scaling '" + std::string(text) +
                     "' (choices: internal, display, custom)");
}

}  // namespace spinscape::core::continuation
