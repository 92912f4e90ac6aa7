#include "spinscape/core/simulation/ControlSchedule.h"

#include <algorithm>
#include <cmath>

namespace spinscape::core {

bool ControlChannel::hasActuator() const {
    return time_constant > 0.0 || std::isfinite(rate_limit);
}

double ControlChannel::actuatorTimeConstant() const {
    return time_constant > 0.0 ? time_constant : kDefaultActuatorTimeConstant;
}

std::vector<double> ControlSchedule::breakpoints() const {
    std::vector<double> times;
    for (const auto& channel : channels) {
        channel.command.breakpoints(times);
        for (const auto& term : channel.feedback) term.reference.breakpoints(times);
    }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    return times;
}

}  // namespace spinscape::core
