#include "parkbot/ui/map/xyz_tile_source.hpp"

#include "parkbot/core/error.hpp"

#include <algorithm>

namespace parkbot::ui::map {

std::unique_ptr<XyzTileSource> XyzTileSource::create(const QString& urlTemplate,
                                                     const comms::tiles::XyzFetcherOptions& options, QString* error)
{
    try {
        auto source = std::unique_ptr<XyzTileSource>(
            new XyzTileSource(std::make_unique<comms::tiles::XyzTileFetcher>(urlTemplate, options)));
        source->attribution_ = defaultAttributionFor(urlTemplate);
        return source;
    } catch (const Error& e) {
        if (error)
            *error = QString::fromUtf8(e.what());
        return nullptr;
    }
}

XyzTileSource::XyzTileSource(std::unique_ptr<comms::tiles::XyzTileFetcher> fetcher)
    : fetcher_(std::move(fetcher))
{
    using comms::tiles::XyzTileFetcher;
    connect(fetcher_.get(), &XyzTileFetcher::tileFetched, this,
            [this](int z, int x, int y, const QByteArray& bytes, bool) {
                QImage image;
                // Decoding a 256-px tile takes well under a millisecond: done here, on arrival.
                if (image.loadFromData(bytes))
                    serve(TileId{z, x, y}, image);
                else
                    refuse(TileId{z, x, y}, tr("tile %1/%2/%3 from %4 is not a readable image")
                                                .arg(z)
                                                .arg(x)
                                                .arg(y)
                                                .arg(fetcher_->urlTemplate()));
            });
    connect(fetcher_.get(), &XyzTileFetcher::tileFailed, this,
            [this](int z, int x, int y, const QString& reason) { refuse(TileId{z, x, y}, reason); });
}

void XyzTileSource::setZoomRange(int minZoom, int maxZoom)
{
    minZoom_ = std::clamp(minZoom, 0, 24);
    maxZoom_ = std::clamp(maxZoom, minZoom_, 24);
}

void XyzTileSource::startLoading(TileId tile) { fetcher_->request(tile.z, tile.x, tile.y); }
void XyzTileSource::stopLoading(TileId tile) { fetcher_->cancel(tile.z, tile.x, tile.y); }

QString XyzTileSource::defaultAttributionFor(const QString& urlTemplate)
{
    if (urlTemplate.contains(QLatin1String("openstreetmap.org"), Qt::CaseInsensitive))
        return tr("© OpenStreetMap contributors");
    return {};
}

} // namespace parkbot::ui::map
