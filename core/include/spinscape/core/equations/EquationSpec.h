#pragma once
// The validated content of an equation-model file (docs/model-format.md, "Equation models"):
// names, units, constants and expression strings, before anything is compiled.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/Variable.h"

namespace spinscape::core {

/// One expression of the file together with where it came from, so that compile errors
/// can name the JSON path ("/rhs/x").
struct NamedExpression {
    std::string name;  ///< the quantity it defines (state, definition, output, "f_x/d_a")
    std::string expr;  ///< muparser syntax
    std::string path;  ///< JSON pointer of the expression in the file
};

/// A parsed, name-checked equation model. Expressions are not compiled yet; see
/// EquationEvaluator. All numbers are in internal units (the declared "unit").
struct EquationSpec {
    std::string source;  ///< file name (or caller's label) used in every message
    std::string name;
    std::string description;
    std::vector<Variable> states;
    std::vector<Variable> parameters;
    std::vector<std::pair<std::string, double>> constants;  ///< finite values, in file order
    std::vector<NamedExpression> definitions;               ///< evaluated in order before the rhs
    std::vector<NamedExpression> rhs;                       ///< one per state, in state order
    std::vector<Variable> outputs;
    std::vector<NamedExpression> output_expressions;  ///< parallel to outputs
    /// Explicit df/dx, row-major n x n; an empty expr is an exact zero. Absent: differenced.
    std::optional<std::vector<NamedExpression>> jacobian_states;
    /// Explicit df/dp, row-major n x m; an empty expr is an exact zero. Absent: differenced.
    std::optional<std::vector<NamedExpression>> jacobian_parameters;
    std::vector<Symmetry> symmetries;
    std::vector<std::string> warnings;  ///< unknown keys and other non-fatal findings
};

/// Reads and validates the JSON document of an equation model (format "spinscape-model",
/// version 1, kind "equations"). Throws InputError "source: /json/path: problem" on
/// wrong types, missing or extra rhs, duplicate or reserved names, unknown units,
/// non-finite numbers. Unknown keys become warnings. Does not compile expressions.
EquationSpec parseEquationSpec(const nlohmann::json& document, const std::string& source);

/// Names an expression may not use for a quantity: muparser's built-in functions
/// (sin, cos, ..., min, max, sum, avg) and constants (_pi, _e), and "pi".
bool isReservedExpressionName(const std::string& name);

}  // namespace spinscape::core
