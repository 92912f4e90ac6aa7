#pragma once
// Compiled expressions of one equation model, bound to one private value buffer.
// muparser binds variables by pointer and keeps its evaluation stack inside the parser,
// so an evaluator is NOT thread-safe: EquationModel keeps one per thread.

#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/equations/EquationSpec.h"

namespace mu {
class Parser;
}

namespace spinscape::core {

/// Every expression of a spec compiled to muparser bytecode over one buffer laid out as
/// [states | parameters | definitions]. Construction compiles (and so validates) all
/// expressions; evaluation allocates nothing.
class EquationEvaluator {
  public:
    /// Throws InputError "source: /json/path: problem" for syntax errors (with column),
    /// unknown symbols (named, with the expression), assignments and several results.
    explicit EquationEvaluator(const EquationSpec& spec);
    ~EquationEvaluator();
    EquationEvaluator(const EquationEvaluator&) = delete;
    EquationEvaluator& operator=(const EquationEvaluator&) = delete;

    /// Loads (x, p) (internal units) and evaluates the definitions.
    void setPoint(ConstVectorRef x, ConstVectorRef p);
    /// f at the loaded point.
    void rhs(VectorRef f);
    /// Derived outputs at the loaded point.
    void outputs(VectorRef y);
    bool hasExplicitStateJacobian() const { return has_jx_; }
    bool hasExplicitParameterJacobian() const { return has_jp_; }
    /// Explicit df/dx, df/dp, df/dp_k at the loaded point (precondition: declared in the file).
    void explicitStateJacobian(MatrixRef J);
    void explicitParameterJacobian(MatrixRef Jp);
    void explicitParameterColumn(Eigen::Index k, VectorRef column);
    /// Richardson-extrapolated central differences at the loaded point (error O(h^4),
    /// about 1e-12 relative for smooth f); the loaded point is restored afterwards.
    void differencedStateJacobian(MatrixRef J);
    void differencedParameterColumn(Eigen::Index k, VectorRef column);

    /// Throws InputError for a '/' whose right operand is a constant zero, or is exactly
    /// zero at every one of the sampled points (e.g. "x/(0*y)"). Load-time check.
    void checkDenominators(const EquationSpec& spec, std::mt19937_64& rng);

  private:
    struct Entry {
        Eigen::Index row;
        Eigen::Index col;
        std::unique_ptr<mu::Parser> parser;
    };
    std::unique_ptr<mu::Parser> compile(const NamedExpression& e, std::size_t visible_definitions,
                                        const EquationSpec& spec);
    void differencedColumn(std::size_t slot, double* column);
    void evaluateDefinitions();
    void evaluateRhs(double* f);

    std::size_t n_ = 0, m_ = 0;
    std::vector<double> values_;  // stable address: parsers hold pointers into it
    std::vector<std::unique_ptr<mu::Parser>> definitions_, rhs_, outputs_;
    std::vector<Entry> jx_, jp_;
    bool has_jx_ = false, has_jp_ = false;
    std::vector<double> f_plus_, f_minus_, coarse_, fine_, column_;  // scratch for differencing
};

/// Resolves constants given as expression strings ("omega": "2*pi") in any order of
/// dependence on other constants; appends them to constants. Throws InputError naming the
/// constant's path for unknown symbols, cycles and non-finite values (e.g. "1/0").
void resolveConstantExpressions(std::vector<NamedExpression> pending,
                                std::vector<std::pair<std::string, double>>& constants,
                                const std::string& source);

/// A point (x, p) drawn uniformly from the declared [min, max] of each variable, or from
/// default +- max(1, |default|) where a bound is infinite. Used by the load-time checks.
std::pair<Vector, Vector> sampleEquationPoint(const EquationSpec& spec, std::mt19937_64& rng);

/// Load-time checks that the file's claims hold at sampled points: every explicit Jacobian
/// entry (omitted entries are zero) agrees with the differenced derivative to 1e-6
/// relative, and every declared symmetry satisfies f(S x, P p) = S f(x, p) to 1e-10
/// relative. Throws InputError naming the entry or symmetry and the point; adds a warning
/// when f is not finite at the default point.
void verifyEquationClaims(EquationEvaluator& evaluator, EquationSpec& spec, std::mt19937_64& rng);

}  // namespace spinscape::core
