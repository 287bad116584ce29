// Costs of the map backgrounds, offscreen on a 1280 x 800 MapView:
//  - building a GeoImageLayer (its pyramid and pieces) from a 7000 x 7000 image (49 MP: a
//    700 m x 700 m orthophoto at 0.1 m, about the 50 ha field of bench_planning);
//  - painting it at whole-image zoom, at 1 px/m and at the closest zoom (200 px/m);
//  - painting a screen of cached Web Mercator tiles (the cost once they have arrived).
#include "parkbot/geo/local_frame.hpp"
#include "parkbot/ui/map/geo_image_layer.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/map/tile_layer.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QPainter>

#include <benchmark/benchmark.h>

#include <memory>

using namespace parkbot;
using namespace parkbot::ui::map;

namespace {

const GeoPoint kOrigin{48.137, 11.575, 520.0};
constexpr int kImageSide = 7000;
constexpr double kPixel_m = 0.1;

QImage orthophoto()
{
    QImage img(kImageSide, kImageSide, QImage::Format_RGB32);
    QPainter p(&img);
    p.fillRect(img.rect(), QColor(70, 130, 50));
    for (int i = 0; i < kImageSide; i += 50) // lanes and paths, so the image is not uniform
        p.fillRect(i, 0, 10, kImageSide, QColor(180, 170, 140));
    for (int j = 0; j < kImageSide; j += 350)
        p.fillRect(0, j, kImageSide, 25, QColor(120, 90, 60));
    return img;
}

ImageGeoreference georef()
{
    // Upper-left corner 350 m west and north of the origin, WGS84 degrees.
    const LocalFrame f(kOrigin);
    const GeoPoint c0 = f.toGeo2({-350 + kPixel_m / 2, 350 - kPixel_m / 2});
    const GeoPoint cx = f.toGeo2({-350 + kPixel_m / 2 + 1000 * kPixel_m, 350 - kPixel_m / 2});
    const GeoPoint cy = f.toGeo2({-350 + kPixel_m / 2, 350 - kPixel_m / 2 - 1000 * kPixel_m});
    return ImageGeoreference(WorldFile{(cx.lon_deg - c0.lon_deg) / 1000, (cx.lat_deg - c0.lat_deg) / 1000,
                                       (cy.lon_deg - c0.lon_deg) / 1000, (cy.lat_deg - c0.lat_deg) / 1000, c0.lon_deg,
                                       c0.lat_deg},
                             ImageCrs{});
}

struct ImageScene {
    MapView view;
    GeoImageLayer* layer = nullptr;
    double build_ms = 0;
    ImageScene()
    {
        view.resize(1280, 800);
        view.setOrigin(kOrigin);
        QImage img = orthophoto();
        QElapsedTimer t;
        t.start();
        auto owned = std::make_unique<GeoImageLayer>(std::move(img), georef());
        build_ms = static_cast<double>(t.nsecsElapsed()) / 1e6;
        layer = owned.get();
        view.addLayer(owned.release());
    }
};

ImageScene& imageScene()
{
    static ImageScene s;
    return s;
}

/// Serves a colour tile at once (the cost measured is the layer's drawing, not the source).
class InstantTiles : public TileSource {
public:
    int minZoom() const override { return 0; }
    int maxZoom() const override { return 19; }
    QString attribution() const override { return {}; }
    QString spec() const override { return QStringLiteral("instant"); }

protected:
    void startLoading(TileId t) override
    {
        QImage img(256, 256, QImage::Format_RGB32);
        img.fill(QColor(40 + 10 * (t.x % 8), 120, 40 + 10 * (t.y % 8)));
        serve(t, img);
    }
    void stopLoading(TileId) override {}
};

void renderFrame(MapView& view, QImage& target) { view.viewport()->render(&target); }

void BM_GeoImagePaint(benchmark::State& state)
{
    ImageScene& s = imageScene();
    const int mode = static_cast<int>(state.range(0));
    if (mode == 0)
        s.view.fitSceneRect(s.layer->boundingRect(), 0);
    else
        s.view.setPixelsPerMetre(mode == 1 ? 1.0 : MapView::kMaxPixelsPerMetre);
    s.view.centerOn(0, 0);
    QImage target(1280, 800, QImage::Format_ARGB32_Premultiplied);
    for (auto _ : state)
        renderFrame(s.view, target);
    state.counters["level"] = s.layer->levelFor(s.view.pixelsPerMetre());
    state.counters["px_per_m"] = s.view.pixelsPerMetre();
    state.counters["build_ms"] = s.build_ms;
    state.SetLabel(mode == 0 ? "whole image" : mode == 1 ? "1 px/m" : "closest zoom");
}
BENCHMARK(BM_GeoImagePaint)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_TileLayerPaint(benchmark::State& state)
{
    MapView view;
    view.resize(1280, 800);
    view.setOrigin(kOrigin);
    auto* layer = new TileLayer(std::make_unique<InstantTiles>());
    view.addLayer(layer);
    view.setPixelsPerMetre(state.range(0) == 0 ? 0.5 : 40.0);
    view.centerOn(0, 0);
    QImage target(1280, 800, QImage::Format_ARGB32_Premultiplied);
    renderFrame(view, target); // requests (and, instantly, caches) the tiles
    for (auto _ : state)
        renderFrame(view, target);
    state.counters["tiles_cached"] = layer->cachedTileCount();
    state.counters["zoom"] = layer->zoomFor(view.pixelsPerMetre());
}
BENCHMARK(BM_TileLayerPaint)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_EmptyMapPaint(benchmark::State& state)
{
    MapView view;
    view.resize(1280, 800);
    QImage target(1280, 800, QImage::Format_ARGB32_Premultiplied);
    for (auto _ : state)
        renderFrame(view, target);
}
BENCHMARK(BM_EmptyMapPaint)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv)
{
    qputenv("QT_QPA_PLATFORM", qgetenv("QT_QPA_PLATFORM").isEmpty() ? QByteArray("offscreen") : qgetenv("QT_QPA_PLATFORM"));
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
