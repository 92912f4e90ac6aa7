// The context menu on plot points (issue 10 item 7), driven as a user does: ALFLEX at
// delta_e = 7 deg over delta_a in [-20, 20] deg; a right-click at a Hopf point's screen
// position selects that special point (nearest in screen distance, as a left-click) and
// opens a menu with the inspector's actions for it; "Copy JSON" puts the point's values on
// the clipboard and "Follow ... in 2 parameters" starts the Hopf curve. On an ordinary
// point the menu has no LP/HB or BP actions. A screenshot of the open menu is saved.
#include <gtest/gtest.h>

#include <QClipboard>
#include <QMenu>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "SpinscapeTestPaths.h"
#include "WorkstationDriver.h"
#include "gui/InspectorDock.h"

namespace {

namespace fs = std::filesystem;
namespace cont = spinscape::core::continuation;
namespace study = spinscape::core::study;
using spinscape::app::MainWindow;
using spinscape::app::PointRef;
using namespace spinscape::testing;

bool rightClickPoint(MainWindow& w, const PointRef& ref) {
    auto* dock = w.branchPlot();
    const auto at = dock->plotPosition(ref);
    if (!at) return false;
    const QPointF px = dock->panel()->pixelOf(at->x(), at->y());
    QTest::mouseClick(dock->panel()->plot(), Qt::RightButton, Qt::NoModifier, px.toPoint());
    QApplication::processEvents();
    return true;
}

QStringList actionTexts(const QMenu* menu) {
    QStringList out;
    for (const QAction* a : menu->actions())
        if (!a->isSeparator()) out << a->text();
    return out;
}

QAction* actionStartingWith(QMenu* menu, const QString& prefix) {
    for (QAction* a : menu->actions())
        if (a->text().startsWith(prefix)) return a;
    return nullptr;
}

TEST(PointMenu, RightClickOnAHopfPointOffersItsActions) {
    MainWindow w;
    w.resize(1500, 950);
    w.show();
    ASSERT_TRUE(setUpContinuation(w, "alflex", "delta_a", "-20", "20"));
    ASSERT_TRUE(setFixed(*w.continuationPanel(), "delta_e", "7"));
    const int id = runAndWait(w);
    ASSERT_GT(id, 0);
    auto& controller = w.studyController();
    ASSERT_TRUE(w.branchPlot()->setAxes("delta_a", "p"));
    const PointRef hb = findSpecial(controller.study(), id, false, cont::SpecialPointType::HB);
    ASSERT_GE(hb.special, 0);

    ASSERT_TRUE(rightClickPoint(w, hb));
    EXPECT_EQ(w.selection().current(), hb) << "the right-click selects the point, as a left-click";
    auto* menu = w.findChild<QMenu*>(QStringLiteral("pointMenu"));
    ASSERT_NE(menu, nullptr);
    EXPECT_TRUE(menu->isVisible());
    const QStringList texts = actionTexts(menu);
    for (const QString& expected : {QStringLiteral("Continue from here..."), QStringLiteral("Follow in 2 parameters"),
                                    QStringLiteral("Continue limit cycle"), QStringLiteral("Simulate from here..."),
                                    QStringLiteral("Copy JSON"), QStringLiteral("Copy CSV")})
        EXPECT_NE(actionStartingWith(menu, expected), nullptr) << expected.toStdString() << " in " << texts.join(" | ").toStdString();
    EXPECT_EQ(actionStartingWith(menu, QStringLiteral("Switch branch")), nullptr) << "no BP here";
    EXPECT_EQ(actionStartingWith(menu, QStringLiteral("Branch in")), nullptr) << "not a curve point";
    // The follow action says which second parameter and range it uses.
    const QString follow = actionStartingWith(menu, QStringLiteral("Follow in 2 parameters"))->text();
    EXPECT_TRUE(follow.contains(w.inspector()->secondParameter()->currentText())) << follow.toStdString();
    EXPECT_TRUE(follow.contains(w.inspector()->secondMin()->text())) << follow.toStdString();
    QApplication::processEvents();
    EXPECT_TRUE(w.grab().save(QString::fromStdString((fs::path(SPINSCAPE_BINARY_DIR) / "workstation-point-menu.png").string())));
    const QImage menu_image = menu->grab().toImage();
    EXPECT_TRUE(menu_image.save(QString::fromStdString((fs::path(SPINSCAPE_BINARY_DIR) / "workstation-point-menu-only.png").string())));

    // Copy JSON: the clipboard holds the Hopf point's parameters and state (display units).
    QApplication::clipboard()->clear();
    actionStartingWith(menu, QStringLiteral("Copy JSON"))->trigger();
    menu->hide();
    const auto j = nlohmann::json::parse(QApplication::clipboard()->text().toStdString());
    const auto& sp = controller.study().result(id).branches[static_cast<std::size_t>(hb.branch)]
                         .special_points[static_cast<std::size_t>(hb.special)];
    const auto& sys = *controller.study().find(id)->system;
    EXPECT_EQ(j.at("special").get<std::string>(), "HB");
    for (std::size_t i = 0; i < sys.parameters().size(); ++i)
        EXPECT_DOUBLE_EQ(j.at("parameters").at(sys.parameters()[i].header()).get<double>(),
                         sys.parameters()[i].toDisplay(sp.parameters[static_cast<Eigen::Index>(i)]));
    for (std::size_t i = 0; i < sys.states().size(); ++i)
        EXPECT_DOUBLE_EQ(j.at("state").at(sys.states()[i].header()).get<double>(),
                         sys.states()[i].toDisplay(sp.state[static_cast<Eigen::Index>(i)]));

    // Follow in 2 parameters: the Hopf curve from this point is computed.
    ASSERT_TRUE(rightClickPoint(w, hb));
    const std::size_t before = controller.study().ids().size();
    actionStartingWith(menu, QStringLiteral("Follow in 2 parameters"))->trigger();
    menu->hide();
    ASSERT_EQ(controller.study().ids().size(), before + 1);
    const int curve = controller.study().ids().back();
    EXPECT_EQ(controller.study().find(curve)->kind, study::ComputationKind::Curve);
    EXPECT_EQ(controller.study().find(curve)->provenance.special_label, "HB");
    ASSERT_TRUE(waitUntil([&] { return !controller.busy(); }, 60000));
    EXPECT_FALSE(controller.study().result(curve).curves.empty());

    // An ordinary point: selected, and its menu has no special-point actions.
    PointRef plain{id, hb.branch, false, hb.point > 5 ? hb.point - 5 : hb.point + 5, -1};
    ASSERT_TRUE(rightClickPoint(w, plain));
    EXPECT_EQ(w.selection().current().special, -1);
    EXPECT_TRUE(menu->isVisible());
    EXPECT_NE(actionStartingWith(menu, QStringLiteral("Copy CSV")), nullptr);
    EXPECT_EQ(actionStartingWith(menu, QStringLiteral("Follow in 2 parameters")), nullptr);
    EXPECT_EQ(actionStartingWith(menu, QStringLiteral("Continue limit cycle")), nullptr);
    menu->hide();
}

}  // namespace
