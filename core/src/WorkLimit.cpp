#include "spinscape/core/WorkLimit.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "spinscape/core/Error.h"

namespace spinscape::core {

std::string formatCount(double amount) {
    std::ostringstream o;
    if (std::isfinite(amount) && amount < 1e9 && amount == std::floor(amount))
        o << static_cast<long long>(amount);
    else
        o << std::setprecision(3) << amount;
    return o.str();
}

void checkWork(double amount, const WorkLimit& limit, const std::string& inputs, bool allow_large) {
    if (allow_large || amount <= limit.limit) return;  // NaN fails the comparison: refused
    throw InputError(inputs + ": " + formatCount(amount) + " " + limit.what +
                     " exceed the limit of " + formatCount(limit.limit) +
                     " (--allow-large lifts the limits)");
}

}  // namespace spinscape::core
