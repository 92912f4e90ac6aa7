#include "spinscape/core/simulation/AttractorClassifier.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <optional>

#include "spinscape/core/analysis/EquilibriumSolver.h"

namespace spinscape::core {

std::string toString(AttractorKind kind) {
    switch (kind) {
        case AttractorKind::KnownEquilibrium: return "equilibrium";
        case AttractorKind::OtherEquilibrium: return "other_equilibrium";
        case AttractorKind::LimitCycle: return "limit_cycle";
        case AttractorKind::Divergent: return "divergent";
        case AttractorKind::Departed: return "departed";
        case AttractorKind::NonFinite: return "non_finite";
        case AttractorKind::Unsettled: return "unsettled";
        case AttractorKind::NotRun: return "not_run";
    }
    return "unknown";
}

namespace {
Vector displayWeights(const DynamicalSystem& s) {
    Vector w(s.stateCount());
    for (Eigen::Index i = 0; i < w.size(); ++i) w[i] = s.states()[i].display_per_internal;
    return w;
}

/// Recurrence in the tail: the latest earlier sample where the trajectory, having moved away
/// from the final state, comes back to it. Returns the period or 0.
double recurrencePeriod(const SimulationResult& r, const Vector& w, const Vector& x_end,
                        const ClassifierOptions& o, double& extent) {
    const size_t n = r.sampleCount();
    const Eigen::Index ns = x_end.size();
    if (n < 8) return 0.0;
    const double t_tail = r.times.back() - o.tail_fraction * (r.times.back() - r.times.front());
    std::vector<double> dist;
    std::vector<double> time;
    for (size_t i = n; i-- > 0 && r.times[i] >= t_tail;) {
        double s = 0.0;
        for (Eigen::Index k = 0; k < ns; ++k) {
            const double d = (r.at(i, static_cast<int>(k)) - x_end[k]) * w[k];
            s += d * d;
        }
        dist.push_back(std::sqrt(s));
        time.push_back(r.times[i]);
    }
    extent = 0.0;
    for (double d : dist) extent = std::max(extent, d);
    if (extent <= 0.0) return 0.0;
    const double tol = o.recurrence_tol * extent;
    bool left = false;
    for (size_t k = 1; k + 1 < dist.size(); ++k) {
        if (dist[k] > 0.5 * extent) left = true;
        if (left && dist[k] < tol && dist[k] <= dist[k - 1] && dist[k] <= dist[k + 1])
            return time.front() - time[k];
    }
    return 0.0;
}

/// Largest distance (weighted) from x to the model states of the samples with t in [t0, t1].
double largestDistance(const SimulationResult& r, const Vector& w, const Vector& x, double t0,
                       double t1) {
    double extent = 0.0;
    for (size_t i = 0; i < r.sampleCount(); ++i) {
        if (r.times[i] < t0 || r.times[i] > t1) continue;
        double s = 0.0;
        for (Eigen::Index k = 0; k < x.size(); ++k) {
            const double d = (r.at(i, static_cast<int>(k)) - x[k]) * w[k];
            s += d * d;
        }
        extent = std::max(extent, std::sqrt(s));
    }
    return extent;
}

/// The convergence test of ClassifierOptions: a stable equilibrium near the final state that
/// the run has been closing in on, or nothing. Only for fixed controls, where the model
/// states evolve by f(x, p0) alone (integrated auxiliaries such as heading or position
/// do not feed back).
std::optional<Vector> convergingEquilibrium(const ControlledSystem& rhs, const SimulationResult& r,
                                            const Vector& w, const ClassifierOptions& o) {
    const DynamicalSystem& sys = rhs.system();
    if (!o.newton_convergence_test || !rhs.schedule().channels.empty()) return std::nullopt;
    const Vector& p = rhs.fixedParameters();
    analysis::EquilibriumSolver solver(sys, analysis::displayScale(sys));
    const analysis::NewtonResult nr = solver.solve(r.x_end, p);
    if (!nr.converged) return std::nullopt;
    const double d_end = (r.x_end - nr.state).cwiseProduct(w).norm();
    if (d_end > o.capture_radius || r.sampleCount() < 8) return std::nullopt;
    // The envelope of the distance must shrink from the first half of the tail to the
    // second: on a limit cycle about x* it stays the same.
    const double t1 = r.times.back(), t0 = t1 - o.tail_fraction * (t1 - r.times.front());
    const double tm = 0.5 * (t0 + t1);
    const double earlier = largestDistance(r, w, nr.state, t0, tm);
    const double later = largestDistance(r, w, nr.state, tm, t1);
    if (!(later < o.capture_ratio * earlier)) return std::nullopt;
    Matrix J(sys.stateCount(), sys.stateCount());
    sys.jacobianState(nr.state, p, J);
    Eigen::EigenSolver<Matrix> eig(J, false);
    if (eig.info() != Eigen::Success || !(eig.eigenvalues().real().maxCoeff() < 0.0))
        return std::nullopt;
    return nr.state;
}
}  // namespace

Classification classifyRun(const ControlledSystem& rhs, const SimulationResult& result,
                           const ClassifierOptions& o) {
    Classification c;
    const DynamicalSystem& sys = rhs.system();
    if (result.end_reason == EndReason::NonFinite || !result.x_end.allFinite()) {
        c.kind = AttractorKind::NonFinite;
        c.label = toString(c.kind);
        return c;
    }
    for (const auto& e : result.events)
        if (e.stopped_run && e.type == "departure") {
            c.kind = AttractorKind::Departed;
            c.label = toString(c.kind);
            return c;
        }
    const Vector w = displayWeights(sys);
    const Vector& x = result.x_end;
    if (x.cwiseProduct(w).norm() > o.divergence_norm) {
        c.kind = AttractorKind::Divergent;
        c.label = toString(c.kind);
        return c;
    }
    c.distance = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < o.equilibria.size(); ++k) {
        const double d = (x - o.equilibria[k].x).cwiseProduct(w).norm();
        if (d < c.distance) c.distance = d, c.equilibrium = static_cast<int>(k);
    }
    // State distance first: a run that ends within distance_tol of a known equilibrium is
    // in its basin even if a lightly damped approach has not met the rate test yet.
    if (c.equilibrium >= 0 && c.distance < o.distance_tol) {
        c.kind = AttractorKind::KnownEquilibrium;
        c.label = o.equilibria[c.equilibrium].label;
        c.attractor = o.equilibria[c.equilibrium].x;
        return c;
    }
    Vector dz(rhs.dimension());
    rhs(result.t_end, result.z_end, dz);
    const double rate = dz.head(sys.stateCount()).cwiseProduct(w).norm();
    if (rate < o.rate_tol) {
        c.kind = AttractorKind::OtherEquilibrium;
        c.label = toString(c.kind);
        c.attractor = x;
        return c;
    }
    if (auto xs = convergingEquilibrium(rhs, result, w, o)) {
        c.converging = true;
        c.attractor = *xs;
        c.kind = AttractorKind::OtherEquilibrium;
        c.label = toString(c.kind);
        double nearest = std::numeric_limits<double>::infinity();
        for (size_t k = 0; k < o.equilibria.size(); ++k) {
            const double d = (*xs - o.equilibria[k].x).cwiseProduct(w).norm();
            if (d < nearest) nearest = d, c.equilibrium = static_cast<int>(k);
        }
        if (c.equilibrium >= 0 && nearest < o.distance_tol) {
            c.kind = AttractorKind::KnownEquilibrium;
            c.label = o.equilibria[c.equilibrium].label;
        } else {
            c.equilibrium = -1;
        }
        return c;
    }
    double extent = 0.0;
    c.period = recurrencePeriod(result, w, x, o, extent);
    c.kind = c.period > 0.0 ? AttractorKind::LimitCycle : AttractorKind::Unsettled;
    c.label = toString(c.kind);
    return c;
}

}  // namespace spinscape::core
