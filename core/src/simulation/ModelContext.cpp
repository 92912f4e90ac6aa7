#include "spinscape/core/simulation/ModelContext.h"

#include <nlohmann/json.hpp>

#include "spinscape/core/io/JsonInput.h"
#include "spinscape/core/models/AircraftFormulations.h"
#include "spinscape/core/models/AlflexModel.h"
#include "spinscape/core/models/ModelRegistry.h"

namespace spinscape::core {
namespace {
std::string alflexFile(const std::string& name_or_path) {
    std::string file = name_or_path;
    for (const auto& info : listModels())
        if (info.name == name_or_path) file = info.file;
    nlohmann::json j;
    try {
        j = readJsonInput(file, "the model file");  // loaded before, so this only re-reads it
    } catch (const std::exception&) {
        return "";
    }
    if (!j.is_object() || j.value("kind", "") != "alflex") return "";
    return file;
}
}  // namespace

ModelContext modelContext(const DynamicalSystem& system, const std::string& model) {
    ModelContext c;
    if (auto data = aircraftDataOf(system)) {
        const auto& m = data->mass;
        c.inertia = InertiaProperties{m.mass_kg, m.Ix_kgm2, m.Iy_kgm2, m.Iz_kgm2, m.Ixz_kgm2};
        return c;
    }
    try {
        const std::string file = alflexFile(model);
        if (file.empty()) return c;
        const AlflexData d = loadAlflexData(file);
        c.inertia = InertiaProperties{d.mass_kg, d.Ix, d.Iy, d.Iz, d.Ixz};
        c.reference_speed_mps = d.V_mps;
    } catch (const std::exception&) {
        // No context: the energies and ALFLEX's derived kinematics are simply not output.
    }
    return c;
}

}  // namespace spinscape::core
