// Text forms of the continuation enums, and small helpers of the result types.
#include <array>
#include <string>

#include "spinscape/core/Error.h"
#include "spinscape/core/continuation/Branch.h"
#include "spinscape/core/continuation/Curve.h"
#include "spinscape/core/continuation/SpecialPoint.h"

namespace spinscape::core::continuation {

namespace {
constexpr std::array<SpecialPointType, 8> kTypes{
    SpecialPointType::LP, SpecialPointType::HB, SpecialPointType::BP, SpecialPointType::EP,
    SpecialPointType::CP, SpecialPointType::BT, SpecialPointType::GH, SpecialPointType::ZH};
constexpr std::array<StopReason, 9> kReasons{
    StopReason::None,          StopReason::BoundReached,  StopReason::StateBoundReached,
    StopReason::StepUnderflow, StopReason::Singular,      StopReason::NotConverging,
    StopReason::MaxSteps,      StopReason::Cancelled,     StopReason::OutsideValidRegion};
}  // namespace

std::string_view label(SpecialPointType type) {
    switch (type) {
        case SpecialPointType::LP: return "LP";
        case SpecialPointType::HB: return "HB";
        case SpecialPointType::BP: return "BP";
        case SpecialPointType::EP: return "EP";
        case SpecialPointType::CP: return "CP";
        case SpecialPointType::BT: return "BT";
        case SpecialPointType::GH: return "GH";
        case SpecialPointType::ZH: return "ZH";
    }
    return "EP";
}

SpecialPointType parseSpecialPointType(std::string_view text, std::string_view where) {
    for (auto t : kTypes) {
        if (text == label(t)) return t;
    }
    throw InputError(std::string(where) + ": unknown special point type '" + std::string(text) +
                     "' (choices: LP, HB, BP, EP, CP, BT, GH, ZH)");
}

std::string_view toString(StopReason reason) {
    switch (reason) {
        case StopReason::None: return "none";
        case StopReason::BoundReached: return "bound-reached";
        case StopReason::StateBoundReached: return "state-bound-reached";
        case StopReason::StepUnderflow: return "step-underflow";
        case StopReason::Singular: return "singular";
        case StopReason::NotConverging: return "not-converging";
        case StopReason::MaxSteps: return "max-steps";
        case StopReason::Cancelled: return "cancelled";
        case StopReason::OutsideValidRegion: return "outside-valid-region";
    }
    return "none";
}

StopReason parseStopReason(std::string_view text, std::string_view where) {
    for (auto r : kReasons) {
        if (text == toString(r)) return r;
    }
    throw InputError(std::string(where) + ": unknown stop reason '" + std::string(text) + "'");
}

std::string_view toString(CurveType type) { return type == CurveType::Fold ? "fold" : "hopf"; }

Vector Branch::parametersAt(std::size_t i) const {
    Vector p = parameters;
    if (i < points.size()) p[free_parameter] = points[i].parameter;
    return p;
}

Vector Curve::parametersAt(std::size_t i) const {
    Vector p = parameters;
    if (i < points.size()) {
        p[free_parameters[0]] = points[i].parameters[0];
        p[free_parameters[1]] = points[i].parameters[1];
    }
    return p;
}

}  // namespace spinscape::core::continuation
