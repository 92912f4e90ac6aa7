#pragma once
// Open-loop command histories: a sum of steps, ramps, doublets, sines and piecewise-linear
// tables, in internal units (rad, rad/s, N, ...). Used for control surfaces, thrust, any
// parameter, and for scheduled references such as Warley's sinusoidal beta_cmd (Phase I).

#include <utility>
#include <vector>

namespace spinscape::core {

/// One term of a Signal. Times in s, values in internal units.
struct SignalTerm {
    enum class Kind {
        Step,     ///< amplitude for t >= start, 0 before
        Ramp,     ///< rate (t - start) for start <= t <= end, held after end, 0 before
        Doublet,  ///< +amplitude on [start, start + width), -amplitude on the next width
        Sine,     ///< amplitude sin(2 pi (t - start) / period + phase) on [start, end]
        Table     ///< piecewise-linear through table (t, value), held outside
    };
    Kind kind = Kind::Step;
    double start = 0.0;
    double end = 1e300;       ///< ramp/sine end
    double amplitude = 0.0;
    double rate = 0.0;        ///< ramp slope per second
    double width = 0.0;       ///< doublet half-duration
    double period = 1.0;      ///< sine period [s]
    double phase = 0.0;       ///< sine phase [rad]
    std::vector<std::pair<double, double>> table;  ///< (t, value), t strictly increasing

    double value(double t) const;
};

/// Sum of terms; zero when empty.
struct Signal {
    std::vector<SignalTerm> terms;
    double value(double t) const;
    bool empty() const { return terms.empty(); }
    /// Times where the signal or its slope jumps; the simulation ends a step there so
    /// fixed-step and adaptive integrators do not straddle the discontinuity.
    void breakpoints(std::vector<double>& out) const;
};

/// Piecewise-linear y(x) through (x, y) points, held constant outside (no extrapolation).
double interpolateTable(const std::vector<std::pair<double, double>>& table, double x);

}  // namespace spinscape::core
