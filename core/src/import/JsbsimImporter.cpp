// JSBSim FDM import: structure, mass and propulsion here; function trees in
// JsbsimFunctions, forces and moments to body coefficients in JsbsimAxes.
#include "spinscape/core/import/JsbsimImporter.h"

#include <cmath>
#include <cstring>

#include "JsbsimAxes.h"
#include "JsbsimFunctions.h"
#include "XmlSource.h"
#include "spinscape/core/Error.h"
#include "spinscape/core/Variable.h"
#include "spinscape/core/aircraft/Atmospheres.h"
#include "spinscape/core/import/FixedThrustPropulsion.h"

namespace spinscape::core {

namespace fs = std::filesystem;

namespace {

constexpr double kFt = 0.3048;

// Structural frame (x aft, y right, z up) location in ft; unit IN by default.
Eigen::Vector3d location(const XmlSource& xml, const XmlElement* loc) {
    const std::string unit = XmlSource::attribute(loc, "unit");
    const double k = unit.empty() ? 1.0 / 12.0 : xmlUnitToSi(unit) / kFt;
    if (k == 0.0) xml.fail(loc, "unknown unit '" + unit + "' (expected IN, FT, M)");
    return Eigen::Vector3d(xml.childNumber(loc, "x", 0.0, false), xml.childNumber(loc, "y", 0.0, false),
                           xml.childNumber(loc, "z", 0.0, false)) * k;
}

const XmlElement* namedLocation(const XmlElement* parent, const char* name) {
    for (const XmlElement* l = parent->FirstChildElement("location"); l; l = l->NextSiblingElement("location"))
        if (XmlSource::attribute(l, "name") == name) return l;
    return nullptr;
}

// Structural offset (ft) to body axes (x forward, z down), as JSBSim's StructuralToBody.
Eigen::Vector3d toBody(const Eigen::Vector3d& d) { return Eigen::Vector3d(-d.x(), d.y(), -d.z()); }

// A value child in the given default unit (factor to SI when the child has no unit).
double valueIn(const XmlSource& xml, const XmlElement* parent, const char* name, double si_per_default,
               bool required, double fallback = 0.0) {
    const XmlElement* c = parent->FirstChildElement(name);
    if (!c) {
        if (required) xml.fail(parent, std::string("missing required element <") + name + ">");
        return fallback;
    }
    const std::string unit = XmlSource::attribute(c, "unit");
    const double k = unit.empty() ? si_per_default : xmlUnitToSi(unit);
    if (k == 0.0) xml.fail(c, "unknown unit '" + unit + "'");
    return xml.number(c) * k;
}

JsbsimMetrics readMetrics(const XmlSource& xml, const XmlElement* m, Eigen::Vector3d& aero_rp_ft) {
    JsbsimMetrics g;
    const double ft2 = kFt * kFt;
    g.S_ft2 = valueIn(xml, m, "wingarea", ft2, true) / ft2;
    g.b_ft = valueIn(xml, m, "wingspan", kFt, true) / kFt;
    g.cbar_ft = valueIn(xml, m, "chord", kFt, true) / kFt;
    g.Sh_ft2 = valueIn(xml, m, "htailarea", ft2, false) / ft2;
    g.lh_ft = valueIn(xml, m, "htailarm", kFt, false) / kFt;
    g.Sv_ft2 = valueIn(xml, m, "vtailarea", ft2, false) / ft2;
    g.lv_ft = valueIn(xml, m, "vtailarm", kFt, false) / kFt;
    g.iw_deg = valueIn(xml, m, "wing_incidence", 1.0 / kDegPerRad, false) * kDegPerRad;
    if (!(g.S_ft2 > 0 && g.b_ft > 0 && g.cbar_ft > 0)) xml.fail(m, "wingarea, wingspan and chord must be positive");
    const XmlElement* rp = namedLocation(m, "AERORP");
    if (!rp) xml.fail(m, "missing <location name=\"AERORP\"> (the aerodynamic reference point)");
    aero_rp_ft = location(xml, rp);
    for (const XmlElement* c = m->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string n = c->Name();
        static const char* known[] = {"wingarea", "wingspan", "chord", "htailarea", "htailarm", "vtailarea",
                                      "vtailarm", "wing_incidence", "location", "description"};
        bool ok = false;
        for (const char* k : known) ok = ok || n == k;
        if (!ok) xml.fail(c, "unknown metrics element <" + n + ">");
    }
    return g;
}

struct PointMass {
    double m_kg;
    Eigen::Vector3d at_ft;  // structural
};

// mass_balance plus the tanks' contents (fuel as fixed mass): total mass, c.g. and the
// inertias about it (base inertias as given, point masses by the parallel-axis theorem,
// as JSBSim's FGMassBalance does).
void readMass(const XmlSource& xml, const XmlElement* mb, std::vector<PointMass> extra, AircraftData& a,
              Eigen::Vector3d& cg_ft) {
    const double I = xmlUnitToSi("SLUG*FT2");
    const double lbs = xmlUnitToSi("LBS");
    const double ixx = valueIn(xml, mb, "ixx", I, true), iyy = valueIn(xml, mb, "iyy", I, true);
    const double izz = valueIn(xml, mb, "izz", I, true), ixz = valueIn(xml, mb, "ixz", I, false);
    for (const char* k : {"ixy", "iyz"})
        if (valueIn(xml, mb, k, I, false) != 0.0)
            xml.fail(mb->FirstChildElement(k), std::string(k) + " != 0: the formulations assume a mass distribution "
                                                                 "symmetric about the x-z plane (only Ixz)");
    const double empty = valueIn(xml, mb, "emptywt", lbs, true);
    const XmlElement* cgl = namedLocation(mb, "CG");
    if (!cgl) xml.fail(mb, "missing <location name=\"CG\">");
    std::vector<PointMass> parts{{empty, location(xml, cgl)}};
    for (const XmlElement* p = mb->FirstChildElement("pointmass"); p; p = p->NextSiblingElement("pointmass")) {
        const XmlElement* l = p->FirstChildElement("location");
        if (!l) xml.fail(p, "pointmass without <location>");
        parts.push_back({valueIn(xml, p, "weight", lbs, true), location(xml, l)});
    }
    for (const XmlElement* c = mb->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string n = c->Name();
        if (n != "ixx" && n != "iyy" && n != "izz" && n != "ixy" && n != "ixz" && n != "iyz" && n != "emptywt" &&
            n != "location" && n != "pointmass" && n != "description")
            xml.fail(c, "unknown mass_balance element <" + n + ">");
    }
    parts.insert(parts.end(), extra.begin(), extra.end());
    double m = 0.0;
    Eigen::Vector3d cg = Eigen::Vector3d::Zero();
    for (const auto& p : parts) m += p.m_kg, cg += p.m_kg * p.at_ft;
    if (!(m > 0.0)) xml.fail(mb, "the total mass must be positive");
    cg /= m;
    cg_ft = cg;
    // JSBSim's inertia matrix holds +ixz where the tensor has -Ixz, so Ixz = -ixz.
    double Ix = ixx, Iy = iyy, Iz = izz, Ixz = -ixz;
    for (size_t k = 1; k < parts.size(); ++k) {
        const Eigen::Vector3d d = toBody(parts[k].at_ft - cg) * kFt;
        const double pm = parts[k].m_kg;
        if (d.y() != 0.0 && (d.x() != 0.0 || d.z() != 0.0))
            xml.fail(mb, "a point mass off the x-z plane gives Ixy or Iyz != 0 (not supported)");
        Ix += pm * (d.y() * d.y() + d.z() * d.z());
        Iy += pm * (d.x() * d.x() + d.z() * d.z());
        Iz += pm * (d.x() * d.x() + d.y() * d.y());
        Ixz += pm * d.x() * d.z();
    }
    a.mass.mass_kg = m;
    a.mass.Ix_kgm2 = Ix, a.mass.Iy_kgm2 = Iy, a.mass.Iz_kgm2 = Iz, a.mass.Ixz_kgm2 = Ixz;
    if (!(Ix > 0 && Iy > 0 && Iz > 0 && Ix * Iz - Ixz * Ixz > 0))
        xml.fail(mb, "the inertias must be positive with Ix Iz - Ixz^2 > 0");
}

struct Engines {
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> thrusters;  // location (ft, structural), axis (body)
    std::vector<PointMass> tanks;
};

Engines readPropulsion(const XmlSource& xml, const XmlElement* p, ImportReport& report) {
    Engines out;
    const double lbs = xmlUnitToSi("LBS");
    for (const XmlElement* c = p->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string n = c->Name();
        if (n == "tank") {
            const XmlElement* l = c->FirstChildElement("location");
            if (!l) xml.fail(c, "tank without <location>");
            out.tanks.push_back({valueIn(xml, c, "contents", lbs, false), location(xml, l)});
            continue;
        }
        if (n != "engine") {
            if (n != "description" && n != "dump-rate" && n != "refuel" && n != "dump")
                xml.fail(c, "unknown propulsion element <" + n + ">");
            continue;
        }
        const XmlElement* th = c->FirstChildElement("thruster");
        const XmlElement* loc = th && th->FirstChildElement("location") ? th->FirstChildElement("location")
                                                                         : c->FirstChildElement("location");
        if (!loc) xml.fail(c, "engine without a thruster or engine <location>");
        double pitch = 0.0, yaw = 0.0;
        if (const XmlElement* o = th ? th->FirstChildElement("orient") : nullptr) {
            const std::string unit = XmlSource::attribute(o, "unit");
            const double k = unit.empty() ? 1.0 / kDegPerRad : xmlUnitToSi(unit);
            if (k == 0.0) xml.fail(o, "unknown unit '" + unit + "'");
            pitch = xml.childNumber(o, "pitch", 0.0, false) * k;
            yaw = xml.childNumber(o, "yaw", 0.0, false) * k;
        }
        const Eigen::Vector3d axis(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), -std::sin(pitch));
        out.thrusters.emplace_back(location(xml, loc), axis);
        report.ignored.push_back(xml.where(c) + ": engine file '" + XmlSource::attribute(c, "file") +
                                 "' not read: its thrust is the parameter 'thrust' (shared equally by the engines)");
    }
    return out;
}

// Top-level elements: what each is and whether it can change the equations of motion.
enum class Role { Metrics, Mass, Aero, Propulsion, Ignored, Refused };

Role roleOf(const std::string& n, std::string& why) {
    if (n == "metrics") return Role::Metrics;
    if (n == "mass_balance") return Role::Mass;
    if (n == "aerodynamics") return Role::Aero;
    if (n == "propulsion") return Role::Propulsion;
    if (n == "fileheader") return why = "file header", Role::Ignored;
    if (n == "flight_control" || n == "autopilot" || n == "system")
        return why = "FCS not simulated: the control-surface positions are the model's parameters delta_e, delta_a, "
                     "delta_r", Role::Ignored;
    if (n == "ground_reactions") return why = "no ground contact in trims, continuation and these simulations", Role::Ignored;
    if (n == "input" || n == "output") return why = "JSBSim I/O settings", Role::Ignored;
    if (n == "external_reactions" || n == "buoyant_forces")
        return why = "forces outside the aerodynamics and engines are not supported", Role::Refused;
    return why = "unknown element", Role::Refused;
}

}  // namespace

std::string xmlRootName(const fs::path& file) {
    XmlSource xml;
    return xml.load(file)->Name();
}

AircraftData importJsbsim(const fs::path& file) {
    XmlSource xml;
    const XmlElement* root = xml.load(file);
    if (std::strcmp(root->Name(), "fdm_config") != 0)
        xml.fail(root, std::string("not a JSBSim aircraft file: the root element is <") + root->Name() +
                           "> (expected <fdm_config>)");
    ImportReport report;
    report.format = "JSBSim";
    report.file = file.filename().string();
    const XmlElement *metrics = nullptr, *mass = nullptr, *aero = nullptr, *prop = nullptr;
    for (const XmlElement* c = root->FirstChildElement(); c; c = c->NextSiblingElement()) {
        std::string why;
        const Role role = roleOf(c->Name(), why);
        if (role == Role::Refused) {
            const bool empty = !c->FirstChildElement() && XmlSource::text(c).empty() && !c->Attribute("file");
            if (!empty || why == "unknown element") xml.fail(c, why + " <" + c->Name() + ">");
            continue;
        }
        if (role == Role::Ignored) {
            report.ignored.push_back(xml.where(c) + ": " + why);
            continue;
        }
        const XmlElement* e = xml.resolveInclude(c);
        if (std::strcmp(e->Name(), c->Name()) != 0)
            xml.fail(e, std::string("the included file's root is <") + e->Name() + ">, expected <" + c->Name() + ">");
        const XmlElement** slot = role == Role::Metrics ? &metrics : role == Role::Mass ? &mass : role == Role::Aero ? &aero : &prop;
        if (*slot) xml.fail(c, std::string("a second <") + c->Name() + ">");
        *slot = e;
    }
    if (!metrics) xml.fail(root, "missing <metrics>");
    Eigen::Vector3d rp_ft, cg_ft;
    const JsbsimMetrics m = readMetrics(xml, metrics, rp_ft);
    if (!mass) xml.fail(root, "missing <mass_balance>");
    if (!aero) xml.fail(root, "missing <aerodynamics>");

    AircraftData a;
    a.name = XmlSource::attribute(root, "name").empty() ? file.stem().string() : XmlSource::attribute(root, "name");
    a.source = "JSBSim file " + file.filename().string();
    a.imperial_display = true;
    a.model_file = file.string();
    a.geometry = ReferenceGeometry{m.S_ft2 * kFt * kFt, m.b_ft * kFt, m.cbar_ft * kFt};
    const Engines engines = prop ? readPropulsion(xml, prop, report) : Engines{};
    readMass(xml, mass, engines.tanks, a, cg_ft);
    a.atmosphere = std::make_shared<IsaTroposphereAtmosphere>();
    report.notes.push_back("atmosphere: ISA troposphere (JSBSim's standard atmosphere below 11 km)");
    report.notes.push_back("FCS not simulated: delta_e, delta_a, delta_r are the surface positions");
    if (!engines.thrusters.empty()) {
        std::vector<FixedThruster> th;
        for (const auto& [at, axis] : engines.thrusters) th.push_back({toBody(at - cg_ft) * kFt, axis});
        a.propulsion = std::make_shared<FixedThrustPropulsion>(std::move(th));
    }
    a.aerodynamics = buildJsbsimAerodynamics(xml, aero, m, toBody(rp_ft - cg_ft), std::move(report));
    const auto* imported = dynamic_cast<const ImportedAerodynamics*>(a.aerodynamics.get());
    for (const std::string& w : imported->report().ignored) a.warnings.push_back(w);
    a.mirror_symmetric = imported->report().mirror_symmetric;
    if (a.propulsion) {
        Controls u;
        u.thrust_N = 1000.0;
        const BodyForcesMoments f = a.propulsion->forcesAndMoments(AeroState{}, u);
        if (std::abs(f.Y) + std::abs(f.L) + std::abs(f.N) > 1e-9 * 1000.0) a.mirror_symmetric = false;
    }
    return a;
}

}  // namespace spinscape::core
