#include "spinscape/core/DynamicalSystem.h"

#include <cmath>
#include <limits>

#include "spinscape/core/Error.h"

namespace spinscape::core {

double centralDifferenceStep(double value) {
    // h ~ eps^(1/3) balances truncation O(h^2) against round-off O(eps/h).
    static const double kCubeRootEps = std::cbrt(std::numeric_limits<double>::epsilon());
    return kCubeRootEps * std::max(1.0, std::abs(value));
}

void DynamicalSystem::jacobianState(ConstVectorRef x, ConstVectorRef p, MatrixRef J) const {
    const Eigen::Index n = stateCount();
    Vector xh = x;
    Vector f_plus(n), f_minus(n);
    for (Eigen::Index j = 0; j < n; ++j) {
        const double h = centralDifferenceStep(x[j]);
        xh[j] = x[j] + h;
        evaluate(xh, p, f_plus);
        xh[j] = x[j] - h;
        evaluate(xh, p, f_minus);
        xh[j] = x[j];
        J.col(j) = (f_plus - f_minus) / (2.0 * h);
    }
}

void DynamicalSystem::jacobianParameter(ConstVectorRef x, ConstVectorRef p, Eigen::Index k,
                                        VectorRef df_dpk) const {
    const Eigen::Index n = stateCount();
    Vector ph = p;
    Vector f_plus(n), f_minus(n);
    const double h = centralDifferenceStep(p[k]);
    ph[k] = p[k] + h;
    evaluate(x, ph, f_plus);
    ph[k] = p[k] - h;
    evaluate(x, ph, f_minus);
    df_dpk = (f_plus - f_minus) / (2.0 * h);
}

void DynamicalSystem::jacobianParameters(ConstVectorRef x, ConstVectorRef p, MatrixRef Jp) const {
    for (Eigen::Index k = 0; k < parameterCount(); ++k) {
        Vector column(stateCount());
        jacobianParameter(x, p, k, column);
        Jp.col(k) = column;
    }
}

void DynamicalSystem::evaluateOutputs(ConstVectorRef, ConstVectorRef, VectorRef) const {}

EvaluationFlags DynamicalSystem::flags(ConstVectorRef, ConstVectorRef) const { return {}; }

namespace {
std::optional<Eigen::Index> findByName(const std::vector<Variable>& vars, std::string_view name) {
    for (size_t i = 0; i < vars.size(); ++i) {
        if (vars[i].name == name) return static_cast<Eigen::Index>(i);
    }
    return std::nullopt;
}
std::string namesOf(const std::vector<Variable>& vars) {
    std::string all;
    for (const auto& v : vars) all += (all.empty() ? "" : ", ") + v.name;
    return all;
}
}  // namespace

std::optional<Eigen::Index> DynamicalSystem::stateIndex(std::string_view name) const {
    return findByName(states_, name);
}
std::optional<Eigen::Index> DynamicalSystem::parameterIndex(std::string_view name) const {
    return findByName(parameters_, name);
}
Eigen::Index DynamicalSystem::requireStateIndex(std::string_view name) const {
    if (auto i = stateIndex(name)) return *i;
    throw InputError("unknown state '" + std::string(name) + "' of " + this->name() +
                     " (states: " + namesOf(states_) + ")");
}
Eigen::Index DynamicalSystem::requireParameterIndex(std::string_view name) const {
    if (auto i = parameterIndex(name)) return *i;
    throw InputError("unknown parameter '" + std::string(name) + "' of " + this->name() +
                     " (parameters: " + namesOf(parameters_) + ")");
}

Vector DynamicalSystem::defaultState() const {
    Vector x(stateCount());
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = states_[i].default_value;
    return x;
}
Vector DynamicalSystem::defaultParameters() const {
    Vector p(parameterCount());
    for (Eigen::Index i = 0; i < p.size(); ++i) p[i] = parameters_[i].default_value;
    return p;
}

Vector DynamicalSystem::operator()(const Vector& x, const Vector& p) const {
    Vector f(stateCount());
    evaluate(x, p, f);
    return f;
}

}  // namespace spinscape::core
