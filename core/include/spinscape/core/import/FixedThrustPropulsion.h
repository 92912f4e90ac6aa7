#pragma once
// Propulsion of an imported model: the thrust parameter, shared equally by the engines,
// along each thruster's fixed axis at its location (JSBSim <thruster> <location> and
// <orient>). Forces and the moments r x F about the c.g. in body axes.

#include <Eigen/Core>
#include <vector>

#include "spinscape/core/aircraft/AircraftData.h"

namespace spinscape::core {

struct FixedThruster {
    Eigen::Vector3d arm_m = Eigen::Vector3d::Zero();   ///< from the c.g., body axes (x fwd, z down)
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();   ///< unit thrust direction, body axes
};

class FixedThrustPropulsion : public PropulsionModel {
public:
    explicit FixedThrustPropulsion(std::vector<FixedThruster> thrusters);
    BodyForcesMoments forcesAndMoments(const AeroState& s, const Controls& u) const override;
    const std::vector<FixedThruster>& thrusters() const { return thrusters_; }

private:
    std::vector<FixedThruster> thrusters_;
};

}  // namespace spinscape::core
