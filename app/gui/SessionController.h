#pragma once
// Puts a session in the workstation: runs its computations on a worker thread (progress in
// the status bar, cancel between runs), lists runs and figures in the Session dock, and
// shows a chosen figure live - branch diagrams and time histories in the Plot dock, the
// equilibrium surface or the aircraft's attitude in the 3-D view.

#include <QObject>
#include <atomic>
#include <filesystem>
#include <thread>

#include "spinscape/core/session/Session.h"

class QProgressBar;
class QPushButton;
class QTreeWidgetItem;

namespace spinscape::app {

class MainWindow;

class SessionController : public QObject {
    Q_OBJECT
public:
    explicit SessionController(MainWindow& window);
    /// Cancels and waits for the worker (a run in progress finishes first).
    ~SessionController() override;

    /// Loads the session and starts computing its runs. A bad file is reported in a
    /// message box and the current session is kept.
    void open(const std::filesystem::path& path);
    /// Saves the session (runs, figures, view) atomically; reports failure, keeps the work.
    void save(const std::filesystem::path& path);
    void cancel();
    bool running() const { return worker_.joinable() && !finished_; }

signals:
    void runFinished(int index, int status, QString message);
    void allRunsFinished(bool cancelled);

private:
    void startWorker();
    void onRunFinished(int index, int status, const QString& message);
    void onAllRunsFinished(bool cancelled);
    void showFigure(QTreeWidgetItem* item);
    void showFigure(const core::SessionFigure& figure);
    void populateTree();
    void joinWorker();

    MainWindow& window_;
    core::Session session_;
    std::filesystem::path session_path_;
    std::filesystem::path output_dir_;
    std::thread worker_;
    std::atomic<bool> cancel_{false};
    std::atomic<bool> finished_{true};
    QProgressBar* progress_;
    QPushButton* cancel_button_;
    std::vector<QTreeWidgetItem*> run_items_;
};

}  // namespace spinscape::app
