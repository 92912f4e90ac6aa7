#include "gui/CurveActions.h"

namespace spinscape::app {

namespace cont = core::continuation;
namespace study = core::study;

bool startsOtherCurve(const PointValues& v) {
    return v.curve && v.special &&
           (v.special->type == cont::SpecialPointType::BT || v.special->type == cont::SpecialPointType::ZH);
}

std::optional<study::Computation> otherCurveAt(const study::Study& s, const PointRef& ref, std::string& why) {
    const auto v = resolvePoint(s, ref);
    const auto* from = s.find(ref.computation);
    if (!v || !from || !v->curve || from->kind != study::ComputationKind::Curve) {
        why = "select a point of a fold or Hopf curve";
        return std::nullopt;
    }
    if (!startsOtherCurve(*v)) {
        why = "the other curve starts only at a BT or ZH point of this curve";
        return std::nullopt;
    }
    if (!v->special->converged) {
        why = "this " + std::string(cont::label(v->special->type)) + " was not located: " + v->special->note;
        return std::nullopt;
    }
    study::Computation c = *from;
    c.id = -1;
    auto& problem = c.curve.problem;
    problem.type = v->curve->type == cont::CurveType::Fold ? cont::CurveType::Hopf : cont::CurveType::Fold;
    problem.parameters = v->special->parameters;
    problem.start_state = v->special->state;
    // At a fold curve's BT the engine starts the Hopf system on kappa = 0: Forward is the
    // Hopf side, Backward the neutral saddles, which are not Hopf points.
    const bool hopf_at_bt = problem.type == cont::CurveType::Hopf && v->special->type == cont::SpecialPointType::BT;
    if (hopf_at_bt) c.curve.both_directions = false;
    const auto& sys = *from->system;
    const std::string label(cont::label(v->special->type));
    c.name = std::string(problem.type == cont::CurveType::Fold ? "fold" : "Hopf") + " curve in (" +
             sys.parameters()[static_cast<std::size_t>(problem.free_parameters[0])].name + ", " +
             sys.parameters()[static_cast<std::size_t>(problem.free_parameters[1])].name + ") from " + label +
             (hopf_at_bt ? " (Hopf side)" : "");
    c.provenance = {ref.computation, ref.branch, ref.point, ref.special, label};
    return c;
}

}  // namespace spinscape::app
