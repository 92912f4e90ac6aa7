#include "spinscape/core/import/FixedThrustPropulsion.h"

#include <Eigen/Geometry>

#include "spinscape/core/Error.h"

namespace spinscape::core {

FixedThrustPropulsion::FixedThrustPropulsion(std::vector<FixedThruster> thrusters) : thrusters_(std::move(thrusters)) {
    if (thrusters_.empty()) throw InputError("FixedThrustPropulsion: no thrusters");
}

BodyForcesMoments FixedThrustPropulsion::forcesAndMoments(const AeroState&, const Controls& u) const {
    const double share = u.thrust_N / static_cast<double>(thrusters_.size());
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
    for (const FixedThruster& t : thrusters_) {
        const Eigen::Vector3d f = share * t.axis;
        F += f;
        M += t.arm_m.cross(f);
    }
    return BodyForcesMoments{F.x(), F.y(), F.z(), M.x(), M.y(), M.z()};
}

}  // namespace spinscape::core
