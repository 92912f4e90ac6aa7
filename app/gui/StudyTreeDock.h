#pragma once
// The study as a provenance tree: model > computations (status, what they started from) >
// results (branches and curves with their origin, point counts and stop reasons) > special
// points. Selecting a special point or a branch selects that point in every view; the
// selected point's item is highlighted when another view selects it.

#include <QWidget>
#include <map>

#include "gui/Selection.h"

class QTreeWidget;
class QTreeWidgetItem;

namespace spinscape::app {

class StudyController;

class StudyTreeDock : public QWidget {
    Q_OBJECT
public:
    StudyTreeDock(StudyController& controller, Selection& selection, QWidget* parent = nullptr);
    QTreeWidget* tree() { return tree_; }
    /// The item of a computation (nullptr if unknown).
    QTreeWidgetItem* itemOf(int computation) const;

private:
    void rebuildComputation(int id);
    QTreeWidgetItem* modelItem(const std::string& label);
    void onSelectionChanged();

    StudyController& controller_;
    Selection& selection_;
    QTreeWidget* tree_;
    std::map<int, QTreeWidgetItem*> items_;
    bool selecting_ = false;
};

}  // namespace spinscape::app
