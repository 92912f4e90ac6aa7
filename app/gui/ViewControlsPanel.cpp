#include "gui/ViewControlsPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QSignalBlocker>
#include <numbers>

namespace spinscape::app {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;

QDoubleSpinBox* angleBox(double lo, double hi, const QString& tip, QWidget* parent) {
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(lo, hi);
    box->setDecimals(1);
    box->setSingleStep(5.0);
    box->setSuffix(QStringLiteral(" deg"));
    box->setToolTip(tip);
    box->setKeyboardTracking(false);
    return box;
}
}  // namespace

ViewControlsPanel::ViewControlsPanel(QWidget* parent) : QWidget(parent) {
    auto* form = new QFormLayout(this);
    phi_ = angleBox(-180, 180, tr("Bank angle phi (> 0: right wing down)"), this);
    theta_ = angleBox(-90, 90, tr("Pitch angle theta (> 0: nose up)"), this);
    psi_ = angleBox(-180, 180, tr("Heading psi (0: north)"), this);
    view_ = new QComboBox(this);
    view_->addItem(tr("Three-quarter"), static_cast<int>(render::ViewPreset::ThreeQuarter));
    view_->addItem(tr("Rear"), static_cast<int>(render::ViewPreset::Rear));
    axes_ = new QCheckBox(tr("Body axes"), this);
    axes_->setChecked(true);
    ground_ = new QCheckBox(tr("Ground grid"), this);
    ground_->setChecked(true);
    form->addRow(tr("phi"), phi_);
    form->addRow(tr("theta"), theta_);
    form->addRow(tr("psi"), psi_);
    form->addRow(tr("Camera"), view_);
    form->addRow(axes_);
    form->addRow(ground_);
    for (auto* box : {phi_, theta_, psi_})
        connect(box, &QDoubleSpinBox::valueChanged, this, &ViewControlsPanel::attitudeChanged);
    connect(view_, &QComboBox::activated, this,
            [this] { emit viewPresetChosen(viewPreset()); });
    connect(axes_, &QCheckBox::toggled, this, &ViewControlsPanel::layersToggled);
    connect(ground_, &QCheckBox::toggled, this, &ViewControlsPanel::layersToggled);
}

render::Attitude ViewControlsPanel::attitude() const {
    return {phi_->value() * kDegToRad, theta_->value() * kDegToRad, psi_->value() * kDegToRad};
}

void ViewControlsPanel::setAttitudeDegrees(double phi_deg, double theta_deg, double psi_deg) {
    const QSignalBlocker b1(phi_), b2(theta_), b3(psi_);
    phi_->setValue(phi_deg);
    theta_->setValue(theta_deg);
    psi_->setValue(psi_deg);
}

render::ViewPreset ViewControlsPanel::viewPreset() const {
    return static_cast<render::ViewPreset>(view_->currentData().toInt());
}

bool ViewControlsPanel::showBodyAxes() const { return axes_->isChecked(); }
bool ViewControlsPanel::showGround() const { return ground_->isChecked(); }

}  // namespace spinscape::app
