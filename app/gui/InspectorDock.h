#pragma once
// The point inspector: the selected point's parameters and state in display units, its
// stability label, eigenvalues (real, imaginary, frequency, damping ratio, time to double or
// half), for a special point its type, l1 or fold coefficient and whether it was located;
// and the actions from a point (continue in another parameter, follow an LP/HB in two
// parameters, switch branch at a BP, simulate from here, copy as JSON/CSV).

#include <QWidget>
#include <complex>
#include <vector>

#include "gui/Selection.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace spinscape::app {

class StudyController;

class InspectorDock : public QWidget {
    Q_OBJECT
public:
    InspectorDock(StudyController& controller, Selection& selection, QWidget* parent = nullptr);

    QTableWidget* eigenvalueTable() { return eigen_; }
    QTableWidget* valueTable() { return values_; }
    QLabel* header() { return header_; }
    QPushButton* curveButton() { return curve_button_; }
    QPushButton* simulateButton() { return simulate_button_; }
    QPushButton* cycleButton() { return cycle_button_; }
    /// Curve points: an equilibrium branch from here in the curve's first / second parameter.
    QPushButton* branchInFirstButton() { return branch_first_; }
    QPushButton* branchInSecondButton() { return branch_second_; }
    /// BT or ZH of a curve: the other curve (Hopf from a fold curve's BT/ZH, fold from a
    /// Hopf curve's).
    QPushButton* switchCurveButton() { return switch_curve_; }
    QComboBox* secondParameter() { return second_; }
    QLineEdit* secondMin() { return second_min_; }
    QLineEdit* secondMax() { return second_max_; }
    QPushButton* copyJsonButton() { return copy_json_; }
    QPushButton* copyCsvButton() { return copy_csv_; }
    /// Every action button in the inspector's order (the point menu offers the enabled,
    /// shown ones: gui/PointMenu.h).
    std::vector<QPushButton*> actionButtons() const;
    /// The selected point as JSON {"parameters": {name[unit]: v}, "state": {...}} / CSV.
    QString pointJson() const;
    QString pointCsv() const;
    /// Frequency [rad/s], damping ratio, and time to double (> 0) or half (< 0) [s] of lambda.
    struct Mode {
        double frequency, damping_ratio, time_to_double_or_half;
    };
    static Mode modeOf(std::complex<double> lambda);

signals:
    void continueFrom(const PointRef& ref);
    void simulateFrom(const PointRef& ref);
    void followCurve(const PointRef& ref, int second_parameter, double min_display, double max_display);
    void switchBranch(const PointRef& ref);
    /// "Continue limit cycle" at a selected HB of a branch (issue 13).
    void continueCycle(const PointRef& ref);
    /// An equilibrium branch from a curve point in parameter `parameter` (run at once).
    void continueIn(const PointRef& ref, int parameter);
    /// The other two-parameter curve through the selected BT/ZH point.
    void switchCurve(const PointRef& ref);
    void message(const QString& text);

private:
    void refresh();
    void showSpecial(const PointValues& v);
    void showCurvePoint(const PointValues& v);
    /// The second parameter's range fields at its model limits (+-20 display units around
    /// its value where it has none), unless the user typed a range.
    void fillSecondRange();

    StudyController& controller_;
    Selection& selection_;
    QLabel* header_;
    QLabel* special_;
    QTableWidget* values_;
    QTableWidget* eigen_;
    QComboBox* second_;
    QLineEdit* second_min_;
    QLineEdit* second_max_;
    QPushButton* continue_button_;
    QPushButton* curve_button_;
    QPushButton* switch_button_;
    QPushButton* simulate_button_;
    QPushButton* cycle_button_;
    QPushButton* branch_first_;
    QPushButton* branch_second_;
    QPushButton* switch_curve_;
    QPushButton* copy_json_;
    QPushButton* copy_csv_;
    bool range_typed_ = false;  ///< the second parameter's range was typed by the user
};

}  // namespace spinscape::app
