#pragma once
// A problem found while reading or checking a field: what, where, and how bad.

#include "parkbot/core_export.hpp"

#include <string>
#include <vector>

namespace parkbot {

enum class Severity {
    Error,   ///< the field cannot be used as given
    Warning, ///< the field was changed to make it usable (e.g. obstacle clipped)
    Info,    ///< harmless normalisation worth knowing (e.g. orientation reversed)
};

struct Problem {
    Severity severity = Severity::Error;
    std::string code;    ///< stable identifier, e.g. "ring-not-closed"
    std::string where;   ///< e.g. "feature 2 ('oak') ring 0"
    std::string message; ///< full sentence for people
};

PARKBOT_CORE_EXPORT const char* severityName(Severity s);
PARKBOT_CORE_EXPORT bool hasErrors(const std::vector<Problem>& problems);
/// "where: message" (or only the message when where is empty).
PARKBOT_CORE_EXPORT std::string describe(const Problem& p);

} // namespace parkbot
