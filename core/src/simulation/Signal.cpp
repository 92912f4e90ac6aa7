#include "spinscape/core/simulation/Signal.h"

#include <algorithm>
#include <cmath>

#include "spinscape/core/Variable.h"

namespace spinscape::core {

double interpolateTable(const std::vector<std::pair<double, double>>& table, double x) {
    if (table.empty()) return 0.0;
    if (x <= table.front().first) return table.front().second;
    if (x >= table.back().first) return table.back().second;
    auto hi = std::upper_bound(table.begin(), table.end(), x,
                               [](double v, const auto& point) { return v < point.first; });
    auto lo = hi - 1;
    const double s = (x - lo->first) / (hi->first - lo->first);
    return lo->second + s * (hi->second - lo->second);
}

double SignalTerm::value(double t) const {
    switch (kind) {
        case Kind::Step: return t >= start ? amplitude : 0.0;
        case Kind::Ramp:
            if (t < start) return 0.0;
            return rate * (std::min(t, end) - start);
        case Kind::Doublet:
            if (t < start || t >= start + 2.0 * width) return 0.0;
            return t < start + width ? amplitude : -amplitude;
        case Kind::Sine:
            if (t < start || t > end) return 0.0;
            return amplitude * std::sin(2.0 * kPi * (t - start) / period + phase);
        case Kind::Table: return interpolateTable(table, t);
    }
    return 0.0;
}

double Signal::value(double t) const {
    double sum = 0.0;
    for (const auto& term : terms) sum += term.value(t);
    return sum;
}

void Signal::breakpoints(std::vector<double>& out) const {
    for (const auto& term : terms) {
        switch (term.kind) {
            case SignalTerm::Kind::Step: out.push_back(term.start); break;
            case SignalTerm::Kind::Ramp:
            case SignalTerm::Kind::Sine:
                out.push_back(term.start);
                if (term.end < 1e299) out.push_back(term.end);
                break;
            case SignalTerm::Kind::Doublet:
                for (int k = 0; k < 3; ++k) out.push_back(term.start + k * term.width);
                break;
            case SignalTerm::Kind::Table:
                for (const auto& point : term.table) out.push_back(point.first);
                break;
        }
    }
}

}  // namespace spinscape::core
