#pragma once
// A map layer that draws one long polyline fast at any zoom (a planned path, a trail):
// each frame picks the PolylineLod level whose error is under half a pixel and draws only
// the chunks that meet the exposed rect. Optional direction arrows (fixed pixel size, at a
// fixed spacing along the line so they stay put while panning, capped per frame) and the
// line's width in pixels (cosmetic). Subclasses draw markers on top (paintOverlay).

#include "parkbot/ui/map/map_layer.hpp"
#include "parkbot/ui/map/polyline_lod.hpp"

#include <QColor>

#include <memory>

namespace parkbot::ui::map {

class PolylineLayer : public MapLayer {
    Q_OBJECT
public:
    PolylineLayer(QString id, QString name, qreal zValue, QGraphicsItem* parent = nullptr);

    /// The polyline (scene metres), prepared with PolylineLod::build (any thread); null clears.
    void setPolyline(std::shared_ptr<const PolylineLod> lod);
    const std::shared_ptr<const PolylineLod>& polyline() const { return lod_; }

    void setLineStyle(const QColor& colour, double widthPx, const QColor& casing = {}, double casingWidthPx = 0);
    /// Arrows every spacingPx along the line, only from minPixelsPerMetre on (0: never).
    void setArrows(double spacingPx, double minPixelsPerMetre);
    void setAntialiased(bool on) { antialiased_ = on; update(); }
    /// Largest allowed distance of the drawn line from the real one, pixels (default 0.5).
    void setMaxErrorPx(double px) { maxErrorPx_ = px; update(); }
    /// Detail never drawn finer than this, metres (default 0): for a GNSS trail, its noise
    /// (stroking centimetre jitter at the closest zoom costs more than all else in a frame).
    void setMinError_m(double m) { minError_m_ = m; update(); }
    /// Below this scale (pixels per metre) the line is drawn thin, without casing and
    /// antialiasing: where lanes are a few pixels apart the detail is lost anyway (0: never).
    void setDetailFrom(double pixelsPerMetre) { detailFromPpm_ = pixelsPerMetre; update(); }

    /// What the last paint drew (for benchmarks and tests): points, chunks, arrows, level.
    struct PaintStats {
        int points = 0;
        int chunks = 0;
        int arrows = 0;
        int level = 0;
        QRectF exposed; ///< the exposed rect it was given, scene
    };
    PaintStats lastPaint() const { return stats_; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

protected:
    /// Drawn after the line, same painter state (scene coordinates). Default: nothing.
    virtual void paintOverlay(QPainter* painter, const QRectF& exposed, double pixelsPerMetre);
    /// Margin around the line's bounds for markers, scene metres (default: none).
    virtual double overlayMargin_m() const { return 0; }
    /// Direction arrows (fixed pixel size) every spacing_m along the level's line, inside
    /// exposed (scene); painter in scene coordinates. Counted in lastPaint().arrows.
    void paintArrows(QPainter* painter, const PolylineLod::Level& level, const QRectF& exposed, double spacing_m);
    void resetPaintStats(const QRectF& exposed = {}) { stats_ = {}; stats_.exposed = exposed; }

private:

    std::shared_ptr<const PolylineLod> lod_;
    QColor colour_{0x10, 0x30, 0xc0};
    double widthPx_ = 2;
    QColor casing_;
    double casingWidthPx_ = 0;
    double arrowSpacingPx_ = 0;
    double arrowMinPpm_ = 0;
    bool antialiased_ = true;
    double maxErrorPx_ = 0.5;
    double detailFromPpm_ = 0;
    double minError_m_ = 0;
    PaintStats stats_;
};

} // namespace parkbot::ui::map
