#pragma once
// Plain-text summaries of branches for the aircraft studies (printed by the study tests so the
// numbers in docs/continuation.md can be regenerated: ctest -R Study --verbose).

#include <iomanip>
#include <sstream>
#include <string>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/continuation/Branch.h"

namespace spinscape::core::analysis::test {

/// "S delta_a[-20,1.9] p[80,120]; U ..." : runs of equal stability along the branch, with
/// the free parameter and one state in display units.
inline std::string stabilityRuns(const DynamicalSystem& s, const continuation::Branch& b, Eigen::Index shown) {
    std::ostringstream o;
    o << std::fixed << std::setprecision(2);
    const Variable& pv = s.parameters()[static_cast<std::size_t>(b.free_parameter)];
    const Variable& xv = s.states()[static_cast<std::size_t>(shown)];
    std::size_t i = 0;
    while (i < b.points.size()) {
        std::size_t j = i;
        while (j + 1 < b.points.size() && b.points[j + 1].stability.label == b.points[i].stability.label) ++j;
        double pmin = 1e300, pmax = -1e300, xmin = 1e300, xmax = -1e300;
        for (std::size_t k = i; k <= j; ++k) {
            pmin = std::min(pmin, pv.toDisplay(b.points[k].parameter));
            pmax = std::max(pmax, pv.toDisplay(b.points[k].parameter));
            xmin = std::min(xmin, xv.toDisplay(b.points[k].state[shown]));
            xmax = std::max(xmax, xv.toDisplay(b.points[k].state[shown]));
        }
        o << (i ? "; " : "") << (b.points[i].stability.label.empty() ? "-" : b.points[i].stability.label) << ' '
          << pv.name << '[' << pmin << ',' << pmax << "] " << xv.name << '[' << xmin << ',' << xmax << ']';
        i = j + 1;
    }
    return o.str();
}

inline std::string specialPoints(const DynamicalSystem& s, const continuation::Branch& b, Eigen::Index shown) {
    std::ostringstream o;
    o << std::fixed << std::setprecision(3);
    const Variable& pv = s.parameters()[static_cast<std::size_t>(b.free_parameter)];
    const Variable& xv = s.states()[static_cast<std::size_t>(shown)];
    for (const auto& sp : b.special_points) {
        o << "  " << continuation::label(sp.type) << ' ' << pv.name << '=' << pv.toDisplay(sp.parameters[b.free_parameter])
          << ' ' << xv.name << '=' << xv.toDisplay(sp.state[shown]);
        if (sp.type == continuation::SpecialPointType::HB)
            o << " omega=" << sp.frequency << " l1=" << std::setprecision(4) << sp.lyapunov << std::setprecision(3);
        o << " label=" << sp.stability.label << (sp.converged ? "" : " (not located)") << '\n';
    }
    return o.str();
}

/// "p=-95.1(S) p=130.2(L)": the shown state and label where the branch crosses parameter value
/// `at` (display units), by linear interpolation between neighbouring points.
inline std::string crossings(const DynamicalSystem& s, const continuation::Branch& b, Eigen::Index shown, double at) {
    std::ostringstream o;
    o << std::fixed << std::setprecision(1);
    const Variable& pv = s.parameters()[static_cast<std::size_t>(b.free_parameter)];
    const Variable& xv = s.states()[static_cast<std::size_t>(shown)];
    for (std::size_t i = 0; i + 1 < b.points.size(); ++i) {
        const double a = pv.toDisplay(b.points[i].parameter), c = pv.toDisplay(b.points[i + 1].parameter);
        if ((a - at) * (c - at) > 0 || a == c || c == at) continue;
        const double t = (at - a) / (c - a);
        const double x = xv.toDisplay(b.points[i].state[shown] + t * (b.points[i + 1].state[shown] - b.points[i].state[shown]));
        o << ' ' << xv.name << '=' << x << '(' << (t < 0.5 ? b.points[i] : b.points[i + 1]).stability.label << ')';
    }
    return o.str();
}

}  // namespace spinscape::core::analysis::test
