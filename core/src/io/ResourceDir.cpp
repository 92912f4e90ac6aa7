#include "spinscape/core/io/ResourceDir.h"

#include <cstdlib>

namespace spinscape::core {

std::filesystem::path resourceDir() {
    const char* env = std::getenv("SPINSCAPE_RESOURCE_DIR");
    if (env && *env) return env;
    return SPINSCAPE_SOURCE_RESOURCE_DIR;
}

}  // namespace spinscape::core
