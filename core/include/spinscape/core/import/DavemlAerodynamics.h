#pragma once
// DAVE-ML (ANSI/AIAA S-119) aerodynamic models inside a Spinscape aircraft file:
//   "aerodynamics": {"model": "dave-ml", "file": "f16_aero.dml",
//                    "inputs": {"alpha": "ALPHA", "V": "VT", ...},
//                    "constants": {"XCG": 0.35},
//                    "outputs": {"Cx": "CX", ..., "Cn": "CN"}}
// The Spinscape file gives mass, geometry, atmosphere and propulsion; the DAVE-ML file
// the coefficients. Its checkData static shots are run at load: a failing model is
// refused. docs/model-format.md, "DAVE-ML import".

namespace spinscape::core {

/// Registers the "dave-ml" aerodynamics parser (idempotent; loadModel calls it).
void registerDavemlAerodynamics();

}  // namespace spinscape::core
