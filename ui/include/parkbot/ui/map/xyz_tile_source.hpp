#pragma once
// Tiles from an XYZ server (OpenStreetMap or one's own), through comms' XyzTileFetcher (its
// own worker thread, disk cache, retries). The encoded bytes are decoded here.

#include "parkbot/comms/tiles/xyz_tile_fetcher.hpp"
#include "parkbot/ui/map/tile_source.hpp"

#include <memory>

namespace parkbot::ui::map {

class XyzTileSource : public TileSource {
    Q_OBJECT
public:
    /// nullptr with *error when urlTemplate is not a valid template.
    static std::unique_ptr<XyzTileSource> create(const QString& urlTemplate, const comms::tiles::XyzFetcherOptions& options,
                                                 QString* error);

    int minZoom() const override { return minZoom_; }
    int maxZoom() const override { return maxZoom_; }
    void setZoomRange(int minZoom, int maxZoom);
    QString attribution() const override { return attribution_; }
    void setAttribution(const QString& text) { attribution_ = text; }
    QString spec() const override { return fetcher_->urlTemplate(); }

    comms::tiles::XyzTileFetcher* fetcher() const { return fetcher_.get(); }

    /// The usual attribution for well-known servers (OpenStreetMap), else empty.
    static QString defaultAttributionFor(const QString& urlTemplate);

protected:
    void startLoading(TileId tile) override;
    void stopLoading(TileId tile) override;

private:
    explicit XyzTileSource(std::unique_ptr<comms::tiles::XyzTileFetcher> fetcher);
    std::unique_ptr<comms::tiles::XyzTileFetcher> fetcher_;
    int minZoom_ = 0;
    int maxZoom_ = 19;
    QString attribution_;
};

} // namespace parkbot::ui::map
