#pragma once
// Formulation-agnostic flight quantities from named states (BACTM app. E, Warley app. D
// STORE): works on body axes (u, v, w, ..., psi, x, y, h), wind axes (alpha, beta, V, ...),
// and angle-of-attack sets without V (ALFLEX: beta, alpha, p, q, r [, phi, theta], V a
// parameter). Whatever attitude (phi, theta, psi) or position (x, y, h) the formulation
// lacks is integrated as an auxiliary state from the Euler kinematics and the earth-axis
// velocity; such auxiliaries do not feed back into the model (document: e.g. the wind8
// density uses the parameter h, the ALFLEX-5 gravity is frozen at its reference trim).

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"

namespace spinscape::core {

/// Quantities that follow from the state alone (internal units).
struct FlightState {
    double alpha = 0, beta = 0, V = 0;
    double u = 0, v = 0, w = 0;  ///< body-axis velocity
    double p = 0, q = 0, r = 0;
    double phi = 0, theta = 0, psi = 0;
    double x = 0, y = 0, h = 0;  ///< down-range, cross-range (earth axes), altitude
};

/// Their time derivatives, from the state derivative f.
struct FlightRates {
    double alphadot = 0, betadot = 0, Vdot = 0;
    double udot = 0, vdot = 0, wdot = 0;
    double pdot = 0, qdot = 0, rdot = 0;
    double phidot = 0, thetadot = 0, psidot = 0;
    double xdot = 0, ydot = 0, hdot = 0;
    /// sin and cos of phi and theta as the kinematics used them (reused by output rows).
    double sin_phi = 0, cos_phi = 1, sin_theta = 0, cos_theta = 1;
};

class FlightKinematics {
public:
    /// Attitude/position quantities that can be auxiliary, in this order.
    enum Aux { kPhi, kTheta, kPsi, kX, kY, kH, kAuxCount };

    /// reference_speed [m/s]: V for angle-only formulations that have no V state or
    /// parameter (ALFLEX: V is fixed by the model file); NaN = none.
    explicit FlightKinematics(const DynamicalSystem& system,
                              double reference_speed = std::numeric_limits<double>::quiet_NaN());

    /// "body", "wind", "angles" (alpha, beta states, V a parameter) or "generic".
    const std::string& formulation() const { return formulation_; }
    /// True when alpha, beta, V and p, q, r are all available (derived outputs are defined).
    bool isFlight() const { return kind_ != Kind::Generic; }
    /// Auxiliary quantities to integrate, and the internal-unit initial value of each
    /// (phi/theta from a theta0/phi0 parameter if the model has one, h from parameter h).
    const std::vector<Aux>& auxiliaries() const { return aux_; }
    double auxiliaryInitial(Aux a, ConstVectorRef p) const;
    static const char* auxName(Aux a);

    /// State quantities from x, the parameters and the auxiliary values (aux[k] is the
    /// value of auxiliaries()[k]).
    void state(const double* x, ConstVectorRef p, const double* aux, FlightState& s) const;
    /// Rates from s and the model derivative f; also the auxiliary derivatives (Euler
    /// kinematics, BACTM E.4; earth-axis velocity, BACTM E.7).
    void rates(const FlightState& s, const double* f, FlightRates& d) const;
    /// Derivatives of the auxiliaries into daux (size auxiliaries().size()).
    void auxiliaryRates(const FlightRates& d, double* daux) const;
    /// Gravity [m/s^2]: parameter g if the model has one, else standard.
    double gravity(ConstVectorRef p) const;

private:
    std::string formulation_ = "generic";
    enum class Kind { Generic, Body, Wind, Angles };
    Kind kind_ = Kind::Generic;  ///< formulation_ as an enum: state() and rates() run per f
    // state indices, -1 when absent
    int iu_ = -1, iv_ = -1, iw_ = -1, ialpha_ = -1, ibeta_ = -1, iV_ = -1;
    int ip_ = -1, iq_ = -1, ir_ = -1;
    std::array<int, kAuxCount> istate_{};  ///< state index of phi..h, or -1 when auxiliary
    std::array<int, kAuxCount> iaux_{};    ///< position in the aux vector, or -1
    double reference_speed_ = 0.0;
    int pV_ = -1, pg_ = -1, ph_ = -1, ptheta0_ = -1, palpha0_ = -1;
    std::vector<Aux> aux_;
};

}  // namespace spinscape::core
