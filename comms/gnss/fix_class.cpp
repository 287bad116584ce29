#include "parkbot/comms/gnss/fix_class.hpp"

namespace parkbot::gnss {

std::string_view fixClassName(FixClass c)
{
    switch (c) {
    case FixClass::None: return "none";
    case FixClass::Single: return "single";
    case FixClass::Dgps: return "dgps";
    case FixClass::RtkFloat: return "rtk-float";
    case FixClass::RtkFixed: return "rtk-fixed";
    }
    return "none";
}

std::optional<FixClass> fixClassFromName(std::string_view name)
{
    for (FixClass c : {FixClass::None, FixClass::Single, FixClass::Dgps, FixClass::RtkFloat, FixClass::RtkFixed})
        if (fixClassName(c) == name)
            return c;
    return std::nullopt;
}

} // namespace parkbot::gnss
