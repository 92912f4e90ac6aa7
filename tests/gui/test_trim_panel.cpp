// The trim panel driven through its widgets (real MainWindow, offscreen): the F-111A level
// flight and a 30 deg coordinated turn at h = 20000 ft, V = 500 ft/s, trimmed from the
// window, equal `spinscape trim` for the same inputs to 1e-9; a bank the CLI refuses is
// refused at the field; the trimmed point is selected (inspector, aircraft) and starts a
// continuation ("Continue from here").
#include <gtest/gtest.h>

#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ProcessRunner.h"
#include "SpinscapeTestPaths.h"
#include "ScratchFolder.h"
#include "WorkstationDriver.h"
#include "gui/InspectorDock.h"
#include "gui/TrimPanel.h"
#include "gui/ViewControlsPanel.h"

namespace {

namespace fs = std::filesystem;
namespace study = spinscape::core::study;
using spinscape::app::MainWindow;
using spinscape::app::PointRef;
using spinscape::app::TrimPanel;
using namespace spinscape::testing;

bool setValue(TrimPanel& panel, const QString& name, const QString& value) {
    QTableWidget* t = panel.valuesTable();
    for (int r = 0; r < t->rowCount(); ++r)
        if (t->item(r, 0)->text() == name) {
            t->item(r, 1)->setText(value);
            return true;
        }
    return false;
}

// Types into a condition field and commits it (Enter), as a user does.
void commit(QLineEdit* edit, const QString& text) {
    edit->setFocus();
    typeInto(edit, text);
    QTest::keyClick(edit, Qt::Key_Return);
}

// `spinscape trim` for the same inputs: the "result" object.
nlohmann::json cliTrim(const std::vector<std::string>& extra) {
    const fs::path out = spinscape::testing::scratchFile("trim_cli.json");
    std::vector<std::string> argv{SPINSCAPE_EXE, "trim", "--model", "f111a", "--formulation", "wind8",
                                  "--set", "h=20000", "--set", "V=500", "--output", out.string()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    const auto r = runProcess(argv);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream in(out);
    auto j = nlohmann::json::parse(in);
    fs::remove(out);
    return j.at("result");
}

int runTrim(MainWindow& w) {
    TrimPanel* panel = w.trimPanel();
    const int before = panel->lastRunId();
    QTest::mouseClick(panel->runButton(), Qt::LeftButton);
    const int id = panel->lastRunId();
    if (id == before) return -1;
    auto& c = w.studyController();
    const bool done = waitUntil([&] { return !c.busy(); }, 30000);
    QApplication::processEvents();
    return done ? id : -1;
}

// Every state and parameter of the GUI's trim equals the CLI's (display units in the JSON).
void expectSameAsCli(const study::Study& s, int id, const nlohmann::json& cli) {
    const auto& r = s.result(id);
    ASSERT_EQ(r.status, study::ResultStatus::Finished) << r.message;
    ASSERT_TRUE(r.trim.has_value());
    ASSERT_EQ(cli.at("status").get<std::string>(), "converged");
    const auto& sys = *s.find(id)->system;
    auto compare = [](const std::vector<spinscape::core::Variable>& vars, const spinscape::core::Vector& v,
                      const nlohmann::json& named) {
        for (std::size_t i = 0; i < vars.size(); ++i) {
            const std::string key = vars[i].name + "[" + vars[i].display_unit + "]";
            ASSERT_TRUE(named.contains(key)) << key;
            const double gui = vars[i].toDisplay(v[static_cast<Eigen::Index>(i)]);
            const double cli_v = named.at(key).get<double>();
            EXPECT_NEAR(gui, cli_v, 1e-9 * std::max(1.0, std::abs(cli_v))) << key;
        }
    };
    compare(sys.states(), r.trim->x, cli.at("state"));
    compare(sys.parameters(), r.trim->p, cli.at("parameters"));
    // The one-point branch holds the same point, with its eigenvalues.
    ASSERT_EQ(r.branches.size(), 1u);
    EXPECT_EQ(r.branches[0].points[0].state, r.trim->x);
    EXPECT_EQ(r.branches[0].points[0].eigenvalues.size(), sys.stateCount());
}

TEST(TrimPanel, F111aLevelAndTurnEqualTheCli) {
    MainWindow w;
    w.resize(1500, 950);
    w.show();
    TrimPanel* panel = w.trimPanel();
    ASSERT_NE(panel, nullptr);
    ASSERT_TRUE(chooseText(panel->modelBox(), "f111a"));
    ASSERT_TRUE(chooseText(panel->formulationBox(), "wind8"));
    ASSERT_TRUE(chooseText(panel->conditionBox(), "level"));
    EXPECT_TRUE(panel->errorLabel()->text().isEmpty()) << panel->errorLabel()->text().toStdString();
    ASSERT_TRUE(setValue(*panel, "h", "20000"));
    ASSERT_TRUE(setValue(*panel, "V", "500"));
    // A value outside its range is refused at the cell with the CLI's message.
    ASSERT_TRUE(setValue(*panel, "h", "1e7"));
    EXPECT_TRUE(panel->errorLabel()->text().contains("h")) << panel->errorLabel()->text().toStdString();

    const int level = runTrim(w);
    ASSERT_GT(level, 0) << panel->errorLabel()->text().toStdString();
    expectSameAsCli(w.studyController().study(), level, cliTrim({"--condition", "level"}));
    // The trimmed point is the selection: the inspector shows it.
    EXPECT_EQ(w.selection().current(), (PointRef{level, 0, false, 0, -1}));
    EXPECT_GT(w.inspector()->eigenvalueTable()->rowCount(), 0);

    // Turn: a bank of 95 deg is refused at the field (the CLI's "bank must be below 90 deg").
    ASSERT_TRUE(chooseText(panel->conditionBox(), "turn"));
    commit(panel->bankEdit(), "95");
    EXPECT_TRUE(panel->errorLabel()->text().contains("bank")) << panel->errorLabel()->text().toStdString();
    EXPECT_EQ(panel->bankEdit()->text(), "30");
    commit(panel->bankEdit(), "abc");
    EXPECT_TRUE(panel->errorLabel()->text().contains("number")) << panel->errorLabel()->text().toStdString();
    EXPECT_EQ(panel->bankEdit()->text(), "30");
    const int turn = runTrim(w);
    ASSERT_GT(turn, 0) << panel->errorLabel()->text().toStdString();
    expectSameAsCli(w.studyController().study(), turn, cliTrim({"--condition", "turn", "--bank", "30"}));
    // The aircraft flies the trimmed bank.
    // A copy: adding computations below moves the study's results.
    const spinscape::core::Vector turn_state = w.studyController().study().result(turn).trim->x;
    const auto phi = w.studyController().study().find(turn)->system->stateIndex("phi");
    ASSERT_TRUE(phi.has_value());
    EXPECT_NEAR(turn_state[*phi] * 180.0 / M_PI, 30.0, 1e-6);
    EXPECT_NEAR(w.viewControls()->attitude().phi_rad * 180.0 / M_PI, 30.0, 1e-6);

    // "Continue from here" on the trimmed point: the continuation panel starts there.
    QPushButton* cont = nullptr;
    for (auto* b : w.inspector()->findChildren<QPushButton*>())
        if (b->text().startsWith("Continue from here")) cont = b;
    ASSERT_NE(cont, nullptr);
    ASSERT_TRUE(cont->isEnabled());
    QTest::mouseClick(cont, Qt::LeftButton);
    auto* cp = w.continuationPanel();
    EXPECT_EQ(cp->modelBox()->currentText(), "f111a");
    EXPECT_EQ(cp->startBox()->currentIndex(), 1);  // "selected point"
    ASSERT_TRUE(chooseText(cp->freeBox(), "delta_a"));
    typeInto(cp->minEdit(), "-5");
    typeInto(cp->maxEdit(), "5");
    const int branch = runAndWait(w);
    ASSERT_GT(branch, 0) << cp->errorLabel()->text().toStdString();
    const auto& b = w.studyController().study().result(branch);
    ASSERT_FALSE(b.branches.empty()) << b.message;
    EXPECT_EQ(w.studyController().study().find(branch)->provenance.computation, turn);
    // The branch passes through the trimmed turn (its start point).
    const auto& start = b.branches[0].points[b.branches[0].start_index];
    EXPECT_LT((start.state - turn_state).norm(), 1e-6 * (1.0 + turn_state.norm()));
    w.trimPanel()->parentWidget()->raise();
    const fs::path shot = fs::path(SPINSCAPE_BINARY_DIR) / "workstation-trim.png";
    EXPECT_TRUE(w.grab().save(QString::fromStdString(shot.string())));
}

}  // namespace
