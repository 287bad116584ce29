#pragma once
// Detections and pickups on the map. A detection marker is coloured AND shaped by its
// outcome (detection_outcome.hpp: pending triangle, picked circle, missed square, false
// diamond, each with a glyph); a pickup result adds a small ring with a check or a cross
// where the rake cycle ended. Markers keep their size in pixels at every zoom.
//
// Hovering a marker shows a tooltip with the thumbnail and p(trash); clicking one emits
// detectionClicked(id). MapView keeps the mouse for panning and tools, so the layer watches
// its views' viewports through an event filter (it never eats a press: panning still works)
// and hit-tests its markers in pixels.

#include "parkbot/geo/point.hpp"
#include "parkbot/ui/livemap/detection_outcome.hpp"
#include "parkbot/ui/map/map_frame.hpp"
#include "parkbot/ui/map/map_layer.hpp"

#include <QHash>
#include <QImage>
#include <QPoint>
#include <QPointer>

#include <optional>

class QGraphicsView;

namespace parkbot::ui::livemap {

class DetectionMarkerItem;
class PickupMarkerItem;

class DetectionLayer : public map::MapLayer {
    Q_OBJECT
public:
    static constexpr double kMarker_px = 26.0;
    /// A press and release closer than this (pixels) is a click, not a pan.
    static constexpr int kClickSlop_px = 5;

    explicit DetectionLayer(const map::MapFrame& frame, QGraphicsItem* parent = nullptr);
    ~DetectionLayer() override;

    int count() const { return static_cast<int>(detections_.size()); }
    bool contains(quint32 id) const { return detections_.contains(id); }
    DetectionOutcome outcome(quint32 id) const;
    QGraphicsItem* markerItem(quint32 id) const;
    QGraphicsItem* pickupItem(quint32 id) const;
    /// The tooltip's rich text: outcome, p(trash), time and the thumbnail inline.
    QString toolTipHtml(quint32 id) const;
    /// The detection under a viewport pixel of view, if any (nearest within the marker).
    std::optional<quint32> detectionAt(const QGraphicsView* view, QPoint viewportPos) const;

    void reproject(const map::MapFrame& frame) override;

public slots:
    /// A new detection (or an update of a known id): position WGS84, p_trash 0..1 (NaN when
    /// unknown), robot time t_s, thumbnail may be null and come later.
    void addDetection(quint32 id, double t_s, const parkbot::GeoPoint& position, double p_trash, const QImage& thumbnail = {});
    void setThumbnail(quint32 id, const QImage& thumbnail);
    /// Returns false (and changes nothing) for an unknown id.
    bool setOutcome(quint32 id, parkbot::ui::livemap::DetectionOutcome outcome);
    /// PARKBOT_PICKUP_RESULT: marks the pickup where the cycle ended and sets the outcome.
    /// A result for an id never seen (its detection message lost) creates the marker there.
    void addPickupResult(quint32 id, double t_s, const parkbot::GeoPoint& position, bool picked);
    void clear();

signals:
    void detectionClicked(quint32 id);
    /// The pointer entered a marker (hoverEnded when it left all markers).
    void detectionHovered(quint32 id);
    void hoverEnded();

protected:
    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Detection {
        double t_s = 0;
        GeoPoint position;
        double p_trash = 0;
        QImage thumbnail;
        DetectionOutcome outcome = DetectionOutcome::Pending;
        bool hasPickup = false;
        bool picked = false;
        double pickup_t_s = 0;
        GeoPoint pickupPosition;
        DetectionMarkerItem* marker = nullptr;
        PickupMarkerItem* pickup = nullptr;
    };
    void watchViews();
    void refresh(quint32 id);
    QGraphicsView* viewOf(QObject* viewport) const;

    map::MapFrame frame_;
    QHash<quint32, Detection> detections_;
    struct Watched {
        QPointer<QGraphicsView> view;
        QPointer<QWidget> viewport;
    };
    QList<Watched> watched_;
    QPoint pressPos_;
    std::optional<quint32> pressed_;
    std::optional<quint32> hovered_;
};

} // namespace parkbot::ui::livemap
