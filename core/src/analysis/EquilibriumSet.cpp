#include "spinscape/core/analysis/EquilibriumSet.h"

#include <cmath>

#include "spinscape/core/Error.h"

namespace spinscape::core::analysis {

EquilibriumSet::EquilibriumSet(Vector scale, double tolerance)
    : scale_(std::move(scale)), tolerance_(tolerance) {
    if (!(tolerance_ > 0.0) || !std::isfinite(tolerance_))
        throw InputError("equilibrium set: merge tolerance must be positive and finite");
    if (!((scale_.array() > 0.0).all() && scale_.allFinite()))
        throw InputError("equilibrium set: scales must be positive and finite");
}

std::vector<Symmetry> EquilibriumSet::symmetriesFixing(const DynamicalSystem& system,
                                                       const Vector& p) {
    std::vector<Symmetry> fixing;
    for (const Symmetry& s : system.symmetries()) {
        if (s.parameter_signs.size() != p.size() || s.state_signs.size() != system.stateCount())
            continue;
        const Vector image = s.applyToParameters(p);
        if ((image - p).norm() <= 1e-12 * (1.0 + p.norm())) fixing.push_back(s);
    }
    return fixing;
}

double EquilibriumSet::distance(const Vector& a, const Vector& b) const {
    return (a - b).cwiseQuotient(scale_).norm();
}

long EquilibriumSet::find(const Vector& x) const {
    for (std::size_t i = 0; i < states_.size(); ++i)
        if (distance(states_[i], x) <= tolerance_) return static_cast<long>(i);
    return -1;
}

bool EquilibriumSet::insert(const Vector& x) {
    if (x.size() != scale_.size() || !x.allFinite()) return false;
    if (find(x) >= 0) return false;
    states_.push_back(x);
    return true;
}

int EquilibriumSet::insertWithImages(const Vector& x, const std::vector<Symmetry>& symmetries) {
    int added = insert(x) ? 1 : 0;
    for (const Symmetry& s : symmetries) added += insert(s.applyToState(x)) ? 1 : 0;
    return added;
}

}  // namespace spinscape::core::analysis
