#pragma once
// The <aerodynamics> of a JSBSim file as body-axis coefficients about the c.g.: axis
// forces (LIFT/DRAG/SIDE in wind axes, X/Y/Z body, AXIAL/NORMAL) and moments (ROLL,
// PITCH, YAW in body, stability or wind axes by the frame attribute), the moment transfer
// from the aerodynamic reference point (M_cg = M_rp + r x F, as JSBSim's FGAerodynamics),
// then divided by qbar S (forces) and qbar S b|cbar (moments). Private to core/src/import.

#include <Eigen/Core>
#include <memory>

#include "JsbsimFunctions.h"
#include "spinscape/core/import/ImportedAerodynamics.h"

namespace spinscape::core {

/// rp_arm_ft: the aerodynamic reference point relative to the c.g., body axes, ft.
std::shared_ptr<const ImportedAerodynamics> buildJsbsimAerodynamics(XmlSource& xml, const XmlElement* aero,
                                                                    const JsbsimMetrics& metrics,
                                                                    const Eigen::Vector3d& rp_arm_ft,
                                                                    ImportReport report);

}  // namespace spinscape::core
