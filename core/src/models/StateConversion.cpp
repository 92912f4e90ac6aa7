#include "spinscape/core/models/StateConversion.h"

#include <cmath>

#include "spinscape/core/Error.h"

namespace spinscape::core {

Vector windToBodyState(const Vector& w, double psi_rad, double x_m, double y_m, double h_m) {
    if (w.size() != 8) throw InputError("windToBodyState: expected the 8 wind-axis states");
    const double a = w[3], b = w[4], V = w[5];
    Vector s(12);
    s << V * std::cos(a) * std::cos(b), V * std::sin(b), V * std::sin(a) * std::cos(b), w[0], w[1],
        w[2], w[7], w[6], psi_rad, x_m, y_m, h_m;
    return s;
}

Vector bodyToWindState(const Vector& s) {
    if (s.size() != 12) throw InputError("bodyToWindState: expected the 12 body-axis states");
    const double V = s.head<3>().norm();
    Vector w(8);
    w << s[3], s[4], s[5], std::atan2(s[2], s[0]), std::asin(s[1] / V), V, s[7], s[6];
    return w;
}

}  // namespace spinscape::core
