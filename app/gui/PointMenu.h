#pragma once
// The context menu on a plot point (issue 10 item 7): a right-click near a branch or curve
// point selects it (as a left-click does, nearest in screen distance) and opens this menu
// with the actions the inspector offers for that point - continue in another parameter,
// follow the LP/HB in two parameters, switch at a BP, continue the limit cycle, the curve
// point's branches and curve switch, simulate from here, copy as JSON/CSV. Each entry
// presses the inspector's own button, so the menu and the inspector never disagree.

#include <QObject>
#include <QPoint>

class QMenu;

namespace spinscape::app {

class InspectorDock;

class PointMenu : public QObject {
    Q_OBJECT
public:
    PointMenu(InspectorDock& inspector, QWidget* parent);
    /// Fills the menu for the selected point (the inspector shows it already) and opens it
    /// at the global position, without blocking.
    void popup(const QPoint& global_pos);
    QMenu* menu() { return menu_; }

private:
    void fill();

    InspectorDock& inspector_;
    QMenu* menu_;
};

}  // namespace spinscape::app
