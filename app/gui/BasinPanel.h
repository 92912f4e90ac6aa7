#pragma once
// Basins of attraction from a point: a grid over two initial states (or parameters) around
// the selected equilibrium's state and parameters, each cell simulated for `duration` and
// classified. Long runs show their cell progress and stop on Cancel between cells.

#include <QWidget>
#include <optional>

#include "gui/Selection.h"
#include "spinscape/core/study/Computation.h"

class QLabel;
class QLineEdit;
class QPushButton;

namespace spinscape::app {

class StudyController;

class BasinPanel : public QWidget {
    Q_OBJECT
public:
    BasinPanel(StudyController& controller, QWidget* parent = nullptr);
    void startFrom(const PointRef& ref);
    QLineEdit* xAxis() { return x_; }
    QLineEdit* yAxis() { return y_; }
    QLineEdit* durationEdit() { return duration_; }
    QPushButton* runButton() { return run_; }
    QLabel* errorLabel() { return error_; }
    core::study::Computation computation() const;

signals:
    void submitted(int id);

private:
    StudyController& controller_;
    QLabel* from_;
    QLineEdit* x_;
    QLineEdit* y_;
    QLineEdit* duration_;
    QLabel* error_;
    QPushButton* run_;
    std::optional<PointRef> from_ref_;
};

}  // namespace spinscape::app
