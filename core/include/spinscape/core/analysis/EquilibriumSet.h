#pragma once
// Distinct equilibria at one parameter vector: duplicates (within a scaled tolerance) merged,
// and symmetric images (DynamicalSystem::symmetries() whose parameter action leaves p fixed)
// added as the distinct equilibria they are.

#include <cstddef>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"

namespace spinscape::core::analysis {

class EquilibriumSet {
public:
    /// scale: per-state scale of the distance |a - b|_s (see EquilibriumSolver); tolerance:
    /// scaled distance below which two states are the same equilibrium.
    EquilibriumSet(Vector scale, double tolerance);

    /// Symmetries of `system` that map the parameter vector p to itself (P p = p to 1e-12
    /// relative); only these map equilibria at p to equilibria at p.
    static std::vector<Symmetry> symmetriesFixing(const DynamicalSystem& system, const Vector& p);

    /// Adds x unless a stored state lies within tolerance. Returns true if added.
    bool insert(const Vector& x);
    /// insert(x), then insert(S x) for each symmetry. Returns how many were added.
    int insertWithImages(const Vector& x, const std::vector<Symmetry>& symmetries);
    /// Index of the stored state within tolerance of x, or -1.
    long find(const Vector& x) const;

    const std::vector<Vector>& states() const { return states_; }
    std::size_t size() const { return states_.size(); }
    double tolerance() const { return tolerance_; }
    double distance(const Vector& a, const Vector& b) const;

private:
    Vector scale_;
    double tolerance_;
    std::vector<Vector> states_;
};

}  // namespace spinscape::core::analysis
