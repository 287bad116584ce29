#include "background_checks.hpp"

#include "parkbot/ui/map/tile_math.hpp"

#include <GeographicLib/UTMUPS.hpp>

#include <QFile>
#include <QTest>

#include <cmath>

using namespace parkbot::ui::map;

namespace parkbot::test {


/// View pixels to sample: a grid clear of the scale bar, north arrow and attribution.
QList<QPoint> samplePoints(const MapView& view)
{
    QList<QPoint> pts;
    const QRect vp = view.viewport()->rect();
    for (int y = 80; y < vp.height() - 60; y += 23)
        for (int x = 30; x < vp.width() - 70; x += 29)
            pts.append({x, y});
    return pts;
}

/// Expected colour at a view pixel, or nullopt to skip it (near an edge in the image).

/// Counts samples whose colour differs from the expectation by more than tolerance in a
/// channel; `checked` gets the number compared. The first mismatch is described in *first.
int mismatches(const QImage& shot, const QList<QPoint>& pts, const Expectation& expect, int tolerance, int* checked,
               QString* first)
{
    int bad = 0;
    *checked = 0;
    for (const QPoint& p : pts) {
        const auto want = expect(p);
        if (!want)
            continue;
        ++*checked;
        const QColor got = shot.pixelColor(p);
        if (std::abs(got.red() - want->red()) > tolerance || std::abs(got.green() - want->green()) > tolerance
            || std::abs(got.blue() - want->blue()) > tolerance) {
            if (bad++ == 0)
                *first = QStringLiteral("at view (%1,%2): got %3 want %4")
                             .arg(p.x())
                             .arg(p.y())
                             .arg(got.name(), want->name());
        }
    }
    return bad;
}

/// The colour tile_colours.hpp gives the point's tile at zoom z, or nullopt near a tile's
/// edge or middle (where smoothing blends two colours).
std::optional<QColor> expectedTileColour(GeoPoint g, int z)
{
    double fx = 0, fy = 0;
    tileCoordinates(g, z, fx, fy);
    const double ux = fx - std::floor(fx), uy = fy - std::floor(fy);
    if (ux < 0.03 || ux > 0.97 || uy < 0.03 || uy > 0.97 || std::abs(uy - 0.5) < 0.03)
        return std::nullopt;
    const int x = static_cast<int>(std::floor(fx)), y = static_cast<int>(std::floor(fy));
    return QColor(12 * z + (uy >= 0.5 ? 6 : 0), x & 0xff, y & 0xff);
}

/// Scale at which zoom z is drawn at 1.5x its native size.
double scaleForZoom(int z) { return 1.5 / tileMetresPerPixel(z, kOrigin.lat_deg); }

/// The tiles of zoom z within r of the origin's tile.
TileBlock blockAround(GeoPoint g, int z, int r)
{
    double fx = 0, fy = 0;
    tileCoordinates(g, z, fx, fy);
    const int cx = static_cast<int>(fx), cy = static_cast<int>(fy);
    return {z, cx - r, cx + r, cy - r, cy + r};
}

void showView(MapView& view)
{
    view.resize(480, 360);
    view.setOrigin(kOrigin);
    view.centreOnGeo(kOrigin); // setOrigin keeps the old centre (lat 0, lon 0: off the scene)
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
}

/// A checkerboard image (cells of `cell` px) in two colours per row band, to tell any shift.
QColor checkerColour(int col, int row, int cell)
{
    const bool odd = ((col / cell) + (row / cell)) % 2;
    return odd ? QColor(220, 60, 40) : QColor(30, 70, 200 - 20 * ((row / cell) % 3));
}

QImage checkerImage(int w, int h, int cell)
{
    QImage img(w, h, QImage::Format_RGB32);
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c)
            img.setPixelColor(c, r, checkerColour(c, r, cell));
    return img;
}

bool writeText(const QString& path, const QString& text)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Text) && f.write(text.toUtf8()) >= 0;
}


/// Writes a checker image with a UTM world file: upper-left corner 30 m west and 20 m north
/// of the origin's UTM position (zone 32N, 5 cm pixels). Returns the corner's easting/northing.
QPointF writeUtmImage(const QString& imagePath, const QString& worldPath, const char* format)
{
    int zone = 0;
    bool north = true;
    double e = 0, n = 0;
    GeographicLib::UTMUPS::Forward(kOrigin.lat_deg, kOrigin.lon_deg, zone, north, e, n);
    const QPointF ul(std::round(e) - 30, std::round(n) + 20);
    checkerImage(1200, 800, 50).save(imagePath, format);
    writeText(worldPath, QStringLiteral("0.05\n0\n0\n-0.05\n%1\n%2\n").arg(ul.x() + 0.025, 0, 'f', 3).arg(ul.y() - 0.025, 0, 'f', 3));
    return ul;
}

void checkUtmImage(MapView& view, QPointF ul, double ppm)
{
    view.setPixelsPerMetre(ppm);
    view.centreOnGeo(kOrigin);
    const QImage shot = view.grab().toImage();
    int checked = 0;
    QString first;
    const int bad = mismatches(
        shot, samplePoints(view),
        [&](QPoint p) -> std::optional<QColor> {
            const GeoPoint g = view.geoAt(p);
            int zone = 32;
            bool north = true;
            double e = 0, n = 0, gamma = 0, k = 0;
            GeographicLib::UTMUPS::Forward(g.lat_deg, g.lon_deg, zone, north, e, n, gamma, k, 32);
            const double col = (e - ul.x()) / 0.05, row = (ul.y() - n) / 0.05;
            const int level = static_cast<int>(std::floor(std::log2(std::max(1.0, 1.0 / (ppm * 0.05)))));
            const double uc = std::fmod(col, 50), ur = std::fmod(row, 50), margin = 1.5 * (1 << level) + 1.0 / (ppm * 0.05);
            if (col < 0 || row < 0 || col >= 1200 || row >= 800 || uc < margin || uc > 50 - margin || ur < margin
                || ur > 50 - margin)
                return std::nullopt;
            return checkerColour(static_cast<int>(col), static_cast<int>(row), 50);
        },
        3, &checked, &first);
    QVERIFY2(checked > 40, qPrintable(QString::number(checked)));
    QVERIFY2(bad == 0, qPrintable(QStringLiteral("%1 of %2 wrong, first %3").arg(bad).arg(checked).arg(first)));
}

} // namespace parkbot::test
