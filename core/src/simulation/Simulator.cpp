#include "spinscape/core/simulation/Simulator.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "spinscape/core/Error.h"

namespace spinscape::core {

std::string toString(EndReason reason) {
    switch (reason) {
        case EndReason::TimeLimit: return "time_limit";
        case EndReason::Event: return "event";
        case EndReason::NonFinite: return "non_finite";
        case EndReason::StepUnderflow: return "step_underflow";
        case EndReason::Cancelled: return "cancelled";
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
    const auto& b = events.beta_derivatives;
    if (b.enabled && (!(b.interval > 0.0) || b.persistence < 1))
        throw InputError("events/departure: interval must be > 0 and persistence >= 1");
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
