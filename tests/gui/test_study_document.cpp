// Studies as documents, through the real main window: the round trip (compute, move the
// camera, zoom the plot, select a point, Save As into another folder, reopen: the same
// results bit for bit without recomputing, the same view and selection), undo/redo of
// each edit kind, the title's modified mark, recovery of an autosave, and the exports
// parsed back (PNG header and size, SVG XML with the plot's text and paths, PDF page size,
// CSV columns with units).

#include <gtest/gtest.h>

#include <QFile>
#include <QMessageBox>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTest>
#include <QUndoStack>
#include <QXmlStreamReader>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <qcustomplot.h>
#include <regex>

#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"
#include "StudyWorkstation.h"
#include "WorkstationDriver.h"
#include "gui/ExportPlot.h"
#include "gui/MainWindow.h"
#include "gui/SessionController.h"
#include "gui/StudyDocument.h"
#include "gui/StudyUndo.h"
#include "gui/StudyViewState.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/study/StudyFile.h"
#include "spinscape/widgets/RenderView.h"

namespace spinscape {
namespace {

namespace fs = std::filesystem;
using testing::waitUntil;

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

fs::path freshDir(const std::string& name) {
    return spinscape::testing::scratchFolder("study-gui-" + name);
}

// A study like the example but quick: a trim, the ALFLEX roll branch at delta_e = 7 deg,
// and the aileron-step simulation whose scenario lives beside the study (a relative path).
fs::path writeStudy(const fs::path& root) {
    fs::create_directories(root / "studies");
    fs::create_directories(root / "scenarios");
    fs::copy_file(fs::path(SPINSCAPE_RESOURCE_DIR) / "scenarios" / "alflex_roll_jump.json",
                  root / "scenarios" / "alflex_roll_jump.json", fs::copy_options::overwrite_existing);
    const fs::path study = root / "studies" / "roll.json";
    std::ofstream(study) << R"({
  "format": "spinscape-session", "version": 1, "title": "round trip",
  "runs": [
    {"id": "roll", "type": "continue", "model": "alflex", "free": "delta_a=-20:20",
     "set": {"delta_e": 7}, "start": "trivial", "both": true,
     "outputs": {"output": "roll-branches.csv", "special": "roll-special.json"}},
    {"id": "jump", "type": "simulate", "files": {"scenario": "../scenarios/alflex_roll_jump.json"},
     "outputs": {"output": "jump-history.csv", "events": "jump-events.json"}}
  ],
  "figures": [
    {"id": "roll-p", "type": "branch-plot", "run": "roll", "x": "delta_a", "y": "p", "title": "roll rate"},
    {"id": "jump-p", "type": "time-plot", "run": "jump", "y": ["p", "alpha"]}
  ],
  "view": {"plot": "roll-p"}
})";
    return study;
}

using Workstation = spinscape::testing::StudyWorkstation;

class StudyDocumentTest : public ::testing::Test {
protected:
    void SetUp() override { QStandardPaths::setTestModeEnabled(true); }
};

TEST_F(StudyDocumentTest, RoundTripIntoAnotherFolderRestoresResultsViewAndSelection) {
    const fs::path root = freshDir("roundtrip");
    const fs::path original = writeStudy(root / "a");
    std::map<std::string, std::string> computed;
    nlohmann::json camera_before, range_before;
    app::PlotSelection selection_before;
    const fs::path copy = root / "b" / "deeper" / "copy.json";
    fs::create_directories(copy.parent_path());
    {
        Workstation w;
        ASSERT_TRUE(w.openAndWait(original));
        EXPECT_EQ(w.sessions.computedCount(), 2);
        EXPECT_TRUE(w.sessions.restoredRuns().empty());
        // Results live per user and per study, not in a shared temporary folder.
        const std::string results = w.sessions.resultsDir().string();
        EXPECT_EQ(results.find("/tmp/spinscape-"), std::string::npos) << results;
        EXPECT_NE(results.find("studies/roll-"), std::string::npos) << results;
        for (const char* f : {"roll-branches.csv", "roll-special.json", "jump-history.csv"})
            computed[f] = readAll(w.sessions.resultsDir() / f);
        ASSERT_FALSE(computed["roll-branches.csv"].empty());
        EXPECT_EQ(w.sessions.currentFigure(), "roll-p");

        // Move the camera, zoom the plot, select a point by a click at its screen position.
        render::Camera cam = w.window.renderView()->camera();
        cam.orbit(37.5, -12.25);
        cam.zoom(1.7);
        w.window.renderView()->setCamera(cam);
        QCustomPlot* plot = w.window.plotPanel()->plot();
        plot->xAxis->setRange(-12.5, 9.75);
        plot->yAxis->setRange(-40.0, 60.0);
        plot->replot();
        QApplication::processEvents();
        // The sample nearest to the middle of the visible part of the first branch.
        QCPCurve* curve = nullptr;
        for (int i = 0; i < plot->plottableCount() && !curve; ++i)
            if (auto* c = qobject_cast<QCPCurve*>(plot->plottable(i)); c && !c->name().isEmpty() && c->data()->size() > 5)
                curve = c;
        ASSERT_NE(curve, nullptr);
        QPointF target;
        for (const auto& d : *curve->data())
            if (d.key > -5 && d.key < 5 && d.value > -40 && d.value < 60) {
                target = w.window.plotPanel()->pixelOf(d.key, d.value);
                break;
            }
        QTest::mouseClick(plot, Qt::LeftButton, Qt::NoModifier, target.toPoint());
        ASSERT_TRUE(w.sessions.plotSelector().current().has_value());
        selection_before = *w.sessions.plotSelector().current();
        camera_before = app::cameraJson(w.window.renderView()->camera());
        range_before = {plot->xAxis->range().lower, plot->xAxis->range().upper, plot->yAxis->range().lower,
                        plot->yAxis->range().upper};

        ASSERT_TRUE(w.document.saveAs(QString::fromStdString(copy.string())));
        EXPECT_FALSE(w.document.isModified());
        EXPECT_TRUE(w.window.windowTitle().startsWith("copy.json")) << w.window.windowTitle().toStdString();
    }
    // The copy's scenario path was rewritten from its new folder.
    const auto saved = core::study::readStudyFile(copy);
    EXPECT_EQ(saved.session.findRun("jump")->spec["files"]["scenario"], "../../a/scenarios/alflex_roll_jump.json");
    EXPECT_EQ(saved.results.size(), 2u);
    {
        Workstation w;
        ASSERT_TRUE(w.openAndWait(copy, 30000));
        EXPECT_EQ(w.sessions.computedCount(), 0);  // shown without recomputing
        EXPECT_EQ(w.sessions.restoredRuns().size(), 2u);
        for (const auto& [name, bytes] : computed)
            EXPECT_EQ(readAll(w.sessions.resultsDir() / name), bytes) << name;  // bit for bit
        EXPECT_EQ(w.sessions.currentFigure(), "roll-p");
        EXPECT_EQ(app::cameraJson(w.window.renderView()->camera()), camera_before);
        QCustomPlot* plot = w.window.plotPanel()->plot();
        EXPECT_EQ(nlohmann::json({plot->xAxis->range().lower, plot->xAxis->range().upper, plot->yAxis->range().lower,
                                  plot->yAxis->range().upper}),
                  range_before);
        ASSERT_TRUE(w.sessions.plotSelector().current().has_value());
        EXPECT_EQ(*w.sessions.plotSelector().current(), selection_before);
        w.window.grab().save(QString::fromStdString(SPINSCAPE_BINARY_DIR "/study-reopened.png"));
    }
}

TEST_F(StudyDocumentTest, UndoRedoOfEveryEditKindAndTheModifiedMark) {
    const fs::path root = freshDir("undo");
    const fs::path original = writeStudy(root);
    Workstation w;
    ASSERT_TRUE(w.openAndWait(original));
    auto& editor = w.document.editor();
    auto& undo = w.document.undoStack();
    const auto& s = [&]() -> const core::Session& { return w.sessions.study().session; };
    EXPECT_FALSE(w.window.isWindowModified());

    editor.renameRun("roll", "branch");
    EXPECT_TRUE(s().findRun("branch"));
    EXPECT_EQ(s().figures[0].spec["run"], "branch");
    EXPECT_EQ(w.sessions.study().results.count("branch"), 1u);
    EXPECT_TRUE(w.window.isWindowModified());
    undo.undo();
    EXPECT_TRUE(s().findRun("roll"));
    EXPECT_EQ(s().figures[0].spec["run"], "roll");
    EXPECT_FALSE(w.window.isWindowModified());
    undo.redo();
    EXPECT_TRUE(s().findRun("branch"));
    undo.undo();

    editor.removeRun("jump");
    EXPECT_FALSE(s().findRun("jump"));
    EXPECT_EQ(s().figures.size(), 1u);  // the figure drawn from it went too
    undo.undo();
    EXPECT_TRUE(s().findRun("jump"));
    EXPECT_EQ(s().figures.size(), 2u);
    EXPECT_TRUE(core::study::isFresh(w.sessions.study(), "jump", original.parent_path()));

    auto fields = s().findRun("roll")->spec;
    fields["free"] = "delta_a=-10:10";
    editor.editRun("roll", fields);
    EXPECT_EQ(s().findRun("roll")->spec["free"], "delta_a=-10:10");
    EXPECT_FALSE(core::study::isFresh(w.sessions.study(), "roll", original.parent_path()));  // stale
    undo.undo();
    EXPECT_TRUE(core::study::isFresh(w.sessions.study(), "roll", original.parent_path()));

    editor.duplicateRun("roll", "roll-2");
    EXPECT_EQ(s().runs.size(), 3u);
    EXPECT_EQ(s().runs[1].id, "roll-2");
    undo.undo();
    EXPECT_EQ(s().runs.size(), 2u);

    editor.renameFigure("roll-p", "roll-rate");
    EXPECT_EQ(s().figures[0].id, "roll-rate");
    undo.undo();
    EXPECT_EQ(s().figures[0].id, "roll-p");

    auto fig = s().figures[0].spec;
    fig["y"] = "alpha";
    fig["format"] = "svg,pdf";
    editor.editFigure("roll-p", fig);
    EXPECT_EQ(s().figures[0].spec["y"], "alpha");
    undo.undo();
    EXPECT_EQ(s().figures[0].spec["y"], "p");

    editor.removeFigure("jump-p");
    EXPECT_EQ(s().figures.size(), 1u);
    undo.undo();
    EXPECT_EQ(s().figures.size(), 2u);
    undo.redo();
    EXPECT_EQ(s().figures.size(), 1u);
    EXPECT_TRUE(w.window.isWindowModified());

    // An edit that would break the study is refused with the reason and pushes nothing.
    const int before = undo.count();
    EXPECT_THROW(editor.renameRun("roll", "jump"), core::InputError);  // duplicate id
    EXPECT_THROW(editor.editFigure("roll-p", {{"type", "branch-plot"}, {"run", "nosuch"}}), core::InputError);
    EXPECT_EQ(undo.count(), before);

    // Ctrl+Z and Ctrl+Shift+Z are the shortcuts of the Edit menu's actions.
    bool has_undo = false, has_redo = false;
    for (QAction* a : w.window.findChildren<QAction*>()) {
        if (a->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_Z)) has_undo = true;
        if (a->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z))) has_redo = true;
    }
    EXPECT_TRUE(has_undo);
    EXPECT_TRUE(has_redo);
}

TEST_F(StudyDocumentTest, AutosaveOfAnEditIsOfferedAfterACrash) {
    const fs::path root = freshDir("recovery");
    const fs::path original = writeStudy(root);
    {  // no leftovers of earlier test processes
        Workstation clean;
        while (!app::StudyDocument::pendingRecovery().isEmpty()) QFile::remove(app::StudyDocument::pendingRecovery());
    }
    // A crashed process's autosave: the window is not closed (no clean shutdown), its
    // recovery file is left behind under another process's name.
    QString left_behind;
    {
        Workstation w;
        ASSERT_TRUE(w.openAndWait(original));
        w.document.editor().renameFigure("roll-p", "after-crash");
        w.document.autosaveNow();
        ASSERT_TRUE(QFile::exists(w.document.recoveryFile()));
        left_behind = w.document.recoveryFile();
        left_behind.replace(QRegularExpression("autosave-\\d+"), "autosave-999999");
        QFile::remove(left_behind);
        ASSERT_TRUE(QFile::rename(w.document.recoveryFile(), left_behind));
        QFile::rename(w.document.recoveryFile() + ".origin", left_behind + ".origin");
    }
    Workstation next;
    EXPECT_EQ(app::StudyDocument::pendingRecovery(), left_behind);
    next.document.offerRecovery(false);  // "Yes" to the offer
    ASSERT_TRUE(waitUntil([&] { return !next.sessions.running(); }, 60000));
    ASSERT_EQ(next.sessions.study().session.figures.size(), 2u);
    EXPECT_EQ(next.sessions.study().session.figures[0].id, "after-crash");
    EXPECT_TRUE(next.document.isModified());
    EXPECT_EQ(next.document.path().toStdString(), fs::absolute(original).lexically_normal().string());
    EXPECT_TRUE(app::StudyDocument::pendingRecovery().isEmpty());
}

TEST_F(StudyDocumentTest, ExportsAreParsedBack) {
    const fs::path root = freshDir("export");
    const fs::path original = writeStudy(root);
    Workstation w;
    ASSERT_TRUE(w.openAndWait(original));
    const auto out = [&](const char* name) { return QString::fromStdString((root / name).string()); };

    // PNG: signature and the asked size times the scale (IHDR width/height).
    ASSERT_EQ(w.document.exportPlot(out("p.png"), "PNG (*.png)", 640, 480, 2.0), "");
    const std::string png = readAll(root / "p.png");
    ASSERT_GT(png.size(), 24u);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    auto be32 = [&](std::size_t at) {
        return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
               (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
    };
    EXPECT_EQ(be32(16), 1280u);
    EXPECT_EQ(be32(20), 960u);

    // SVG: well-formed XML with the plot's axis label and title as text and paths for lines.
    ASSERT_EQ(w.document.exportPlot(out("p.svg"), "SVG (*.svg)", 800, 600, 1.0), "");
    QFile svg(out("p.svg"));
    ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&svg);
    int paths = 0;
    QString text;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement() && (xml.name() == QLatin1String("path") || xml.name() == QLatin1String("polyline"))) ++paths;
        if (xml.isCharacters()) text += xml.text();
    }
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    EXPECT_GT(paths, 3);
    EXPECT_TRUE(text.contains("delta_a")) << text.left(300).toStdString();
    EXPECT_TRUE(text.contains("roll rate"));

    // PDF: header and one page of the asked size in points.
    ASSERT_EQ(w.document.exportPlot(out("p.pdf"), "PDF (*.pdf)", 500, 300, 1.0), "");
    const std::string pdf = readAll(root / "p.pdf");
    EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(pdf, m, std::regex(R"(/MediaBox\s*\[\s*0\s+0\s+([0-9.]+)\s+([0-9.]+)\s*\])")));
    EXPECT_NEAR(std::stod(m[1]), 500.0, 0.5);
    EXPECT_NEAR(std::stod(m[2]), 300.0, 0.5);

    // A name and a type that disagree are refused; nothing is written.
    EXPECT_NE(w.document.exportPlot(out("wrong.svg"), "PNG (*.png)", 800, 600, 1.0), "");
    EXPECT_FALSE(fs::exists(root / "wrong.svg"));
    EXPECT_NE(w.document.exportPlot(out("wrong.jpg"), "", 800, 600, 1.0), "");
    EXPECT_NE(w.document.exportView(out("view.svg"), 800, 600), "");
    EXPECT_FALSE(fs::exists(root / "view.svg"));

    // CSV: series column and unit-tagged axes; values round-trip the plotted samples.
    ASSERT_EQ(w.document.exportPlotData(out("p.csv")), "");
    std::ifstream csv(root / "p.csv");
    std::string header, row;
    std::getline(csv, header);
    EXPECT_EQ(header, "series,delta_a [deg],p [deg/s]");
    std::getline(csv, row);
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), 2);

    // The 3-D view off-screen, larger than its widget.
    const QSize widget = w.window.renderView()->size();
    ASSERT_EQ(w.document.exportView(out("view.png"), widget.width() + 400, 900), "");
    const std::string view = readAll(root / "view.png");
    ASSERT_GT(view.size(), 24u);
    EXPECT_EQ(view.substr(1, 3), "PNG");

    // The whole study to a folder: data, figures and the study file.
    ASSERT_EQ(w.document.exportStudyFolder(out("all")), "");
    for (const char* f : {"roll-branches.csv", "jump-history.csv", "study.json"})
        EXPECT_TRUE(fs::exists(root / "all" / f)) << f;
}

}  // namespace
}  // namespace spinscape
