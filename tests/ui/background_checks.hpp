#pragma once
// Pixel checks for the background tests: sample a MapView's grab at known geographic
// positions and compare with what the tile / image there must show.

#include "parkbot/geo/point.hpp"
#include "parkbot/ui/map/map_view.hpp"

#include <QColor>
#include <QImage>
#include <QList>
#include <QPoint>
#include <QString>

#include <functional>
#include <optional>

namespace parkbot::test {

inline const GeoPoint kOrigin{48.137, 11.575, 520.0}; // a park in Munich (UTM zone 32N)

/// View pixels to sample: a grid clear of the scale bar, north arrow and attribution.
QList<QPoint> samplePoints(const ui::map::MapView& view);

/// Expected colour at a view pixel, or nullopt to skip it (near an edge in the image).
using Expectation = std::function<std::optional<QColor>(QPoint viewPos)>;

/// Counts samples whose colour differs from the expectation by more than tolerance in a
/// channel; `checked` gets the number compared; the first mismatch is described in *first.
int mismatches(const QImage& shot, const QList<QPoint>& pts, const Expectation& expect, int tolerance, int* checked,
               QString* first);

/// The colour tile_colours.hpp gives the point's tile at zoom z, or nullopt near a tile's
/// edge or middle (where smoothing blends two colours).
std::optional<QColor> expectedTileColour(GeoPoint g, int z);
/// Scale at which zoom z is drawn at 1.5x its native size.
double scaleForZoom(int z);

struct TileBlock {
    int z, x0, x1, y0, y1;
};
/// The tiles of zoom z within r of g's tile.
TileBlock blockAround(GeoPoint g, int z, int r);

/// 480 x 360, origin kOrigin, shown and exposed.
void showView(ui::map::MapView& view);

/// A checkerboard (cells of `cell` px) whose blue varies per row band, to tell any shift.
QColor checkerColour(int col, int row, int cell);
QImage checkerImage(int w, int h, int cell);
bool writeText(const QString& path, const QString& text);

/// Writes a 1200 x 800 checker image with a UTM world file: upper-left corner 30 m west and
/// 20 m north of the origin's UTM position (zone 32N, 5 cm pixels). Returns that corner.
QPointF writeUtmImage(const QString& imagePath, const QString& worldPath, const char* format);
/// Checks the view (at ppm) against that image through an independent UTM conversion.
void checkUtmImage(ui::map::MapView& view, QPointF upperLeft, double ppm);

} // namespace parkbot::test
