// Actions from points of two-parameter curves, through the inspector's buttons (real
// MainWindow, offscreen):
//  - the cusp x' = -(x^3 + a x + b): its fold curve from an LP of the b-branch at a = -1
//    meets the cusp point CP at a = b = 0 (x = 0); the inspector names it with its
//    coefficients; "Branch in b" and "Branch in a" from it run equilibrium branches that
//    start at the CP;
//  - the Bogdanov-Takens normal form x' = y, y' = beta1 + beta2 x + x^2 + s x y (s = -1):
//    the Hopf curve from the HB of the beta1-branch is beta1 = 0, beta2 < 0 (trace s x = 0 at
//    x = 0, det = -beta2 > 0) and ends at the BT at the origin; "Switch to the fold curve"
//    there runs the fold curve, which is beta1 = beta2^2 / 4 (x = -beta2 / 2); the fold
//    curve's BT offers the Hopf curve back;
//  - the same model's fold curve from the LP of the beta1-branch (beta2 = -1, at beta1 = 1/4)
//    has the BT at the origin; "Hopf curve from this BT" runs the Hopf curve's Hopf side, the
//    analytic beta1 = 0 with kappa = omega^2 = -beta2 > 0.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <cmath>

#include "SpinscapeTestPaths.h"
#include "WorkstationDriver.h"
#include "gui/InspectorDock.h"

namespace {

namespace cont = spinscape::core::continuation;
namespace study = spinscape::core::study;
using spinscape::app::MainWindow;
using spinscape::app::PointRef;
using namespace spinscape::testing;

// The first located special point of `type` on branch/curve `index` of result id.
bool waitIdle(MainWindow& w) {
    const bool ok = waitUntil([&] { return !w.studyController().busy(); }, 60000);
    QApplication::processEvents();
    return ok;
}

// Follows the selected LP/HB in `second` over [lo, hi] through the inspector; the new id.
int followSelected(MainWindow& w, const QString& second, const QString& lo, const QString& hi) {
    auto* in = w.inspector();
    for (int i = 0; i < in->secondParameter()->count(); ++i)
        if (in->secondParameter()->itemText(i).startsWith(second + " [")) in->secondParameter()->setCurrentIndex(i);
    typeInto(in->secondMin(), lo);
    typeInto(in->secondMax(), hi);
    const auto ids = w.studyController().study().ids();
    const int before = ids.empty() ? -1 : ids.back();
    QTest::mouseClick(in->curveButton(), Qt::LeftButton);
    if (!waitIdle(w)) return -1;
    const int after = w.studyController().study().ids().back();
    return after == before ? -1 : after;
}

int lastId(MainWindow& w) { return w.studyController().study().ids().back(); }

// The line edit of the continuation panel's "Advanced" row labelled `label`.
QLineEdit* advancedField(MainWindow& w, const QString& label) {
    auto* form = qobject_cast<QFormLayout*>(w.continuationPanel()->advancedBox()->layout());
    for (int row = 0; form && row < form->rowCount(); ++row) {
        auto* name = form->itemAt(row, QFormLayout::LabelRole);
        auto* field = form->itemAt(row, QFormLayout::FieldRole);
        if (name && field && qobject_cast<QLabel*>(name->widget()) &&
            qobject_cast<QLabel*>(name->widget())->text() == label)
            return qobject_cast<QLineEdit*>(field->widget());
    }
    ADD_FAILURE() << "no Advanced field " << label.toStdString();
    return nullptr;
}

TEST(CurveActions, BranchesFromTheCuspPoint) {
    MainWindow w;
    w.resize(1500, 950);
    w.show();
    auto& s = w.studyController().study();
    ASSERT_TRUE(setUpContinuation(w, "cusp", "b", "-1", "1"));
    w.continuationPanel()->discoverBox()->setChecked(false);
    const int branch = runAndWait(w);
    ASSERT_GT(branch, 0);
    const PointRef lp = findSpecial(s, branch, false, cont::SpecialPointType::LP);
    ASSERT_TRUE(lp.valid());
    w.selection().set(lp);
    const int fold = followSelected(w, "a", "-2", "1");
    ASSERT_GT(fold, 0);
    ASSERT_EQ(s.result(fold).status, study::ResultStatus::Finished) << s.result(fold).message;
    const PointRef cp = findSpecial(s, fold, true, cont::SpecialPointType::CP);
    ASSERT_TRUE(cp.valid()) << s.result(fold).summary();
    const auto cp_point = s.result(fold).curves[static_cast<std::size_t>(cp.branch)].special_points[static_cast<std::size_t>(cp.special)];
    EXPECT_NEAR(cp_point.parameters[0], 0.0, 1e-6);  // a
    EXPECT_NEAR(cp_point.parameters[1], 0.0, 1e-6);  // b
    EXPECT_NEAR(cp_point.state[0], 0.0, 1e-4);

    // The inspector names the CP; an ordinary fold-curve point shows what the curve carries.
    w.selection().set(cp);
    auto* in = w.inspector();
    EXPECT_TRUE(in->findChildren<QLabel*>().size() > 0);
    bool named = false;
    for (auto* l : in->findChildren<QLabel*>()) named = named || l->text().contains("<b>CP</b>");
    EXPECT_TRUE(named);
    EXPECT_TRUE(in->branchInFirstButton()->isVisible());
    EXPECT_FALSE(in->switchCurveButton()->isEnabled());  // a CP starts no other curve
    w.selection().set(PointRef{fold, cp.branch, true, 1, -1});
    bool curve_point = false;
    for (auto* l : in->findChildren<QLabel*>()) curve_point = curve_point || l->text().contains("fold curve</b> point");
    EXPECT_TRUE(curve_point);

    // "Branch in b" and "Branch in a" from the CP: branches that start at the CP.
    for (int k = 0; k < 2; ++k) {
        w.selection().set(cp);
        QPushButton* button = k == 0 ? in->branchInFirstButton() : in->branchInSecondButton();
        EXPECT_TRUE(button->text().contains(k == 0 ? "Branch in b" : "Branch in a")) << button->text().toStdString();
        QTest::mouseClick(button, Qt::LeftButton);
        ASSERT_TRUE(waitIdle(w));
        const int id = lastId(w);
        const auto* c = s.find(id);
        ASSERT_EQ(c->kind, study::ComputationKind::Continuation);
        EXPECT_EQ(c->continuation.problem.free_parameter, k == 0 ? 1 : 0);  // the curve is in (b, a)
        EXPECT_EQ(c->provenance.computation, fold);
        const auto& r = s.result(id);
        ASSERT_EQ(r.status, study::ResultStatus::Finished) << r.message;
        ASSERT_FALSE(r.branches.empty());
        const auto& b = r.branches[0];
        const auto& start = b.points[b.start_index];
        EXPECT_NEAR(start.state[0], cp_point.state[0], 1e-6);
        EXPECT_NEAR(b.parametersAt(b.start_index)[k == 0 ? 0 : 1], 0.0, 1e-6);  // the other parameter stays at the CP
        EXPECT_GT(b.points.size(), 10u);
    }
}

TEST(CurveActions, FoldCurveFromTheBogdanovTakensPoint) {
    MainWindow w;
    w.resize(1500, 950);
    w.show();
    auto& s = w.studyController().study();
    ASSERT_TRUE(setUpContinuation(w, "bogdanov_takens", "beta1", "-1", "1"));
    w.continuationPanel()->discoverBox()->setChecked(false);
    const int branch = runAndWait(w);
    ASSERT_GT(branch, 0);
    // The HB of the beta1-branch (x = 0, beta1 = 0) starts the Hopf curve beta1 = 0, beta2 < 0.
    const PointRef hb = findSpecial(s, branch, false, cont::SpecialPointType::HB);
    ASSERT_TRUE(hb.valid()) << s.result(branch).summary();
    w.selection().set(hb);
    const int hopf = followSelected(w, "beta2", "-2", "2");
    ASSERT_GT(hopf, 0);
    const PointRef bt = findSpecial(s, hopf, true, cont::SpecialPointType::BT);
    ASSERT_TRUE(bt.valid()) << s.result(hopf).summary();
    {
        const auto& sp = s.result(hopf).curves[static_cast<std::size_t>(bt.branch)].special_points[static_cast<std::size_t>(bt.special)];
        EXPECT_NEAR(sp.parameters[0], 0.0, 1e-6);  // BT at the origin
        EXPECT_NEAR(sp.parameters[1], 0.0, 1e-6);
    }
    w.selection().set(bt);
    auto* in = w.inspector();
    ASSERT_TRUE(in->switchCurveButton()->isEnabled());
    EXPECT_EQ(in->switchCurveButton()->text().toStdString(), "Fold curve from this BT");
    QTest::mouseClick(in->switchCurveButton(), Qt::LeftButton);
    ASSERT_TRUE(waitIdle(w));
    const int fold = lastId(w);
    ASSERT_NE(fold, hopf);
    const auto& r = s.result(fold);
    ASSERT_EQ(r.status, study::ResultStatus::Finished) << r.message;
    ASSERT_EQ(r.curves.size(), 1u);
    EXPECT_EQ(r.curves[0].type, cont::CurveType::Fold);
    EXPECT_EQ(s.find(fold)->provenance.special_label, "BT");
    // Analytic: the fold curve is beta1 = beta2^2 / 4 (x = -beta2 / 2).
    ASSERT_GE(r.curves[0].points.size(), 10u) << r.summary();
    for (const auto& p : r.curves[0].points)
        EXPECT_NEAR(p.parameters[0], p.parameters[1] * p.parameters[1] / 4, 1e-8) << "beta2 = " << p.parameters[1];
    // The fold curve's own BT offers the Hopf curve.
    const PointRef fold_bt = findSpecial(s, fold, true, cont::SpecialPointType::BT);
    if (fold_bt.valid()) {
        w.selection().set(fold_bt);
        EXPECT_TRUE(in->switchCurveButton()->isEnabled());
        EXPECT_EQ(in->switchCurveButton()->text().toStdString(), "Hopf curve from this BT");
    }
}

TEST(CurveActions, HopfCurveFromTheFoldCurvesBogdanovTakensPoint) {
    MainWindow w;
    w.resize(1500, 950);
    w.show();
    auto& s = w.studyController().study();
    ASSERT_TRUE(setUpContinuation(w, "bogdanov_takens", "beta1", "-1", "1"));
    w.continuationPanel()->discoverBox()->setChecked(false);
    // Dense curves: ds_max 0.1 under "Advanced" (the default 2 gives the Hopf curve 4 points).
    w.continuationPanel()->advancedBox()->setChecked(true);
    QLineEdit* ds = advancedField(w, "initial step --ds");
    ASSERT_NE(ds, nullptr);
    typeInto(ds, "0.05");
    typeInto(w.continuationPanel()->dsMaxEdit(), "0.1");
    const int branch = runAndWait(w);
    ASSERT_GT(branch, 0);
    const PointRef lp = findSpecial(s, branch, false, cont::SpecialPointType::LP);
    ASSERT_TRUE(lp.valid()) << s.result(branch).summary();
    w.selection().set(lp);
    const int fold = followSelected(w, "beta2", "-1.5", "1");
    ASSERT_GT(fold, 0);
    ASSERT_EQ(s.result(fold).curves.at(0).type, cont::CurveType::Fold);
    const PointRef bt = findSpecial(s, fold, true, cont::SpecialPointType::BT);
    ASSERT_TRUE(bt.valid()) << s.result(fold).summary();
    const auto bt_point = s.result(fold).curves[static_cast<std::size_t>(bt.branch)].special_points[static_cast<std::size_t>(bt.special)];
    EXPECT_NEAR(bt_point.parameters[0], 0.0, 1e-6);
    EXPECT_NEAR(bt_point.parameters[1], 0.0, 1e-6);
    // Selected by a click on its marker in the branch plot (beta2 across, beta1 up), as a
    // user would.
    ASSERT_TRUE(w.branchPlot()->setAxes("beta2", "beta1"));
    QApplication::processEvents();
    ASSERT_TRUE(clickPoint(w, bt));
    QApplication::processEvents();
    ASSERT_EQ(w.selection().current().special, bt.special) << "the click did not select the BT";
    auto* in = w.inspector();
    ASSERT_TRUE(in->switchCurveButton()->isEnabled());
    EXPECT_EQ(in->switchCurveButton()->text().toStdString(), "Hopf curve from this BT");
    QTest::mouseClick(in->switchCurveButton(), Qt::LeftButton);
    ASSERT_TRUE(waitIdle(w));
    const int hopf = lastId(w);
    ASSERT_NE(hopf, fold);
    const auto* c = s.find(hopf);
    EXPECT_EQ(c->provenance.computation, fold);
    EXPECT_EQ(c->provenance.special_label, "BT");
    EXPECT_FALSE(c->curve.both_directions);  // the Hopf side only
    EXPECT_NE(c->name.find("(Hopf side)"), std::string::npos) << c->name;
    const auto& r = s.result(hopf);
    ASSERT_EQ(r.status, study::ResultStatus::Finished) << r.message;
    ASSERT_EQ(r.curves.size(), 1u);
    const auto& curve = r.curves[0];
    EXPECT_EQ(curve.type, cont::CurveType::Hopf);
    ASSERT_GE(curve.points.size(), 10u) << r.summary() << " (ds_max " << c->options.ds_max << ")";
    EXPECT_EQ(curve.points.front().kappa, 0.0);  // starts on the BT
    EXPECT_NEAR(curve.points.back().parameters[1], -1.5, 1e-9);  // to the beta2 bound
    for (std::size_t i = 0; i < curve.points.size(); ++i) {
        const auto& p = curve.points[i];
        EXPECT_NEAR(p.parameters[0], 0.0, 1e-8) << "point " << i;  // beta1 = 0
        EXPECT_NEAR(p.kappa, -p.parameters[1], 1e-8) << "point " << i;
        if (i > 0) {
            EXPECT_GT(p.kappa, 0.0) << "point " << i;
        }
    }
    // A Hopf-curve point picked in the plot: the inspector shows it as a Hopf point.
    const PointRef mid{hopf, 0, true, static_cast<int>(curve.points.size() / 2), -1};
    ASSERT_TRUE(clickPoint(w, mid));
    QApplication::processEvents();
    EXPECT_EQ(w.selection().current().computation, hopf);
    bool hopf_point = false;
    for (auto* l : in->findChildren<QLabel*>()) hopf_point = hopf_point || l->text().contains("<b>Hopf curve</b> point");
    EXPECT_TRUE(hopf_point);
    EXPECT_TRUE(w.grab().save(QString::fromUtf8(SPINSCAPE_BINARY_DIR "/hopf-from-fold-bt.png")));
}

}  // namespace
