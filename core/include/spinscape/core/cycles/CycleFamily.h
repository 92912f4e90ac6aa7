#pragma once
// A one-parameter family of limit cycles as plain data, for files and for a GUI: per orbit
// the parameter, period, Floquet multipliers, stability, min/max of every state and the
// orbit itself on its mesh; the located LPC/PD/NS points; why the run stopped.

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/continuation/Stability.h"
#include "spinscape/core/cycles/CycleOptions.h"
#include "spinscape/core/cycles/PeriodicOrbit.h"

namespace spinscape::core::cycles {

/// Why a family ended. Numerical outcomes are data, never exceptions.
enum class CycleStopReason {
    None,                ///< still running
    BoundReached,        ///< the free parameter reached its range end (EP recorded)
    StepUnderflow,       ///< the step fell below ds_min (the corrector kept failing)
    Singular,            ///< the collocation Jacobian was singular
    NotConverging,       ///< the start orbit could not be corrected
    MaxSteps,            ///< max_steps orbits computed
    Cancelled,           ///< cancel flag
    PeriodUnbounded,     ///< T grew past max_period: approach to a homoclinic orbit
    HopfReturn,          ///< the amplitude shrank below min_amplitude: back at a Hopf point
    OutsideValidRegion,  ///< the orbit left the model's tables (DynamicalSystem::flags)
};
std::string_view toString(CycleStopReason reason);

/// LPC fold of cycles (a multiplier +1, the parameter turns), PD period doubling (-1),
/// NS Neimark-Sacker (a complex pair on the unit circle), HB the zero-amplitude end at a
/// Hopf point, EP an end point of the range.
enum class CycleEventType { LPC, PD, NS, HB, EP };
std::string_view label(CycleEventType type);

/// One computed orbit.
struct CycleOrbit {
    PeriodicOrbit orbit;           ///< mesh, nodes, period, parameter (internal units)
    double arclength = 0.0;        ///< scaled arclength from the start along the family
    Vector state_min, state_max;   ///< over the orbit (at the nodes and Gauss points)
    double amplitude = 0.0;        ///< max over states of (max - min) / scale (scaled)
    Eigen::VectorXcd multipliers;  ///< trivial first (see FloquetAnalysis)
    double trivial_error = std::numeric_limits<double>::quiet_NaN();
    continuation::Stability stability;
    double parameter_tangent = 0.0;  ///< d lambda / ds: changes sign at an LPC
    int newton_iterations = 0;

    double parameter() const { return orbit.parameter; }
    double period() const { return orbit.period; }
};

struct CycleSpecialPoint {
    CycleEventType type = CycleEventType::EP;
    CycleOrbit orbit;        ///< the located (or bracketing) orbit
    std::size_t index = 0;   ///< orbit index it was found before (bracket end)
    bool converged = false;  ///< located to tolerance
    double test_value = std::numeric_limits<double>::quiet_NaN();
    std::string note;
};

struct CycleFamily {
    std::string system_name;
    Eigen::Index free_parameter = 0;
    Vector parameters;  ///< all parameters (the free one at the start value)
    double parameter_min = -std::numeric_limits<double>::infinity();
    double parameter_max = std::numeric_limits<double>::infinity();
    Vector state_scale;  ///< scaling used for arclength and amplitude
    double period_scale = 1.0, parameter_scale = 1.0;
    CycleOptions options;
    std::vector<CycleOrbit> orbits;
    std::vector<CycleSpecialPoint> special_points;
    CycleStopReason stop = CycleStopReason::None;
    std::string stop_detail;
    std::string start;  ///< how it started ("Hopf point", "simulation", "PD switch")
};

}  // namespace spinscape::core::cycles
