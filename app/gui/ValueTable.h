#pragma once
// The value tables of the Trim and Continuation panels: one row per variable - its name, its
// value in display units (the only editable cell, checked by the panel when committed), its
// unit, and a note (what the row is, or the variable's range).

#include <QHeaderView>
#include <QString>
#include <QStringList>
#include <QTableWidget>

#include "spinscape/core/DynamicalSystem.h"

namespace spinscape::app {

/// The four columns with these titles, no row numbers, each column as wide as its text and
/// the note taking the rest.
inline void setUpValueTable(QTableWidget& table, const QStringList& titles) {
    table.setColumnCount(4);
    table.setHorizontalHeaderLabels(titles);
    table.verticalHeader()->setVisible(false);
    table.horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table.horizontalHeader()->setStretchLastSection(true);
}

/// Appends the row for v at value (internal units); returns its index.
inline int addValueRow(QTableWidget& table, const core::Variable& v, double value, const QString& note) {
    auto fixed = [](const QString& text) {
        auto* item = new QTableWidgetItem(text);
        item->setFlags(item->flags() & ~Qt::ItemIsEditable);
        return item;
    };
    const int row = table.rowCount();
    table.insertRow(row);
    table.setItem(row, 0, fixed(QString::fromStdString(v.name)));
    table.setItem(row, 1, new QTableWidgetItem(QString::number(v.toDisplay(value), 'g', 10)));
    table.setItem(row, 2, fixed(QString::fromStdString(v.display_unit)));
    table.setItem(row, 3, fixed(note));
    return row;
}

}  // namespace spinscape::app
