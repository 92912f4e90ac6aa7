#pragma once
// The workstation as the study document tests drive it: the window, its session controller
// and its study document, shown, with no modal prompt and no autosave unless a test asks.

#include <QApplication>
#include <QMessageBox>
#include <QObject>
#include <filesystem>

#include "WorkstationDriver.h"
#include "gui/MainWindow.h"
#include "gui/SessionController.h"
#include "gui/StudyDocument.h"

namespace spinscape::testing {

struct StudyWorkstation {
    app::MainWindow window;
    app::SessionController sessions{window};
    app::StudyDocument document{window, sessions};
    explicit StudyWorkstation(int width = 1200, int height = 800) {
        window.resize(width, height);
        window.show();
        document.setPromptAnswer(QMessageBox::Discard);  // no modal prompt in a test
        document.setAutosaveInterval(3600 * 1000);         // autosaves only when a test asks
    }
    /// Opens a study or session file and waits until its runs are done and its view is back.
    bool openAndWait(const std::filesystem::path& p, int timeout_ms = 120000) {
        bool restored = false;
        auto c = QObject::connect(&sessions, &app::SessionController::viewRestored, [&] { restored = true; });
        const bool ok = document.open(QString::fromStdString(p.string())) &&
                        waitUntil([&] { return restored && !sessions.running(); }, timeout_ms);
        QObject::disconnect(c);
        QApplication::processEvents();
        return ok;
    }
};

}  // namespace spinscape::testing
