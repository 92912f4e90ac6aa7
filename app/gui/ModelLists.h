#pragma once
// The "second parameter" and "lifted state" lists of the panels that sweep a branch over a
// second control (Surface, Map): every parameter and state of the model, delta_e and p
// chosen first when the model has them (the seeds' usual surface); and the one check of the
// second parameter and its range both panels start their computation with.

#include <QComboBox>
#include <algorithm>

#include "cli/Arguments.h"
#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/study/Study.h"

namespace spinscape::app {

inline void fillSecondParameterAndLiftedState(const core::DynamicalSystem& system, QComboBox& second,
                                              QComboBox& lifted) {
    second.clear();
    lifted.clear();
    for (const auto& p : system.parameters()) second.addItem(QString::fromStdString(p.name));
    for (const auto& x : system.states()) lifted.addItem(QString::fromStdString(x.name));
    second.setCurrentIndex(std::max(0, second.findText(QStringLiteral("delta_e"))));
    lifted.setCurrentIndex(std::max(0, lifted.findText(QStringLiteral("p"))));
}

/// The same for the model a panel names, when the study can load it: one that does not (a
/// file gone) leaves the lists as they are, and the panel's Run reports why.
inline void fillSecondParameterAndLiftedState(core::study::Study& study, const core::study::ModelRef& model,
                                              QComboBox& second, QComboBox& lifted) {
    std::shared_ptr<const core::DynamicalSystem> system;
    try {
        system = study.model(model);
    } catch (const std::exception&) {
        return;
    }
    fillSecondParameterAndLiftedState(*system, second, lifted);
}

/// The second parameter of a sweep over the branch in `free_parameter`, and its range (display
/// texts -> internal units): a parameter other than the free one, two numbers in the CLI's
/// grammar, from < to, inside the parameter's range; InputError naming the field otherwise.
struct SecondParameter {
    Eigen::Index index = 0;
    double min = 0, max = 0;                  ///< internal units
    double min_display = 0, max_display = 0;  ///< as typed
};
inline SecondParameter checkSecondParameter(const core::DynamicalSystem& system, Eigen::Index free_parameter,
                                       const QString& name, const QString& from, const QString& to) {
    using core::InputError;
    SecondParameter s;
    s.index = system.requireParameterIndex(name.toStdString());
    if (s.index == free_parameter) throw InputError("second parameter: must differ from the free parameter");
    const core::Variable& var = system.parameters()[static_cast<std::size_t>(s.index)];
    s.min_display = parseNumber(from.trimmed().toStdString(), "from");
    s.max_display = parseNumber(to.trimmed().toStdString(), "to");
    s.min = var.fromDisplay(s.min_display);
    s.max = var.fromDisplay(s.max_display);
    if (!(s.min < s.max)) throw InputError("second parameter range: 'from' must be below 'to'");
    for (double v : {s.min, s.max})
        if (v < var.lower || v > var.upper)
            throw InputError("second parameter range: " + std::to_string(var.toDisplay(v)) + " " + var.display_unit +
                             " is outside " + var.name + "'s range");
    return s;
}

}  // namespace spinscape::app
