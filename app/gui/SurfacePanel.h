#pragma once
// The equilibrium surface over two parameters: the continuation panel's model, free
// parameter, range, fixed values and start, swept over rows of a second parameter, with one
// state lifted; fold and Hopf curves on the sheet by two-parameter continuation. The result
// is drawn in the 3-D view.

#include <QWidget>

#include "spinscape/core/study/Computation.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace spinscape::app {

class ContinuationPanel;
class StudyController;

class SurfacePanel : public QWidget {
    Q_OBJECT
public:
    SurfacePanel(StudyController& controller, ContinuationPanel& continuation, QWidget* parent = nullptr);
    QComboBox* secondParameter() { return second_; }
    QComboBox* liftedState() { return lifted_; }
    QLineEdit* minEdit() { return min_; }
    QLineEdit* maxEdit() { return max_; }
    QLineEdit* rowsEdit() { return rows_; }
    QPushButton* runButton() { return run_; }
    QLabel* errorLabel() { return error_; }
    int lastRunId() const { return last_run_; }
    /// InputError naming the field if invalid.
    core::study::Computation computation() const;

signals:
    void submitted(int id);

private:
    void fillLists();
    StudyController& controller_;
    ContinuationPanel& continuation_;
    QComboBox* second_;
    QLineEdit* min_;
    QLineEdit* max_;
    QLineEdit* rows_;
    QComboBox* lifted_;
    QCheckBox* discover_;
    QLabel* error_;
    QPushButton* run_;
    int last_run_ = -1;
};

}  // namespace spinscape::app
