#pragma once
// Between the wind-axis state (p, q, r, alpha, beta, V, theta, phi) and the body-axis
// state (u, v, w, p, q, r, phi, theta, psi, x, y, h): u = V cos a cos b, v = V sin b,
// w = V sin a cos b (inverse of Warley eqs B-13, B-14).

#include "spinscape/core/DynamicalSystem.h"

namespace spinscape::core {

/// wind8 state -> body12 state with the given heading and position (internal units).
Vector windToBodyState(const Vector& wind8, double psi_rad, double x_m, double y_m, double h_m);

/// body12 state -> wind8 state (psi, x, y, h dropped). Precondition: V > 0.
Vector bodyToWindState(const Vector& body12);

}  // namespace spinscape::core
