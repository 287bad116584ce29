#pragma once
// The robot's driven track. Positions are kept in WGS84 (with their robot time) and, for
// drawing, in scene metres inside an IncrementalPolylineLod: appending is O(levels), a paint
// draws the level whose tolerance is under a pixel at the current zoom, culled to the
// exposed rect, so a 100 000-fix trail stays cheap at every zoom.

#include "parkbot/geo/point.hpp"
#include "parkbot/ui/livemap/incremental_polyline_lod.hpp"
#include "parkbot/ui/map/map_frame.hpp"
#include "parkbot/ui/map/map_layer.hpp"

#include <vector>

namespace parkbot::ui::livemap {

class TrailLayer : public map::MapLayer {
    Q_OBJECT
public:
    /// Tolerance of the drawn polyline, screen pixels...
    static constexpr double kTolerance_px = 0.6;
    /// ...but never finer than this, metres: below an RTK fix's own noise, drawing every
    /// centimetre of jitter at the closest zoom tells nothing and costs a lot of stroking.
    static constexpr double kMinTolerance_m = 0.02;
    /// Points per drawPolyline call: a long self-overlapping antialiased wide stroke costs
    /// several times more than the same line in short pieces (round caps hide the joints).
    static constexpr int kStrokePiece = 8;

    explicit TrailLayer(const map::MapFrame& frame, QGraphicsItem* parent = nullptr);

    std::size_t pointCount() const { return geo_.size(); }
    /// Robot time of the newest fix, s (NaN when empty).
    double lastTime_s() const;
    const IncrementalPolylineLod& lod() const { return lod_; }
    /// Scene rect of the fixes (boundingRect() is the whole scene; fit the view to this one).
    QRectF trackBounds() const { return lod_.bounds(); }
    /// Points handed to the painter by the last paint (for tests and the benchmark).
    std::size_t lastPaintedPoints() const { return lastPainted_; }
    /// The level a paint at pixelsPerMetre uses.
    int levelForScale(double pixelsPerMetre) const;

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
    void reproject(const map::MapFrame& frame) override;

public slots:
    /// One fix at robot time t_s. A fix older than the newest one (a replay jumping back)
    /// starts the trail afresh from it; non-finite positions are ignored.
    void append(const parkbot::GeoPoint& position, double t_s);
    void clear();

private:
    map::MapFrame frame_;
    std::vector<GeoPoint> geo_;
    std::vector<double> t_s_;
    IncrementalPolylineLod lod_;
    std::size_t lastPainted_ = 0;
};

} // namespace parkbot::ui::livemap
