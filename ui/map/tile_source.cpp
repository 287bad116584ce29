#include "parkbot/ui/map/tile_source.hpp"

namespace parkbot::ui::map {

void TileSource::request(TileId tile)
{
    wanted_.insert(tile);
    startLoading(tile);
}

void TileSource::cancel(TileId tile)
{
    wanted_.remove(tile);
    stopLoading(tile);
}

void TileSource::serve(TileId tile, const QImage& image)
{
    if (wanted_.remove(tile))
        emit tileReady(tile, image);
}

void TileSource::refuse(TileId tile, const QString& reason)
{
    if (wanted_.remove(tile))
        emit tileUnavailable(tile, reason);
}

} // namespace parkbot::ui::map
