// A small DAVE-ML model whose coefficients are computable by hand: MathML calculations
// (plus, minus, times, divide, power, cos, piecewise), a simple 1-D function, a gridded
// 2-D table of bilinear data, units of every kind the pairing maps (rad, deg, m_s, rad_s,
// deg_s), a constant set by the pairing file, and two checkData shots computed by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "ImportTestSupport.h"
#include "spinscape/core/Variable.h"
#include "spinscape/core/aircraft/AircraftLoader.h"
#include "spinscape/core/import/DavemlAerodynamics.h"
#include "spinscape/core/import/ImportReport.h"
#include "spinscape/core/models/ModelRegistry.h"

namespace spinscape::core {
namespace {

const char* const kDml = R"(<?xml version="1.0" encoding="UTF-8"?>
<DAVEfunc>
  <fileHeader name="toy"><author name="test"/></fileHeader>
  <variableDef name="alpha" varID="ALP" units="rad" initialValue="0"/>
  <variableDef name="beta" varID="BET" units="deg" initialValue="0"/>
  <variableDef name="speed" varID="VT" units="m_s" initialValue="100"/>
  <variableDef name="pitch rate" varID="QB" units="rad_s" initialValue="0"/>
  <variableDef name="roll rate" varID="PB" units="deg_s" initialValue="0"/>
  <variableDef name="elevator" varID="DE" units="deg" initialValue="0"/>
  <variableDef varID="CLA" units="nd" initialValue="5"/>
  <variableDef varID="K" units="nd" initialValue="1"/>
  <variableDef varID="TDE" units="nd"/>
  <variableDef varID="CM2" units="nd"/>
  <variableDef varID="CL" units="nd"><calculation><math><apply><plus/><cn>0.2</cn>
    <apply><times/><ci>CLA</ci><ci>ALP</ci></apply><ci>TDE</ci></apply></math></calculation></variableDef>
  <variableDef varID="CX" units="nd"><calculation><math><apply><minus/><cn>-0.02</cn>
    <apply><times/><ci>K</ci><cn>0.1</cn><apply><power/><ci>ALP</ci><cn>2</cn></apply></apply></apply></math></calculation></variableDef>
  <variableDef varID="CZ" units="nd"><calculation><math><apply><minus/><ci>CL</ci></apply></math></calculation></variableDef>
  <variableDef varID="CY" units="nd"><calculation><math><apply><times/><cn>-0.01</cn><ci>BET</ci></apply></math></calculation></variableDef>
  <variableDef varID="CR" units="nd"><calculation><math><apply><minus/>
    <apply><times/><cn>-0.002</cn><ci>BET</ci><apply><cos/><ci>ALP</ci></apply></apply>
    <apply><divide/><apply><times/><cn>0.05</cn><ci>PB</ci></apply><ci>VT</ci></apply></apply></math></calculation></variableDef>
  <variableDef varID="CMM" units="nd"><calculation><math><apply><minus/><ci>CM2</ci>
    <apply><divide/><apply><times/><cn>3</cn><ci>QB</ci></apply><ci>VT</ci></apply></apply></math></calculation></variableDef>
  <variableDef varID="CN" units="nd"><calculation><math><apply><plus/><apply><times/><cn>0.003</cn><ci>BET</ci></apply>
    <piecewise>
      <piece><cn>0.001</cn><apply><gt/><ci>BET</ci><cn>5</cn></apply></piece>
      <piece><cn>-0.001</cn><apply><lt/><ci>BET</ci><cn>-5</cn></apply></piece>
      <otherwise><apply><times/><cn>0.0002</cn><ci>BET</ci></apply></otherwise>
    </piecewise></apply></math></calculation></variableDef>
  <breakpointDef bpID="ALP_bp" units="rad"><bpVals>-0.2, 0, 0.4</bpVals></breakpointDef>
  <breakpointDef bpID="DE_bp" units="deg"><bpVals>-20 20</bpVals></breakpointDef>
  <griddedTableDef gtID="CM2_table" name="CM2 table">
    <breakpointRefs><bpRef bpID="ALP_bp"/><bpRef bpID="DE_bp"/></breakpointRefs>
    <dataTable>0.22, -0.26,
               0.2,  -0.2,
               0.16, -0.08</dataTable>
  </griddedTableDef>
  <function name="TDE_fn">
    <independentVarPts varID="DE">-20, 0, 20</independentVarPts>
    <dependentVarPts varID="TDE">-0.4, 0, 0.2</dependentVarPts>
  </function>
  <function name="CM2_fn">
    <independentVarRef varID="ALP" extrapolate="neither"/>
    <independentVarRef varID="DE" min="-20" max="20"/>
    <dependentVarRef varID="CM2"/>
    <functionDefn><griddedTableRef gtID="CM2_table"/></functionDefn>
  </function>
  <checkData>
    <staticShot name="by hand 1">
      <checkInputs>
        <signal><varID>ALP</varID><signalValue>0.1</signalValue></signal>
        <signal><varID>BET</varID><signalValue>2</signalValue></signal>
        <signal><varID>VT</varID><signalValue>100</signalValue></signal>
        <signal><varID>QB</varID><signalValue>0.2</signalValue></signal>
        <signal><signalName>roll rate</signalName><signalValue>10</signalValue></signal>
        <signal><varID>DE</varID><signalValue>10</signalValue></signal>
      </checkInputs>
      <checkOutputs>
        <signal><varID>CX</varID><signalValue>-0.021</signalValue><tol>1e-12</tol></signal>
        <signal><varID>CZ</varID><signalValue>-0.8</signalValue><tol>1e-12</tol></signal>
        <signal><varID>CY</varID><signalValue>-0.02</signalValue><tol>1e-12</tol></signal>
        <signal><varID>CR</varID><signalValue>-0.00898001666111</signalValue><tol>1e-12</tol></signal>
        <signal><varID>CMM</varID><signalValue>-0.086</signalValue><tol>1e-12</tol></signal>
        <signal><varID>CN</varID><signalValue>0.0064</signalValue><tol>1e-12</tol></signal>
      </checkOutputs>
    </staticShot>
    <staticShot name="by hand 2, clamped elevator">
      <checkInputs>
        <signal><varID>ALP</varID><signalValue>-0.1</signalValue></signal>
        <signal><varID>BET</varID><signalValue>-8</signalValue></signal>
        <signal><varID>VT</varID><signalValue>50</signalValue></signal>
        <signal><varID>QB</varID><signalValue>-0.1</signalValue></signal>
        <signal><varID>PB</varID><signalValue>-20</signalValue></signal>
        <signal><varID>DE</varID><signalValue>-30</signalValue></signal>
      </checkInputs>
      <checkOutputs>
        <signal><varID>CX</varID><signalValue>-0.021</signalValue><tol>1e-12</tol></signal>
        <signal><varID>CZ</varID><signalValue>0.7</signalValue><tol>1e-12</tol></signal>
        <signal><varID>CY</varID><signalValue>0.08</signalValue><tol>1e-12</tol></signal>
        <signal><varID>CR</varID><signalValue>0.0359200666444</signalValue><tol>1e-12</tol></signal>
        <signal><varID>CMM</varID><signalValue>0.216</signalValue><tol>1e-12</tol></signal>
        <signal><varID>CN</varID><signalValue>-0.025</signalValue><tol>1e-12</tol></signal>
      </checkOutputs>
    </staticShot>
  </checkData>
</DAVEfunc>
)";

const char* const kPairing = R"({
  "format": "spinscape-model", "version": 1, "kind": "aircraft", "name": "toy_daveml",
  "units": {"length": "m", "mass": "kg", "force": "N", "angle": "deg"},
  "mass": {"mass": 1000, "Ix": 1000, "Iy": 3000, "Iz": 3500, "Ixz": 50},
  "geometry": {"S": 20, "b": 10, "cbar": 2},
  "atmosphere": {"model": "isa"},
  "aerodynamics": {
    "model": "dave-ml", "file": "toy.dml",
    "inputs": {"alpha": "ALP", "beta": "BET", "V": "VT", "q": "QB", "p": "PB", "delta_e": "DE"},
    "constants": {"K": 2},
    "outputs": {"Cx": "CX", "Cy": "CY", "Cz": "CZ", "Cl": "CR", "Cm": "CMM", "Cn": "CN"}
  }
})";

AeroCoefficients byHand(const AeroState& s, const Controls& u) {
    const double a = s.alpha_rad, b = s.beta_rad * kDegPerRad, de = u.delta_e_rad * kDegPerRad;
    const double pd = s.p_radps * kDegPerRad, V = s.V_mps, q = s.q_radps;
    const double dec = std::clamp(de, -20.0, 20.0);
    const double tde = dec < 0 ? 0.02 * dec : 0.01 * dec;
    const double cl = 0.2 + 5 * a + tde;
    const double ac = std::clamp(a, -0.2, 0.4);
    const double cm2 = 0.1 * ac - 0.01 * dec + 0.01 * ac * dec;  // the bilinear data
    const double pw = b > 5 ? 0.001 : b < -5 ? -0.001 : 0.0002 * b;
    return {-0.02 - 2 * 0.1 * a * a, -0.01 * b, -cl, -0.002 * b * std::cos(a) - 0.05 * pd / V, cm2 - 3 * q / V,
            0.003 * b + pw};
}

std::filesystem::path writeToy(const std::string& name, const std::string& dml) {
    const auto dir = testing::freshDir(name);
    testing::writeFile(dir / "toy.dml", dml);
    return testing::writeFile(dir / "toy.json", kPairing);
}

TEST(DavemlAnalytic, CoefficientsMatchTheHandFormulas) {
    registerDavemlAerodynamics();
    const AircraftData a = loadAircraftData(writeToy("dml_toy", kDml));
    unsigned seed = 7u;
    auto U = [&](double lo, double hi) {
        seed = seed * 1664525u + 1013904223u;
        return lo + (hi - lo) * ((seed >> 8) & 0xffffff) / 16777215.0;
    };
    for (int k = 0; k < 300; ++k) {
        AeroState s;
        Controls u;
        s.alpha_rad = U(-0.3, 0.5), s.beta_rad = U(-12, 12) / kDegPerRad, s.V_mps = U(30, 150);
        s.p_radps = U(-1, 1), s.q_radps = U(-1, 1), u.delta_e_rad = U(-25, 25) / kDegPerRad;
        const AeroCoefficients c = a.aerodynamics->coefficients(s, u, a.geometry), w = byHand(s, u);
        const double d[6] = {c.Cx - w.Cx, c.Cy - w.Cy, c.Cz - w.Cz, c.Cl - w.Cl, c.Cm - w.Cm, c.Cn - w.Cn};
        for (int i = 0; i < 6; ++i) ASSERT_NEAR(d[i], 0.0, 1e-14) << "coefficient " << i << " point " << k;
        // Exact gradient against differences (away from the kinks of piecewise and clamps).
        AeroCoefficientGradient g;
        (void)a.aerodynamics->coefficientsWithGradient(s, u, a.geometry, g);
        const double h = 1e-7;
        AeroState sp = s, sm = s;
        sp.alpha_rad += h, sm.alpha_rad -= h;
        const double dcz = (a.aerodynamics->coefficients(sp, u, a.geometry).Cz -
                            a.aerodynamics->coefficients(sm, u, a.geometry).Cz) / (2 * h);
        EXPECT_NEAR(g.d(2, kAeroAlpha), dcz, 1e-6);
        EXPECT_NEAR(g.d(3, kAeroP), -0.05 * kDegPerRad / s.V_mps, 1e-12);
        EXPECT_NEAR(g.d(4, kAeroV), 3 * s.q_radps / (s.V_mps * s.V_mps), 1e-12);
    }
}

TEST(DavemlAnalytic, CheckCasesRunAtLoadAndTheReportListsTheImport) {
    const auto file = writeToy("dml_toy_sys", kDml);
    const std::shared_ptr<const DynamicalSystem> sys = loadModel(file.string(), "body12");
    const auto r = importReportOf(*sys);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(r->format, "DAVE-ML");
    EXPECT_EQ(r->check_cases, 2);
    EXPECT_TRUE(r->mirror_symmetric);
    EXPECT_EQ(sys->symmetries().size(), 1u);
    const std::string text = formatImportReport(*r);
    for (const char* piece : {"check cases passed at load: 2", "CM2_fn", "ALP [-0.2 .. 0.4, 3 nodes]",
                              "PB [deg_s] <- p", "K = 2", "Cl <- CR"})
        EXPECT_NE(text.find(piece), std::string::npos) << piece << " not in:\n" << text;
    // A wrong hand value is caught at load, naming the shot and the output.
    const std::string bad = testing::replaced(kDml, "<signalValue>0.0064</signalValue>", "<signalValue>0.0065</signalValue>");
    testing::expectError([&] { (void)loadModel(writeToy("dml_toy_bad", bad).string()); },
                         {"toy.dml:", "check case 'by hand 1' fails: output CN = 0.0064"});
}

}  // namespace
}  // namespace spinscape::core
