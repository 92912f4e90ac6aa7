#pragma once
// Options of a continuation run, validated once before any step (BifurcationKit style:
// problem + options + iterator + events + results).

#include <string>
#include <string_view>
#include <vector>

namespace spinscape::core::continuation {

/// How a branch is parameterised between points.
enum class ContinuationMethod {
    /// Keller's pseudo-arclength: the corrector is constrained to the hyperplane orthogonal to
    /// the (scaled) tangent at distance ds; regular through folds.
    PseudoArclength,
    /// Kubicek's local parameterisation (BACTM ch. V-B eq. 5.8-5.9, ch. VI-C): at each step the
    /// variable with the largest scaled tangent component is held fixed at its predicted value,
    /// i.e. the "most singular" column is removed from the augmented Jacobian [F, f_lambda].
    Kubicek,
};

/// Work done at each point, in stages (BifurcationKit's detection levels).
enum class DetectionLevel {
    Off,          ///< no eigenvalues, no events (fastest; stability label is empty "")
    Eigenvalues,  ///< eigenvalues and stability labels only
    Detect,       ///< plus test functions: special points reported with their bracket only
    Locate,       ///< plus location of each special point to locate_tolerance
};

/// How states and the free parameter are scaled before measuring arclength.
/// The arclength is ds^2 = sum_i (dx_i / s_i)^2 + (dlambda / s_lambda)^2.
enum class ScalingMode {
    Internal,  ///< s = 1: arclength in internal units (SI, radians)
    Display,   ///< s = 1/display_per_internal: arclength in display units (deg, deg/s, ft/s)
    Custom,    ///< s from state_scale and parameter_scale below
};

struct ContinuationOptions {
    double ds = 0.01;       ///< initial step, scaled arclength; > 0
    double ds_min = 1e-8;   ///< below this the run stops with StepUnderflow
    double ds_max = 0.1;    ///< largest step, scaled arclength
    double step_growth = 1.5;          ///< factor after an easy step (1 < g <= 4)
    double max_angle_rad = 0.25;       ///< tangent turn per step above which a step is redone
    double newton_tolerance = 1e-9;    ///< scaled correction norm and residual norm
    int newton_max_iterations = 7;     ///< per corrector solve
    int max_steps = 10000;             ///< points per direction
    ContinuationMethod method = ContinuationMethod::PseudoArclength;
    DetectionLevel detection = DetectionLevel::Locate;
    bool detect_fold = true;           ///< LP events
    bool detect_hopf = true;           ///< HB events (two-parameter: GH, ZH, BT as well)
    bool detect_branch_point = true;   ///< BP events
    bool store_eigenvalues = true;     ///< keep eigenvalues in every BranchPoint
    bool compute_eigenvectors = false; ///< keep eigenvectors in every BranchPoint (slower)
    double locate_tolerance = 1e-10;   ///< relative bracket width in the parameter when located
    int locate_max_iterations = 80;    ///< bisection/secant iterations per event
    ScalingMode scaling = ScalingMode::Internal;
    std::vector<double> state_scale;      ///< Custom: one positive scale per state
    std::vector<double> parameter_scale;  ///< Custom: one positive scale per parameter

    /// Throws InputError naming the offending option ("continuation options: ds_min ...").
    void validate() const;
};

std::string_view toString(ContinuationMethod method);
std::string_view toString(DetectionLevel level);
std::string_view toString(ScalingMode mode);
/// "pseudo-arclength"|"pal", "kubicek"; throws InputError naming `where` and the choices.
ContinuationMethod parseContinuationMethod(std::string_view text, std::string_view where);
/// "off", "eigenvalues", "detect", "locate"; throws InputError naming `where`.
DetectionLevel parseDetectionLevel(std::string_view text, std::string_view where);
/// "internal", "display", "custom"; throws InputError naming `where`.
ScalingMode parseScalingMode(std::string_view text, std::string_view where);

}  // namespace spinscape::core::continuation
