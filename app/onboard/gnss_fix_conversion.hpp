#pragma once
// A receiver's epoch (comms/gnss: WGS84, fix class, accuracy, speed and course over ground) as
// the localisation's GnssFix (local ENU metres of the field, robot time).

#include "parkbot/comms/gnss/epoch_assembler.hpp"
#include "parkbot/geo/local_frame.hpp"
#include "parkbot/localization/sensor_samples.hpp"

#include <optional>

namespace parkbot::onboard {

/// Nothing when the epoch has no position or no fix. Without a reported accuracy (NMEA without
/// GST, for example) hAcc_m is HDOP times a typical error of the fix class (kTypicalError_m).
/// velocity_mps comes from speed and course over ground (course clockwise from north).
std::optional<localization::GnssFix> toLocalizationFix(const gnss::GnssFix& fix, const LocalFrame& frame,
                                                       double robotTime_s);

localization::FixType toFixType(gnss::FixClass c);

/// One-sigma horizontal error of a fix class at HDOP 1, metres, for receivers that do not say.
double typicalError_m(localization::FixType type);

} // namespace parkbot::onboard
