// Simulator::run: the stepping loop, sampling by dense output, and event location.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

#include "spinscape/core/Error.h"
#include "spinscape/core/WorkLimit.h"
#include "spinscape/core/simulation/Simulator.h"

namespace spinscape::core {
namespace {
constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

struct Threshold {
    ThresholdEvent spec;
    int column = -1;
    double g_prev = -1.0;
    bool fired = false;
    double g(const double* row) const {
        const double v = spec.abs ? std::abs(row[column]) : row[column];
        return spec.above ? v - spec.limit : spec.limit - v;
    }
};

std::string describe(double t) {
    std::ostringstream s;
    s.precision(10);
    s << t;
    return s.str();
}
}  // namespace

struct Simulator::Monitor {
    const ControlledSystem& rhs;
    const DerivedOutputs& outputs;
    const Integrator& integ;
    std::vector<Threshold> thresholds;
    BetaDerivativeCriterion beta;
    int col_beta = -1, col_betadot = -1;
    double next_beta_check = 0.0, prev_betadot = 0.0;
    bool have_prev_betadot = false, beta_fired = false;
    int beta_count = 0;
    bool table = false, table_stop = false, was_outside = false, table_fired = false;
    Vector zi, dzi, p;
    std::vector<double> row;

    Monitor(const ControlledSystem& r, const DerivedOutputs& o, const Integrator& i)
        : rhs(r), outputs(o), integ(i) {
        zi.resize(r.dimension());
        dzi.resize(r.dimension());
        p.resize(r.system().parameterCount());
        row.resize(o.columns().size());
    }
    /// Row at t inside the last step (internal units).
    const std::vector<double>& rowAt(double t) {
        integ.interpolate(t, zi);
        rhs(t, zi, dzi);
        outputs.evaluate(t, zi, dzi, row.data());
        return row;
    }
    bool outsideAt(double t) {
        integ.interpolate(t, zi);
        rhs.parametersAt(t, zi, p);
        return rhs.system().flags(zi.head(rhs.modelStateCount()), p).outside_table;
    }
    /// First t in [a, b] where cond(t) holds, given !cond(a) and cond(b) (bisection).
    double locate(double a, double b, const std::function<bool(double)>& cond) {
        for (int k = 0; k < 60 && b - a > 1e-10 * (1.0 + std::abs(b)); ++k) {
            const double m = 0.5 * (a + b);
            (cond(m) ? b : a) = m;
        }
        return b;
    }
    void check(const double* row_end, std::vector<SimulationEvent>& found);
    void checkBeta(std::vector<SimulationEvent>& found);
};

void Simulator::Monitor::check(const double* row_end, std::vector<SimulationEvent>& found) {
    const double a = integ.tPrevious(), b = integ.t();
    for (auto& th : thresholds) {
        const double g = th.g(row_end);
        if (!th.fired && th.g_prev < 0.0 && g >= 0.0) {
            Threshold* self = &th;
            const double te = locate(a, b, [&](double t) { return self->g(rowAt(t).data()) >= 0; });
            SimulationEvent e{th.spec.type, th.spec.name, th.spec.column, te, th.spec.stop, {}};
            e.row = rowAt(te);
            found.push_back(std::move(e));
            th.fired = true;
        }
        th.g_prev = g;
    }
    if (table && !table_fired) {
        const bool outside = outsideAt(b);
        if (outside && !was_outside) {
            const double te = locate(a, b, [&](double t) { return outsideAt(t); });
            integ.interpolate(te, zi);
            rhs.parametersAt(te, zi, p);
            SimulationEvent e{"outside_table", "outside_table",
                              rhs.system().flags(zi.head(rhs.modelStateCount()), p).detail, te,
                              table_stop, {}};
            e.row = rowAt(te);
            found.push_back(std::move(e));
            table_fired = true;
        }
        was_outside = outside;
    }
    if (beta.enabled && !beta_fired) checkBeta(found);
}

void Simulator::Monitor::checkBeta(std::vector<SimulationEvent>& found) {
    // Warley SPEVAL: BEDDT = BEDOT(J) - BEDOT(J-1) on the 0.1 s grid; departure when
    // BEDOT * BEDDT > 0 on three consecutive samples after TIME >= 5 s.
    while (next_beta_check <= integ.t() + 1e-12) {
        const double t = next_beta_check;
        next_beta_check += beta.interval;
        const auto& r = rowAt(t);
        const double betadot = r[col_betadot];
        if (have_prev_betadot && t >= beta.start_time - 1e-12) {
            const double betaddot = (betadot - prev_betadot) / beta.interval;
            const double first = beta.use_beta ? r[col_beta] : betadot;
            const bool ok = first * betaddot > 0.0 && std::abs(betadot) >= beta.min_betadot;
            beta_count = ok ? beta_count + 1 : 0;
            if (beta_count >= beta.persistence) {
                std::string detail = beta.use_beta ? "beta and beta-double-dot"
                                                   : "beta-dot and beta-double-dot";
                detail += " of the same sign on " + std::to_string(beta.persistence) +
                          " samples " + describe(beta.interval) + " s apart (Warley app. D)";
                found.push_back({"departure", "beta_derivatives", detail, t, beta.stop, r});
                beta_fired = true;
                return;
            }
        }
        prev_betadot = betadot;
        have_prev_betadot = true;
    }
}

void Simulator::configureMonitor(Monitor& mon, double t0) const {
    const auto& ev = options_.events;
    auto addThreshold = [&](ThresholdEvent spec) {
        const int c = outputs_.column(spec.column);
        if (c < 0) throw InputError("events: no output column '" + spec.column + "'");
        mon.thresholds.push_back({std::move(spec), c});
    };
    for (const auto& th : ev.thresholds) addThreshold(th);
    if (ev.heading_change > 0.0 && outputs_.column("turns") >= 0)
        addThreshold({"heading_change", "turns", true, true, ev.heading_change / kTwoPi,
                      ev.stop_on_heading_change, "departure"});
    if (ev.ground_contact && outputs_.column("h") >= 0)
        addThreshold({"ground_contact", "h", false, false, 0.0, ev.stop_on_ground, "ground_contact"});
    mon.table = ev.outside_table;
    mon.table_stop = ev.stop_on_outside_table;
    mon.beta = ev.beta_derivatives;
    mon.col_beta = outputs_.column("beta");
    mon.col_betadot = outputs_.column("betadot");
    if (mon.beta.enabled && (mon.col_beta < 0 || mon.col_betadot < 0))
        throw InputError("events/departure: the beta criterion needs beta and betadot outputs");
    mon.next_beta_check = t0;
}

SimulationResult Simulator::run(const Vector& x0) {
    SimulationResult res;
    res.columns = outputs_.columns();
    const size_t nc = res.columns.size();
    const double t0 = options_.t0, t_end = t0 + options_.duration;
    Vector z0 = rhs_.initialState(t0, x0);
    Vector dz(z0.size());
    rhs_(t0, z0, dz);
    if (rhs_.kinematics().isFlight()) {
        FlightState s;
        FlightRates d;
        rhs_.flightAt(z0, dz.head(rhs_.modelStateCount()), s, d);
        outputs_.setInitialHeading(s.psi);
    }
    auto integ = makeIntegrator(options_.integrator);
    integ->reset(rhs_, t0, z0);
    Monitor mon(rhs_, outputs_, *integ);
    configureMonitor(mon, t0);

    std::vector<double> row(nc);
    outputs_.evaluate(t0, z0, dz, row.data());
    for (auto& th : mon.thresholds) th.g_prev = th.g(row.data());
    Vector p0(rhs_.system().parameterCount());
    rhs_.parametersAt(t0, z0, p0);
    mon.was_outside = rhs_.system().flags(x0, p0).outside_table;
    const double interval = options_.output_interval > 0.0 ? options_.output_interval
                            : options_.integrator.kind == IntegratorKind::RungeKutta4
                                ? options_.integrator.dt
                                : 0.01;
    auto record = [&](double t, const double* r) {
        if (!options_.record_history) return;
        res.times.push_back(t);
        res.rows.insert(res.rows.end(), r, r + nc);
    };
    if (options_.record_history) {
        // Capped: with --allow-large the estimate may not fit in memory, the run may stop early.
        const size_t expected =
            static_cast<size_t>(std::min(options_.duration / interval, kHistoryRows.limit)) + 2;
        res.times.reserve(expected);
        res.rows.reserve(expected * nc);
    }
    record(t0, row.data());
    long k_sample = 1;
    // A whole row costs an evaluation of every derived column; at a step end it is built
    // only when a sample falls there or a threshold reads a derived (not a state) column.
    bool row_each_step = false;
    for (const auto& th : mon.thresholds)
        row_each_step = row_each_step || !outputs_.isStateColumn(th.column);
    std::vector<double> breaks = rhs_.schedule().breakpoints();
    auto next_break = std::upper_bound(breaks.begin(), breaks.end(), t0 + 1e-12);
    std::vector<SimulationEvent> found;
    double stop_time = t_end;
    res.end_reason = EndReason::TimeLimit;
    while (integ->t() < t_end) {
        if (!options_.allow_large && integ->acceptedSteps() >= static_cast<long>(kSimulationSteps.limit)) {
            // An adaptive run's steps are not known in advance: bounded while it runs.
            res.end_reason = EndReason::StepLimit;
            res.end_message = "stopped after " + formatCount(kSimulationSteps.limit) + " steps at t = " +
                              describe(integ->t()) + " s (the step limit; --allow-large lifts it)";
            break;
        }
        if (options_.cancel && options_.cancel->load(std::memory_order_relaxed)) {
            res.end_reason = EndReason::Cancelled;
            res.end_message = "cancelled at t = " + describe(integ->t()) + " s";
            break;
        }
        while (next_break != breaks.end() && *next_break <= integ->t() + 1e-12) ++next_break;
        const double target = next_break != breaks.end() ? std::min(*next_break, t_end) : t_end;
        const bool at_break = target < t_end && next_break != breaks.end();
        rhs_.setLeftLimit(at_break ? target : std::numeric_limits<double>::quiet_NaN());
        const StepStatus status = integ->step(target);
        rhs_.setLeftLimit(std::numeric_limits<double>::quiet_NaN());
        if (status != StepStatus::Ok) {
            res.end_reason = status == StepStatus::NonFinite ? EndReason::NonFinite
                                                            : EndReason::StepUnderflow;
            res.end_message = (status == StepStatus::NonFinite
                                   ? "state or derivative became NaN/inf in step "
                                   : "step size underflow in step ") +
                              std::to_string(integ->acceptedSteps() + 1) + " after t = " +
                              describe(integ->t()) + " s";
            break;
        }
        const double t = integ->t();
        if (at_break && t == target) integ->refreshDerivative();  // F after the jump
        bool row_ready = row_each_step;
        if (row_each_step) {
            outputs_.evaluate(t, integ->state(), integ->derivative(), row.data());
        } else {
            for (const auto& th : mon.thresholds)
                row[static_cast<size_t>(th.column)] = outputs_.valueFromState(th.column, integ->state());
        }
        found.clear();
        mon.check(row.data(), found);
        std::stable_sort(found.begin(), found.end(),
                         [](const auto& x, const auto& y) { return x.time < y.time; });
        for (auto& e : found) {
            if (e.time > stop_time) break;
            if (e.stopped_run) stop_time = e.time;
            res.events.push_back(std::move(e));
        }
        const double until = std::min(t, stop_time);
        for (; options_.record_history; ++k_sample) {
            const double ts = t0 + static_cast<double>(k_sample) * interval;
            if (ts > until + 1e-9 * interval) break;
            if (std::abs(ts - t) > 1e-9 * interval) {
                record(ts, mon.rowAt(ts).data());
                continue;
            }
            if (!row_ready) outputs_.evaluate(t, integ->state(), integ->derivative(), row.data());
            row_ready = true;
            record(t, row.data());
        }
        if (stop_time < t_end) {
            res.end_reason = EndReason::Event;
            for (const auto& e : res.events)
                if (e.stopped_run) res.end_message = "stopped by " + e.name + " at t = " +
                                                     describe(e.time) + " s";
            if (res.times.empty() || res.times.back() < stop_time - 1e-12)
                record(stop_time, mon.rowAt(stop_time).data());
            break;
        }
    }
    res.t_end = res.end_reason == EndReason::Event ? stop_time : integ->t();
    res.z_end.resize(z0.size());
    if (res.end_reason == EndReason::Event) integ->interpolate(stop_time, res.z_end);
    else res.z_end = integ->state();
    res.x_end = res.z_end.head(rhs_.modelStateCount());
    res.steps = integ->acceptedSteps();
    res.rejected_steps = integ->rejectedSteps();
    res.evaluations = integ->evaluations();
    if (res.end_reason == EndReason::TimeLimit)
        res.end_message = "time limit t = " + describe(t_end) + " s reached";
    return res;
}

}  // namespace spinscape::core
