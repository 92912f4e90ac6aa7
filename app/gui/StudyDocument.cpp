#include "gui/StudyDocument.h"

#include <QAction>
#include <cmath>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDesktopServices>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QTreeWidget>
#include <QUndoStack>
#include <QUrl>

#include "cli/ComputationOutputs.h"
#include "cli/SessionExecutor.h"
#include "gui/ComputationUndo.h"
#include "gui/ExportDialog.h"
#include "gui/ExportPlot.h"
#include "gui/MainWindow.h"
#include "gui/SessionController.h"
#include "gui/StudyController.h"
#include "gui/StudyTreeDock.h"
#include "gui/StudyUndo.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/io/AtomicFile.h"
#include "spinscape/render/Png.h"
#include "spinscape/widgets/RenderView.h"

namespace spinscape::app {

namespace fs = std::filesystem;

namespace {
constexpr int kMaxRecent = 8;
constexpr int kFigureRole = Qt::UserRole + 1;  // as SessionController's tree items
constexpr int kRunRole = Qt::UserRole + 2;
const char* kRecentKey = "study/recent";
const char* kLayoutKey = "window/state";
const char* kGeometryKey = "window/geometry";

QString recoveryDir() {
    return QStandardPaths::writableLocation(QStandardPaths::CacheLocation) + QStringLiteral("/recovery");
}
// The study file a recovery file was autosaved from ("" for an untitled study).
QString originOf(const QString& recovery) { return recovery + QStringLiteral(".origin"); }
}  // namespace

StudyDocument::StudyDocument(MainWindow& window, SessionController& sessions)
    : QObject(&window),
      window_(window),
      sessions_(sessions),
      undo_(new QUndoStack(this)),
      editor_(std::make_unique<StudyEditor>(sessions, *undo_)),
      computations_(std::make_unique<ComputationEditor>(window.studyController(), *undo_)),
      autosave_(new QTimer(this)) {
    createActions();
    connect(undo_, &QUndoStack::cleanChanged, this, [this] { updateTitle(); });
    connect(undo_, &QUndoStack::indexChanged, this, [this] { emit documentChanged(); });
    connect(&sessions_, &SessionController::studyPathChanged, this, [this] { updateTitle(); });
    autosave_->setInterval(30000);
    connect(autosave_, &QTimer::timeout, this, &StudyDocument::autosaveNow);
    autosave_->start();
    window.installEventFilter(this);
    connect(&window.studyController(), &StudyController::computationRemoved, this, [this](int id) {
        if (window_.selection().current().computation == id) window_.selection().clear();
    });
    QSettings settings;
    window.restoreGeometry(settings.value(kGeometryKey).toByteArray());
    window.restoreState(settings.value(kLayoutKey).toByteArray());
    updateTitle();
}

StudyDocument::~StudyDocument() = default;

void StudyDocument::createActions() {
    QMenu* file = nullptr;
    for (QAction* a : window_.menuBar()->actions())
        if (a->menu() && a->text().remove(QLatin1Char('&')) == QLatin1String("File")) file = a->menu();
    if (!file) file = window_.menuBar()->addMenu(tr("&File"));
    QAction* first = file->actions().isEmpty() ? nullptr : file->actions().first();
    auto add = [&](const QString& text, const QKeySequence& keys, auto slot) {
        auto* a = new QAction(text, file);
        a->setShortcut(keys);
        connect(a, &QAction::triggered, this, slot);
        file->insertAction(first, a);
        return a;
    };
    add(tr("&Open study..."), QKeySequence::Open, [this] {
        if (!maybeSave()) return;
        const QString p = QFileDialog::getOpenFileName(&window_, tr("Open study"), {},
                                                       tr("Spinscape studies (*.json);;All files (*)"));
        if (!p.isEmpty()) open(p);
    });
    recent_menu_ = new QMenu(tr("Open &recent"), file);
    file->insertMenu(first, recent_menu_);
    add(tr("&Save"), QKeySequence::Save, [this] { save(); });
    add(tr("Save &as..."), QKeySequence::SaveAs, [this] {
        const QString p = QFileDialog::getSaveFileName(&window_, tr("Save study as"), path_.isEmpty() ? QStringLiteral("study.json") : path_,
                                                       tr("Spinscape studies (*.json)"));
        if (!p.isEmpty()) saveAs(p);
    });
    add(tr("&Close study"), QKeySequence::Close, [this] { close(); });
    file->insertSeparator(first);
    add(tr("Export &plot..."), QKeySequence(), [this] { exportPlotDialog(); });
    add(tr("Export plot &data (CSV)..."), QKeySequence(), [this] { exportDataDialog(); });
    add(tr("Export 3-D &view (PNG)..."), QKeySequence(), [this] { exportViewDialog(); });
    add(tr("Export study to &folder..."), QKeySequence(), [this] { exportFolderDialog(); });
    add(tr("Open &results folder"), QKeySequence(), [this] {
        const QString dir = QString::fromStdString(sessions_.resultsDir().string());
        window_.statusBar()->showMessage(tr("Results in %1").arg(dir.isEmpty() ? tr("(no study open)") : dir), 10000);
        if (!dir.isEmpty()) QDesktopServices::openUrl(QUrl::fromLocalFile(dir));
    });
    add(tr("Recompute &all"), QKeySequence(), [this] { sessions_.recompute(); });
    file->insertSeparator(first);

    auto* edit = new QMenu(tr("&Edit"), &window_);
    const auto bar_actions = window_.menuBar()->actions();
    window_.menuBar()->insertMenu(bar_actions.size() > 1 ? bar_actions.at(1) : nullptr, edit);
    QAction* u = undo_->createUndoAction(edit, tr("&Undo"));
    u->setShortcut(QKeySequence::Undo);
    QAction* r = undo_->createRedoAction(edit, tr("&Redo"));
    r->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    edit->addAction(u);
    edit->addAction(r);
    edit->addSeparator();
    edit->addAction(tr("Re&name selected run or figure..."), this, [this] { editSelectedItem("rename"); });
    edit->addAction(tr("&Edit selected run or figure..."), this, [this] { editSelectedItem("edit"); });
    edit->addAction(tr("&Duplicate selected run"), this, [this] { editSelectedItem("duplicate"); });
    edit->addAction(tr("Re&move selected run or figure"), this, [this] { editSelectedItem("remove"); });
    edit->addSeparator();
    edit->addAction(tr("Rename selected &computation..."), this, [this] {
        const int id = selectedComputation();
        const auto* c = id < 0 ? nullptr : window_.studyController().study().find(id);
        if (!c) return;
        bool ok = false;
        const QString name = QInputDialog::getText(&window_, tr("Rename computation"), tr("New name:"), QLineEdit::Normal,
                                                   QString::fromStdString(c->name), &ok);
        if (ok && !name.trimmed().isEmpty()) computations_->rename(id, name.trimmed().toStdString());
    });
    edit->addAction(tr("Remove selected comp&utation"), this, [this] {
        if (const int id = selectedComputation(); id >= 0) computations_->remove(id);
    });
    edit->addAction(tr("Recompute selected computation"), this, [this] {
        // Explicit, and an edit like any other (undo puts the earlier result back).
        const int id = selectedComputation();
        if (const auto* c = id < 0 ? nullptr : window_.studyController().study().find(id))
            window_.studyController().resubmit(*c);
    });
    rebuildRecentMenu();
}

void StudyDocument::editSelectedItem(const QString& what) {
    QTreeWidgetItem* item = window_.sessionTree()->currentItem();
    if (!item) return;
    const auto& session = sessions_.study().session;
    const bool is_run = item->data(0, kRunRole).isValid();
    const bool is_figure = item->data(0, kFigureRole).isValid();
    if (!is_run && !is_figure) return;
    const std::string id = is_run ? item->data(0, kRunRole).toString().toStdString()
                                  : session.figures.at(static_cast<std::size_t>(item->data(0, kFigureRole).toInt())).id;
    try {
        if (what == QLatin1String("rename")) {
            bool ok = false;
            const QString name = QInputDialog::getText(&window_, tr("Rename"), tr("New id:"), QLineEdit::Normal,
                                                       QString::fromStdString(id), &ok);
            if (!ok) return;
            is_run ? editor_->renameRun(id, name.toStdString()) : editor_->renameFigure(id, name.toStdString());
        } else if (what == QLatin1String("remove")) {
            is_run ? editor_->removeRun(id) : editor_->removeFigure(id);
        } else if (what == QLatin1String("duplicate") && is_run) {
            editor_->duplicateRun(id, id + "-copy");
        } else if (what == QLatin1String("edit")) {
            nlohmann::json spec;
            for (const auto& r : session.runs)
                if (is_run && r.id == id) spec = r.spec;
            for (const auto& f : session.figures)
                if (!is_run && f.id == id) spec = f.spec;
            bool ok = false;
            const QString text = QInputDialog::getMultiLineText(&window_, tr("Edit %1").arg(QString::fromStdString(id)),
                                                                tr("Fields (JSON, display units):"),
                                                                QString::fromStdString(spec.dump(2)), &ok);
            if (!ok) return;
            const auto fields = nlohmann::json::parse(text.toStdString(), nullptr, false);
            if (fields.is_discarded()) throw core::InputError("not valid JSON");
            is_run ? editor_->editRun(id, fields) : editor_->editFigure(id, fields);
        }
    } catch (const std::exception& e) {
        QMessageBox::warning(&window_, tr("Edit study"), QString::fromStdString(e.what()));
    }
}

int StudyDocument::selectedComputation() const {
    StudyTreeDock* dock = window_.studyTree();
    const auto& study = window_.studyController().study();
    for (QTreeWidgetItem* item = dock ? dock->tree()->currentItem() : nullptr; item; item = item->parent())
        for (int id : study.ids())
            if (dock->itemOf(id) == item) return id;
    return -1;
}

bool StudyDocument::isModified() const { return !undo_->isClean(); }

void StudyDocument::updateTitle() {
    const QString name = path_.isEmpty() ? (sessions_.studyPath().empty() ? tr("untitled") : tr("untitled (recovered)"))
                                         : QFileInfo(path_).fileName();
    window_.setWindowTitle(name + QStringLiteral("[*] - Spinscape"));
    window_.setWindowModified(isModified());
    emit documentChanged();
}

bool StudyDocument::open(const QString& path) {
    if (!sessions_.open(path.toStdString())) return false;
    path_ = QFileInfo(path).absoluteFilePath();
    undo_->clear();
    undo_->setClean();
    addRecent(path_);
    updateTitle();
    return true;
}

bool StudyDocument::save() {
    if (path_.isEmpty()) {
        const QString p = QFileDialog::getSaveFileName(&window_, tr("Save study as"), QStringLiteral("study.json"),
                                                       tr("Spinscape studies (*.json)"));
        return !p.isEmpty() && saveAs(p);
    }
    return saveAs(path_);
}

bool StudyDocument::saveAs(const QString& path) {
    if (!QFileInfo(path).suffix().isEmpty() && QFileInfo(path).suffix().toLower() != QLatin1String("json")) {
        QMessageBox::warning(&window_, tr("Save study"), tr("'%1': a study file ends in .json").arg(path));
        return false;
    }
    if (!sessions_.save(path.toStdString())) return false;
    path_ = QFileInfo(path).absoluteFilePath();
    undo_->setClean();
    removeRecoveryFile();
    addRecent(path_);
    updateTitle();
    return true;
}

bool StudyDocument::maybeSave() {
    if (!isModified()) return true;
    int answer = prompt_answer_;
    if (!answer)
        answer = QMessageBox::question(&window_, tr("Unsaved changes"),
                                       tr("The study %1 has unsaved changes. Save them?")
                                           .arg(path_.isEmpty() ? tr("untitled") : QFileInfo(path_).fileName()),
                                       QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

bool StudyDocument::close() {
    if (!maybeSave()) return false;
    sessions_.closeStudy();
    path_.clear();
    undo_->clear();
    removeRecoveryFile();
    updateTitle();
    return true;
}

bool StudyDocument::eventFilter(QObject* watched, QEvent* event) {
    if (watched == &window_ && event->type() == QEvent::Close) {
        if (!maybeSave()) {
            event->ignore();
            return true;
        }
        QSettings settings;
        settings.setValue(kGeometryKey, window_.saveGeometry());
        settings.setValue(kLayoutKey, window_.saveState());
        removeRecoveryFile();  // a clean close leaves nothing to recover
    }
    return QObject::eventFilter(watched, event);
}

QStringList StudyDocument::recentStudies() const { return QSettings().value(kRecentKey).toStringList(); }

void StudyDocument::addRecent(const QString& path) {
    QStringList list = recentStudies();
    list.removeAll(path);
    list.prepend(path);
    while (list.size() > kMaxRecent) list.removeLast();
    QSettings().setValue(kRecentKey, list);
    rebuildRecentMenu();
}

void StudyDocument::rebuildRecentMenu() {
    if (!recent_menu_) return;
    recent_menu_->clear();
    for (const QString& p : recentStudies())
        recent_menu_->addAction(QFileInfo(p).fileName() + QStringLiteral("  (") + QFileInfo(p).absolutePath() + QStringLiteral(")"),
                                this, [this, p] {
                                    if (maybeSave()) open(p);
                                });
    recent_menu_->setEnabled(!recent_menu_->isEmpty());
}

QString StudyDocument::recoveryFile() const {
    return recoveryDir() + QStringLiteral("/autosave-%1.json").arg(QCoreApplication::applicationPid());
}

void StudyDocument::setAutosaveInterval(int ms) { autosave_->setInterval(ms); }

void StudyDocument::autosaveNow() {
    if (!isModified()) return;
    try {
        QDir().mkpath(recoveryDir());
        sessions_.writeCopy(recoveryFile().toStdString());
        core::writeFileAtomically(originOf(recoveryFile()).toStdString(), path_.toStdString());
        window_.statusBar()->showMessage(tr("Autosaved to %1").arg(recoveryFile()), 3000);
    } catch (const std::exception& e) {
        window_.statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromStdString(e.what())), 8000);
    }
}

void StudyDocument::removeRecoveryFile() {
    QFile::remove(recoveryFile());
    QFile::remove(originOf(recoveryFile()));
}

QString StudyDocument::pendingRecovery() {
    const QDir dir(recoveryDir());
    const QString own = QStringLiteral("autosave-%1.json").arg(QCoreApplication::applicationPid());
    for (const QFileInfo& f : dir.entryInfoList({QStringLiteral("autosave-*.json")}, QDir::Files, QDir::Time))
        if (f.fileName() != own) return f.absoluteFilePath();
    return {};
}

bool StudyDocument::recover(const QString& recovery_path) {
    QString origin;
    if (QFile f(originOf(recovery_path)); f.open(QIODevice::ReadOnly)) origin = QString::fromUtf8(f.readAll());
    if (!sessions_.open(recovery_path.toStdString())) return false;
    QFile::remove(recovery_path);
    QFile::remove(originOf(recovery_path));
    path_ = origin;
    // Recovered work is unsaved work: an empty command makes the stack "not clean".
    undo_->clear();
    undo_->push(new QUndoCommand(tr("Recovered autosave")));
    updateTitle();
    window_.statusBar()->showMessage(tr("Recovered the autosaved study; save it to keep it"), 10000);
    return true;
}

void StudyDocument::offerRecovery(bool ask) {
    const QString pending = pendingRecovery();
    if (pending.isEmpty()) return;
    if (ask && QMessageBox::question(&window_, tr("Recover study"),
                                     tr("Spinscape did not close cleanly. Recover the study autosaved at %1?")
                                         .arg(QFileInfo(pending).lastModified().toString(Qt::ISODate)),
                                     QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) != QMessageBox::Yes) {
        QFile::remove(pending);
        QFile::remove(originOf(pending));
        return;
    }
    recover(pending);
}

QString StudyDocument::exportPlot(const QString& path, const QString& filter, int width, int height, double scale) {
    PlotExportOptions o;
    o.width = width;
    o.height = height;
    o.scale = scale;
    return exportPlot(path, filter, o);
}

QString StudyDocument::exportPlot(const QString& path, const QString& filter, const PlotExportOptions& o) {
    QString error;
    const auto format = resolveImageFormat(path, filter, &error);
    try {
        if (!format) throw core::InputError(error.toStdString());
        app::exportPlot(*window_.plotPanel()->plot(), path.toStdString(), *format, o);
    } catch (const std::exception& e) {
        return QString::fromStdString(e.what());
    }
    window_.statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
    return {};
}

QString StudyDocument::exportPlotData(const QString& path) {
    if (QFileInfo(path).suffix().toLower() != QLatin1String("csv"))
        return tr("'%1': plot data is written as CSV; the name must end in .csv").arg(path);
    try {
        app::exportPlotData(*window_.plotPanel()->plot(), path.toStdString());
    } catch (const std::exception& e) {
        return QString::fromStdString(e.what());
    }
    window_.statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
    return {};
}

QString StudyDocument::exportView(const QString& path, int width, int height) {
    if (QFileInfo(path).suffix().toLower() != QLatin1String("png"))
        return tr("'%1': the 3-D view is written as PNG; the name must end in .png").arg(path);
    if (width < 16 || height < 16 || width > 8192 || height > 8192)
        return tr("size %1x%2: each side must be 16..8192 pixels").arg(width).arg(height);
    try {
        // Off-screen at the asked size, whatever the window's size.
        render::writePng(window_.renderView()->renderImage(width, height), path.toStdString());
    } catch (const std::exception& e) {
        return QString::fromStdString(e.what());
    }
    window_.statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
    return {};
}

QString StudyDocument::exportStudyFolder(const QString& folder) {
    try {
        const fs::path out = folder.toStdString();
        fs::create_directories(out);
        const auto& study = sessions_.study();
        for (const auto& [id, result] : study.results)
            for (const auto& [name, bytes] : result.files) core::writeFileAtomically(out / name, bytes);
        // The panels' computations as `spinscape run` writes them (cN-...), by the same
        // writers; one still queued or running has nothing final to write yet.
        const auto& computations = window_.studyController().study();
        for (int id : computations.ids()) {
            const auto& result = computations.result(id);
            if (result.status == core::study::ResultStatus::Queued || result.status == core::study::ResultStatus::Running)
                continue;
            writeComputationOutputs(*computations.find(id), result, out);
        }
        QStringList failed;
        if (const auto& renderer = figureRenderer())
            for (const auto& figure : study.session.figures) try {
                    renderer(study.session, figure, out);
                } catch (const std::exception& e) {
                    failed << QString::fromStdString(figure.id + ": " + e.what());
                }
        sessions_.writeCopy(out / "study.json");
        if (!failed.isEmpty()) return tr("Some figures failed: %1").arg(failed.join(QStringLiteral("; ")));
    } catch (const std::exception& e) {
        return QString::fromStdString(e.what());
    }
    window_.statusBar()->showMessage(tr("Exported the study to %1").arg(folder), 5000);
    return {};
}

void StudyDocument::exportPlotDialog() {
    ExportDialog dialog(&window_, QStringLiteral("plot"), {ImageFormat::Svg, ImageFormat::Pdf, ImageFormat::Png},
                        QStringLiteral("plot.svg"), 800, 600);
    if (dialog.exec() != QDialog::Accepted || dialog.path().isEmpty()) return;
    const QString error = exportPlot(dialog.path(), dialog.filter(), dialog.options());
    if (!error.isEmpty()) QMessageBox::warning(&window_, tr("Export plot"), error);
}

void StudyDocument::exportDataDialog() {
    const QString path = QFileDialog::getSaveFileName(&window_, tr("Export plot data"), QStringLiteral("plot.csv"),
                                                      tr("CSV (*.csv)"));
    if (path.isEmpty()) return;
    const QString error = exportPlotData(path);
    if (!error.isEmpty()) QMessageBox::warning(&window_, tr("Export plot data"), error);
}

void StudyDocument::exportViewDialog() {
    const QSize now = window_.renderView()->size() * window_.renderView()->devicePixelRatioF();
    ExportDialog dialog(&window_, QStringLiteral("view"), {ImageFormat::Png}, QStringLiteral("view.png"), now.width(),
                        now.height());
    if (dialog.exec() != QDialog::Accepted || dialog.path().isEmpty()) return;
    const PlotExportOptions o = dialog.options();
    const QString error = exportView(dialog.path(), static_cast<int>(std::lround(o.width * o.scale)),
                                     static_cast<int>(std::lround(o.height * o.scale)));
    if (!error.isEmpty()) QMessageBox::warning(&window_, tr("Export 3-D view"), error);
}

void StudyDocument::exportFolderDialog() {
    const QString dir = QFileDialog::getExistingDirectory(&window_, tr("Export study to folder"));
    if (dir.isEmpty()) return;
    const QString error = exportStudyFolder(dir);
    if (!error.isEmpty()) QMessageBox::warning(&window_, tr("Export study"), error);
}

}  // namespace spinscape::app
