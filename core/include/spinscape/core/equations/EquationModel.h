#pragma once
// A DynamicalSystem written as expressions in a model file (docs/model-format.md,
// "Equation models"), the way AUTO, MatCont and XPPAUT users write their systems.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/equations/EquationSpec.h"

namespace spinscape::core {

class EquationEvaluator;

/// dx/dt = f(x, p) with f given as muparser expressions. Evaluation is const and safe to
/// call concurrently: each thread gets its own compiled copy of the expressions (created on
/// the thread's first call, then reused without allocation).
class EquationModel final : public DynamicalSystem {
  public:
    /// Compiles and checks spec: syntax, unknown symbols, division by a constant zero,
    /// explicit Jacobian entries and symmetries against sampled points.
    /// Throws InputError naming spec.source, the JSON path and the problem.
    explicit EquationModel(EquationSpec spec);
    ~EquationModel() override;
    EquationModel(const EquationModel&) = delete;
    EquationModel& operator=(const EquationModel&) = delete;

    std::string name() const override { return spec_.name; }
    void evaluate(ConstVectorRef x, ConstVectorRef p, VectorRef f) const override;
    /// Explicit entries from the file's "jacobian/states" when given, else Richardson-
    /// extrapolated central differences (about 1e-11 relative).
    void jacobianState(ConstVectorRef x, ConstVectorRef p, MatrixRef J) const override;
    void jacobianParameters(ConstVectorRef x, ConstVectorRef p, MatrixRef Jp) const override;
    void jacobianParameter(ConstVectorRef x, ConstVectorRef p, Eigen::Index k,
                           VectorRef df_dpk) const override;
    /// True only when the file gives "jacobian/states" (verified against differences at load).
    bool hasExactJacobian() const override { return spec_.jacobian_states.has_value(); }
    /// True only when the file gives "jacobian/parameters".
    bool hasExactParameterJacobian() const { return spec_.jacobian_parameters.has_value(); }
    void evaluateOutputs(ConstVectorRef x, ConstVectorRef p, VectorRef y) const override;

    const std::string& description() const { return spec_.description; }
    /// The file name (or label) the model came from, as used in messages.
    const std::string& source() const { return spec_.source; }
    /// Non-fatal findings of the load: unknown keys, rhs not finite at the default point.
    const std::vector<std::string>& warnings() const { return spec_.warnings; }
    const EquationSpec& spec() const { return spec_; }

  private:
    EquationEvaluator& evaluator() const;

    EquationSpec spec_;
    std::uint64_t id_;  ///< never reused, so a thread's cached evaluator can't alias another model
};

/// Reads an equation-model file. Throws InputError "file:line:column: malformed JSON ..."
/// or "file: /json/path: problem" (see parseEquationSpec and EquationModel).
std::unique_ptr<EquationModel> loadEquationModel(const std::filesystem::path& json);

/// Same for an already parsed document; source_name labels messages (usually the path).
std::unique_ptr<EquationModel> parseEquationModel(const nlohmann::json& document,
                                                  const std::string& source_name);

}  // namespace spinscape::core
