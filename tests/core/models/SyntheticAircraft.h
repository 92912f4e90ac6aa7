#pragma once
// A synthetic, exactly mirror-symmetric aircraft (fighter-like mass properties with
// Ixz != 0 and an engine rotor, linear-derivative aerodynamics) for the formulation tests.

#include <memory>

#include "spinscape/core/aircraft/AircraftData.h"
#include "spinscape/core/aircraft/Atmospheres.h"
#include "spinscape/core/models/LinearDerivativeAerodynamics.h"

namespace spinscape::core::testing {

inline std::shared_ptr<LinearDerivativeAerodynamics> syntheticAerodynamics() {
    auto a = std::make_shared<LinearDerivativeAerodynamics>();
    auto& D = a->derivatives;
    a->C0 << -0.03, 0.0, -0.15, 0.0, 0.02, 0.0;
    D(0, kLinAlpha) = 0.25;  D(0, kLinDeltaE) = -0.05;
    D(2, kLinAlpha) = -4.5;  D(2, kLinDeltaE) = -0.4;  D(2, kLinQ) = -3.0;
    D(4, kLinAlpha) = -0.6;  D(4, kLinDeltaE) = -1.1;  D(4, kLinQ) = -9.0;  D(4, kLinAlphaDot) = 0.0;
    D(1, kLinBeta) = -0.9;   D(1, kLinDeltaR) = 0.15;  D(1, kLinP) = 0.05;  D(1, kLinR) = 0.3;
    D(3, kLinBeta) = -0.09;  D(3, kLinP) = -0.4;  D(3, kLinR) = 0.12;  D(3, kLinDeltaA) = -0.06;
    D(3, kLinDeltaR) = 0.01;
    D(5, kLinBeta) = 0.11;   D(5, kLinP) = -0.04; D(5, kLinR) = -0.35; D(5, kLinDeltaA) = -0.008;
    D(5, kLinDeltaR) = -0.07;
    return a;
}

inline std::shared_ptr<AircraftData> syntheticAircraft(bool with_ixz = true, bool with_rotor = true) {
    auto d = std::make_shared<AircraftData>();
    d->name = "synthetic";
    d->mass.mass_kg = 9300.0;
    d->mass.Ix_kgm2 = 12875.0;
    d->mass.Iy_kgm2 = 75674.0;
    d->mass.Iz_kgm2 = 85552.0;
    d->mass.Ixz_kgm2 = with_ixz ? 1331.0 : 0.0;
    d->mass.engine_momentum_kgm2ps = with_rotor ? 216.9 : 0.0;
    d->geometry = {27.87, 9.144, 3.45};
    d->aerodynamics = syntheticAerodynamics();
    d->atmosphere = std::make_shared<IsaTroposphereAtmosphere>();
    d->delta_e_min_rad = -25.0 / kDegPerRad;
    d->delta_e_max_rad = 25.0 / kDegPerRad;
    d->delta_a_min_rad = -21.5 / kDegPerRad;
    d->delta_a_max_rad = 21.5 / kDegPerRad;
    d->delta_r_min_rad = -30.0 / kDegPerRad;
    d->delta_r_max_rad = 30.0 / kDegPerRad;
    d->default_V_mps = 150.0;
    d->default_h_m = 3000.0;
    d->default_thrust_N = 20000.0;
    return d;
}

}  // namespace spinscape::core::testing
