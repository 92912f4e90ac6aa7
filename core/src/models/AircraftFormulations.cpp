#include "spinscape/core/models/AircraftFormulations.h"

#include <cmath>

#include "spinscape/core/Error.h"
#include "spinscape/core/models/AircraftSystem.h"
#include "spinscape/core/models/LinearDerivativeAerodynamics.h"

namespace spinscape::core {

const std::vector<std::string>& aircraftFormulations() {
    static const std::vector<std::string> names{"wind8", "body12", "wind6", "wind5"};
    return names;
}

namespace {
void validate(const AircraftData& a) {
    const std::string where = "aircraft '" + a.name + "': ";
    if (!a.aerodynamics) throw InputError(where + "no aerodynamic model");
    const MassProperties& m = a.mass;
    auto positive = [&](double v, const char* what) {
        if (!(v > 0.0) || !std::isfinite(v))
            throw InputError(where + what + " must be positive and finite");
    };
    positive(m.mass_kg, "mass");
    positive(m.Ix_kgm2, "Ix");
    positive(m.Iy_kgm2, "Iy");
    positive(m.Iz_kgm2, "Iz");
    positive(a.geometry.S_m2, "S");
    positive(a.geometry.b_m, "b");
    positive(a.geometry.cbar_m, "cbar");
    // The formulations pass alpha-dot = 0 to the aerodynamics (aircraftLoads): refuse a
    // model that would silently lose its alpha-dot derivatives.
    if (const auto* lin = dynamic_cast<const LinearDerivativeAerodynamics*>(a.aerodynamics.get()))
        if (!lin->derivatives.col(kLinAlphaDot).isZero(0.0))
            throw InputError(where + "alpha-dot derivatives are not supported by the aircraft "
                             "formulations (set them to zero or use an equation model)");
    if (!(m.Ix_kgm2 * m.Iz_kgm2 - m.Ixz_kgm2 * m.Ixz_kgm2 > 0.0))
        throw InputError(where + "Ix Iz - Ixz^2 must be positive (inertia tensor not definite)");
}
}  // namespace

std::unique_ptr<DynamicalSystem> makeAircraftSystem(std::shared_ptr<const AircraftData> data,
                                                    const std::string& formulation) {
    if (!data) throw InputError("makeAircraftSystem: no aircraft data");
    validate(*data);
    const std::string f = formulation.empty() ? aircraftFormulations().front() : formulation;
    if (f == "wind8") return makeWindAxisSystem(std::move(data), 8);
    if (f == "wind6") return makeWindAxisSystem(std::move(data), 6);
    if (f == "wind5") return makeWindAxisSystem(std::move(data), 5);
    if (f == "body12") return makeBodyAxisSystem(std::move(data));
    throw InputError("unknown formulation '" + f + "' for aircraft '" + data->name +
                     "' (formulations: wind8, body12, wind6, wind5)");
}

std::shared_ptr<const AircraftData> aircraftDataOf(const DynamicalSystem& system) {
    if (const auto* a = dynamic_cast<const AircraftSystem*>(&system)) return a->data();
    return nullptr;
}

}  // namespace spinscape::core
