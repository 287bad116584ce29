#pragma once
// What became of one detection (the moving average passed the pickup threshold), shared by
// the map's detection markers and the camera panel's list. Each outcome has a text and a
// distinct marker shape as well as a colour, so nothing is told by colour alone.

#include <QColor>
#include <QIcon>
#include <QMetaType>
#include <QRectF>
#include <QString>

#include <cstdint>

class QPainter;

namespace parkbot::ui::livemap {

enum class DetectionOutcome {
    Pending, ///< detected, rake cycle not finished yet          (triangle)
    Picked,  ///< rake cycle reported the item collected          (circle, check mark)
    Missed,  ///< rake cycle ran, item not collected / aborted    (square, cross)
    False,   ///< not litter (a distractor, shadow), from review  (diamond)
};

/// Short translated label: "pending", "picked", "missed", "false".
QString outcomeText(DetectionOutcome outcome);
/// Fill colour of the outcome's marker (always drawn with a black outline and its glyph).
QColor outcomeColour(DetectionOutcome outcome);
/// The single glyph drawn inside the marker and put before the text in lists.
QString outcomeGlyph(DetectionOutcome outcome);
/// Draws the outcome's marker (shape, fill, black outline, glyph) filling box (pixels).
void paintOutcomeMarker(QPainter& painter, DetectionOutcome outcome, const QRectF& box);
/// The marker as an icon of px x px, for lists.
QIcon outcomeIcon(DetectionOutcome outcome, int px = 20);
/// PARKBOT_PICKUP_RESULT.result (0 picked, 1 missed, 2 aborted, 3 too large) -> outcome.
/// Aborted and too large count as missed (the item is still on the lawn).
DetectionOutcome outcomeFromPickupResult(std::uint8_t result);

} // namespace parkbot::ui::livemap

Q_DECLARE_METATYPE(parkbot::ui::livemap::DetectionOutcome)
