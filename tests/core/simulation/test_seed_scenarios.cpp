// The shipped seed scenarios (resources/scenarios), run in-process and checked against
// independent computations on the same model (Newton, eigenvalues, continuation), not
// against the seeds' prose: the jump of a slow aileron ramp (Jahnke fig. 5) must come after
// the roll branch loses stability and end on another stable equilibrium; a developed spin
// (BACTM ch. VII) must circle the equilibrium spin of the same controls.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <memory>

#include "spinscape/core/aircraft/AircraftLoader.h"
#include "spinscape/core/aircraft/DirectionalStability.h"
#include "spinscape/core/analysis/EquilibriumSolver.h"
#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/models/ModelRegistry.h"
#include "spinscape/core/models/StateConversion.h"
#include "spinscape/core/simulation/ScenarioFile.h"
#include "spinscape/core/simulation/Simulator.h"
#include "spinscape/core/trim/TrimConditions.h"
#include "SpinscapeTestPaths.h"

using namespace spinscape::core;

namespace {

std::string scenarioPath(const char* name) {
    return std::string(SPINSCAPE_RESOURCE_DIR) + "/scenarios/" + name + ".json";
}

double maxRealPart(const DynamicalSystem& sys, const Vector& x, const Vector& p) {
    Matrix J(sys.stateCount(), sys.stateCount());
    sys.jacobianState(x, p, J);
    return Eigen::EigenSolver<Matrix>(J, false).eigenvalues().real().maxCoeff();
}

/// Newton from a guess in display units at parameters p.
Vector equilibriumFrom(const DynamicalSystem& sys, const Vector& p,
                       std::initializer_list<std::pair<const char*, double>> guess) {
    Vector x = sys.defaultState();
    for (const auto& [name, value] : guess)
        x[sys.requireStateIndex(name)] = sys.states()[sys.requireStateIndex(name)].fromDisplay(value);
    analysis::EquilibriumSolver solver(sys, analysis::displayScale(sys));
    const analysis::NewtonResult r = solver.solve(x, p);
    EXPECT_TRUE(r.converged);
    return r.state;
}


/// The F-111A body12 set-up of the scenarios' "trim level" start: trimmed on wind8 at h and
/// V (imperial display units, as the scenario files give them) and converted.
struct F111Start {
    std::shared_ptr<const DynamicalSystem> wind, body;
    Vector wind_state, wind_parameters;  ///< the trim
    Vector x0, p;                        ///< body12 start and parameters
    double h0 = 0.0;
};

F111Start levelTrimmedF111(double h_ft, double V_fps) {
    F111Start f;
    f.wind = loadModel("f111a", "wind8");
    f.body = loadModel("f111a", "body12");
    Vector xw = f.wind->defaultState(), pw = f.wind->defaultParameters();
    f.h0 = h_ft * kMetresPerFoot;
    xw[f.wind->requireStateIndex("V")] = V_fps * kMetresPerFoot;
    pw[f.wind->requireParameterIndex("h")] = f.h0;
    TrimSpec level;
    level.condition = TrimCondition::Level;
    level.V_mps = V_fps * kMetresPerFoot;
    const TrimResult trimmed = trim(*f.wind, xw, pw, level);
    EXPECT_TRUE(trimmed.converged());
    f.wind_state = trimmed.x;
    f.wind_parameters = trimmed.p;
    f.p = f.body->defaultParameters();
    for (Eigen::Index k = 0; k < f.p.size(); ++k)
        if (auto i = f.wind->parameterIndex(f.body->parameters()[static_cast<size_t>(k)].name))
            f.p[k] = trimmed.p[*i];
    f.x0 = windToBodyState(trimmed.x, 0, 0, 0, f.h0);
    return f;
}

/// A scenario's duration, integrator, output interval, events and spin reference.
SimulationOptions scenarioOptions(const ScenarioFile& sc, const DynamicalSystem& system) {
    SimulationOptions o;
    o.duration = *sc.duration;
    o.integrator = *sc.integrator;
    o.output_interval = *sc.output_interval;
    applyEvents(sc, system, o.events);
    o.spin = buildSpinReference(sc, system);
    return o;
}
}  // namespace

TEST(SeedScenarios, AlflexSlowAileronRampJumpsAfterTheRollBranchLosesStability) {
    const ScenarioFile sc = readScenarioFile(scenarioPath("alflex_aileron_ramp_fold"));
    std::shared_ptr<const DynamicalSystem> sys = loadModel(sc.model, sc.formulation);
    Vector p = sys->defaultParameters();
    for (const auto& [name, value] : sc.set)
        p[sys->requireParameterIndex(name)] = sys->parameters()[sys->requireParameterIndex(name)].fromDisplay(value);
    const Eigen::Index ia = sys->requireParameterIndex("delta_a");
    const Eigen::Index ip = sys->requireStateIndex("p");
    const double deg = sys->parameters()[ia].display_per_internal;
    const Vector x_roll = equilibriumFrom(*sys, p, {{"p", 100.0}, {"alpha", 8.0}});
    ASSERT_GT(x_roll[ip], 0.0);
    ASSERT_LT(maxRealPart(*sys, x_roll, p), 0.0) << "the scenario must start on a stable roll";

    // Continuation of that roll branch in delta_a: where does it first stop being stable?
    auto problem = continuation::makeProblem(sys, "delta_a", p, x_roll, 0.0, 12.0 / deg);
    continuation::ContinuationOptions co;
    co.scaling = continuation::ScalingMode::Display;
    co.ds = 0.2;
    co.ds_max = 1.0;
    co.max_steps = 3000;
    const continuation::Branch branch =
        continuation::continueBranch(problem, co, continuation::Direction::Forward);
    double loss = std::numeric_limits<double>::quiet_NaN();
    for (size_t k = 1; k < branch.points.size(); ++k)
        if (branch.points[k].stability.label != "S" && branch.points[k - 1].stability.label == "S") {
            loss = branch.points[k - 1].parameter * deg;  // last stable point of the branch
            break;
        }
    ASSERT_TRUE(std::isfinite(loss)) << "the roll branch stays stable up to 12 deg";

    const SimulationOptions o = scenarioOptions(sc, *sys);
    ControlledSystem rhs(*sys, p, buildSchedule(sc, *sys));
    const SimulationResult run = Simulator(rhs, o).run(x_roll);
    const int ca = run.column("delta_a");
    double jump = std::numeric_limits<double>::quiet_NaN();
    for (const auto& e : run.events)
        if (e.name == "jump") jump = e.row[static_cast<size_t>(ca)] * deg;
    ASSERT_TRUE(std::isfinite(jump)) << "no jump (p < 0) during the ramp";
    std::printf("ALFLEX ramp: roll branch stable up to delta_a = %.3f deg; jump at %.3f deg\n",
                loss, jump);
    // A slow ramp cannot leave a stable equilibrium early (the branch point is tracked to
    // within the ramp's lag, which only delays the jump).
    EXPECT_GE(jump, loss - 0.05);

    // Where it lands: a stable equilibrium with p < 0 at the final aileron, which the run
    // has settled on (Newton from the final state, and a small remaining distance).
    Vector p_end = p;
    p_end[ia] = run.at(run.sampleCount() - 1, ca);
    analysis::EquilibriumSolver solver(*sys, analysis::displayScale(*sys));
    const analysis::NewtonResult landed = solver.solve(run.x_end, p_end);
    ASSERT_TRUE(landed.converged);
    EXPECT_LT(landed.state[ip], 0.0);
    EXPECT_LT(maxRealPart(*sys, landed.state, p_end), 0.0);
    EXPECT_LT(solver.distance(landed.state, run.x_end), 1.0);  // display units (deg, deg/s)
    std::printf("  lands on p = %.1f deg/s at delta_a = %.2f deg\n",
                landed.state[ip] * sys->states()[ip].display_per_internal, p_end[ia] * deg);
}

TEST(SeedScenarios, F111aSpinOscillatesAboutTheUnstableEquilibriumSpinUntilRecovery) {
    // BACTM ch. VII: the developed spin of a simulation is predicted by an equilibrium of the
    // full equations at the pro-spin controls. The scenario's spin_state must be such an
    // equilibrium (Newton in wind8 at the spin's mean altitude), an unstable focus that the
    // simulated oscillatory spin circles; DSPIN must fall while the pro-spin controls are
    // held and rise again after the recovery inputs.
    const ScenarioFile sc = readScenarioFile(scenarioPath("f111a_spin_recovery"));
    const F111Start start = levelTrimmedF111(20000.0, 500.0);
    const auto& wind = start.wind;
    const auto& body = start.body;
    SimulationOptions o = scenarioOptions(sc, *body);
    ASSERT_TRUE(o.spin.has_value());
    ControlledSystem rhs(*body, start.p, buildSchedule(sc, *body));
    const SimulationResult run = Simulator(rhs, o).run(start.x0);
    const int cd = run.column("dspin");
    auto meanOf = [&](int column, double t0, double t1) {
        double sum = 0.0;
        int n = 0;
        for (size_t i = 0; i < run.sampleCount(); ++i)
            if (run.times[i] >= t0 && run.times[i] <= t1) sum += run.at(i, column), ++n;
        return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
    };
    // Pro-spin controls are held from 3 s to 40 s; the spin is developed from ~15 s. Newton
    // from the scenario's spin state at the spin's mean altitude and controls.
    Vector guess = wind->defaultState();
    for (const char* name : {"V", "theta"}) guess[wind->requireStateIndex(name)] = meanOf(run.column(name), 15.0, 40.0);
    for (const auto& e : o.spin->entries) guess[wind->requireStateIndex(e.name)] = e.value;
    Vector p_spin = start.wind_parameters;
    for (const char* name : {"delta_e", "delta_a", "delta_r", "h"})
        p_spin[wind->requireParameterIndex(name)] = meanOf(run.column(name), 15.0, 40.0);
    analysis::EquilibriumSolver solver(*wind, analysis::displayScale(*wind));
    const analysis::NewtonResult spin = solver.solve(guess, p_spin);
    ASSERT_TRUE(spin.converged) << "the spin state is not near an equilibrium";
    auto deg = [&](const char* name) {
        const Eigen::Index i = wind->requireStateIndex(name);
        return spin.state[i] * wind->states()[static_cast<size_t>(i)].display_per_internal;
    };
    EXPECT_GT(deg("alpha"), 45.0);
    EXPECT_LT(deg("r"), -30.0);  // a left spin, as the pro-spin rudder asks
    Matrix J(8, 8);
    wind->jacobianState(spin.state, p_spin, J);
    const Eigen::VectorXcd lambda = Eigen::EigenSolver<Matrix>(J, false).eigenvalues();
    bool unstable_pair = false;
    for (const auto& l : lambda) unstable_pair = unstable_pair || (l.real() > 0.0 && std::abs(l.imag()) > 0.1);
    EXPECT_TRUE(unstable_pair) << "an oscillatory spin circles an unstable focus";
    // The scenario's reference is that equilibrium (it was found at h = 14,000 ft), and the
    // developed spin circles it: its time-mean lies within one dspin unit.
    double mean_distance = 0.0;
    for (const auto& e : o.spin->entries) {
        const Eigen::Index i = wind->requireStateIndex(e.name);
        EXPECT_NEAR(spin.state[i], e.value, 0.5 * e.scale) << e.name;
        const double d = (meanOf(run.column(e.name), 15.0, 40.0) - spin.state[i]) / e.scale;
        mean_distance += d * d;
    }
    EXPECT_LT(std::sqrt(mean_distance), 1.0);
    const double at_start = run.at(0, cd), in_spin = meanOf(cd, 15.0, 40.0),
                 recovered = meanOf(cd, 62.0, run.t_end);
    std::printf("F-111A spin: equilibrium alpha %.1f deg, r %.1f deg/s; dspin %.2f at trim, %.2f in "
                "the spin, %.2f after recovery\n",
                deg("alpha"), deg("r"), at_start, in_spin, recovered);
    EXPECT_LT(in_spin, 0.5 * at_start);
    EXPECT_GT(recovered, 2.0 * in_spin);
}

TEST(SeedScenarios, F111aPullUpLosesSideslipWhereDynamicDirectionalStabilityIsLost) {
    // Warley sec. III: departure follows the sign change of C_n_beta,dyn (eq. 20). The
    // pull-up with low feedback gains must lose sideslip control (|beta| > 15 deg) after
    // the data's C_n_beta,dyn turns negative and before the yaw-rate departure limit.
    const ScenarioFile sc = readScenarioFile(scenarioPath("f111a_pullup_departure"));
    const F111Start start = levelTrimmedF111(20000.0, 500.0);
    const SimulationOptions o = scenarioOptions(sc, *start.body);
    ControlledSystem rhs(*start.body, start.p, buildSchedule(sc, *start.body));
    const SimulationResult run = Simulator(rhs, o).run(start.x0);
    const int ca = run.column("alpha");
    double alpha_sideslip = NAN, t_sideslip = NAN, t_yaw = NAN;
    for (const auto& e : run.events) {
        if (e.name == "sideslip_15") alpha_sideslip = e.row[static_cast<size_t>(ca)] * kDegPerRad, t_sideslip = e.time;
        if (e.name == "yaw_rate_departure") t_yaw = e.time;
    }
    ASSERT_TRUE(std::isfinite(alpha_sideslip)) << "the sideslip never exceeded 15 deg";
    ASSERT_TRUE(std::isfinite(t_yaw)) << "no yaw-rate departure";
    EXPECT_LT(t_sideslip, t_yaw);
    const AircraftData data = loadAircraftData(builtinModelFile("f111a"));
    const auto changes = findStabilitySignChanges(*data.aerodynamics, data.geometry, data.mass,
                                                  StabilityQuantity::CnBetaDyn, 0.0, 1.5, 0.25 / kDegPerRad);
    double alpha_dyn = NAN;
    for (const auto& c : changes)
        if (c.direction < 0 && !std::isfinite(alpha_dyn)) alpha_dyn = c.alpha_rad * kDegPerRad;
    ASSERT_TRUE(std::isfinite(alpha_dyn));
    std::printf("F-111A pull-up: C_n_beta,dyn < 0 from alpha = %.2f deg; |beta| > 15 deg at alpha = %.2f deg\n",
                alpha_dyn, alpha_sideslip);
    EXPECT_GT(alpha_sideslip, alpha_dyn - 2.0);
    EXPECT_LT(alpha_sideslip, alpha_dyn + 10.0);
}

