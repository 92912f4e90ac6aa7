#include "gui/ExampleSeries.h"

#include <cmath>

namespace spinscape::app {

double RollResponse::phiAt(double t) const {
    if (t <= 0) return 0;
    return p_steady_deg_s * (t - tau_s * (1.0 - std::exp(-t / tau_s)));
}

RollResponse computeRollResponse(double tau_s, double p_steady_deg_s, double duration_s,
                                 int samples) {
    RollResponse r;
    r.tau_s = tau_s;
    r.p_steady_deg_s = p_steady_deg_s;
    for (int i = 0; i < samples; ++i) {
        const double t = duration_s * i / (samples - 1);
        r.t_s.push_back(t);
        r.p_deg_s.push_back(p_steady_deg_s * (1.0 - std::exp(-t / tau_s)));
        r.phi_deg.push_back(r.phiAt(t));
    }
    return r;
}

}  // namespace spinscape::app
