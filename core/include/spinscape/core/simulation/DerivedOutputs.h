#pragma once
// The columns of a time history: model states, the derived quantities of BACTM app. E and
// Warley's program (app. D, subroutine STORE), the control histories and model outputs.
//
//   alpha, beta, V            BACTM E.1-E.2, E.11 (when not states)
//   alphadot, betadot, Vdot   from the state derivative
//   ax, ay, az [g]            specific force along body axes / g (Warley STORE:
//                             ax = (udot + q w - r v)/g + sin theta, az = -1 in level flight)
//   n_z [g]                   normal load factor = -az (+1 in level flight)
//   gamma                     flight-path angle asin(hdot / V)
//   phi, theta, psi, x, y, h  attitude, down-range, cross-range, altitude (auxiliary when
//                             the formulation lacks them, see FlightKinematics)
//   turns                     (psi - psi0) / 360 deg, psi unwrapped (BACTM E.5-E.6)
//   omega                     |(p, q, r)| (BACTM E.12)
//   KE, KEdot                 1/2 m V^2 + 1/2 (Ix p^2 + Iy q^2 + Iz r^2) - Ixz p r and its
//                             rate (BACTM E.9-E.10), when mass properties are known
//   spin_energy               1/2 I_v omega^2, I_v the inertia about the earth vertical
//                             (BACTM E.14 as read from the OCR; see docs/simulation.md)
//   dspin                     distance to a given spin state (BACTM E.13)
//   <control>, <control>_cmd  parameter in effect and the limited command (actuated channels)

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "spinscape/core/Variable.h"
#include "spinscape/core/simulation/ControlledSystem.h"

namespace spinscape::core {

/// Mass properties for the energy outputs (SI).
struct InertiaProperties {
    double mass_kg = 0, Ix = 0, Iy = 0, Iz = 0, Ixz = 0;
};

/// A spin state for DSPIN = sqrt(sum_i ((x_i - s_i) / scale_i)^2) over named columns.
struct SpinReference {
    struct Entry {
        std::string name;
        double value = 0.0;  ///< internal units
        double scale = 1.0;  ///< internal units
    };
    std::vector<Entry> entries;
};

class DerivedOutputs {
public:
    DerivedOutputs(const ControlledSystem& rhs, std::optional<InertiaProperties> inertia,
                   std::optional<SpinReference> spin, double psi0);

    /// Column descriptions, display units (time is not a column).
    const std::vector<Variable>& columns() const { return columns_; }
    /// Column index by name, or -1.
    int column(const std::string& name) const;

    /// Heading at the start, for turns (rad).
    void setInitialHeading(double psi0) { psi0_ = psi0; }
    /// One row (internal units) at (t, z) with dz = F(t, z).
    void evaluate(double t, ConstVectorRef z, ConstVectorRef dz, double* row) const;
    /// True when column c is read straight from the integrator state (a model state or an
    /// auxiliary): valueFromState(c, z) then costs nothing, unlike a whole row.
    bool isStateColumn(int c) const;
    double valueFromState(int c, ConstVectorRef z) const;

private:
    enum class Kind { State, Aux, Flight, Control, Command, ModelOutput, Spin };
    struct Column {
        Kind kind;
        int index;
    };
    void add(Variable v, Kind kind, int index);
    double flightValue(int k, const FlightState& s, const FlightRates& d, double g) const;

    const ControlledSystem& rhs_;
    std::optional<InertiaProperties> inertia_;
    std::vector<std::pair<int, SpinReference::Entry>> spin_;  ///< column index, entry
    double psi0_ = 0.0;
    std::vector<Variable> columns_;
    std::vector<Column> kinds_;
    mutable Vector p_, commands_, outputs_;
    bool model_outputs_used_ = false;
};

}  // namespace spinscape::core
