#include "gui/CatastropheMapWindow.h"

#include <QTabWidget>
#include <QVBoxLayout>

#include "figures/SurfaceFigures.h"
#include "spinscape/core/analysis/SurfaceIO.h"
#include "spinscape/render/SurfaceFraming.h"
#include "spinscape/widgets/PlotPanel.h"
#include "spinscape/widgets/RenderView.h"

namespace spinscape::app {

namespace an = core::analysis;

nlohmann::json catastropheMapDocument(const core::DynamicalSystem& system, const an::EquilibriumSurface& surface,
                                      const an::CountGrid& counts) {
    const an::CatastropheMap map = an::makeCatastropheMap(system.name(), counts, surface.fold_curves);
    nlohmann::json doc = an::surfaceJson(system, surface);
    doc["catastrophe_map"] = an::catastropheMapJson(system, map);
    return doc;
}

CatastropheMapWindow::CatastropheMapWindow(QWidget* parent)
    : QWidget(parent, Qt::Window), tabs_(new QTabWidget(this)), plot_(new widgets::PlotPanel(this)),
      view_(new widgets::RenderView(this)) {
    setWindowTitle(tr("Catastrophe map"));
    tabs_->addTab(plot_, tr("2-D map"));
    tabs_->addTab(view_, tr("3-D map"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(tabs_);
    resize(1000, 750);
    // A page that was never shown has no real size: frame the 3-D map when it is shown.
    connect(tabs_, &QTabWidget::currentChanged, this, [this](int page) {
        if (page == 1) fitCamera();
    });
}

void CatastropheMapWindow::fitCamera() {
    // Both pages share the tab area's size; the shown page has it even before the other.
    const QSize size = view_->isVisible() ? view_->size() : plot_->size();
    if (size.width() < 50 || size.height() < 50) return;
    view_->setCamera(render::fitCameraToScene(scene_, render::cameraForCatastropheMap(), size.width(), size.height()));
}

void CatastropheMapWindow::showMap(const nlohmann::json& document, const QString& title, int page) {
    figures::plotCatastropheMap(*plot_, document, title.toStdString());
    tabs_->setCurrentIndex(page);
    show();
    raise();
    scene_ = figures::catastropheMapScene(document, "catastrophe map");
    view_->setScene(scene_);
    view_->setCamera(render::cameraForCatastropheMap());
    fitCamera();
}

}  // namespace spinscape::app
