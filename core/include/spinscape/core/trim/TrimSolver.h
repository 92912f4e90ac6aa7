#pragma once
// Trim: solve f(x, p) = 0 together with condition equations c(x, p) = 0 for chosen unknown
// states and parameters, by Levenberg-Marquardt (Marquardt's diagonal scaling; it becomes
// Gauss-Newton, hence Newton for square problems, near the root).

#include <complex>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"

namespace spinscape::core {

enum class TrimStatus {
    Converged,     ///< residual below tolerance, unknowns within their limits
    NotConverged,  ///< iteration limit or no descent step (a local minimum of |G|)
    Singular,      ///< not converged and the Jacobian is numerically singular there
    OutOfLimits,   ///< converged, but a control or state is beyond its declared limit
};
std::string toString(TrimStatus status);

/// An unknown of the trim: state `index` (is_state) or parameter `index`.
struct TrimUnknown {
    bool is_state = true;
    Eigen::Index index = 0;
};

/// A condition equation c(x, p) = 0 added to f = 0 (e.g. V - V0, sin(gamma) - sin(gamma0)).
struct TrimConstraint {
    std::string name;
    std::function<double(const Vector& x, const Vector& p)> residual;
};

struct TrimProblem {
    const DynamicalSystem* system = nullptr;
    std::string condition;       ///< "level", "climb", "turn", "roll", "equilibrium"
    Vector x0, p0;               ///< initial guess of the unknowns; values of the rest
    std::vector<TrimUnknown> unknowns;
    std::vector<TrimConstraint> constraints;
};

struct TrimOptions {
    double tolerance = 1e-11;  ///< on |G|_2, internal units
    int max_iterations = 200;
    bool check_limits = true;  ///< report OutOfLimits for unknowns beyond Variable::lower/upper
};

struct TrimResult {
    TrimStatus status = TrimStatus::NotConverged;
    std::string condition;
    std::string reason;  ///< why it failed, empty when converged
    Vector x, p;         ///< last iterate (internal units)
    double residual_norm = std::numeric_limits<double>::quiet_NaN();  ///< |(f, c)|_2
    double condition_number = std::numeric_limits<double>::quiet_NaN();  ///< of d(f, c)/d(unknowns)
    int iterations = 0;
    std::vector<std::complex<double>> eigenvalues;  ///< of df/dx at (x, p)
    bool stable = false;                            ///< all eigenvalues in the open left half-plane
    std::vector<std::string> warnings;              ///< table edges, states beyond their ranges
    bool converged() const { return status == TrimStatus::Converged; }
};

/// Solves the problem. Never throws for numerical trouble; InputError only for an
/// inconsistent problem (no system, wrong sizes, no unknowns, out-of-range indices).
TrimResult solveTrim(const TrimProblem& problem, const TrimOptions& options = {});

}  // namespace spinscape::core
