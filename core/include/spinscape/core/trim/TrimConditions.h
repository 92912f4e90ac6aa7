#pragma once
// Flight conditions as trim problems over the named states and parameters of a system:
// straight flight (level or at a flight-path angle), the coordinated level turn, the
// steady velocity-vector roll, and a general equilibrium; multi-start equilibrium search.

#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "spinscape/core/trim/TrimSolver.h"

namespace spinscape::core {

enum class TrimCondition {
    Level,               ///< straight, wings level, gamma = 0 (wind8)
    Climb,               ///< straight, wings level, gamma given (wind8)
    Turn,                ///< coordinated (beta = 0) level turn at a bank or load factor (wind8)
    VelocityVectorRoll,  ///< steady roll about the velocity vector, beta = 0 (wind5/wind6, g = 0)
    Equilibrium,         ///< f = 0 from a guess, with optional free parameters (any system)
};
/// "level", "climb", "turn", "roll", "equilibrium"; nullopt for an unknown name.
std::optional<TrimCondition> parseTrimCondition(const std::string& name);
std::string toString(TrimCondition c);

/// What the condition fixes (internal units). NaN means "take it from the given state".
struct TrimSpec {
    TrimCondition condition = TrimCondition::Equilibrium;
    double V_mps = std::numeric_limits<double>::quiet_NaN();  ///< level/climb/turn speed
    double gamma_rad = 0.0;                                   ///< climb: flight-path angle
    double bank_rad = std::numeric_limits<double>::quiet_NaN();  ///< turn: bank angle (+ right)
    double load_factor = std::numeric_limits<double>::quiet_NaN();  ///< turn: n = 1/cos(bank)
    double roll_rate_radps = 0.0;  ///< roll: rate about the velocity vector
    /// Equilibrium: parameters solved for as well (then add constraints or accept a
    /// minimum-norm under-determined solution); other conditions choose their own.
    std::vector<std::string> free_parameters;
};

/// The trim problem of spec for system at guess x (states) and parameters p. The aircraft
/// conditions need the wind-axis names (p, q, r, alpha, beta, V, theta, phi; delta_e,
/// delta_a, delta_r, thrust) and throw InputError naming what is missing or wrong (e.g. a
/// velocity-vector roll asked of wind8, which has no such steady state with gravity).
/// Unknowns of level/climb/turn: all states and delta_e, delta_a, delta_r, thrust;
/// of roll: all states and delta_a, delta_r (delta_e and thrust stay as given).
TrimProblem makeTrimProblem(const DynamicalSystem& system, const Vector& x, const Vector& p,
                            const TrimSpec& spec);

/// makeTrimProblem + solveTrim.
TrimResult trim(const DynamicalSystem& system, const Vector& x, const Vector& p,
                const TrimSpec& spec, const TrimOptions& options = {});

struct MultiStartOptions {
    int starts = 64;
    unsigned seed = 1;
    /// Sampling box per state (internal units); empty: each state's range, clipped to
    /// +-90 deg for angles, +-3 rad/s for rates, [0.3, 2] x default for speeds.
    std::vector<std::pair<double, double>> box;
    double merge_tolerance = 1e-6;  ///< |dx_i| / max(1, |x_i|) below which two are one
    bool merge_mirrors = true;      ///< treat S x as the same solution when P p = p
    /// Keep equilibria with a state outside its declared range (e.g. alpha = 185 deg of a
    /// small-angle model); dropped by default.
    bool keep_out_of_range = false;
};

/// One distinct equilibrium found by multiStartEquilibria.
struct FoundEquilibrium {
    TrimResult result;
    int hits = 1;                ///< starts that converged to it (or to its mirror image)
    bool has_mirror = false;     ///< its mirror image (a different point) was found or implied
};

/// General equilibrium search: starts from a grid of random guesses (uniform in the box),
/// solves f(x, p) = 0 at fixed p, merges duplicates and mirror images; sorted by hits.
std::vector<FoundEquilibrium> multiStartEquilibria(const DynamicalSystem& system, const Vector& p,
                                                   const MultiStartOptions& options = {},
                                                   const TrimOptions& trim_options = {});

}  // namespace spinscape::core
