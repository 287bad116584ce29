#pragma once
// A map tool (as OpenOrienteering Mapper's MapEditorTool): one is active at a time on a
// MapView and receives mouse and key events with their map coordinates first. A handler
// returns true when it used the event; otherwise the view does its default (left drag pans,
// wheel zooms). Tools may add their own items (handles, rubber bands) to the view's scene
// and must remove them in deactivate().

#include "parkbot/geo/point.hpp"

#include <QObject>
#include <QPoint>
#include <QPointF>

class QKeyEvent;

namespace parkbot::ui::map {

class MapView;

struct MapMouseEvent {
    QPointF scenePos;              ///< scene coordinates (east m, -north m of the map frame)
    QPoint viewPos;                ///< viewport pixels
    GeoPoint geo;                  ///< WGS84 of scenePos
    Qt::MouseButton button = Qt::NoButton; ///< the button that changed (press/release)
    Qt::MouseButtons buttons;      ///< buttons held
    Qt::KeyboardModifiers modifiers;
};

class MapTool : public QObject {
    Q_OBJECT
public:
    explicit MapTool(QObject* parent = nullptr)
        : QObject(parent)
    {
    }

    /// Called by MapView::setTool; view stays valid until deactivate().
    virtual void activate(MapView* view) { view_ = view; }
    virtual void deactivate() { view_ = nullptr; }
    MapView* view() const { return view_; }

    virtual bool mousePress(const MapMouseEvent&) { return false; }
    virtual bool mouseMove(const MapMouseEvent&) { return false; }
    virtual bool mouseRelease(const MapMouseEvent&) { return false; }
    virtual bool mouseDoubleClick(const MapMouseEvent&) { return false; }
    virtual bool keyPress(QKeyEvent*) { return false; }
    /// Shown in the status bar while the tool is active (tr()'d).
    virtual QString hint() const { return {}; }
    virtual Qt::CursorShape cursor() const { return Qt::ArrowCursor; }

signals:
    void hintChanged(const QString& hint);

private:
    MapView* view_ = nullptr;
};

} // namespace parkbot::ui::map
