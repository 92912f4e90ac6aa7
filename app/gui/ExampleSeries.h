#pragma once
// The data the main window shows before a session is loaded: the roll-subsidence response
// of a rigid aircraft to a step aileron input, computed in closed form. It exists so the plot
// and the 3-D view show real, consistent numbers now; MainWindow::showSeries replaces it
// with session data (branches, simulations) in later issues.

#include <vector>

namespace spinscape::app {

struct RollResponse {
    std::vector<double> t_s;
    std::vector<double> p_deg_s;   ///< roll rate
    std::vector<double> phi_deg;   ///< bank angle
    double tau_s = 0;              ///< roll-mode time constant, -1/Lp
    double p_steady_deg_s = 0;

    /// Bank angle at time t (closed form, any t >= 0).
    double phiAt(double t) const;
};

/// First-order roll mode p' = Lp p + L_da da (Etkin & Reid, "roll subsidence"): for a step at
/// t = 0, p(t) = p_ss (1 - exp(-t/tau)) and phi(t) = p_ss (t - tau (1 - exp(-t/tau))).
/// Preconditions: tau_s > 0, duration_s > 0, samples >= 2.
RollResponse computeRollResponse(double tau_s, double p_steady_deg_s, double duration_s,
                                 int samples);

}  // namespace spinscape::app
