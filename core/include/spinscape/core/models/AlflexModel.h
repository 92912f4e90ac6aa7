#pragma once
// The ALFLEX reentry-vehicle model (seed 002): small-angle equations 1-7 with the linear
// derivatives of Table 1, as a 7-state system (beta, alpha, p, q, r, phi, theta) for
// simulation and attitude, and the 5-state bifurcation form (beta, alpha, p, q, r) of the
// source's stability analysis (eqs 13-14).
//
// Interpretation (issue 3, item 2): alpha is the absolute angle of attack, alpha0 + Delta
// alpha, inside exact sin/cos in eq. 1 (not the linearised entries of eq. 14); eq. 2 keeps
// its printed -p beta. In the 5-state form the gravity terms of eqs 1-2 are frozen at the
// reference trim (phi = 0, theta = theta0), so (g/V) cos(theta0) cancels z-hat-0 and level
// flight at alpha0 is the trivial trim. Rate derivatives multiply p, q, r in rad/s; angle
// and control derivatives are per rad; delta_e is absolute, Delta delta_e = delta_e -
// delta_e0. Eqs 3 and 5 are implicit in (pdot, rdot) through Ixz: the 2x2 system is solved.
// The alpha-dot term of m-hat uses alphadot from eq. 2 (Table 1 has C_m_alphadot = 0).

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"

namespace spinscape::core {

/// Table 1 in SI units and radians (derivatives per rad, rate derivatives per rad/s).
struct AlflexData {
    std::string name = "alflex";
    std::string source;
    std::string description;
    double mass_kg = 0, g_mps2 = 9.80665;
    double Ix = 0, Iy = 0, Iz = 0, Ixz = 0;  ///< kg m^2
    double S_m2 = 0, cbar_m = 0, b_m = 0;
    double V_mps = 0, rho_kgpm3 = 0, alpha0_rad = 0, theta0_rad = 0, delta_e0_rad = 0;
    double CL = 0, CL_alpha = 0, CL_delta_e = 0, CD = 0, CD_alpha = 0, CD_delta_e = 0;
    double Cm_alpha = 0, Cm_alphadot = 0, Cm_q = 0, Cm_delta_e = 0;
    double Cy_beta = 0, Cy_r = 0, Cy_delta_r = 0;
    double Cl_beta = 0, Cl_p = 0, Cl_r = 0, Cl_delta_a = 0, Cl_delta_r = 0;
    double Cn_beta = 0, Cn_p = 0, Cn_r = 0, Cn_delta_a = 0, Cn_delta_r = 0;
    /// Parameter ranges (rad) offered to continuation and trim.
    double delta_e_min = -kPi, delta_e_max = kPi, delta_a_min = -kPi, delta_a_max = kPi;
    double delta_r_min = -kPi, delta_r_max = kPi;
    /// Unknown keys met while loading ("alflex.json: /colour: unknown key ..."); not errors.
    std::vector<std::string> warnings;

    /// Table 1: C_z_alpha = -CL_a cos a0 + CL sin a0 - CD_a sin a0 - CD cos a0.
    double Cz_alpha() const;
    /// Table 1: C_z_delta_e = -CL_de cos a0 - CD_de sin a0.
    double Cz_delta_e() const;
};

/// Reads a model file of kind "alflex" (docs/model-format.md). Throws InputError naming the
/// file, the JSON path and the problem (missing key, unknown key or derivative, wrong or
/// unknown unit, non-positive mass/inertia, inconsistent theta0 = gamma0 + alpha0).
AlflexData loadAlflexData(const std::filesystem::path& file);
AlflexData parseAlflexData(const nlohmann::json& root, const std::string& file_label);

/// "alflex5" (default) or "alflex7".
std::unique_ptr<DynamicalSystem> makeAlflexSystem(const AlflexData& data, int state_count = 5);

}  // namespace spinscape::core
