#include "gnss_fix_conversion.hpp"

#include <cmath>

namespace parkbot::onboard {

localization::FixType toFixType(gnss::FixClass c)
{
    switch (c) {
    case gnss::FixClass::None: return localization::FixType::None;
    case gnss::FixClass::Single: return localization::FixType::Single;
    case gnss::FixClass::Dgps: return localization::FixType::Dgps;
    case gnss::FixClass::RtkFloat: return localization::FixType::RtkFloat;
    case gnss::FixClass::RtkFixed: return localization::FixType::RtkFixed;
    }
    return localization::FixType::None;
}

double typicalError_m(localization::FixType type)
{
    switch (type) {
    case localization::FixType::RtkFixed: return 0.02;
    case localization::FixType::RtkFloat: return 0.3;
    case localization::FixType::Dgps: return 0.7;
    case localization::FixType::Single: return 2.5;
    case localization::FixType::None: break;
    }
    return 1e3;
}

std::optional<localization::GnssFix> toLocalizationFix(const gnss::GnssFix& fix, const LocalFrame& frame,
                                                       double robotTime_s)
{
    if (!fix.lat_deg || !fix.lon_deg || fix.fix == gnss::FixClass::None)
        return std::nullopt;
    if (!std::isfinite(*fix.lat_deg) || !std::isfinite(*fix.lon_deg))
        return std::nullopt;
    localization::GnssFix out;
    out.t_s = robotTime_s;
    out.type = toFixType(fix.fix);
    out.antenna_m = frame.toLocal2(GeoPoint{*fix.lat_deg, *fix.lon_deg, 0.0});
    if (fix.hacc_m && std::isfinite(*fix.hacc_m) && *fix.hacc_m > 0)
        out.hAcc_m = *fix.hacc_m;
    else
        out.hAcc_m = typicalError_m(out.type) * (fix.hdop && *fix.hdop > 0 ? *fix.hdop : 1.5);
    if (fix.speed_mps && fix.course_deg && std::isfinite(*fix.speed_mps) && std::isfinite(*fix.course_deg)) {
        const double course_rad = *fix.course_deg * 3.14159265358979323846 / 180.0;
        out.velocity_mps = Point2{*fix.speed_mps * std::sin(course_rad), *fix.speed_mps * std::cos(course_rad)};
    }
    return out;
}

} // namespace parkbot::onboard
