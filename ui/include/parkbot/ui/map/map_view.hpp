#pragma once
// The station's map: a QGraphicsView over a local tangent plane (map_frame.hpp), north up.
// Wheel, +/- keys and zoomIn()/zoomOut() zoom anchored under the cursor; left drag (when the
// active tool does not take it), middle drag and the arrow keys pan. A scale bar, a north
// arrow and an attribution line are drawn over the map. Layers (map_layer.hpp) are added to
// its scene; one MapTool (map_tool.hpp) at a time gets the mouse first.
//
// Scale: ground pixels per metre at the view's centre, from kMinPixelsPerMetre (about
// 1:20 000 on a 96 dpi screen, a whole park) to kMaxPixelsPerMetre (a 0.3 m cell at 60 px).

#include "parkbot/geo/point.hpp"
#include "parkbot/ui/map/map_frame.hpp"
#include "parkbot/ui/map/map_layer.hpp"

#include <QGraphicsView>
#include <QList>
#include <QPointer>

namespace parkbot::ui::map {

class MapLayer;
class MapTool;

class MapView : public QGraphicsView {
    Q_OBJECT
public:
    static constexpr double kMinPixelsPerMetre = MapLayer::kWidestViewScale_pxPerMetre;
    static constexpr double kMaxPixelsPerMetre = 200.0;
    /// Scene extent around the origin, metres (keeps scroll bar ranges inside int).
    static constexpr double kSceneHalfExtent_m = 100000.0;

    explicit MapView(QWidget* parent = nullptr);
    ~MapView() override;

    const MapFrame& frame() const { return frame_; }
    /// Moves the map's origin: every layer is reprojected. The view keeps its centre.
    void setOrigin(GeoPoint origin);

    /// Adds a layer (the scene takes ownership). layerAdded() is emitted.
    void addLayer(MapLayer* layer);
    QList<MapLayer*> layers() const { return layers_; }
    MapLayer* layer(const QString& id) const;
    /// Removes and deletes the layer (e.g. the background when the operator picks another).
    void removeLayer(MapLayer* layer);

    /// The active tool, or nullptr. setTool(nullptr) returns to plain navigation.
    void setTool(MapTool* tool);
    MapTool* tool() const;

    /// Ground pixels per metre (px/m).
    double pixelsPerMetre() const;
    /// Sets the scale, clamped to the limits, keeping the view centre.
    void setPixelsPerMetre(double pxPerMetre);
    /// Multiplies the scale by factor, keeping the scene point under viewPos fixed.
    void zoomAt(double factor, QPoint viewPos);
    void zoomIn();
    void zoomOut();
    /// Shows the scene rect with a margin of marginPx on each side (clamped to the limits).
    void fitSceneRect(const QRectF& rect, int marginPx = 30);
    void centreOnGeo(GeoPoint p);
    GeoPoint centreGeo() const;
    /// Scene position at the viewport's centre (sub-pixel).
    QPointF sceneCentre() const;
    /// Scene and WGS84 positions under a viewport pixel.
    QPointF sceneAt(QPoint viewPos) const { return mapToScene(viewPos); }
    GeoPoint geoAt(QPoint viewPos) const;
    /// Length of the scale bar, metres (1, 2 or 5 x 10^n), and its length in pixels.
    double scaleBarLength_m(int* pixels = nullptr) const;
    /// Text shown at the map's foot (the background's attribution).
    void setAttribution(const QString& text);

    /// The nice 1-2-5 length not above maxLength_m.
    static double niceLength_m(double maxLength_m);

signals:
    void cursorMoved(const parkbot::GeoPoint& geo, QPointF scenePos);
    void cursorLeft();
    void viewChanged();
    void originChanged();
    void layerAdded(parkbot::ui::map::MapLayer* layer);
    void layerRemoved();
    void toolChanged(parkbot::ui::map::MapTool* tool);

protected:
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void scrollContentsBy(int dx, int dy) override;
    void drawForeground(QPainter* painter, const QRectF& rect) override;

private:
    struct ToolEvent;
    /// Raises QPixmapCache's limit (never lowers it) so the device-cached layers' pixmaps for
    /// this viewport all fit at once.
    void fitPixmapCacheToLayers();
    /// Sets the view's scale and tells every layer (MapLayer::setViewScale).
    void applyScale(double pxPerMetre);

    bool forwardToTool(QMouseEvent* event, int kind);
    void panBy(QPoint deltaPx);

    MapFrame frame_;
    QList<MapLayer*> layers_;
    QPointer<MapTool> tool_;
    bool panning_ = false;
    QPoint panLast_;
    QString attribution_;
};

} // namespace parkbot::ui::map
