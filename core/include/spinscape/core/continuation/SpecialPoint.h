#pragma once
// A bifurcation found along a branch or a two-parameter curve, with AUTO/MatCont labels.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/continuation/Stability.h"

namespace spinscape::core::continuation {

enum class SpecialPointType {
    LP,  ///< limit point (fold, turning point): one real eigenvalue crosses 0, branch turns
    HB,  ///< Hopf: a complex pair crosses the imaginary axis (neutral saddles rejected)
    BP,  ///< branch point: two branches cross (pitchfork, transcritical)
    EP,  ///< end point: a parameter or state bound reached
    CP,  ///< cusp on a fold curve: fold coefficient a = <w, B(v,v)>/2 changes sign
    BT,  ///< Bogdanov-Takens: double zero eigenvalue (fold curve meets Hopf curve)
    GH,  ///< generalised Hopf (Bautin): first Lyapunov coefficient changes sign on a Hopf curve
    ZH,  ///< zero-Hopf (fold-Hopf): zero eigenvalue and an imaginary pair
};

std::string_view label(SpecialPointType type);
/// "LP", "HB", ...; throws InputError naming `where`.
SpecialPointType parseSpecialPointType(std::string_view text, std::string_view where);

struct SpecialPoint {
    SpecialPointType type = SpecialPointType::EP;
    Vector state;       ///< internal units
    Vector parameters;  ///< every parameter of the system, internal units
    Eigen::VectorXcd eigenvalues;  ///< of F at the point
    Stability stability;           ///< label of the point itself (often marginal)
    /// Values of the (first) free parameter at the two branch points it was found between;
    /// except for LP the located parameter lies in [min, max] of these.
    std::array<double, 2> bracket{std::numeric_limits<double>::quiet_NaN(),
                                  std::numeric_limits<double>::quiet_NaN()};
    std::array<std::size_t, 2> bracket_indices{0, 0};  ///< the two point indices
    /// Index of the point of the branch or curve that is this special point: a point the
    /// continuation landed on (start, bound, exact zero of a test), or a located point
    /// inserted between its bracket's two points (so point indices stay unique and ordered).
    std::size_t point_index = 0;
    /// Signed scaled arclength of the two bracketing points and of the located point; the
    /// located arclength always lies inside this bracket. (At an LP the parameter itself is an
    /// extremum and lies beyond both bracket parameters, on the same side.)
    std::array<double, 2> bracket_arclength{std::numeric_limits<double>::quiet_NaN(),
                                            std::numeric_limits<double>::quiet_NaN()};
    double arclength = std::numeric_limits<double>::quiet_NaN();
    bool converged = false;  ///< located to tolerance (false: detected only, or failed)
    double test_value = std::numeric_limits<double>::quiet_NaN();  ///< test function there
    /// HB, GH: omega (rad/s) of the critical pair; NaN otherwise.
    double frequency = std::numeric_limits<double>::quiet_NaN();
    /// HB: first Lyapunov coefficient l1 (< 0 supercritical, > 0 subcritical), Kuznetsov
    /// eq. 3.20 with <q, q> = 1 as in MatCont (see HopfNormalForm); NaN otherwise.
    double lyapunov = std::numeric_limits<double>::quiet_NaN();
    /// LP: fold coefficient a = <w, B(v,v)>/2 with F v = 0, F^T w = 0, <w, v> = 1.
    double fold_coefficient = std::numeric_limits<double>::quiet_NaN();
    /// Branch tangent (dx, dlambda) there, unit in scaled arclength (size n + 1).
    Vector tangent;
    /// BP: the second null direction of [F, f_lambda], orthogonal to tangent (size n + 1).
    Vector branch_direction;
    /// Two-parameter curves: the second free parameter index; -1 for branches.
    Eigen::Index second_parameter = -1;
    std::string note;  ///< why not converged, or which bound for EP
};

}  // namespace spinscape::core::continuation
