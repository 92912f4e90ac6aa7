#include "JsbsimAxes.h"

#include <array>
#include <cstring>

#include "spinscape/core/Error.h"

namespace spinscape::core {

namespace {

enum Axis { kDrag, kSide, kLift, kX, kY, kZ, kAxial, kNormal, kRoll, kPitch, kYaw, kAxisCount };
const char* const kAxisNames[kAxisCount] = {"DRAG", "SIDE", "LIFT", "X", "Y", "Z", "AXIAL", "NORMAL", "ROLL", "PITCH", "YAW"};

int axisIndex(const std::string& n) {
    for (int k = 0; k < kAxisCount; ++k)
        if (n == kAxisNames[k]) return k;
    return -1;
}

struct Vec3 { int x, y, z; };

// Wind (Tw2b) or stability (rotation by alpha) axes to body axes, as nodes.
// The trigonometric nodes are made only when a rotation is used (body axes need none).
struct Rotations {
    FunctionGraph& g;
    int ca = -1, sa = -1, cb = -1, sb = -1;
    explicit Rotations(FunctionGraph& graph) : g(graph) {}
    void trig() {
        if (ca >= 0) return;
        ca = g.unary(GraphOp::Cos, g.input(kAeroAlpha)), sa = g.unary(GraphOp::Sin, g.input(kAeroAlpha));
        cb = g.unary(GraphOp::Cos, g.input(kAeroBeta)), sb = g.unary(GraphOp::Sin, g.input(kAeroBeta));
    }
    int mul(int a, int b) { return g.binary(GraphOp::Mul, a, b); }
    int add(int a, int b) { return g.binary(GraphOp::Add, a, b); }
    int sub(int a, int b) { return g.binary(GraphOp::Sub, a, b); }
    // Tw2b = [ca cb, -ca sb, -sa; sb, cb, 0; sa cb, -sa sb, ca] (wind x along V, z down).
    Vec3 windToBody(const Vec3& w) {
        trig();
        const int x = sub(sub(mul(mul(ca, cb), w.x), mul(mul(ca, sb), w.y)), mul(sa, w.z));
        const int y = add(mul(sb, w.x), mul(cb, w.y));
        const int z = add(sub(mul(mul(sa, cb), w.x), mul(mul(sa, sb), w.y)), mul(ca, w.z));
        return {x, y, z};
    }
    Vec3 stabilityToBody(const Vec3& s) {
        trig();
        return {sub(mul(ca, s.x), mul(sa, s.z)), s.y, add(mul(sa, s.x), mul(ca, s.z))};
    }
};

}  // namespace

namespace {

// The graph of the six coefficients; qbar_input: aero/qbar-psf is the graph's dynamic-
// pressure input (for the proportionality check) rather than the constant 1 it is when
// the coefficients are evaluated (then qbar S folds into constants).
std::shared_ptr<FunctionGraph> buildGraph(XmlSource& xml, const XmlElement* aero, const JsbsimMetrics& m,
                                          const Eigen::Vector3d& arm, ImportReport& report, bool qbar_input,
                                          int (&outputs)[6]) {
    auto graph = std::make_shared<FunctionGraph>();
    FunctionGraph& g = *graph;
    JsbsimFunctions fn(xml, g, m, report, qbar_input);
    // Declare every named function first, so references may come before definitions.
    std::vector<const XmlElement*> axes, tops;
    for (const XmlElement* c = aero->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string n = c->Name();
        if (n == "axis") {
            axes.push_back(c);
            for (const XmlElement* f = c->FirstChildElement("function"); f; f = f->NextSiblingElement("function"))
                fn.declare(f);
        } else if (n == "function") {
            tops.push_back(c);
            fn.declare(c);
        } else if (n == "alphalimits" || n == "hysteresis_limits") {
            report.ignored.push_back(xml.where(c) + ": only JSBSim's stall-hysteresis flag reads it");
        } else if (n != "description") {
            xml.fail(c, "unsupported aerodynamics element <" + n + "> (supported: axis, function)");
        }
    }
    std::array<int, kAxisCount> sum;
    sum.fill(-1);
    std::array<std::string, kAxisCount> frame;
    for (const XmlElement* ax : axes) {
        const std::string name = XmlSource::attribute(ax, "name");
        const int k = axisIndex(name);
        if (k < 0) xml.fail(ax, "unknown axis '" + name + "' (DRAG, SIDE, LIFT, X, Y, Z, AXIAL, NORMAL, ROLL, PITCH, YAW)");
        if (sum[static_cast<size_t>(k)] >= 0) xml.fail(ax, "axis " + name + " is defined twice");
        const std::string unit = XmlSource::attribute(ax, "unit");
        double to_imperial = 1.0;  // forces in lbf, moments in lbf ft
        if (unit == "N") to_imperial = 1.0 / 4.4482216152605;
        else if (unit == "N*M" || unit == "NM") to_imperial = 1.0 / 1.3558179483314004;
        else if (!unit.empty() && unit != "LBS" && unit != "LBSFT" && unit != "LBS*FT")
            xml.fail(ax, "unknown axis unit '" + unit + "' (LBS, N; LBSFT, N*M)");
        frame[static_cast<size_t>(k)] = XmlSource::attribute(ax, "frame");
        int s = g.constant(0.0);
        std::string terms;
        for (const XmlElement* c = ax->FirstChildElement(); c; c = c->NextSiblingElement()) {
            if (std::strcmp(c->Name(), "description") == 0) continue;
            if (std::strcmp(c->Name(), "function") != 0) xml.fail(c, std::string("unexpected <") + c->Name() + "> in an axis");
            s = g.binary(GraphOp::Add, s, fn.function(c));
            terms += (terms.empty() ? "" : " + ") + (XmlSource::attribute(c, "name").empty() ? "(unnamed)" : XmlSource::attribute(c, "name"));
        }
        sum[static_cast<size_t>(k)] = g.binary(GraphOp::Mul, s, g.constant(to_imperial));
        report.coefficients.push_back(name + (frame[static_cast<size_t>(k)].empty() ? "" : " (" + frame[static_cast<size_t>(k)] + ")") +
                                      ": " + (terms.empty() ? "0" : terms));
    }
    for (const XmlElement* t : tops) (void)fn.function(t);  // checked, even when unused
    auto at = [&](int k) { return sum[static_cast<size_t>(k)] >= 0 ? sum[static_cast<size_t>(k)] : g.constant(0.0); };
    const bool wind = sum[kDrag] >= 0 || sum[kLift] >= 0, body = sum[kX] >= 0 || sum[kY] >= 0 || sum[kZ] >= 0;
    const bool axial = sum[kAxial] >= 0 || sum[kNormal] >= 0;
    if (int(wind) + int(body) + int(axial) > 1)
        xml.fail(aero, "force axes mix LIFT/DRAG, X/Y/Z and AXIAL/NORMAL systems");
    if (body && sum[kSide] >= 0) xml.fail(aero, "SIDE goes with LIFT/DRAG or AXIAL/NORMAL, not with X/Y/Z");
    Rotations R(g);
    Vec3 F;
    if (wind) {
        F = R.windToBody({g.unary(GraphOp::Neg, at(kDrag)), at(kSide), g.unary(GraphOp::Neg, at(kLift))});
    } else if (axial) {
        F = {g.unary(GraphOp::Neg, at(kAxial)), at(kSide), g.unary(GraphOp::Neg, at(kNormal))};
    } else {
        F = {at(kX), at(kY), at(kZ)};
    }
    Vec3 M{at(kRoll), at(kPitch), at(kYaw)};
    const std::string mf = frame[kRoll].empty() ? (frame[kPitch].empty() ? frame[kYaw] : frame[kPitch]) : frame[kRoll];
    for (int k : {kRoll, kPitch, kYaw})
        if (sum[static_cast<size_t>(k)] >= 0 && frame[static_cast<size_t>(k)] != mf)
            xml.fail(aero, "the moment axes must share one frame");
    if (mf == "STABILITY") M = R.stabilityToBody(M);
    else if (mf == "WIND") M = R.windToBody(M);
    else if (!mf.empty() && mf != "BODY") xml.fail(aero, "unknown moment frame '" + mf + "' (BODY, STABILITY, WIND)");
    // M_cg = M_rp + r x F, r from the c.g. to the reference point (body axes, ft).
    auto c = [&](double v) { return g.constant(v); };
    auto mul = [&](int a, int b) { return g.binary(GraphOp::Mul, a, b); };
    auto add = [&](int a, int b) { return g.binary(GraphOp::Add, a, b); };
    auto sub = [&](int a, int b) { return g.binary(GraphOp::Sub, a, b); };
    M = {add(M.x, sub(mul(c(arm.y()), F.z), mul(c(arm.z()), F.y))),
         add(M.y, sub(mul(c(arm.z()), F.x), mul(c(arm.x()), F.z))),
         add(M.z, sub(mul(c(arm.x()), F.y), mul(c(arm.y()), F.x)))};
    const int qS = mul(qbar_input ? g.input(kGraphQbar) : c(1.0), c(m.S_ft2));
    auto coeff = [&](int node, double length) { return g.binary(GraphOp::Div, node, length == 1.0 ? qS : mul(qS, c(length))); };
    const int out[6] = {coeff(F.x, 1.0), coeff(F.y, 1.0), coeff(F.z, 1.0), coeff(M.x, m.b_ft), coeff(M.y, m.cbar_ft), coeff(M.z, m.b_ft)};
    for (int i = 0; i < 6; ++i) outputs[i] = out[i];
    return graph;
}

}  // namespace

std::shared_ptr<const ImportedAerodynamics> buildJsbsimAerodynamics(XmlSource& xml, const XmlElement* aero,
                                                                    const JsbsimMetrics& m,
                                                                    const Eigen::Vector3d& arm, ImportReport report) {
    int outputs[6];
    ImportReport scratch = report;
    const auto check = std::make_shared<ImportedAerodynamics>(buildGraph(xml, aero, m, arm, scratch, true, outputs), outputs, scratch);
    if (const std::string q = check->checkQbarProportional(); !q.empty())
        xml.fail(aero, q + " (every force and moment must be qbar times a coefficient)");
    const auto graph = buildGraph(xml, aero, m, arm, report, false, outputs);
    const auto model = std::make_shared<ImportedAerodynamics>(graph, outputs, report);
    ImportReport r = model->report();
    r.mirror_symmetric = model->checkMirror().empty();
    if (!r.mirror_symmetric) r.notes.push_back("lateral mirror symmetry not declared: " + model->checkMirror());
    return std::make_shared<ImportedAerodynamics>(graph, outputs, std::move(r));
}

}  // namespace spinscape::core
