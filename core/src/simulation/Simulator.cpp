#include "spinscape/core/simulation/Simulator.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "spinscape/core/Error.h"
#include "spinscape/core/WorkLimit.h"

namespace spinscape::core {

std::string toString(EndReason reason) {
    switch (reason) {
        case EndReason::TimeLimit: return "time_limit";
        case EndReason::Event: return "event";
        case EndReason::NonFinite: return "non_finite";
        case EndReason::StepUnderflow: return "step_underflow";
        case EndReason::Cancelled: return "cancelled";
        case EndReason::StepLimit: return "step_limit";
    }
    return "unknown";
}

void SimulationOptions::validate() const {
    if (!(duration > 0.0) || !std::isfinite(duration))
        throw InputError("simulation: duration must be a positive number of seconds");
    if (!(output_interval >= 0.0) || !std::isfinite(output_interval))
        throw InputError("simulation: output interval must be >= 0 s (0 = integrator step)");
    if (!std::isfinite(t0)) throw InputError("simulation: start time must be finite");
    integrator.validate("simulation integrator");
    checkSimulationWork(*this, "duration", "dt", "output interval");
    const auto& b = events.beta_derivatives;
    if (b.enabled && (!(b.interval > 0.0) || b.persistence < 1))
        throw InputError("events/departure: interval must be > 0 and persistence >= 1");
}

void checkSimulationWork(const SimulationOptions& o, const std::string& duration_name,
                         const std::string& dt_name, const std::string& interval_name) {
    auto seconds = [](double v) {
        std::ostringstream out;
        out << v << " s";
        return out.str();
    };
    const bool rk4 = o.integrator.kind == IntegratorKind::RungeKutta4;
    if (rk4)
        checkWork(o.duration / o.integrator.dt, kSimulationSteps,
                  duration_name + " " + seconds(o.duration) + " / " + dt_name + " " + seconds(o.integrator.dt),
                  o.allow_large);
    if (!o.record_history) return;
    // The sampling interval the run will use (0 = every RK4 step, or 0.01 s for DP54).
    const double interval = o.output_interval > 0.0 ? o.output_interval : rk4 ? o.integrator.dt : 0.01;
    const std::string by = o.output_interval > 0.0 ? interval_name : rk4 ? dt_name : "the DP54 sampling";
    checkWork(o.duration / interval, kHistoryRows,
              duration_name + " " + seconds(o.duration) + " / " + by + " " + seconds(interval), o.allow_large);
}

int SimulationResult::column(const std::string& name) const {
    for (size_t i = 0; i < columns.size(); ++i)
        if (columns[i].name == name) return static_cast<int>(i);
    return -1;
}

std::vector<double> SimulationResult::series(const std::string& name) const {
    const int c = column(name);
    if (c < 0) throw InputError("simulation result: no column '" + name + "'");
    std::vector<double> out(times.size());
    for (size_t i = 0; i < times.size(); ++i) out[i] = at(i, c);
    return out;
}

Simulator::Simulator(const ControlledSystem& rhs, SimulationOptions options)
    : rhs_(rhs), options_(std::move(options)), outputs_(rhs, options_.inertia, options_.spin, 0.0) {
    options_.validate();
}

}  // namespace spinscape::core
