#include "parkbot/localization/sensor_samples.hpp"

namespace parkbot::localization {

std::string fixTypeName(FixType type)
{
    switch (type) {
    case FixType::None: return "none";
    case FixType::Single: return "single";
    case FixType::Dgps: return "dgps";
    case FixType::RtkFloat: return "rtk-float";
    case FixType::RtkFixed: return "rtk-fixed";
    }
    return "none";
}

} // namespace parkbot::localization
