#pragma once
// The one-parameter continuation panel (no JSON by hand): model and formulation, the free
// parameter and its range (the model's limits as default), every other parameter in an
// editable table in display units with the unit shown, the start (the model's default
// state, or the selected point), both directions, discovery of disconnected branches, and
// the method and step options under "Advanced". A value is checked when it is entered, with
// the command line's own checks (applyAssignment), and refused with the reason. Editing a
// fixed value of the last run and pressing Enter recomputes that run.

#include <QWidget>
#include <array>
#include <optional>

#include "gui/Selection.h"
#include "spinscape/core/study/Computation.h"

class QCheckBox;
class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;
class QTableWidgetItem;

namespace spinscape::app {

class StudyController;

class ContinuationPanel : public QWidget {
    Q_OBJECT
public:
    ContinuationPanel(StudyController& controller, Selection& selection, QWidget* parent = nullptr);

    QComboBox* modelBox() { return model_; }
    QComboBox* freeBox() { return free_; }
    QLineEdit* minEdit() { return min_; }
    QLineEdit* maxEdit() { return max_; }
    QTableWidget* fixedTable() { return fixed_; }
    QPushButton* runButton() { return run_; }
    QCheckBox* discoverBox() { return discover_; }
    QCheckBox* liveBox() { return live_; }
    QLabel* errorLabel() { return error_; }
    QComboBox* startBox() { return start_; }
    QGroupBox* advancedBox() { return advanced_; }
    QComboBox* scalingBox() { return scaling_; }
    QLineEdit* dsMaxEdit() { return ds_max_; }
    /// Adds a model (a registry name or a model file) to the list and selects it.
    void addModel(const QString& name_or_path);
    /// Current model as chosen (name, formulation).
    core::study::ModelRef model() const;
    /// Pre-fills the panel to continue from a point: its model, its parameter values, the
    /// start "selected point" (the caller then picks another free parameter).
    void startFrom(const PointRef& ref);
    /// Builds the computation from the fields; InputError with the field's name if invalid.
    core::study::Computation computation() const;
    int lastRunId() const { return last_run_; }

signals:
    void modelChanged(const core::study::ModelRef& model);
    void submitted(int id);
    void message(const QString& text);

private:
    void loadModel();
    void fillFreeRange();
    void onFixedEdited(QTableWidgetItem* item);
    void run();
    core::continuation::ContinuationOptions advancedOptions() const;
    /// The step fields at the command line's defaults for the chosen scaling.
    void fillStepDefaults();

    StudyController& controller_;
    Selection& selection_;
    QComboBox* model_;
    QComboBox* formulation_;
    QComboBox* free_;
    QLineEdit* min_;
    QLineEdit* max_;
    QLabel* min_unit_;
    QLabel* max_unit_;
    QTableWidget* fixed_;
    QComboBox* start_;
    QCheckBox* both_;
    QCheckBox* discover_;
    QCheckBox* live_;
    QGroupBox* advanced_;
    QComboBox* method_;
    QComboBox* scaling_;
    QLineEdit* ds_;
    QLineEdit* ds_max_;
    QLineEdit* max_steps_;
    QLineEdit* tolerance_;
    QLabel* error_;
    QPushButton* run_;

    std::shared_ptr<const core::DynamicalSystem> system_;
    core::Vector parameters_;  ///< internal units, as accepted in the table
    core::Vector state_;       ///< default state (internal)
    std::optional<PointRef> start_point_;
    core::Vector start_state_;
    std::array<QString, 4> step_defaults_;  ///< ds, ds_max, max steps, tolerance as filled
    int last_run_ = -1;
    bool filling_ = false;  ///< guards table edits made by the panel itself
};

}  // namespace spinscape::app
