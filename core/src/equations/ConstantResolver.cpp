// Constants given as expression strings ("omega": "2*pi", "k": "omega^2"), resolved in
// dependence order by a topological sort: each expression is parsed once for the names it
// uses, so a chain of 1,000 constants costs 1,000 parses, not a million evaluations.

#include <muParser.h>

#include <cmath>
#include <deque>
#include <locale>
#include <memory>
#include <sstream>
#include <unordered_map>

#include "spinscape/core/Error.h"
#include "spinscape/core/Variable.h"
#include "spinscape/core/equations/EquationEvaluator.h"
#include "spinscape/core/equations/ExpressionLint.h"
#include "spinscape/core/io/NumberText.h"

namespace spinscape::core {

namespace {

std::string formatValue(double v) {
    std::ostringstream out;
    out.imbue(std::locale::classic());
    out.precision(10);
    out << v;
    return out.str();
}

struct Pending {
    const NamedExpression* e;
    std::unique_ptr<mu::Parser> parser;
    std::vector<std::string> uses;  // names of variables the expression reads
    std::vector<std::size_t> dependents;
    std::size_t waiting = 0;  // pending constants it still needs
};

[[noreturn]] void parseError(const std::string& where, const NamedExpression& e, const mu::ParserError& err) {
    throw InputError(where + ": syntax error in '" + excerpt(e.expr, 80) + "': " + err.GetMsg());
}

}  // namespace

void resolveConstantExpressions(std::vector<NamedExpression> pending_in,
                                std::vector<std::pair<std::string, double>>& constants,
                                const std::string& source) {
    std::unordered_map<std::string, double> known(constants.begin(), constants.end());
    std::unordered_map<std::string, std::size_t> index;
    std::vector<Pending> pending(pending_in.size());
    for (std::size_t k = 0; k < pending_in.size(); ++k) index[pending_in[k].name] = k;
    for (std::size_t k = 0; k < pending_in.size(); ++k) {
        Pending& p = pending[k];
        p.e = &pending_in[k];
        const std::string where = source + ": " + p.e->path;
        if (findAssignment(p.e->expr) != std::string::npos)
            throw InputError(where + ": assignment '=' is not allowed");
        p.parser = std::make_unique<mu::Parser>();
        p.parser->DefineConst("pi", kPi);
        try {
            p.parser->SetExpr(p.e->expr);
            for (const auto& [name, ptr] : p.parser->GetUsedVar()) p.uses.push_back(name);
        } catch (const mu::ParserError& err) {
            parseError(where, *p.e, err);
        }
        for (const std::string& name : p.uses) {
            if (auto it = index.find(name); it != index.end()) {
                pending[it->second].dependents.push_back(k);
                ++p.waiting;
            } else if (!known.count(name)) {
                throw InputError(where + ": unknown symbol '" + excerpt(name, 40) +
                                 "' in constant expression '" + excerpt(p.e->expr, 80) +
                                 "' (constants may use numbers, pi and other constants)");
            }
        }
    }
    std::deque<std::size_t> ready;
    for (std::size_t k = 0; k < pending.size(); ++k)
        if (pending[k].waiting == 0) ready.push_back(k);
    std::size_t resolved = 0;
    std::deque<double> storage;  // stable addresses for the parsers' variables
    while (!ready.empty()) {
        Pending& p = pending[ready.front()];
        ready.pop_front();
        const std::string where = source + ": " + p.e->path;
        double value = 0.0;
        try {
            for (const std::string& name : p.uses) p.parser->DefineVar(name, &storage.emplace_back(known.at(name)));
            value = p.parser->Eval();
        } catch (const mu::ParserError& err) {
            parseError(where, *p.e, err);
        }
        if (!std::isfinite(value))
            throw InputError(where + ": constant '" + p.e->name + "' = '" + excerpt(p.e->expr, 80) +
                             "' evaluates to " + formatValue(value) + " (constants must be finite)");
        known[p.e->name] = value;
        constants.emplace_back(p.e->name, value);
        ++resolved;
        for (std::size_t d : p.dependents)
            if (--pending[d].waiting == 0) ready.push_back(d);
    }
    if (resolved == pending.size()) return;
    std::string names;
    const NamedExpression* first = nullptr;
    for (const Pending& p : pending)
        if (p.waiting > 0) {
            if (!first) first = p.e;
            names += (names.empty() ? "" : ", ") + p.e->name;
        }
    throw InputError(source + ": " + first->path + ": constants depend on each other in a cycle (" +
                     excerpt(names, 200) + ")");
}

}  // namespace spinscape::core
