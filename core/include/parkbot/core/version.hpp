#pragma once

#include "parkbot/core_export.hpp"

namespace parkbot {

/// Version of libparkbot_core, "MAJOR.MINOR.PATCH" (the project version it was built from).
PARKBOT_CORE_EXPORT const char* coreVersion();

} // namespace parkbot
