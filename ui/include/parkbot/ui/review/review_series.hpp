#pragma once
// Turning a trial's rows into what the review plots draw (QtCore only, no widgets): samples
// in seconds since the trial's start, thinned for display so a 2-hour trial (360 000 poses)
// becomes a few thousand points per chart without losing a spike (min and max per bucket),
// a GNSS fix type as labelled levels, and "the latest sample at or before t" for readouts.

#include <QList>
#include <QPointF>
#include <QString>

#include <optional>
#include <vector>

namespace parkbot::ui::review {

/// Display buckets across the visible time range: about one per pixel of a wide chart.
inline constexpr int kDisplayBuckets = 2000;

/// Thins points (sorted by x) inside [x0, x1] to at most 2 per bucket: each bucket's minimum
/// and maximum, in time order, so peaks and dips survive. Fewer than 2 x buckets points
/// come back as they are (those inside the range).
QList<QPointF> decimateMinMax(const std::vector<QPointF>& points, double x0, double x1, int buckets = kDisplayBuckets);

/// A step line (value held until the next sample) for a level-valued signal such as the fix
/// type: the points where the value changes, each as two points (old, new level) at the
/// same x, plus the ends. Falls back to decimateMinMax when there are more changes than
/// maxPoints / 2 (a flapping fix becomes a band).
QList<QPointF> stepLine(const std::vector<QPointF>& points, double x0, double x1, int maxPoints = 2 * kDisplayBuckets);

/// Fix quality levels drawn on the fix chart: 0 none, 1 single, 2 DGPS, 3 RTK float, 4 RTK fixed.
enum class FixLevel { None = 0, Single = 1, Dgps = 2, Float = 3, Fixed = 4 };
/// GPS_RAW_INT fix_type (0 no GPS, 1 no fix, 2 2D, 3 3D, 4 DGPS, 5 RTK float, 6 RTK fixed,
/// 7 static, 8 PPP) as a level.
FixLevel fixLevelOf(int gpsFixType);
/// "none", "single", "DGPS", "RTK float", "RTK fixed" (translated).
QString fixLevelName(FixLevel level);

/// The sample at or before x (binary search in points sorted by x); nullopt before the first.
std::optional<QPointF> sampleAtOrBefore(const std::vector<QPointF>& points, double x);

} // namespace parkbot::ui::review
