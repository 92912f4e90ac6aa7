#pragma once
// Runs a ControlledSystem from an initial state: integrator stepping to control breakpoints,
// output at a user interval by dense output, derived columns, events located by bisection on
// the dense output, and a stop reason.

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spinscape/core/simulation/ControlledSystem.h"
#include "spinscape/core/simulation/DerivedOutputs.h"
#include "spinscape/core/simulation/Events.h"
#include "spinscape/core/simulation/Integrator.h"

namespace spinscape::core {

struct SimulationOptions {
    double t0 = 0.0;
    double duration = 10.0;           ///< [s]
    IntegratorOptions integrator;
    double output_interval = 0.0;     ///< [s]; 0 = the RK4 step, or 0.01 s for DP54
    bool record_history = true;
    EventOptions events;
    std::optional<InertiaProperties> inertia;
    std::optional<SpinReference> spin;
    const std::atomic<bool>* cancel = nullptr;
    /// Lifts the work limits (core/WorkLimit.h): steps and history rows are then unbounded.
    bool allow_large = false;
    /// Throws InputError for a non-positive duration or interval, or work above the limits.
    void validate() const;
};

/// Refuses, before a run starts, a run whose RK4 steps (duration/dt) or history rows
/// (duration/output interval) exceed kSimulationSteps / kHistoryRows; the messages name
/// the inputs as given (e.g. "--duration", "scenario.json: /duration").
void checkSimulationWork(const SimulationOptions& options, const std::string& duration_name,
                         const std::string& dt_name, const std::string& interval_name);

/// StepLimit: an adaptive (DP54) run took kSimulationSteps steps without reaching the end.
enum class EndReason { TimeLimit, Event, NonFinite, StepUnderflow, Cancelled, StepLimit };
std::string toString(EndReason reason);

struct SimulationResult {
    std::vector<Variable> columns;  ///< display units; time is separate
    std::vector<double> times;      ///< [s]
    std::vector<double> rows;       ///< times.size() x columns.size(), internal units
    std::vector<SimulationEvent> events;
    EndReason end_reason = EndReason::TimeLimit;
    std::string end_message;
    double t_end = 0.0;
    Vector z_end;                   ///< full integrator state at t_end
    Vector x_end;                   ///< model states at t_end
    long steps = 0, rejected_steps = 0, evaluations = 0;

    size_t sampleCount() const { return times.size(); }
    int column(const std::string& name) const;
    /// Value of a column at sample i, internal units.
    double at(size_t i, int column) const { return rows[i * columns.size() + column]; }
    /// Whole column, internal units.
    std::vector<double> series(const std::string& name) const;
};

class Simulator {
public:
    /// Prepares derived outputs and events (throws InputError for unknown columns).
    Simulator(const ControlledSystem& rhs, SimulationOptions options);
    /// Runs from model state x0 (internal units).
    SimulationResult run(const Vector& x0);
    const DerivedOutputs& outputs() const { return outputs_; }

private:
    struct Monitor;
    /// Compiles the event options into the monitor (InputError for unknown columns).
    void configureMonitor(Monitor& mon, double t0) const;
    const ControlledSystem& rhs_;
    SimulationOptions options_;
    DerivedOutputs outputs_;
};

}  // namespace spinscape::core
