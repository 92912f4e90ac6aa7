#include "spinscape/core/aircraft/Atmospheres.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace spinscape::core {

namespace {

constexpr double kSlugPerFt3InKgPerM3 = 14.59390293720636 / (0.3048 * 0.3048 * 0.3048);
// Warley app. D constants.
constexpr double kWarleyRho0 = 0.002378;  // slug/ft^3
constexpr double kWarleyK = 6.88e-6;      // 1/ft
constexpr double kWarleyN = 4.256;
// ISA (ISO 2533) troposphere constants.
constexpr double kT0 = 288.15, kP0 = 101325.0, kLapse = 0.0065, kR = 287.05287, kG0 = 9.80665;

}  // namespace

double WarleyAtmosphere::density_kgpm3(double h_m) const {
    const double base = 1.0 - kWarleyK * (h_m / kMetresPerFoot);
    if (base <= 0.0) return 0.0;
    return kWarleyRho0 * std::pow(base, kWarleyN) * kSlugPerFt3InKgPerM3;
}

double WarleyAtmosphere::densityGradient_kgpm4(double h_m) const {
    const double base = 1.0 - kWarleyK * (h_m / kMetresPerFoot);
    if (base <= 0.0) return 0.0;
    return -kWarleyRho0 * kWarleyN * std::pow(base, kWarleyN - 1.0) * kWarleyK / kMetresPerFoot *
           kSlugPerFt3InKgPerM3;
}

EvaluationFlags WarleyAtmosphere::flags(double h_m) const {
    EvaluationFlags f;
    if (1.0 - kWarleyK * (h_m / kMetresPerFoot) <= 0.0) {
        f.outside_table = true;
        f.detail = "Warley atmosphere: h = " + std::to_string(h_m / kMetresPerFoot) +
                   " ft is above 145349 ft, where its formula reaches zero density";
    }
    return f;
}

double IsaTroposphereAtmosphere::density_kgpm3(double h_m) const {
    const double h = std::clamp(h_m, kMinAltitude_m, kMaxAltitude_m);
    const double T = kT0 - kLapse * h;
    const double p = kP0 * std::pow(T / kT0, kG0 / (kR * kLapse));
    return p / (kR * T);
}

double IsaTroposphereAtmosphere::densityGradient_kgpm4(double h_m) const {
    if (h_m < kMinAltitude_m || h_m > kMaxAltitude_m) return 0.0;
    // rho ~ T^(g0/(R L) - 1), dT/dh = -L.
    const double T = kT0 - kLapse * h_m;
    return density_kgpm3(h_m) * (kG0 / (kR * kLapse) - 1.0) * (-kLapse / T);
}

EvaluationFlags IsaTroposphereAtmosphere::flags(double h_m) const {
    EvaluationFlags f;
    if (h_m < kMinAltitude_m || h_m > kMaxAltitude_m) {
        char text[160];
        std::snprintf(text, sizeof text, "ISA troposphere: h = %.1f m outside [-2000, 11000] m (density clamped)", h_m);
        f.outside_table = true;
        f.detail = text;
    }
    return f;
}

}  // namespace spinscape::core
