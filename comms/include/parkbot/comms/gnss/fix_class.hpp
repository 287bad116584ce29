#pragma once
// The fix classes Parkbot distinguishes (DESIGN.md §8: none|single|dgps|rtk-float|rtk-fixed).

#include <optional>
#include <string_view>

namespace parkbot::gnss {

enum class FixClass { None, Single, Dgps, RtkFloat, RtkFixed };

/// "none", "single", "dgps", "rtk-float", "rtk-fixed".
std::string_view fixClassName(FixClass c);
std::optional<FixClass> fixClassFromName(std::string_view name);

} // namespace parkbot::gnss
