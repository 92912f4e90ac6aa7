// Load-time checks of an equation model: constant expressions, divisions by zero, and the
// file's claims (explicit Jacobians, symmetries) tested at sampled points.

#include <muParser.h>

#include <cmath>
#include <locale>
#include <sstream>

#include "spinscape/core/Error.h"
#include "spinscape/core/equations/EquationEvaluator.h"
#include "spinscape/core/equations/ExpressionLint.h"

namespace spinscape::core {
namespace {

constexpr int kSamplePoints = 8;
constexpr double kJacobianTolerance = 1e-6;   // relative; Richardson differences reach ~1e-11
constexpr double kSymmetryTolerance = 1e-10;  // relative; mirrored f agree to round-off

std::string formatNumber(double v) {
    std::ostringstream out;
    out.imbue(std::locale::classic());  // messages read the same under any global locale
    out.precision(10);
    out << v;
    return out.str();
}

std::string describePoint(const EquationSpec& spec, const Vector& x, const Vector& p) {
    std::string text;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
        text += (text.empty() ? "" : ", ") + spec.states[static_cast<std::size_t>(i)].name + "=" +
                formatNumber(x[i]);
    }
    for (Eigen::Index k = 0; k < p.size(); ++k) {
        text += ", " + spec.parameters[static_cast<std::size_t>(k)].name + "=" + formatNumber(p[k]);
    }
    return "(" + text + ")";
}

double drawBetween(const Variable& v, std::mt19937_64& rng) {
    const double spread = std::max(1.0, std::abs(v.default_value));
    const double lo = std::isfinite(v.lower) ? v.lower : v.default_value - spread;
    const double hi = std::isfinite(v.upper) ? v.upper : v.default_value + spread;
    if (!(hi > lo)) return lo;
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Compares one explicit Jacobian block with differences at the loaded point.
void compareBlock(const Matrix& exact, const Matrix& differenced,
                  const std::vector<NamedExpression>& block, const std::vector<Variable>& columns,
                  const EquationSpec& spec, const std::string& block_path, const Vector& f,
                  const std::string& where) {
    for (Eigen::Index i = 0; i < exact.rows(); ++i) {
        // Differencing round-off is ~eps |f_i| / h ~ 3e-13 |f_i|: allow for it when f_i is
        // large (x' = 1e8 + x) so that a right Jacobian is never rejected.
        const double scale = 1.0 +
                             std::max(exact.row(i).cwiseAbs().maxCoeff(),
                                      differenced.row(i).cwiseAbs().maxCoeff()) +
                             1e-4 * std::abs(f[i]);
        for (Eigen::Index j = 0; j < exact.cols(); ++j) {
            if (std::abs(exact(i, j) - differenced(i, j)) <= kJacobianTolerance * scale) continue;
            const auto& entry = block[static_cast<std::size_t>(i * exact.cols() + j)];
            const std::string row = spec.states[static_cast<std::size_t>(i)].name;
            const std::string col = columns[static_cast<std::size_t>(j)].name;
            const std::string what =
                entry.expr.empty()
                    ? block_path + "/" + row + ": entry for '" + col + "' is omitted (taken as 0)"
                    : entry.path + ": '" + entry.expr + "' gives " + formatNumber(exact(i, j));
            throw InputError(spec.source + ": " + what + " but d(" + row + ")/d(" + col +
                             ") by differences is " + formatNumber(differenced(i, j)) + " at " +
                             where);
        }
    }
}

void checkSymmetry(const Symmetry& s, EquationEvaluator& ev, const EquationSpec& spec,
                   const Vector& x, const Vector& p, const Vector& f) {
    const Vector xs = s.applyToState(x);
    const Vector ps = s.applyToParameters(p);
    Vector fs(f.size());
    ev.setPoint(xs, ps);
    ev.rhs(fs);
    const Vector expected = s.state_signs.cwiseProduct(f);
    const double scale = 1.0 + f.cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i < f.size(); ++i) {
        if (std::abs(fs[i] - expected[i]) <= kSymmetryTolerance * scale) continue;
        throw InputError(spec.source + ": /symmetries: symmetry '" + s.name +
                         "' does not hold: at " + describePoint(spec, x, p) +
                         " the mirrored rhs of '" + spec.states[static_cast<std::size_t>(i)].name +
                         "' is " + formatNumber(fs[i]) + " but the sign-mapped rhs is " +
                         formatNumber(expected[i]));
    }
}

}  // namespace

std::pair<Vector, Vector> sampleEquationPoint(const EquationSpec& spec, std::mt19937_64& rng) {
    Vector x(static_cast<Eigen::Index>(spec.states.size()));
    Vector p(static_cast<Eigen::Index>(spec.parameters.size()));
    for (Eigen::Index i = 0; i < x.size(); ++i)
        x[i] = drawBetween(spec.states[static_cast<std::size_t>(i)], rng);
    for (Eigen::Index k = 0; k < p.size(); ++k)
        p[k] = drawBetween(spec.parameters[static_cast<std::size_t>(k)], rng);
    return {x, p};
}

void EquationEvaluator::checkDenominators(const EquationSpec& spec, std::mt19937_64& rng) {
    const std::size_t d = spec.definitions.size();
    std::vector<std::pair<const NamedExpression*, std::size_t>>
        all;  // expression, visible definitions
    for (std::size_t i = 0; i < d; ++i) all.emplace_back(&spec.definitions[i], i);
    for (const auto& e : spec.rhs) all.emplace_back(&e, d);
    for (const auto& e : spec.output_expressions) all.emplace_back(&e, d);
    for (const auto* block : {&spec.jacobian_states, &spec.jacobian_parameters}) {
        if (*block) {
            for (const auto& e : **block) all.emplace_back(&e, d);
        }
    }
    for (const auto& [e, visible] : all) {
        for (const std::string& text : denominators(e->expr)) {
            std::unique_ptr<mu::Parser> parser;
            try {
                parser = compile({e->name, text, e->path}, visible, spec);
            } catch (const InputError&) {
                continue;  // not a self-contained operand; the whole expression compiled fine
            }
            const std::string where = spec.source + ": " + e->path + ": ";
            if (parser->GetUsedVar().empty()) {
                if (parser->Eval() == 0.0) {
                    throw InputError(where + "division by a constant zero: the denominator '" +
                                     text + "' of '" + e->expr + "' is 0");
                }
                continue;
            }
            bool always_zero = true;
            for (int s = 0; s < kSamplePoints && always_zero; ++s) {
                const auto [x, p] = sampleEquationPoint(spec, rng);
                setPoint(x, p);
                always_zero = parser->Eval() == 0.0;
            }
            if (always_zero) {
                throw InputError(where + "division by zero: the denominator '" + text + "' of '" +
                                 e->expr + "' is 0 at every sampled point");
            }
        }
    }
}

void verifyEquationClaims(EquationEvaluator& ev, EquationSpec& spec, std::mt19937_64& rng) {
    const auto n = static_cast<Eigen::Index>(spec.states.size());
    const auto m = static_cast<Eigen::Index>(spec.parameters.size());
    Vector f(n);
    Matrix exact(n, n), differenced(n, n), exact_p(n, m), differenced_p(n, m);
    for (int s = 0; s <= kSamplePoints; ++s) {
        Vector x(n), p(m);
        if (s == 0) {
            for (Eigen::Index i = 0; i < n; ++i)
                x[i] = spec.states[static_cast<std::size_t>(i)].default_value;
            for (Eigen::Index k = 0; k < m; ++k)
                p[k] = spec.parameters[static_cast<std::size_t>(k)].default_value;
        } else {
            std::tie(x, p) = sampleEquationPoint(spec, rng);
        }
        ev.setPoint(x, p);
        ev.rhs(f);
        if (!f.allFinite()) {
            if (s == 0)
                spec.warnings.push_back(spec.source +
                                        ": the rhs is not finite at the default point");
            continue;
        }
        const std::string where = describePoint(spec, x, p);
        if (ev.hasExplicitStateJacobian()) {
            ev.explicitStateJacobian(exact);
            ev.differencedStateJacobian(differenced);
            if (differenced.allFinite()) {
                compareBlock(exact, differenced, *spec.jacobian_states, spec.states, spec,
                             "/jacobian/states", f, where);
            }
        }
        if (ev.hasExplicitParameterJacobian() && m > 0) {
            ev.explicitParameterJacobian(exact_p);
            for (Eigen::Index k = 0; k < m; ++k)
                ev.differencedParameterColumn(k, differenced_p.col(k));
            if (differenced_p.allFinite()) {
                compareBlock(exact_p, differenced_p, *spec.jacobian_parameters, spec.parameters,
                             spec, "/jacobian/parameters", f, where);
            }
        }
        for (const Symmetry& sym : spec.symmetries) checkSymmetry(sym, ev, spec, x, p, f);
    }
}

}  // namespace spinscape::core
