#pragma once
// Static lateral-directional stability from the aerodynamic data (Warley sec. III and
// its list of symbols):
//   C_n_beta, C_l_beta       = dCn/dbeta, dCl/dbeta at beta = 0 (per rad), rates and controls 0,
//   C_n_beta,dyn             = C_n_beta cos(alpha) - (Iz/Ix) C_l_beta sin(alpha)  (Warley eq. 20),
//   LCDP                     = C_n_beta - C_l_beta C_n_delta_a / C_l_delta_a
// and the angles of attack where one of them changes sign.

#include <vector>

#include "spinscape/core/aircraft/AircraftData.h"

namespace spinscape::core {

struct DirectionalStabilityOptions {
    /// 0: the model's analytic beta derivative at beta = 0 (for linear tables that is the
    /// slope of the cell above beta = 0). > 0: the central difference
    /// (C(+h) - C(-h)) / 2h, e.g. one table step to average the two cells of linear tables.
    double beta_step_rad = 0.0;
    double V_mps = 100.0;  ///< irrelevant without rates; any positive speed
};

/// All quantities per rad, at one alpha.
struct DirectionalStabilityPoint {
    double alpha_rad = 0.0;
    double Cn_beta = 0.0, Cl_beta = 0.0, Cn_beta_dyn = 0.0;
    double Cn_delta_a = 0.0, Cl_delta_a = 0.0, LCDP = 0.0;
};

DirectionalStabilityPoint directionalStability(const AerodynamicModel& aero, const ReferenceGeometry& geometry,
                                               const MassProperties& mass, double alpha_rad,
                                               const DirectionalStabilityOptions& options = {});

enum class StabilityQuantity { CnBeta, ClBeta, CnBetaDyn, LCDP };

struct StabilitySignChange {
    double alpha_rad;
    int direction;  ///< +1: negative to positive with increasing alpha, -1: positive to negative
};

/// Sign changes of the quantity for alpha in [alpha_lo, alpha_hi]: sampled every
/// sample_step_rad, each bracket refined by bisection to 1e-10 rad. The quantity is
/// continuous in alpha for every interpolation (piecewise smooth for linear tables), so
/// bisection converges to a true crossing; a touch without a sign change is not reported.
std::vector<StabilitySignChange> findStabilitySignChanges(const AerodynamicModel& aero,
                                                          const ReferenceGeometry& geometry,
                                                          const MassProperties& mass, StabilityQuantity quantity,
                                                          double alpha_lo_rad, double alpha_hi_rad,
                                                          double sample_step_rad,
                                                          const DirectionalStabilityOptions& options = {});

}  // namespace spinscape::core
