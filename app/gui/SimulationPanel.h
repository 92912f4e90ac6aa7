#pragma once
// Simulation from a point (no JSON by hand): the initial state is the selected equilibrium
// (pre-filled from the inspector's "Simulate from here"), optionally perturbed in one state;
// one control input (step, ramp or doublet) on any parameter; duration and integrator.
// Values in display units with the unit shown; bad values are refused with the reason.

#include <QWidget>
#include <optional>

#include "gui/Selection.h"
#include "spinscape/core/study/Computation.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace spinscape::app {

class StudyController;

class SimulationPanel : public QWidget {
    Q_OBJECT
public:
    SimulationPanel(StudyController& controller, QWidget* parent = nullptr);

    /// Takes the point's model, state and parameters as the initial condition.
    void startFrom(const PointRef& ref);
    QPushButton* runButton() { return run_; }
    QLineEdit* durationEdit() { return duration_; }
    QLabel* errorLabel() { return error_; }
    QComboBox* inputParameter() { return input_parameter_; }
    QLineEdit* inputAmount() { return input_amount_; }
    /// The computation from the fields; InputError naming the field if invalid.
    core::study::Computation computation() const;

signals:
    void submitted(int id);

private:
    void run();
    void updateUnits();

    StudyController& controller_;
    QLabel* from_;
    QLineEdit* duration_;
    QComboBox* perturb_state_;
    QLineEdit* perturb_amount_;
    QLabel* perturb_unit_;
    QComboBox* input_kind_;
    QComboBox* input_parameter_;
    QLineEdit* input_amount_;
    QLabel* input_unit_;
    QLineEdit* input_time_;
    QLineEdit* input_width_;
    QComboBox* integrator_;
    QLineEdit* dt_;
    QLabel* error_;
    QPushButton* run_;

    std::optional<PointRef> from_ref_;
    core::study::ModelRef model_;
    std::shared_ptr<const core::DynamicalSystem> system_;
    core::Vector state_, parameters_;
};

}  // namespace spinscape::app
