#include "gui/PointMenu.h"

#include <QComboBox>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>

#include "gui/InspectorDock.h"

namespace spinscape::app {

PointMenu::PointMenu(InspectorDock& inspector, QWidget* parent)
    : QObject(parent), inspector_(inspector), menu_(new QMenu(parent)) {
    menu_->setObjectName(QStringLiteral("pointMenu"));
}

// The inspector's action buttons in its order, those it offers for this point: enabled and
// not hidden (the curve-point actions are hidden on branch points). Button texts say the
// action; "Follow in 2 parameters" names the second parameter and range it will use.
void PointMenu::fill() {
    menu_->clear();
    const std::vector<QPushButton*> buttons = inspector_.actionButtons();
    for (QPushButton* b : buttons) {
        if (!b->isEnabled() || !b->isVisibleTo(&inspector_)) continue;
        QString text = b->text();
        if (b == inspector_.curveButton())
            text += tr(": %1 from %2 to %3")
                        .arg(inspector_.secondParameter()->currentText(), inspector_.secondMin()->text(),
                             inspector_.secondMax()->text());
        if (b == inspector_.copyJsonButton()) menu_->addSeparator();
        QAction* a = menu_->addAction(text);
        connect(a, &QAction::triggered, b, &QPushButton::click);
    }
}

void PointMenu::popup(const QPoint& global_pos) {
    fill();
    if (!menu_->isEmpty()) menu_->popup(global_pos);
}

}  // namespace spinscape::app
