#pragma once
// Air density models: constant density, Warley's formula (app. D subroutine GYRATES),
// and the ISA troposphere (ISO 2533). All take h in metres and return kg/m^3.

#include "spinscape/core/aircraft/AircraftData.h"

namespace spinscape::core {

/// rho = const at every altitude (the 5th-order and pseudo-steady studies fix it).
class ConstantDensityAtmosphere : public Atmosphere {
public:
    /// Precondition: rho > 0 and finite (the loader checks it).
    explicit ConstantDensityAtmosphere(double rho_kgpm3) : rho_(rho_kgpm3) {}
    double density_kgpm3(double) const override { return rho_; }
    double densityGradient_kgpm4(double) const override { return 0.0; }

private:
    double rho_;
};

/// Warley (1973) app. D, GYRATES: rho = 0.002378 (1 - 6.88e-6 h)^4.256 slug/ft^3, h in ft.
/// The base vanishes at h = 1/6.88e-6 ft (about 44.3 km); above that the density is held
/// at 0 and flags() reports it.
class WarleyAtmosphere : public Atmosphere {
public:
    double density_kgpm3(double h_m) const override;
    double densityGradient_kgpm4(double h_m) const override;
    EvaluationFlags flags(double h_m) const override;
};

/// ISA troposphere: T = 288.15 K - 0.0065 K/m h, p = 101325 Pa (T/288.15)^(g0/(R L)),
/// rho = p/(R T), R = 287.05287 J/(kg K), g0 = 9.80665 m/s^2. Valid -2000 m .. 11000 m;
/// outside, h is clamped to that range (so the density stays at the edge value) and
/// flags() reports it.
class IsaTroposphereAtmosphere : public Atmosphere {
public:
    static constexpr double kMinAltitude_m = -2000.0;
    static constexpr double kMaxAltitude_m = 11000.0;
    double density_kgpm3(double h_m) const override;
    double densityGradient_kgpm4(double h_m) const override;
    EvaluationFlags flags(double h_m) const override;
};

}  // namespace spinscape::core
