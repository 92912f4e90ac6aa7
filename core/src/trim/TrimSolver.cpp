#include "spinscape/core/trim/TrimSolver.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <sstream>

#include "spinscape/core/Error.h"

namespace spinscape::core {

std::string toString(TrimStatus status) {
    switch (status) {
        case TrimStatus::Converged: return "converged";
        case TrimStatus::NotConverged: return "not converged";
        case TrimStatus::Singular: return "singular";
        default: return "out of limits";
    }
}

namespace {

class TrimEquations {
public:
    explicit TrimEquations(const TrimProblem& pr)
        : pr_(pr), sys_(*pr.system), n_(sys_.stateCount()),
          m_(n_ + static_cast<Eigen::Index>(pr.constraints.size())),
          k_(static_cast<Eigen::Index>(pr.unknowns.size())) {}

    Eigen::Index rows() const { return m_; }
    Eigen::Index cols() const { return k_; }

    Vector initial() const {
        Vector z(k_);
        for (Eigen::Index j = 0; j < k_; ++j) z[j] = get(pr_.x0, pr_.p0, j);
        return z;
    }
    void unpack(const Vector& z, Vector& x, Vector& p) const {
        x = pr_.x0;
        p = pr_.p0;
        for (Eigen::Index j = 0; j < k_; ++j) (unknown(j).is_state ? x : p)[unknown(j).index] = z[j];
    }
    Vector residual(const Vector& z) const {
        Vector x, p, G(m_);
        unpack(z, x, p);
        Vector f(n_);
        sys_.evaluate(x, p, f);
        G.head(n_) = f;
        for (size_t c = 0; c < pr_.constraints.size(); ++c)
            G[n_ + static_cast<Eigen::Index>(c)] = pr_.constraints[c].residual(x, p);
        return G;
    }
    /// d(f, c)/dz: exact f-rows from the system, differenced constraint rows.
    Matrix jacobian(const Vector& z) const {
        Vector x, p;
        unpack(z, x, p);
        Matrix J(m_, k_), Jx(n_, n_);
        sys_.jacobianState(x, p, Jx);
        Vector col(n_);
        for (Eigen::Index j = 0; j < k_; ++j) {
            if (unknown(j).is_state) {
                J.col(j).head(n_) = Jx.col(unknown(j).index);
            } else {
                sys_.jacobianParameter(x, p, unknown(j).index, col);
                J.col(j).head(n_) = col;
            }
        }
        for (size_t c = 0; c < pr_.constraints.size(); ++c) {
            for (Eigen::Index j = 0; j < k_; ++j) {
                const double h = centralDifferenceStep(z[j]);
                Vector zp = z, zm = z, xp, pp, xm, pm;
                zp[j] += h;
                zm[j] -= h;
                unpack(zp, xp, pp);
                unpack(zm, xm, pm);
                J(n_ + static_cast<Eigen::Index>(c), j) =
                    (pr_.constraints[c].residual(xp, pp) - pr_.constraints[c].residual(xm, pm)) / (2 * h);
            }
        }
        return J;
    }
    const Variable& variable(Eigen::Index j) const {
        return unknown(j).is_state ? sys_.states()[static_cast<size_t>(unknown(j).index)]
                                   : sys_.parameters()[static_cast<size_t>(unknown(j).index)];
    }

private:
    const TrimUnknown& unknown(Eigen::Index j) const { return pr_.unknowns[static_cast<size_t>(j)]; }
    double get(const Vector& x, const Vector& p, Eigen::Index j) const {
        return (unknown(j).is_state ? x : p)[unknown(j).index];
    }
    const TrimProblem& pr_;
    const DynamicalSystem& sys_;
    Eigen::Index n_, m_, k_;
};

void validate(const TrimProblem& pr) {
    if (!pr.system) throw InputError("trim: no system");
    const auto& s = *pr.system;
    if (pr.x0.size() != s.stateCount() || pr.p0.size() != s.parameterCount())
        throw InputError("trim: state or parameter vector has the wrong size for " + s.name());
    if (pr.unknowns.empty()) throw InputError("trim: no unknowns");
    for (const auto& u : pr.unknowns)
        if (u.index < 0 || u.index >= (u.is_state ? s.stateCount() : s.parameterCount()))
            throw InputError("trim: unknown index out of range for " + s.name());
}

std::string formatValue(const Variable& v, double internal) {
    std::ostringstream os;
    os.precision(4);
    os << v.name << " = " << v.toDisplay(internal) << " " << v.display_unit;
    return os.str();
}

// Converged: check limits of the unknowns, table flags and stability.
void finish(const TrimEquations& eq, const Vector& z, const Matrix& J, const TrimOptions& o,
            TrimResult& res) {
    if (J.size() > 0) {
        Eigen::JacobiSVD<Matrix> svd(J);
        const auto& s = svd.singularValues();
        res.condition_number = s.minCoeff() > 0 ? s.maxCoeff() / s.minCoeff()
                                                : std::numeric_limits<double>::infinity();
    }
    if (res.status == TrimStatus::Converged && o.check_limits) {
        for (Eigen::Index j = 0; j < z.size(); ++j) {
            const Variable& v = eq.variable(j);
            const bool low = z[j] < v.lower, high = z[j] > v.upper;
            if (!low && !high) continue;
            std::ostringstream os;
            os.precision(4);
            os << formatValue(v, z[j]) << " is beyond the limit " << v.toDisplay(low ? v.lower : v.upper)
               << " " << v.display_unit;
            res.status = TrimStatus::OutOfLimits;
            res.reason += (res.reason.empty() ? "" : "; ") + os.str();
        }
    }
}

}  // namespace

TrimResult solveTrim(const TrimProblem& pr, const TrimOptions& o) {
    validate(pr);
    const TrimEquations eq(pr);
    const DynamicalSystem& sys = *pr.system;
    TrimResult res;
    res.condition = pr.condition;
    Vector z = eq.initial();
    Vector G = eq.residual(z);
    double norm = G.norm();
    double lambda = 1e-3;
    Matrix J;
    bool stuck = false;
    if (!std::isfinite(norm)) {
        res.reason = "f is not finite at the initial guess";
    }
    for (; std::isfinite(norm) && res.iterations < o.max_iterations; ++res.iterations) {
        if (norm < o.tolerance) break;
        J = eq.jacobian(z);
        if (!J.allFinite()) { res.reason = "the Jacobian is not finite"; break; }
        const Matrix A = J.transpose() * J;
        const Vector g = J.transpose() * G;
        const Vector d = A.diagonal().cwiseMax(1e-12 * (1.0 + A.diagonal().maxCoeff()));
        bool accepted = false;
        for (int attempt = 0; attempt < 40 && !accepted; ++attempt) {
            Matrix M = A;
            M.diagonal() += lambda * d;
            const Vector step = -M.ldlt().solve(g);
            const Vector zn = z + step;
            const Vector Gn = eq.residual(zn);
            const double nn = Gn.norm();
            if (step.allFinite() && std::isfinite(nn) && nn < norm) {
                accepted = true;
                z = zn;
                G = Gn;
                norm = nn;
                lambda = std::max(lambda / 5.0, 1e-14);
            } else {
                lambda *= 8.0;
            }
        }
        if (!accepted) { stuck = true; break; }
    }
    eq.unpack(z, res.x, res.p);
    res.residual_norm = norm;
    J = eq.jacobian(z);
    if (norm < o.tolerance) {
        res.status = TrimStatus::Converged;
    } else if (res.reason.empty()) {
        std::ostringstream os;
        os << (stuck ? "no descent step: |residual| stalled at " : "no convergence in ")
           << (stuck ? std::to_string(norm) : std::to_string(o.max_iterations) + " iterations (|residual| = " +
                                                  std::to_string(norm) + ")")
           << " (a local minimum of the residual, or no trim exists here)";
        // Name the equation that is furthest from satisfied, in display units.
        Eigen::Index worst = 0;
        G.cwiseAbs().maxCoeff(&worst);
        if (worst < sys.stateCount()) {
            const Variable& v = sys.states()[static_cast<size_t>(worst)];
            os << "; largest residual " << v.name << "_dot = " << v.toDisplay(G[worst]) << " "
               << v.display_unit << "/s";
        } else {
            os << "; largest residual in the condition '"
               << pr.constraints[static_cast<size_t>(worst - sys.stateCount())].name << "'";
        }
        res.reason = os.str();
    }
    finish(eq, z, J, o, res);
    if (res.status == TrimStatus::NotConverged && res.condition_number > 1e12) {
        res.status = TrimStatus::Singular;
        res.reason += "; the Jacobian is singular there (condition " +
                      std::to_string(res.condition_number) + ")";
    }
    // Stability and validity of the final point.
    Matrix Jx(sys.stateCount(), sys.stateCount());
    sys.jacobianState(res.x, res.p, Jx);
    if (Jx.allFinite()) {
        Eigen::EigenSolver<Matrix> es(Jx, false);
        res.stable = true;
        for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
            res.eigenvalues.push_back(es.eigenvalues()[i]);
            if (!(es.eigenvalues()[i].real() < 0)) res.stable = false;
        }
    }
    const EvaluationFlags flags = sys.flags(res.x, res.p);
    if (flags.outside_table) res.warnings.push_back("outside the aerodynamic tables: " + flags.detail);
    for (Eigen::Index i = 0; i < sys.stateCount(); ++i) {
        const Variable& v = sys.states()[static_cast<size_t>(i)];
        if (res.x[i] < v.lower || res.x[i] > v.upper)
            res.warnings.push_back(formatValue(v, res.x[i]) + " is outside its range");
    }
    return res;
}

}  // namespace spinscape::core
