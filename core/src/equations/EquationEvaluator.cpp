#include "spinscape/core/equations/EquationEvaluator.h"

#include <muParser.h>

#include <cmath>
#include <limits>
#include <set>

#include "spinscape/core/Error.h"
#include "spinscape/core/equations/ExpressionLint.h"

namespace spinscape::core {
namespace {

// Central differences with Richardson extrapolation have error C h^4 + eps/h, smallest at
// h ~ eps^(1/5) (about 7e-4 relative), giving about eps^(4/5) ~ 3e-13 relative error.
const double kRichardsonStep = std::pow(std::numeric_limits<double>::epsilon(), 0.2);

// muparser's messages end with " at position N"; we report a 1-based column instead.
std::string stripPosition(std::string msg) {
    for (const char* tail : {" at expression position", " at position"}) {
        if (auto at = msg.find(tail); at != std::string::npos) msg = msg.substr(0, at);
    }
    while (!msg.empty() && (msg.back() == '.' || msg.back() == ' ')) msg.pop_back();
    return msg;
}

std::string columnText(const mu::ParserError& err) {
    const int pos = err.GetPos();
    if (pos < 0 || pos > 1'000'000) return "";
    return " at column " + std::to_string(pos + 1);
}

// What a muparser error means for the file's author. `later` names definitions that exist
// but are not visible here (used before being defined).
std::string describeParserError(const mu::ParserError& err, const std::string& expr,
                                const std::set<std::string>& later, const char* allowed) {
    const std::string quoted = "'" + expr + "'";
    if (err.GetCode() == mu::ecUNASSIGNABLE_TOKEN) {
        const std::string& token = err.GetToken();
        if (later.count(token)) {
            return "definition '" + token + "' is used before it is defined in " + quoted +
                   " (definitions may use only earlier definitions)";
        }
        return "unknown symbol '" + token + "'" + columnText(err) + " in " + quoted + " (" +
               allowed + ")";
    }
    return "syntax error" + columnText(err) + " in " + quoted + ": " + stripPosition(err.GetMsg());
}

void checkAssignment(const std::string& expr, const std::string& where) {
    if (const auto pos = findAssignment(expr); pos != std::string::npos) {
        throw InputError(where + ": assignment '=' at column " + std::to_string(pos + 1) + " in '" +
                         expr + "' is not allowed (use '==' to compare)");
    }
    if (expr.find_first_not_of(" \t\r\n") == std::string::npos)
        throw InputError(where + ": empty expression");
}

void defineConstants(mu::Parser& parser,
                     const std::vector<std::pair<std::string, double>>& constants) {
    parser.DefineConst("pi", kPi);
    for (const auto& [name, value] : constants) parser.DefineConst(name, value);
}

}  // namespace

bool isReservedExpressionName(const std::string& name) {
    static const std::set<std::string> reserved = [] {
        std::set<std::string> names{"pi"};
        mu::Parser parser;
        for (const auto& [fun, callback] : parser.GetFunDef()) names.insert(fun);
        for (const auto& [constant, value] : parser.GetConst()) names.insert(constant);
        return names;
    }();
    return reserved.count(name) > 0;
}

EquationEvaluator::EquationEvaluator(const EquationSpec& spec)
    : n_(spec.states.size()), m_(spec.parameters.size()) {
    values_.resize(n_ + m_ + spec.definitions.size());
    for (std::size_t i = 0; i < n_; ++i) values_[i] = spec.states[i].default_value;
    for (std::size_t k = 0; k < m_; ++k) values_[n_ + k] = spec.parameters[k].default_value;
    const std::size_t d = spec.definitions.size();
    for (std::size_t i = 0; i < d; ++i) {
        definitions_.push_back(compile(spec.definitions[i], i, spec));
        values_[n_ + m_ + i] = definitions_.back()->Eval();
    }
    for (const auto& e : spec.rhs) rhs_.push_back(compile(e, d, spec));
    for (const auto& e : spec.output_expressions) outputs_.push_back(compile(e, d, spec));
    const auto compileBlock = [&](const std::vector<NamedExpression>& block, std::size_t columns,
                                  std::vector<Entry>& out) {
        for (std::size_t idx = 0; idx < block.size(); ++idx) {
            if (block[idx].expr.empty()) continue;  // omitted entry: exactly zero
            out.push_back({static_cast<Eigen::Index>(idx / columns),
                           static_cast<Eigen::Index>(idx % columns), compile(block[idx], d, spec)});
        }
    };
    if (spec.jacobian_states) {
        has_jx_ = true;
        compileBlock(*spec.jacobian_states, n_, jx_);
    }
    if (spec.jacobian_parameters) {
        has_jp_ = true;
        compileBlock(*spec.jacobian_parameters, m_ > 0 ? m_ : 1, jp_);
    }
    f_plus_.resize(n_);
    f_minus_.resize(n_);
    coarse_.resize(n_);
    fine_.resize(n_);
    column_.resize(n_);
}

EquationEvaluator::~EquationEvaluator() = default;

std::unique_ptr<mu::Parser> EquationEvaluator::compile(const NamedExpression& e,
                                                       std::size_t visible,
                                                       const EquationSpec& spec) {
    const std::string where = spec.source + ": " + e.path;
    checkAssignment(e.expr, where);
    auto parser = std::make_unique<mu::Parser>();
    defineConstants(*parser, spec.constants);
    for (std::size_t i = 0; i < n_; ++i) parser->DefineVar(spec.states[i].name, &values_[i]);
    for (std::size_t k = 0; k < m_; ++k)
        parser->DefineVar(spec.parameters[k].name, &values_[n_ + k]);
    std::set<std::string> later;
    for (std::size_t i = 0; i < spec.definitions.size(); ++i) {
        if (i < visible) {
            parser->DefineVar(spec.definitions[i].name, &values_[n_ + m_ + i]);
        } else {
            later.insert(spec.definitions[i].name);
        }
    }
    try {
        parser->SetExpr(e.expr);
        parser->Eval();  // compiles to bytecode now, so errors surface at load time
        if (parser->GetNumResults() != 1) {
            throw InputError(where + ": '" + e.expr + "' gives " +
                             std::to_string(parser->GetNumResults()) +
                             " comma-separated values; an expression must give one");
        }
    } catch (const mu::ParserError& err) {
        throw InputError(where + ": " +
                         describeParserError(err, e.expr, later,
                                             "names: states, parameters, constants, definitions"));
    }
    return parser;
}

void EquationEvaluator::evaluateDefinitions() {
    double* slot = values_.data() + n_ + m_;
    for (auto& parser : definitions_) *slot++ = parser->Eval();
}

void EquationEvaluator::evaluateRhs(double* f) {
    for (std::size_t i = 0; i < n_; ++i) f[i] = rhs_[i]->Eval();
}

void EquationEvaluator::setPoint(ConstVectorRef x, ConstVectorRef p) {
    for (std::size_t i = 0; i < n_; ++i) values_[i] = x[static_cast<Eigen::Index>(i)];
    for (std::size_t k = 0; k < m_; ++k) values_[n_ + k] = p[static_cast<Eigen::Index>(k)];
    evaluateDefinitions();
}

void EquationEvaluator::rhs(VectorRef f) {
    for (std::size_t i = 0; i < n_; ++i) f[static_cast<Eigen::Index>(i)] = rhs_[i]->Eval();
}

void EquationEvaluator::outputs(VectorRef y) {
    for (std::size_t i = 0; i < outputs_.size(); ++i)
        y[static_cast<Eigen::Index>(i)] = outputs_[i]->Eval();
}

void EquationEvaluator::explicitStateJacobian(MatrixRef J) {
    J.setZero();
    for (auto& entry : jx_) J(entry.row, entry.col) = entry.parser->Eval();
}

void EquationEvaluator::explicitParameterJacobian(MatrixRef Jp) {
    Jp.setZero();
    for (auto& entry : jp_) Jp(entry.row, entry.col) = entry.parser->Eval();
}

void EquationEvaluator::explicitParameterColumn(Eigen::Index k, VectorRef column) {
    column.setZero();
    for (auto& entry : jp_) {
        if (entry.col == k) column[entry.row] = entry.parser->Eval();
    }
}

void EquationEvaluator::differencedColumn(std::size_t slot, double* column) {
    const double v0 = values_[slot];
    const double h = kRichardsonStep * std::max(1.0, std::abs(v0));
    const auto central = [&](double step, std::vector<double>& d) {
        const double up = v0 + step;
        const double down = v0 - step;
        values_[slot] = up;
        evaluateDefinitions();
        evaluateRhs(f_plus_.data());
        values_[slot] = down;
        evaluateDefinitions();
        evaluateRhs(f_minus_.data());
        const double width = up - down;  // the step actually represented after rounding
        for (std::size_t i = 0; i < n_; ++i) d[i] = (f_plus_[i] - f_minus_[i]) / width;
    };
    central(h, coarse_);
    central(0.5 * h, fine_);
    // D(h) = f' + c h^2 + O(h^4): (4 D(h/2) - D(h)) / 3 cancels the h^2 term.
    for (std::size_t i = 0; i < n_; ++i) column[i] = fine_[i] + (fine_[i] - coarse_[i]) / 3.0;
    values_[slot] = v0;
    evaluateDefinitions();
}

void EquationEvaluator::differencedStateJacobian(MatrixRef J) {
    for (std::size_t j = 0; j < n_; ++j) {
        differencedColumn(j, column_.data());
        for (std::size_t i = 0; i < n_; ++i)
            J(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = column_[i];
    }
}

void EquationEvaluator::differencedParameterColumn(Eigen::Index k, VectorRef column) {
    differencedColumn(n_ + static_cast<std::size_t>(k), column_.data());
    for (std::size_t i = 0; i < n_; ++i) column[static_cast<Eigen::Index>(i)] = column_[i];
}

}  // namespace spinscape::core
