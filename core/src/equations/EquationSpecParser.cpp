// Reads the JSON of an equation model into an EquationSpec, checking types, names, units
// and the completeness of the right-hand side (docs/model-format.md, "Equation models").

#include <cmath>
#include <map>
#include <set>

#include "spinscape/core/Error.h"
#include "spinscape/core/equations/EquationEvaluator.h"
#include "spinscape/core/equations/EquationJson.h"
#include "spinscape/core/equations/EquationSpec.h"
#include "spinscape/core/equations/EquationUnits.h"

namespace spinscape::core {
namespace {

using nlohmann::json;

constexpr int kFormatVersion = 1;

class SpecReader {
  public:
    SpecReader(const json& document, EquationSpec& spec)
        : doc_(document), spec_(spec), in_(spec.source, spec.warnings) {}

    void read() {
        in_.requireObject(doc_, "");
        readHeader();
        readVariables("/states", spec_.states, true);
        if (doc_.contains("parameters")) readVariables("/parameters", spec_.parameters, false);
        if (doc_.contains("constants")) readConstants();
        if (doc_.contains("definitions")) readDefinitions();
        readRhs();
        if (doc_.contains("outputs")) readOutputs();
        if (doc_.contains("jacobian")) readJacobian();
        if (doc_.contains("symmetries")) readSymmetries();
    }

  private:
    void readHeader() {
        in_.warnUnknownKeys(
            doc_, "",
            {"format", "version", "kind", "name", "description", "notes", "references", "states",
             "parameters", "constants", "definitions", "rhs", "outputs", "jacobian", "symmetries"});
        const std::string format = in_.string(in_.member(doc_, "", "format"), "/format");
        if (format != "spinscape-model") {
            in_.fail("/format", "expected \"spinscape-model\", got \"" + format + "\"");
        }
        const json& version = in_.member(doc_, "", "version");
        if (!version.is_number_integer())
            in_.fail("/version", "expected an integer, got " + in_.describe(version));
        if (version.get<long long>() != kFormatVersion) {
            in_.fail("/version", "unsupported version " + version.dump() +
                                     " (this build reads version " +
                                     std::to_string(kFormatVersion) + ")");
        }
        const std::string kind = in_.string(in_.member(doc_, "", "kind"), "/kind");
        if (kind != "equations") {
            in_.fail("/kind", "expected \"equations\" for an equation model, got \"" + kind + "\"");
        }
        spec_.name = in_.string(in_.member(doc_, "", "name"), "/name");
        if (spec_.name.empty()) in_.fail("/name", "must not be empty");
        if (doc_.contains("description"))
            spec_.description = in_.string(doc_["description"], "/description");
    }

    void declare(const std::string& name, const std::string& path) {
        in_.checkIdentifier(name, path);
        auto [it, inserted] = declared_.emplace(name, path);
        if (!inserted)
            in_.fail(path,
                     "duplicate name '" + name + "' (already declared at " + it->second + ")");
    }

    Variable readVariable(const json& entry, const std::string& path, bool is_state) {
        in_.requireObject(entry, path);
        in_.warnUnknownKeys(entry, path,
                            {"name", "unit", "display_unit", "display_per_internal", "default",
                             "min", "max", "description"});
        Variable v;
        v.name = in_.string(in_.member(entry, path, "name"), path + "/name");
        declare(v.name, path + "/name");
        const std::string unit =
            entry.contains("unit") ? in_.string(entry["unit"], path + "/unit") : "1";
        std::optional<std::string> display;
        if (entry.contains("display_unit"))
            display = in_.string(entry["display_unit"], path + "/display_unit");
        std::optional<double> factor;
        if (entry.contains("display_per_internal")) {
            factor = in_.number(entry["display_per_internal"], path + "/display_per_internal");
        }
        const UnitConversion u =
            resolveUnit(unit, display, factor, spec_.source + ": " + path + "/unit");
        v.unit = u.unit;
        v.display_unit = u.display_unit;
        v.display_per_internal = u.display_per_internal;
        if (entry.contains("default"))
            v.default_value = in_.number(entry["default"], path + "/default");
        if (entry.contains("min") && !entry["min"].is_null())
            v.lower = in_.number(entry["min"], path + "/min");
        if (entry.contains("max") && !entry["max"].is_null())
            v.upper = in_.number(entry["max"], path + "/max");
        if (entry.contains("description"))
            v.description = in_.string(entry["description"], path + "/description");
        if (v.lower > v.upper) in_.fail(path, "min > max");
        if (v.default_value < v.lower || v.default_value > v.upper) {
            in_.fail(path + "/default", std::string("default lies outside [min, max] of this ") +
                                            (is_state ? "state" : "parameter"));
        }
        return v;
    }

    void readVariables(const std::string& path, std::vector<Variable>& out, bool is_state) {
        const json& list = in_.member(doc_, "", path.substr(1));
        in_.requireArray(list, path);
        if (is_state && list.empty()) in_.fail(path, "an equation model needs at least one state");
        for (std::size_t i = 0; i < list.size(); ++i) {
            out.push_back(readVariable(list[i], path + "/" + std::to_string(i), is_state));
        }
    }

    void readConstants() {
        const json& constants = doc_["constants"];
        in_.requireObject(constants, "/constants");
        std::vector<NamedExpression> pending;
        for (const auto& [name, value] : constants.items()) {
            const std::string path = "/constants/" + name;
            declare(name, path);
            if (value.is_number()) {
                spec_.constants.emplace_back(name, in_.number(value, path));
            } else if (value.is_string()) {
                pending.push_back({name, value.get<std::string>(), path});
            } else {
                in_.fail(path, "expected a number or a constant expression string, got " +
                                   in_.describe(value));
            }
        }
        resolveConstantExpressions(pending, spec_.constants, spec_.source);
    }

    NamedExpression expression(const json& value, const std::string& name,
                               const std::string& path) {
        if (value.is_string()) return {name, value.get<std::string>(), path};
        if (value.is_number()) return {name, value.dump(), path};
        in_.fail(path, "expected an expression string, got " + in_.describe(value));
    }

    void readDefinitions() {
        const json& list = doc_["definitions"];
        in_.requireArray(list, "/definitions");
        for (std::size_t i = 0; i < list.size(); ++i) {
            const std::string path = "/definitions/" + std::to_string(i);
            in_.requireObject(list[i], path);
            in_.warnUnknownKeys(list[i], path, {"name", "expr", "description"});
            const std::string name = in_.string(in_.member(list[i], path, "name"), path + "/name");
            declare(name, path + "/name");
            spec_.definitions.push_back(
                expression(in_.member(list[i], path, "expr"), name, path + "/expr"));
        }
    }

    void readRhs() {
        const json& rhs = in_.member(doc_, "", "rhs");
        in_.requireObject(rhs, "/rhs");
        for (const auto& [key, value] : rhs.items()) {
            if (!hasState(key)) {
                in_.fail("/rhs/" + key,
                         "rhs for unknown state '" + key + "' (states: " + stateNames() + ")");
            }
        }
        for (const Variable& s : spec_.states) {
            if (!rhs.contains(s.name)) in_.fail("/rhs", "missing rhs for state '" + s.name + "'");
            spec_.rhs.push_back(expression(rhs[s.name], s.name, "/rhs/" + s.name));
        }
    }

    void readOutputs() {
        const json& list = doc_["outputs"];
        in_.requireArray(list, "/outputs");
        for (std::size_t i = 0; i < list.size(); ++i) {
            const std::string path = "/outputs/" + std::to_string(i);
            in_.requireObject(list[i], path);
            json variable = list[i];
            const NamedExpression e =
                expression(in_.member(list[i], path, "expr"), "", path + "/expr");
            variable.erase("expr");
            spec_.outputs.push_back(readVariable(variable, path, false));
            spec_.output_expressions.push_back({spec_.outputs.back().name, e.expr, e.path});
        }
    }

    std::vector<NamedExpression> readJacobianBlock(const json& block, const std::string& path,
                                                   const std::vector<Variable>& columns) {
        in_.requireObject(block, path);
        const std::size_t n = spec_.states.size();
        std::vector<NamedExpression> entries(n * columns.size());
        for (const auto& [row_name, row] : block.items()) {
            const std::string row_path = path + "/" + row_name;
            const auto i = indexOf(spec_.states, row_name);
            if (!i)
                in_.fail(row_path, "jacobian row for unknown state '" + row_name +
                                       "' (states: " + stateNames() + ")");
            in_.requireObject(row, row_path);
            for (const auto& [col_name, value] : row.items()) {
                const auto j = indexOf(columns, col_name);
                if (!j)
                    in_.fail(row_path + "/" + col_name,
                             "jacobian column '" + col_name + "' is not a " +
                                 (&columns == &spec_.states ? "state" : "parameter"));
                entries[*i * columns.size() + *j] = expression(
                    value, "d(" + row_name + ")/d(" + col_name + ")", row_path + "/" + col_name);
            }
        }
        return entries;
    }

    void readJacobian() {
        const json& jac = doc_["jacobian"];
        in_.requireObject(jac, "/jacobian");
        in_.warnUnknownKeys(jac, "/jacobian", {"states", "parameters"});
        if (jac.contains("states")) {
            spec_.jacobian_states =
                readJacobianBlock(jac["states"], "/jacobian/states", spec_.states);
        }
        if (jac.contains("parameters")) {
            spec_.jacobian_parameters =
                readJacobianBlock(jac["parameters"], "/jacobian/parameters", spec_.parameters);
        }
    }

    Vector readSigns(const json& symmetry, const std::string& path, const char* key,
                     const std::vector<Variable>& vars) {
        Vector signs = Vector::Ones(static_cast<Eigen::Index>(vars.size()));
        if (!symmetry.contains(key)) return signs;
        const json& block = symmetry[key];
        const std::string block_path = path + "/" + key;
        in_.requireObject(block, block_path);
        for (const auto& [name, value] : block.items()) {
            const auto i = indexOf(vars, name);
            if (!i) in_.fail(block_path + "/" + name, "unknown name '" + name + "'");
            const double s = in_.number(value, block_path + "/" + name);
            if (s != 1.0 && s != -1.0) in_.fail(block_path + "/" + name, "a sign must be 1 or -1");
            signs[static_cast<Eigen::Index>(*i)] = s;
        }
        return signs;
    }

    void readSymmetries() {
        const json& list = doc_["symmetries"];
        in_.requireArray(list, "/symmetries");
        for (std::size_t i = 0; i < list.size(); ++i) {
            const std::string path = "/symmetries/" + std::to_string(i);
            in_.requireObject(list[i], path);
            in_.warnUnknownKeys(list[i], path, {"name", "states", "parameters", "description"});
            Symmetry s;
            s.name = in_.string(in_.member(list[i], path, "name"), path + "/name");
            s.state_signs = readSigns(list[i], path, "states", spec_.states);
            s.parameter_signs = readSigns(list[i], path, "parameters", spec_.parameters);
            if ((s.state_signs.array() == 1.0).all() && (s.parameter_signs.array() == 1.0).all()) {
                in_.fail(path, "symmetry '" + s.name + "' flips nothing");
            }
            spec_.symmetries.push_back(std::move(s));
        }
    }

    static std::optional<std::size_t> indexOf(const std::vector<Variable>& vars,
                                              const std::string& name) {
        for (std::size_t i = 0; i < vars.size(); ++i) {
            if (vars[i].name == name) return i;
        }
        return std::nullopt;
    }
    bool hasState(const std::string& name) const { return indexOf(spec_.states, name).has_value(); }
    std::string stateNames() const {
        std::string all;
        for (const auto& s : spec_.states) all += (all.empty() ? "" : ", ") + s.name;
        return all;
    }

    const json& doc_;
    EquationSpec& spec_;
    JsonFieldReader in_;
    std::map<std::string, std::string> declared_;
};

}  // namespace

EquationSpec parseEquationSpec(const nlohmann::json& document, const std::string& source) {
    EquationSpec spec;
    spec.source = source;
    SpecReader(document, spec).read();
    return spec;
}

}  // namespace spinscape::core
