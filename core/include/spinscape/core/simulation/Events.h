#pragma once
// Run-time events: Warley's departure criteria (app. D subroutine SPEVAL: beta-dot and
// beta-double-dot of the same sign after an initial time; 20 deg of heading change),
// thresholds on any output column, leaving an aerodynamic table, ground contact.
// Each event records its time and the full output row there. Ending a run on an event is
// data (SimulationResult::end_reason), never an exception.

#include <limits>
#include <string>
#include <vector>

namespace spinscape::core {

/// value(column) compared with a limit; `abs` compares |value|.
struct ThresholdEvent {
    std::string name;     ///< event name in the report, e.g. "beta_limit"
    std::string column;   ///< output column, e.g. "beta", "p", "alpha", "h"
    bool abs = false;
    bool above = true;    ///< fires when (|)value(|) rises above limit, else falls below
    double limit = 0.0;   ///< internal units
    bool stop = false;
    std::string type = "threshold";  ///< "departure" for the configurable departure limits
};

/// Warley's beta-derivative criterion, checked on a sampling grid as his program did:
/// after start_time, the test (betadot * betaddot > 0) must hold on `persistence`
/// consecutive samples `interval` apart (SPEVAL: TIME >= 5 s, three samples, 0.1 s).
/// With use_beta the first factor is beta instead of betadot (the brief's reading).
struct BetaDerivativeCriterion {
    bool enabled = false;
    double start_time = 5.0;
    double interval = 0.1;
    int persistence = 3;
    bool use_beta = false;
    /// Ignore samples where |betadot| is below this (internal rad/s); 0 = Warley's test.
    double min_betadot = 0.0;
    bool stop = false;
};

struct EventOptions {
    BetaDerivativeCriterion beta_derivatives;
    /// Warley's spin criterion: |psi - psi0| >= this (rad); <= 0 disables. Default 20 deg.
    double heading_change = 20.0 * 3.14159265358979323846 / 180.0;
    bool stop_on_heading_change = false;
    std::vector<ThresholdEvent> thresholds;
    bool ground_contact = true;   ///< h <= 0 (needs an altitude column)
    bool stop_on_ground = true;
    bool outside_table = true;    ///< report flags().outside_table
    bool stop_on_outside_table = false;
};

struct SimulationEvent {
    std::string type;    ///< departure, spin, threshold, outside_table, ground_contact
    std::string name;
    std::string detail;
    double time = 0.0;
    bool stopped_run = false;
    std::vector<double> row;  ///< output row at `time`, internal units
};

}  // namespace spinscape::core
