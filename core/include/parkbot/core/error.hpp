#pragma once
// The one exception type the autonomy core throws. Its message says what is wrong
// and where (file, feature, ring, vertex, parameter), so callers can show it as is.

#include "parkbot/core_export.hpp"

#include <stdexcept>
#include <string>

namespace parkbot {

class PARKBOT_CORE_EXPORT Error : public std::runtime_error {
public:
    explicit Error(const std::string& message);
};

} // namespace parkbot
