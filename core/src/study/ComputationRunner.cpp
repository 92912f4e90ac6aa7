#include "spinscape/core/study/ComputationRunner.h"

#include "MapComputation.h"
#include "SurfaceComputation.h"

#include <chrono>
#include <exception>

#include "spinscape/core/Error.h"
#include "spinscape/core/analysis/BranchDiscovery.h"
#include "spinscape/core/analysis/CatastropheMap.h"
#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/continuation/ContinuationIterator.h"
#include "spinscape/core/continuation/CurveIterator.h"
#include "spinscape/core/control/ClosedLoopSystem.h"
#include "spinscape/core/cycles/CycleIterator.h"
#include "spinscape/core/simulation/ControlledSystem.h"
#include "spinscape/core/simulation/ModelContext.h"
#include "spinscape/core/simulation/Simulator.h"

namespace spinscape::core::study {

namespace cont = continuation;
using Clock = std::chrono::steady_clock;

namespace {

bool cancelled(const RunControl& control) {
    return control.cancel && control.cancel->load(std::memory_order_relaxed);
}

// Sends partial results no more often than control.partial_interval_s.
class PartialSender {
public:
    explicit PartialSender(const RunControl& control) : control_(control), last_(Clock::now()) {}
    bool due() const {
        return control_.on_partial &&
               std::chrono::duration<double>(Clock::now() - last_).count() >= control_.partial_interval_s;
    }
    void send(Result partial) {  // a copy: the caller's result keeps its own status
        if (!control_.on_partial) return;
        partial.status = ResultStatus::Running;
        control_.on_partial(partial);
        last_ = Clock::now();
    }

private:
    const RunControl& control_;
    Clock::time_point last_;
};

// One direction by the iterator itself, so the cancel flag is seen inside a step (event
// location) and not only between points; `shown` is what a partial result displays.
cont::Branch runDirection(const ContinuationSpec& spec, const cont::ContinuationOptions& options,
                          cont::Direction direction, const RunControl& control, PartialSender& sender,
                          const cont::Branch* done_backward) {
    cont::ContinuationIterator it(spec.problem, options, direction);
    it.setCancelFlag(control.cancel);
    while (!it.finished()) {
        const cont::StepOutcome out = it.step();
        if (out.has_point && sender.due()) {
            Result partial;
            partial.branches.push_back(done_backward ? cont::joinBranches(*done_backward, it.branch())
                                                     : it.branch());
            partial.branch_origins = {"start"};
            sender.send(std::move(partial));
        }
    }
    return it.takeBranch();
}

// As continueBothDirections (Continuation.cpp), streamed and cancellable within a step.
cont::Branch streamPrimaryBranch(const Computation& c, const RunControl& control, PartialSender& sender) {
    const ContinuationSpec& spec = c.continuation;
    if (!spec.both_directions)
        return runDirection(spec, c.options, cont::Direction::Forward, control, sender, nullptr);
    cont::Branch backward = runDirection(spec, c.options, cont::Direction::Backward, control, sender, nullptr);
    const bool stopped = backward.stop_forward == cont::StopReason::Cancelled ||
                         backward.stop_forward == cont::StopReason::NotConverging;
    if (stopped) {
        cont::Branch empty_forward = backward;
        empty_forward.points.clear();
        empty_forward.special_points.clear();
        cont::Branch joined = cont::joinBranches(backward, empty_forward);
        joined.stop_forward = backward.stop_forward;
        return joined;
    }
    cont::Branch forward = runDirection(spec, c.options, cont::Direction::Forward, control, sender, &backward);
    return cont::joinBranches(backward, forward);
}

void runContinuation(const Computation& c, const RunControl& control, Result& result) {
    PartialSender sender(control);
    const ContinuationSpec& spec = c.continuation;
    cont::Branch primary = streamPrimaryBranch(c, control, sender);
    const bool was_cancelled = primary.stop_forward == cont::StopReason::Cancelled ||
                               primary.stop_backward == cont::StopReason::Cancelled;
    if (was_cancelled || !(spec.discover || spec.switch_at_branch_points)) {
        result.branches.push_back(std::move(primary));
        result.branch_origins.emplace_back("start");
        if (was_cancelled) result.status = ResultStatus::Cancelled;
        return;
    }
    // Discovery has no cancel of its own: show the primary branch, then replace it by the
    // full set (the discovery's first branch is the same deterministic run, CLI-identical).
    result.branches.push_back(primary);
    result.branch_origins.emplace_back("start");
    sender.send(result);
    analysis::BranchDiscoveryOptions d;
    d.multistart = spec.discover;
    d.switch_at_branch_points = spec.switch_at_branch_points;
    d.discovery.random_starts = spec.random_starts;
    auto found = analysis::discoverBranches(spec.problem, c.options, d);
    result.branches.clear();
    result.branch_origins.clear();
    for (auto& b : found.branches) {
        result.branches.push_back(std::move(b.branch));
        result.branch_origins.emplace_back(analysis::toString(b.origin));
    }
    if (cancelled(control)) result.status = ResultStatus::Cancelled;
}

void runCurve(const Computation& c, const RunControl& control, Result& result) {
    PartialSender sender(control);
    auto progress = [&](const cont::Curve& so_far, std::size_t) {
        if (sender.due()) {
            Result partial;
            partial.curves.push_back(so_far);
            sender.send(std::move(partial));
        }
        return !cancelled(control);
    };
    const CurveSpec& spec = c.curve;
    result.curves.push_back(spec.both_directions
                                ? cont::continueCurveBothDirections(spec.problem, c.options, progress)
                                : cont::continueCurve(spec.problem, c.options, cont::Direction::Forward, progress));
    const auto& curve = result.curves.back();
    if (curve.stop_forward == cont::StopReason::Cancelled || curve.stop_backward == cont::StopReason::Cancelled)
        result.status = ResultStatus::Cancelled;
}

void runSimulation(const Computation& c, const RunControl& control, Result& result) {
    const SimulationSpec& spec = c.simulation;
    // A control law's limits are hard in a run, as in `spinscape simulate`.
    const std::shared_ptr<const DynamicalSystem> system = forSimulation(c.system);
    const ModelContext ctx = modelContext(*system, c.model.name);
    SimulationOptions options;
    options.duration = spec.duration_s;
    options.integrator = spec.integrator;
    options.output_interval = spec.output_interval_s;
    options.inertia = ctx.inertia;
    options.cancel = control.cancel;
    options.validate();
    const ControlledSystem rhs(*system, spec.parameters, spec.schedule, ctx.reference_speed_mps);
    result.simulation = Simulator(rhs, options).run(spec.initial_state);
    if (result.simulation->end_reason == EndReason::Cancelled) result.status = ResultStatus::Cancelled;
    result.message = toString(result.simulation->end_reason) + ": " + result.simulation->end_message;
}

void runBasinComputation(const Computation& c, const RunControl& control, Result& result) {
    std::atomic<std::size_t> done{0}, total{1};
    // Progress comes from worker threads under the basin's lock; only the fraction is kept
    // (the partial result carries no cells).
    auto progress = [&](std::size_t d, std::size_t t) {
        done = d;
        total = t;
    };
    // Hard control-law limits in the runs, as in `spinscape basin` and simulations.
    result.basin = runBasin(*forSimulation(c.system), c.basin, c.basin_threads, progress, control.cancel);
    result.progress = total ? static_cast<double>(done) / static_cast<double>(total) : 0.0;
    if (result.basin->cancelled) result.status = ResultStatus::Cancelled;
}

// A cycle family by its iterator (the cancel flag is seen between orbits), streamed as
// partial results; with switch_at_period_doubling the doubled family at the first located
// PD follows (as the CLI's --switch-pd).
void runCycles(const Computation& c, const RunControl& control, Result& result) {
    PartialSender sender(control);
    const CyclesSpec& spec = c.cycles;
    auto family = [&](const cycles::CycleStart& start) {
        cycles::CycleIterator it(spec.problem, spec.options, start);
        it.setCancelFlag(control.cancel);
        while (!it.finished()) {
            const cycles::CycleStepOutcome out = it.step();
            if (out.has_orbit && sender.due()) {
                Result partial;
                partial.cycle_families = result.cycle_families;
                partial.cycle_families.push_back(it.family());
                sender.send(std::move(partial));
            }
        }
        result.cycle_families.push_back(it.takeFamily());
        return result.cycle_families.back().stop != cycles::CycleStopReason::Cancelled;
    };
    if (!family(spec.start)) {
        result.status = ResultStatus::Cancelled;
        return;
    }
    if (spec.switch_at_period_doubling) {
        for (const auto& sp : result.cycle_families[0].special_points) {
            if (sp.type != cycles::CycleEventType::PD || !sp.converged) continue;
            const cycles::CycleOrbit pd = sp.orbit;
            if (!family(cycles::startAtPeriodDoubling(spec.problem, spec.options, pd)))
                result.status = ResultStatus::Cancelled;
            break;
        }
    }
}

// The trim the CLI's `trim` solves (same spec, same default options). A converged trim is
// also kept as a one-point branch in the condition's main control (delta_e, or the first
// free parameter of an equilibrium), so the window selects and continues from it.
void runTrimComputation(const Computation& c, Result& result) {
    const TrimComputationSpec& spec = c.trim;
    result.trim = trim(*c.system, spec.state, spec.parameters, spec.spec, spec.options);
    const TrimResult& r = *result.trim;
    if (!r.converged()) {
        result.status = ResultStatus::Failed;
        result.message = toString(r.status) + ": " + r.reason;
        return;
    }
    cont::Branch b;
    b.system_name = c.system->name();
    std::optional<Eigen::Index> k;
    if (!spec.spec.free_parameters.empty()) k = c.system->parameterIndex(spec.spec.free_parameters.front());
    if (!k && spec.spec.condition != TrimCondition::Equilibrium) k = c.system->parameterIndex("delta_e");
    b.free_parameter = k.value_or(0);
    b.parameters = r.p;
    const auto& var = c.system->parameters()[static_cast<std::size_t>(b.free_parameter)];
    b.parameter_min = var.lower;
    b.parameter_max = var.upper;
    cont::BranchPoint point;
    point.state = r.x;
    point.parameter = r.p[b.free_parameter];
    point.eigenvalues.resize(static_cast<Eigen::Index>(r.eigenvalues.size()));
    for (std::size_t i = 0; i < r.eigenvalues.size(); ++i) point.eigenvalues[static_cast<Eigen::Index>(i)] = r.eigenvalues[i];
    point.stability = cont::classifyStability(point.eigenvalues);
    point.newton_iterations = r.iterations;
    b.points.push_back(std::move(point));
    result.branches.push_back(std::move(b));
    result.branch_origins.push_back("trim");
}

}  // namespace

Result runComputation(const Computation& computation, const RunControl& control) {
    Result result;
    result.status = ResultStatus::Finished;
    const auto start = Clock::now();
    try {
        computation.validate();
        switch (computation.kind) {
            case ComputationKind::Continuation: runContinuation(computation, control, result); break;
            case ComputationKind::Curve: runCurve(computation, control, result); break;
            case ComputationKind::Simulation: runSimulation(computation, control, result); break;
            case ComputationKind::Basin: runBasinComputation(computation, control, result); break;
            case ComputationKind::Surface: runSurfaceComputation(computation, control, result); break;
            case ComputationKind::Cycles: runCycles(computation, control, result); break;
            case ComputationKind::Trim: runTrimComputation(computation, result); break;
            case ComputationKind::Map: runMapComputation(computation, control, result); break;
        }
    } catch (const std::exception& e) {
        // Exceptions never leave a worker: a failure is a result with its reason.
        result.status = ResultStatus::Failed;
        result.message = e.what();
    }
    result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
}

}  // namespace spinscape::core::study
