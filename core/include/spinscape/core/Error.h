#pragma once
// Errors for invalid input. Expected numerical outcomes (no convergence, step
// underflow) are results with a status, never exceptions.

#include <stdexcept>
#include <string>

namespace spinscape::core {

/// Invalid input from a user: a file, a command-line value, an out-of-range parameter.
/// The message names where the problem is ("model.json: /aero/tables/Cl: ...").
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace spinscape::core
