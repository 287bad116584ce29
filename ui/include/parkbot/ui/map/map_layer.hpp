#pragma once
// One layer of the map: a QGraphicsObject with its own z-order, an id for settings and a
// translatable name for the layer list. A layer draws either through children items or by
// overriding boundingRect()/paint(). Layers are owned by MapView's scene.
//
// z-order bands (higher draws on top): background 0, field 100, clearance 110, cells 120,
// unreachable 130, path 200, live coverage 300, trail 310, detections 320, robot 400,
// editor handles 900.

#include <QGraphicsObject>
#include <QString>

namespace parkbot::ui::map {

class MapFrame;

namespace z {
inline constexpr qreal kBackground = 0;
inline constexpr qreal kField = 100;
inline constexpr qreal kClearance = 110;
inline constexpr qreal kCells = 120;
inline constexpr qreal kUnreachable = 130;
inline constexpr qreal kWarnings = 140;
inline constexpr qreal kPath = 200;
inline constexpr qreal kCoverage = 300;
inline constexpr qreal kTrail = 310;
inline constexpr qreal kDetections = 320;
inline constexpr qreal kRobot = 400;
inline constexpr qreal kEditor = 900;
} // namespace z

class MapLayer : public QGraphicsObject {
    Q_OBJECT
public:
    /// id: stable, for settings (e.g. "path"); name: shown in the layer list (already tr()'d).
    MapLayer(QString id, QString name, qreal zValue, QGraphicsItem* parent = nullptr);

    const QString& id() const { return id_; }
    const QString& name() const { return name_; }
    void setName(const QString& name) { name_ = name; }

    /// Called by MapView when the map's origin moves (a field far away was opened): layers
    /// that hold scene positions recompute them from their geographic data.
    virtual void reproject(const MapFrame& frame);

    /// Default: the bounding rect of the children (layers that paint override it).
    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    /// The zoom of the view showing the layer, pixels per metre (MapView sets it at every zoom).
    /// Layers that draw in pixels size their bounding rects by it: the map repaints only what
    /// changed, so a bounding rect sized for the widest zoom would repaint the whole view.
    double viewScale_pxPerMetre() const { return viewScale_pxPerMetre_; }
    void setViewScale(double pxPerMetre);
    /// The widest zoom a view allows (MapView::kMinPixelsPerMetre), the scale before any view.
    static constexpr double kWidestViewScale_pxPerMetre = 0.15;

protected:
    /// Called after the view's zoom changed; a layer whose bounding rect depends on it calls
    /// prepareGeometryChange() here (and for its pixel-sized children).
    virtual void viewScaleChanged() {}

private:
    QString id_;
    QString name_;
    double viewScale_pxPerMetre_ = kWidestViewScale_pxPerMetre;
};

} // namespace parkbot::ui::map
