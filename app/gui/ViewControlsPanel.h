#pragma once
// Dock panel: the aircraft attitude (phi, theta, psi in degrees), the camera preset and
// scene toggles. Emits changes; the main window applies them to the 3-D view.

#include <QWidget>

#include "spinscape/render/AircraftScene.h"

class QDoubleSpinBox;
class QComboBox;
class QCheckBox;

namespace spinscape::app {

class ViewControlsPanel : public QWidget {
    Q_OBJECT
public:
    explicit ViewControlsPanel(QWidget* parent = nullptr);

    render::Attitude attitude() const;  ///< radians
    /// Sets the spin boxes without emitting attitudeChanged.
    void setAttitudeDegrees(double phi_deg, double theta_deg, double psi_deg);
    render::ViewPreset viewPreset() const;
    bool showBodyAxes() const;
    bool showGround() const;

signals:
    void attitudeChanged();
    void viewPresetChosen(spinscape::render::ViewPreset preset);
    void layersToggled();

private:
    QDoubleSpinBox* phi_;
    QDoubleSpinBox* theta_;
    QDoubleSpinBox* psi_;
    QComboBox* view_;
    QCheckBox* axes_;
    QCheckBox* ground_;
};

}  // namespace spinscape::app
