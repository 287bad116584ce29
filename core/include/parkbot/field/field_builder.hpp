#pragma once
// Checking and normalising fields: a RawFieldDocument in, valid Fields and a list of
// problems out. Never silent: every change made to the input is reported.

#include "parkbot/core_export.hpp"
#include "parkbot/field/field.hpp"
#include "parkbot/field/raw_field.hpp"

#include <optional>
#include <vector>

namespace parkbot {

struct FieldBuildOptions {
    /// When set, coordinates are read as local metres (x east, y north) around this
    /// origin, whatever the file's coordinates look like (e.g. f2c-test_ring.json).
    std::optional<GeoPoint> localOrigin;
    /// Fields larger than this get a warning (a 0.3 m grid over 1 km^2 has > 11 M cells).
    double largeFieldWarning_m2 = 1.0e6;
    /// Coordinates read as degrees that span more than this are refused as implausible
    /// for a field (they are probably metres): 0.1 deg is about 11 km.
    double maxSpan_deg = 0.1;
};

struct FieldBuildResult {
    std::vector<Field> fields;
    std::vector<Problem> problems;
    bool ok() const { return !hasErrors(problems) && !fields.empty(); }
};

PARKBOT_CORE_EXPORT FieldBuildResult buildFields(const RawFieldDocument& doc, const FieldBuildOptions& options = {});

} // namespace parkbot
