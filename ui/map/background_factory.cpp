#include "parkbot/ui/map/background_factory.hpp"

#include "parkbot/comms/tiles/tile_url_template.hpp"
#include "parkbot/ui/map/geo_image_layer.hpp"
#include "parkbot/ui/map/grid_background_layer.hpp"
#include "parkbot/records/mbtiles_reader.hpp"
#include "parkbot/ui/map/mbtiles_tile_source.hpp"
#include "parkbot/ui/map/tile_layer.hpp"
#include "parkbot/ui/map/xyz_tile_source.hpp"

#include <QCoreApplication>
#include <QFileInfo>
#include <QUrlQuery>

namespace parkbot::ui::map {

/// The translation context of these texts (Background::tr, which lupdate reads; a helper taking
/// a variable would hide the strings from it).
class Background {
    Q_DECLARE_TR_FUNCTIONS(parkbot::ui::map::Background)
};

BackgroundSpec BackgroundSpec::parse(const QString& text)
{
    BackgroundSpec s;
    const QString t = text.trimmed();
    if (t.isEmpty() || t.compare(QLatin1String("grid"), Qt::CaseInsensitive) == 0)
        return s;
    if (comms::tiles::TileUrlTemplate::looksLikeTemplate(t)) {
        s.kind = Kind::UrlTemplate;
        s.location = t;
        return s;
    }
    if (t.endsWith(QLatin1String(".mbtiles"), Qt::CaseInsensitive)) {
        s.kind = Kind::MbTiles;
        s.location = t;
        return s;
    }
    s.kind = Kind::Image;
    s.location = t;
    // Options after the last '#': crs=...&offset=E,N (a '#' inside a file name stays put
    // unless what follows is options).
    const int hash = t.lastIndexOf(QLatin1Char('#'));
    if (hash > 0) {
        const QString opts = t.mid(hash + 1);
        if (opts.startsWith(QLatin1String("crs=")) || opts.startsWith(QLatin1String("offset="))) {
            s.location = t.left(hash);
            const QUrlQuery query(opts);
            s.crs = query.queryItemValue(QStringLiteral("crs"));
            const QStringList off = query.queryItemValue(QStringLiteral("offset")).split(QLatin1Char(','));
            if (off.size() == 2) {
                s.offsetEast_m = off[0].toDouble();
                s.offsetNorth_m = off[1].toDouble();
            }
        }
    }
    return s;
}

QString BackgroundSpec::toString() const
{
    switch (kind) {
    case Kind::Grid: return QStringLiteral("grid");
    case Kind::MbTiles:
    case Kind::UrlTemplate: return location;
    case Kind::Image: {
        QStringList opts;
        if (!crs.isEmpty())
            opts << QStringLiteral("crs=") + crs;
        if (offsetEast_m != 0 || offsetNorth_m != 0)
            opts << QStringLiteral("offset=%1,%2").arg(offsetEast_m, 0, 'f', 3).arg(offsetNorth_m, 0, 'f', 3);
        return opts.isEmpty() ? location : location + QLatin1Char('#') + opts.join(QLatin1Char('&'));
    }
    }
    return {};
}

std::unique_ptr<MapLayer> makeBackgroundLayer(const QString& specText, QString* error, QString* attribution,
                                              const BackgroundOptions& options)
{
    const BackgroundSpec spec = BackgroundSpec::parse(specText);
    if (attribution)
        attribution->clear();
    QString err;
    std::unique_ptr<MapLayer> layer;
    switch (spec.kind) {
    case BackgroundSpec::Kind::Grid: layer = std::make_unique<GridBackgroundLayer>(); break;
    case BackgroundSpec::Kind::MbTiles:
        if (auto source = MbtilesTileSource::open(spec.location, &err)) {
            const QString name = QString::fromStdString(source->metadata().name);
            if (attribution)
                *attribution = source->attribution();
            auto tiles = std::make_unique<TileLayer>(std::move(source));
            tiles->setName(name.isEmpty() ? Background::tr("Offline tiles") : Background::tr("Offline tiles: %1").arg(name));
            layer = std::move(tiles);
        }
        break;
    case BackgroundSpec::Kind::UrlTemplate:
        if (auto source = XyzTileSource::create(spec.location, options.xyz, &err)) {
            if (attribution)
                *attribution = source->attribution();
            auto tiles = std::make_unique<TileLayer>(std::move(source));
            tiles->setName(Background::tr("Map tiles"));
            layer = std::move(tiles);
        }
        break;
    case BackgroundSpec::Kind::Image:
        if (auto image = GeoImageLayer::open(spec.location, spec.crs, &err)) {
            image->setOffset_m(spec.offsetEast_m, spec.offsetNorth_m);
            image->setName(Background::tr("Image: %1").arg(QFileInfo(spec.location).fileName()));
            layer = std::move(image);
        }
        break;
    }
    if (!layer && error)
        *error = err;
    return layer;
}

QString describeBackground(const BackgroundSpec& spec)
{
    switch (spec.kind) {
    case BackgroundSpec::Kind::Grid: return Background::tr("Grid (no imagery)");
    case BackgroundSpec::Kind::MbTiles: return Background::tr("Offline tiles: %1").arg(QFileInfo(spec.location).fileName());
    case BackgroundSpec::Kind::UrlTemplate: return Background::tr("Tile server: %1").arg(spec.location);
    case BackgroundSpec::Kind::Image:
        return Background::tr("Image: %1").arg(QFileInfo(spec.location).fileName());
    }
    return {};
}

QString backgroundFileFilter()
{
    return Background::tr("Map backgrounds (*.mbtiles *.png *.jpg *.jpeg *.tif *.tiff);;Offline tiles (*.mbtiles);;"
               "Georeferenced images (*.png *.jpg *.jpeg *.tif *.tiff)");
}

} // namespace parkbot::ui::map
