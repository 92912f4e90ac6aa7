#pragma once
// The NASA F-16 low-fidelity model (Nguyen et al. 1979, NASA TP-1538, in the form of
// Stevens & Lewis, "Aircraft Control and Simulation", and NASA's DAVE-ML encoding):
// aerodynamic coefficient build-up, the static engine thrust map and the book's atmosphere.
// Data: resources/models/f16/ (README.md there); format: docs/model-format.md,
// "F-16 aerodynamics".
//
// Units inside: the tables are read in degrees and stored over radian axes; the build-up's
// per-degree constants (-0.02 beta, ail/20, rdr/30, el/25, beta/57.3) are applied to the
// angles converted back to degrees, so the numbers are exactly NASA's.
// Controls (radians): delta_e = el (trailing edge down positive, nose-down moment),
// delta_a = ail (positive gives a negative rolling moment, DLDA < 0), delta_r = rdr
// (positive gives a negative yawing moment, DNDR < 0) - the conventions of constants.json.

#include <array>
#include <filesystem>
#include <memory>
#include <string>

#include "spinscape/core/aircraft/AircraftData.h"
#include "spinscape/core/aircraft/Interpolation.h"
#include "spinscape/core/aircraft/Table.h"

namespace spinscape::core {

/// /aerodynamics/model of the F-16 kind.
inline constexpr const char* kF16AerodynamicsModel = "nasa-f16-low-fidelity";

/// The damping derivative tables of damping_alpha.csv (per rad), in its column order.
enum F16Damping : int { kCXq = 0, kCYr, kCYp, kCZq, kClr, kClp, kCmq, kCnr, kCnp, kF16DampingCount };

/// The tables of the build-up (axes in radians: alpha, delta_e, |beta| or beta).
struct F16Tables {
    std::shared_ptr<const Table> cx0, cm0;        ///< (alpha, delta_e)
    std::shared_ptr<const Table> cz0;             ///< (alpha)
    std::shared_ptr<const Table> cl0, cn0;        ///< (alpha, |beta|), used as sgn(beta) x table
    std::shared_ptr<const Table> dlda, dldr, dnda, dndr;  ///< (alpha, signed beta)
    std::array<std::shared_ptr<const Table>, kF16DampingCount> damping;  ///< (alpha)
};

/// File names of the tables, relative to the model folder.
struct F16TableFiles {
    std::string cx0 = "cx_alpha_de.csv", cm0 = "cm_alpha_de.csv", cz0 = "cz_alpha.csv";
    std::string cl0 = "cl_alpha_absbeta.csv", cn0 = "cn_alpha_absbeta.csv";
    std::string dlda = "dlda_alpha_beta.csv", dldr = "dldr_alpha_beta.csv";
    std::string dnda = "dnda_alpha_beta.csv", dndr = "dndr_alpha_beta.csv";
    std::string damping = "damping_alpha.csv";
};

/// Reads the tables of the NASA CSV layout ("alpha_deg,de_deg=-24,..."; damping with one
/// column per coefficient). Throws InputError "<file>: line N: <problem>".
F16Tables readF16Tables(const std::filesystem::path& dir, const F16TableFiles& files,
                        Interpolation interpolation);

/// The build-up of the README / NASA TP-1538 (see the file comment). Const-thread-safe and
/// allocation-free. Beyond the table edges the arguments are clamped, as DAVE-ML does (the
/// book's listing extrapolates instead), and flags() reports it.
class F16Aerodynamics : public AerodynamicModel {
public:
    /// xcg, xcg_ref: c.g. and moment reference as fractions of cbar (NASA: xcgr = 0.35).
    F16Aerodynamics(F16Tables tables, double xcg, double xcg_ref = 0.35);

    AeroCoefficients coefficients(const AeroState& s, const Controls& u, const ReferenceGeometry& g) const override;
    EvaluationFlags flags(const AeroState& s, const Controls& u) const override;
    /// Analytic through the tables (zero derivative along a clamped argument; one-sided at
    /// breakpoints of linear tables and at beta = 0 the right-hand derivative of |beta|).
    AeroCoefficients coefficientsWithGradient(const AeroState& s, const Controls& u, const ReferenceGeometry& g,
                                              AeroCoefficientGradient& grad) const override;
    bool hasExactGradient() const override { return true; }

    double xcg() const { return xcg_; }
    double xcgRef() const { return xcg_ref_; }
    const F16Tables& tables() const { return t_; }

private:
    AeroCoefficients evaluate(const AeroState& s, const Controls& u, const ReferenceGeometry& g,
                              AeroCoefficientGradient* grad) const;
    F16Tables t_;
    double xcg_, xcg_ref_;
};

/// Registers the "nasa-f16-low-fidelity" aerodynamics parser (idempotent). Keys of the
/// /aerodynamics object: model, interpolation ("linear" default, "spline", "monotone"),
/// xcg (default 0.35), xcg_ref (default 0.35), tables (optional file overrides).
void registerF16Aerodynamics();

/// The F-16 engine of Stevens & Lewis (TGEAR and THRUST subroutines): idle, military and
/// maximum thrust vs altitude (0..50,000 ft, step 10,000) and Mach (0..1, step 0.2),
/// bilinear with the cell index held at the last cell, so it extrapolates beyond the
/// tables as the book does. Static: the power-lag state (PDOT) is omitted, i.e. power =
/// commanded power. Imperial units as the book.
class F16Engine {
public:
    /// Reads thrust_idle_lbf.csv, thrust_mil_lbf.csv, thrust_max_lbf.csv from dir.
    explicit F16Engine(const std::filesystem::path& dir);
    /// TGEAR: commanded power (percent, 0..100) from throttle (0..1).
    static double powerCommand(double throttle);
    /// THRUST: thrust (lbf) at power (percent), altitude (ft) and Mach.
    double thrust_lbf(double power, double h_ft, double mach) const;
    /// Static thrust for a throttle (the steady state of the power lag).
    double thrustAtThrottle_lbf(double throttle, double h_ft, double mach) const {
        return thrust_lbf(powerCommand(throttle), h_ft, mach);
    }
    /// The throttle in [0, 1] giving thrust T (bisection; the map is increasing in the
    /// throttle wherever mil > idle and max > mil). NaN if T is outside [T(0), T(1)].
    double throttleForThrust(double T_lbf, double h_ft, double mach) const;

private:
    double table(int k, double h_ft, double mach) const;  ///< k: 0 idle, 1 mil, 2 max
    std::array<std::array<double, 36>, 3> data_{};          ///< [alt 6][mach 6]
};

/// Stevens & Lewis ADC atmosphere: tfac = 1 - 0.703e-5 h[ft], rho = 2.377e-3 tfac^4.14
/// slug/ft^3, T = 519 tfac R below 35,000 ft and 390 R above, a = sqrt(1.4 * 1716.3 T).
class StevensLewisAtmosphere : public Atmosphere {
public:
    double density_kgpm3(double h_m) const override;
    /// Speed of sound in ft/s at h (ft), for the Mach number of the thrust map.
    static double speedOfSound_fps(double h_ft);
    EvaluationFlags flags(double h_m) const override;
};

}  // namespace spinscape::core
