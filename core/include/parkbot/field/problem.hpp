#pragma once
// A problem found while reading or checking a field: what, where, and how bad.

#include "parkbot/core_export.hpp"
#include "parkbot/geo/point.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace parkbot {

enum class Severity {
    Error,   ///< the field cannot be used as given
    Warning, ///< the field was changed to make it usable (e.g. obstacle clipped)
    Info,    ///< harmless normalisation worth knowing (e.g. orientation reversed)
};

/// Where inside the ring named by Problem::where a problem lies, when the checker can say
/// (an editor shows it on the map). Vertex and edge indices count the ring's vertices as
/// given (RawRing::coords); edge k runs from vertex k to the next one. Every part is optional.
struct ProblemLocation {
    std::optional<std::size_t> vertex;    ///< the vertex named (for an edge problem: the edge's first vertex)
    std::optional<std::size_t> edge;      ///< the edge named
    std::optional<std::size_t> otherEdge; ///< a second edge (the one a self-intersection crosses)
    std::optional<Point2> at_m;           ///< the spot, local ENU metres of the field's frame
    bool empty() const { return !vertex && !edge && !otherEdge && !at_m; }
};

struct Problem {
    Severity severity = Severity::Error;
    std::string code;    ///< stable identifier, e.g. "ring-not-closed"
    std::string where;   ///< e.g. "feature 2 ('oak') ring 0"
    std::string message; ///< full sentence for people
    ProblemLocation location{}; ///< finer location inside `where`, when known
};

PARKBOT_CORE_EXPORT const char* severityName(Severity s);
PARKBOT_CORE_EXPORT bool hasErrors(const std::vector<Problem>& problems);
/// "where: message" (or only the message when where is empty).
PARKBOT_CORE_EXPORT std::string describe(const Problem& p);

} // namespace parkbot
