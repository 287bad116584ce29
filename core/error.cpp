#include "parkbot/core/error.hpp"
#include "parkbot/core/version.hpp"

namespace parkbot {

Error::Error(const std::string& message)
    : std::runtime_error(message)
{
}

const char* coreVersion() { return PARKBOT_VERSION_STRING; }

} // namespace parkbot
