#include "parkbot/field/problem.hpp"

#include <algorithm>

namespace parkbot {

const char* severityName(Severity s)
{
    switch (s) {
    case Severity::Error:
        return "error";
    case Severity::Warning:
        return "warning";
    case Severity::Info:
        return "info";
    }
    return "error";
}

bool hasErrors(const std::vector<Problem>& problems)
{
    return std::any_of(problems.begin(), problems.end(), [](const Problem& p) { return p.severity == Severity::Error; });
}

std::string describe(const Problem& p) { return p.where.empty() ? p.message : p.where + ": " + p.message; }

} // namespace parkbot
