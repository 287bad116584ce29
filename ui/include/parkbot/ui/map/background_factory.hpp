#pragma once
// The map background from one text, as `parkbot-station --background` and the settings
// hold it (DESIGN.md §8):
//   ""  or "grid"                       the clean grid (GridBackgroundLayer)
//   /maps/park.mbtiles                  offline tiles (MBTiles 1.3)
//   https://tile.example.org/{z}/{x}/{y}.png   an XYZ server ({s}, {-y} allowed), disk-cached
//   /maps/ortho.tif[#crs=EPSG:32632&offset=0.4,-1.2]
//                                       a georeferenced image with its world file beside it;
//                                       crs: as ImageCrs::parse (default: WGS84 if the numbers
//                                       are degrees), offset: east,north metres
// Errors come back as text (what and which file), never as exceptions.

#include "parkbot/comms/tiles/xyz_tile_fetcher.hpp"

#include <QString>

#include <memory>

namespace parkbot::ui::map {

class MapLayer;

struct BackgroundSpec {
    enum class Kind { Grid, MbTiles, Image, UrlTemplate };
    Kind kind = Kind::Grid;
    QString location;        ///< file path or URL template
    QString crs;             ///< images only; empty: guessed
    double offsetEast_m = 0;  ///< images only
    double offsetNorth_m = 0; ///< images only

    /// Classifies text (never fails; a wrong file shows up in makeBackgroundLayer).
    static BackgroundSpec parse(const QString& text);
    /// The text that parse() reads back (for QSettings and the command line).
    QString toString() const;
    friend bool operator==(const BackgroundSpec&, const BackgroundSpec&) = default;
};

struct BackgroundOptions {
    comms::tiles::XyzFetcherOptions xyz; ///< cache folder, User-Agent, concurrency, retries
};

/// Builds the layer for spec (id "background", or "grid" for the grid). nullptr with *error
/// when the file/template cannot be used; *attribution gets the text for
/// MapView::setAttribution (empty when the source names none).
std::unique_ptr<MapLayer> makeBackgroundLayer(const QString& spec, QString* error, QString* attribution = nullptr,
                                              const BackgroundOptions& options = {});

/// One line for menus and tooltips: "Offline tiles: park.mbtiles" (tr()'d).
QString describeBackground(const BackgroundSpec& spec);
/// File-dialog filter for the backgrounds that are files (tr()'d).
QString backgroundFileFilter();

} // namespace parkbot::ui::map
