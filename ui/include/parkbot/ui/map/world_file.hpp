#pragma once
// Georeferencing an image the operator owns (a drone orthophoto) with an ESRI world file
// (.pgw/.jgw/.tfw/.wld): six numbers, one per line, A D B E C F, mapping the centre of pixel
// (column, row) to map coordinates X = A*column + B*row + C, Y = D*column + E*row + F.
// The map coordinates are WGS84 degrees (X = longitude, Y = latitude) or UTM metres of one
// zone (X = easting, Y = northing), which the world file cannot say: the operator states it
// (EPSG:4326, EPSG:326zz / 327zz, "UTM 32N"), or it is guessed from the numbers' range.

#include "parkbot/geo/point.hpp"

#include <QString>

#include <optional>

namespace parkbot::ui::map {

struct WorldFile {
    double a = 1, d = 0, b = 0, e = -1, c = 0, f = 0;
};

/// Parses world-file text. Throws parkbot::Error naming fileName and the line (1-based)
/// when a line is missing, not a number, or the mapping is degenerate (A*E - B*D == 0).
WorldFile parseWorldFile(const QString& text, const QString& fileName);
/// Reads and parses a world file (throws parkbot::Error).
WorldFile readWorldFile(const QString& path);

/// Coordinate system of a world file's numbers.
struct ImageCrs {
    enum class Kind { Wgs84, Utm };
    Kind kind = Kind::Wgs84;
    int zone = 0;      ///< UTM zone 1..60
    bool north = true; ///< UTM hemisphere

    /// "EPSG:4326", "4326", "wgs84", "EPSG:32632", "32632", "UTM 32N", "32N", "utm32s"
    /// (case and spaces free). nullopt with *error when not understood.
    static std::optional<ImageCrs> parse(const QString& text, QString* error);
    /// "EPSG:4326" or "EPSG:326zz" / "EPSG:327zz".
    QString epsg() const;
    /// Human-readable: "WGS84 degrees", "UTM zone 32N".
    QString displayName() const;
    friend bool operator==(const ImageCrs&, const ImageCrs&) = default;
};

/// The CRS the numbers fit: WGS84 when C and F are within longitude/latitude ranges and the
/// pixel size is below 0.01 degrees; nullopt otherwise (metres: the zone must be stated).
std::optional<ImageCrs> guessCrs(const WorldFile& world);

/// The world file beside an image: same base name with .pgw/.jgw/.tfw/.gfw (by the
/// image's suffix), .<suffix>w or .wld, any case. Empty when there is none.
QString findWorldFile(const QString& imagePath);

/// Image georeference: WGS84 of a point given in pixel-edge coordinates (0,0 = the image's
/// upper-left corner, (width, height) its lower-right corner).
class ImageGeoreference {
public:
    ImageGeoreference(WorldFile world, ImageCrs crs);
    GeoPoint toGeo(double column, double row) const;
    const WorldFile& worldFile() const { return world_; }
    const ImageCrs& crs() const { return crs_; }

private:
    WorldFile world_;
    ImageCrs crs_;
};

} // namespace parkbot::ui::map
