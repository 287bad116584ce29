#include "parkbot/ui/map/map_view.hpp"

#include "parkbot/ui/map/map_layer.hpp"
#include "parkbot/ui/map/map_tool.hpp"

#include <QGraphicsScene>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPixmapCache>
#include <QScrollBar>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace parkbot::ui::map {

namespace {
enum ToolEventKind { Press, Move, Release, DoubleClick };
constexpr double kWheelStep = 1.25;  // per 120 units of wheel
constexpr double kButtonStep = 1.5;
} // namespace

MapView::MapView(QWidget* parent)
    : QGraphicsView(parent)
    , frame_(GeoPoint{0.0, 0.0, 0.0})
{
    setObjectName(QStringLiteral("mapView"));
    auto* scene = new QGraphicsScene(this);
    scene->setSceneRect(-kSceneHalfExtent_m, -kSceneHalfExtent_m, 2 * kSceneHalfExtent_m, 2 * kSceneHalfExtent_m);
    // Layers are few big items that cull their own contents; a BSP index over them costs
    // more than it saves, and index updates on a moving robot item are pure overhead.
    scene->setItemIndexMethod(QGraphicsScene::NoIndex);
    setScene(scene);
    setRenderHint(QPainter::Antialiasing, true);
    setTransformationAnchor(QGraphicsView::NoAnchor);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    // Repaint only what changed: a robot pose repaints the few hundred pixels around the robot
    // and the trail's tail, not the whole map (a full 1300 x 850 px map repaint was 8-10 ms on
    // the GUI thread with every layer cached, measured under X11 while a run streamed). Layers
    // that draw in pixels keep bounding rects for the current zoom (MapLayer::viewScale).
    setViewportUpdateMode(QGraphicsView::SmartViewportUpdate);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setDragMode(QGraphicsView::NoDrag);
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setFrameShape(QFrame::NoFrame);
    setBackgroundBrush(QColor(0xe8, 0xec, 0xe4));
    setMinimumSize(200, 150);
    setPixelsPerMetre(2.0);
    centerOn(0, 0);
}

MapView::~MapView() = default;

void MapView::setOrigin(GeoPoint origin)
{
    const GeoPoint centre = centreGeo();
    frame_ = MapFrame(origin);
    for (MapLayer* l : layers_)
        l->reproject(frame_);
    // Keep looking where the operator looked, unless that is off the new scene (a first field
    // on a fresh map, whose old origin was 0 N 0 E): then look at the new origin.
    const QPointF kept = frame_.toScene(centre);
    if (std::abs(kept.x()) < kSceneHalfExtent_m * 0.9 && std::abs(kept.y()) < kSceneHalfExtent_m * 0.9)
        centerOn(kept);
    else
        centerOn(0, 0);
    emit originChanged();
    emit viewChanged();
}

void MapView::addLayer(MapLayer* layer)
{
    scene()->addItem(layer);
    layer->setViewScale(pixelsPerMetre());
    layers_.append(layer);
    fitPixmapCacheToLayers();
    std::stable_sort(layers_.begin(), layers_.end(), [](MapLayer* a, MapLayer* b) { return a->zValue() < b->zValue(); });
    emit layerAdded(layer);
}

MapLayer* MapView::layer(const QString& id) const
{
    for (MapLayer* l : layers_)
        if (l->id() == id)
            return l;
    return nullptr;
}

void MapView::removeLayer(MapLayer* layer)
{
    if (!layer || !layers_.removeOne(layer))
        return;
    scene()->removeItem(layer);
    delete layer;
    emit layerRemoved();
}

void MapView::setTool(MapTool* tool)
{
    if (tool_ == tool)
        return;
    if (tool_)
        tool_->deactivate();
    tool_ = tool;
    if (tool_) {
        tool_->activate(this);
        viewport()->setCursor(tool_->cursor());
    } else {
        viewport()->unsetCursor();
    }
    emit toolChanged(tool);
}

MapTool* MapView::tool() const
{
    return tool_.data();
}

double MapView::pixelsPerMetre() const
{
    return transform().m11();
}

QPointF MapView::sceneCentre() const
{
    const QRect vp = viewport()->rect();
    return viewportTransform().inverted().map(QPointF(vp.width() / 2.0, vp.height() / 2.0));
}

void MapView::setPixelsPerMetre(double pxPerMetre)
{
    const QPointF centre = sceneCentre();
    applyScale(std::clamp(pxPerMetre, kMinPixelsPerMetre, kMaxPixelsPerMetre));
    centerOn(centre);
    emit viewChanged();
}

void MapView::applyScale(double pxPerMetre)
{
    setTransform(QTransform::fromScale(pxPerMetre, pxPerMetre));
    for (MapLayer* l : layers_)
        l->setViewScale(pxPerMetre);
}

void MapView::zoomAt(double factor, QPoint viewPos)
{
    const QPointF anchor = mapToScene(viewPos);
    applyScale(std::clamp(pixelsPerMetre() * factor, kMinPixelsPerMetre, kMaxPixelsPerMetre));
    // Put the anchor back under the cursor.
    const QPointF now = mapToScene(viewPos);
    const QPointF centre = sceneCentre() + (anchor - now);
    centerOn(centre);
    emit viewChanged();
}

void MapView::zoomIn()
{
    zoomAt(kButtonStep, viewport()->rect().center());
}

void MapView::zoomOut()
{
    zoomAt(1.0 / kButtonStep, viewport()->rect().center());
}

void MapView::fitSceneRect(const QRectF& rect, int marginPx)
{
    if (rect.isEmpty())
        return;
    const QRect vp = viewport()->rect();
    const double w = std::max(10, vp.width() - 2 * marginPx);
    const double h = std::max(10, vp.height() - 2 * marginPx);
    setPixelsPerMetre(std::min(w / rect.width(), h / rect.height()));
    centerOn(rect.center());
    emit viewChanged();
}

void MapView::centreOnGeo(GeoPoint p)
{
    centerOn(frame_.toScene(p));
    emit viewChanged();
}

GeoPoint MapView::centreGeo() const
{
    return frame_.toGeo(sceneCentre());
}

GeoPoint MapView::geoAt(QPoint viewPos) const
{
    return frame_.toGeo(mapToScene(viewPos));
}

double MapView::niceLength_m(double maxLength_m)
{
    if (!(maxLength_m > 0))
        return 0;
    const double p = std::pow(10.0, std::floor(std::log10(maxLength_m)));
    for (double m : {5.0, 2.0, 1.0})
        if (m * p <= maxLength_m)
            return m * p;
    return p;
}

double MapView::scaleBarLength_m(int* pixels) const
{
    const double ppm = pixelsPerMetre();
    const double len = niceLength_m(150.0 / ppm);
    if (pixels)
        *pixels = static_cast<int>(std::lround(len * ppm));
    return len;
}

void MapView::setAttribution(const QString& text)
{
    attribution_ = text;
    viewport()->update();
}

void MapView::panBy(QPoint deltaPx)
{
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() - deltaPx.x());
    verticalScrollBar()->setValue(verticalScrollBar()->value() - deltaPx.y());
}

bool MapView::forwardToTool(QMouseEvent* event, int kind)
{
    if (!tool_)
        return false;
    MapMouseEvent e;
    e.viewPos = event->position().toPoint();
    e.scenePos = mapToScene(e.viewPos);
    e.geo = frame_.toGeo(e.scenePos);
    e.button = event->button();
    e.buttons = event->buttons();
    e.modifiers = event->modifiers();
    switch (kind) {
    case Press: return tool_->mousePress(e);
    case Move: return tool_->mouseMove(e);
    case Release: return tool_->mouseRelease(e);
    case DoubleClick: return tool_->mouseDoubleClick(e);
    }
    return false;
}

void MapView::wheelEvent(QWheelEvent* event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps != 0)
        zoomAt(std::pow(kWheelStep, steps), event->position().toPoint());
    event->accept();
}

void MapView::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && !forwardToTool(event, Press))) {
        panning_ = true;
        panLast_ = event->position().toPoint();
        viewport()->setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    event->accept();
}

void MapView::mouseMoveEvent(QMouseEvent* event)
{
    const QPoint pos = event->position().toPoint();
    const QPointF scenePos = mapToScene(pos);
    emit cursorMoved(frame_.toGeo(scenePos), scenePos);
    if (panning_) {
        panBy(pos - panLast_);
        panLast_ = pos;
        event->accept();
        return;
    }
    forwardToTool(event, Move);
    event->accept();
}

void MapView::mouseReleaseEvent(QMouseEvent* event)
{
    if (panning_ && (event->button() == Qt::LeftButton || event->button() == Qt::MiddleButton)) {
        panning_ = false;
        if (tool_)
            viewport()->setCursor(tool_->cursor());
        else
            viewport()->unsetCursor();
        event->accept();
        return;
    }
    forwardToTool(event, Release);
    event->accept();
}

void MapView::mouseDoubleClickEvent(QMouseEvent* event)
{
    if (!forwardToTool(event, DoubleClick))
        QGraphicsView::mouseDoubleClickEvent(event);
}

void MapView::keyPressEvent(QKeyEvent* event)
{
    if (tool_ && tool_->keyPress(event)) {
        event->accept();
        return;
    }
    const int step = 80;
    switch (event->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal: zoomIn(); break;
    case Qt::Key_Minus: zoomOut(); break;
    case Qt::Key_Left: panBy({step, 0}); break;
    case Qt::Key_Right: panBy({-step, 0}); break;
    case Qt::Key_Up: panBy({0, step}); break;
    case Qt::Key_Down: panBy({0, -step}); break;
    default: QGraphicsView::keyPressEvent(event); return;
    }
    event->accept();
}

void MapView::leaveEvent(QEvent* event)
{
    emit cursorLeft();
    QGraphicsView::leaveEvent(event);
}

void MapView::resizeEvent(QResizeEvent* event)
{
    QGraphicsView::resizeEvent(event);
    fitPixmapCacheToLayers();
    emit viewChanged();
}

void MapView::fitPixmapCacheToLayers()
{
    // Device-cached layers (field, clearance, cells, path) keep one viewport-sized ARGB pixmap
    // each in QPixmapCache. Qt's default limit (10 MB) holds fewer than three of them for a
    // map of 1300 x 850 px, and then every repaint evicts one cache to make room for another:
    // measured under X11 at 1920 x 1080, every frame repainted all of them (18-36 ms on the GUI
    // thread, 10 times a second). Room for all of them and for Qt's own pixmaps is kept.
    int cached = 0;
    for (const MapLayer* l : layers_)
        cached += l->cacheMode() != QGraphicsItem::NoCache ? 1 : 0;
    const double dpr = viewport()->devicePixelRatioF();
    const double viewportKiB = double(viewport()->width()) * viewport()->height() * dpr * dpr * 4.0 / 1024.0;
    constexpr int kQtOwnKiB = 10 * 1024; // Qt's default, left for the style and icons
    const int needKiB = kQtOwnKiB + static_cast<int>(std::min(viewportKiB * (cached + 1), 1024.0 * 1024.0));
    if (QPixmapCache::cacheLimit() < needKiB)
        QPixmapCache::setCacheLimit(needKiB);
}

void MapView::scrollContentsBy(int dx, int dy)
{
    QGraphicsView::scrollContentsBy(dx, dy);
    emit viewChanged();
}

void MapView::drawForeground(QPainter* painter, const QRectF& rect)
{
    QGraphicsView::drawForeground(painter, rect);
    painter->save();
    painter->resetTransform();
    painter->setRenderHint(QPainter::Antialiasing, true);
    const QRect vp = viewport()->rect();
    QFont font = painter->font();
    font.setPointSizeF(std::max(9.0, font.pointSizeF()));
    font.setBold(true);
    painter->setFont(font);
    const QFontMetrics fm(font);

    // Scale bar, bottom left, on an opaque plate so it reads over any imagery.
    int px = 0;
    const double len = scaleBarLength_m(&px);
    const QString label = len >= 1000 ? tr("%1 km").arg(len / 1000.0) : len >= 1 ? tr("%1 m").arg(len) : tr("%1 cm").arg(len * 100.0);
    const int plateW = std::max(px, fm.horizontalAdvance(label)) + 16;
    const QRect plate(10, vp.height() - 10 - fm.height() - 20, plateW, fm.height() + 16);
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 230));
    painter->drawRoundedRect(plate, 4, 4);
    painter->setPen(QPen(Qt::black, 2));
    const int y = plate.bottom() - 6;
    const int x0 = plate.left() + 8;
    painter->drawLine(x0, y, x0 + px, y);
    painter->drawLine(x0, y - 5, x0, y);
    painter->drawLine(x0 + px, y - 5, x0 + px, y);
    painter->drawText(QRect(plate.left() + 8, plate.top() + 2, plateW - 16, fm.height()), Qt::AlignLeft | Qt::AlignVCenter, label);

    // North arrow, top right.
    const QPointF c(vp.width() - 30, 38);
    painter->setPen(QPen(Qt::black, 1.5));
    painter->setBrush(QColor(255, 255, 255, 230));
    painter->drawEllipse(c, 20, 20);
    QPolygonF arrow;
    arrow << QPointF(c.x(), c.y() - 15) << QPointF(c.x() + 7, c.y() + 8) << QPointF(c.x(), c.y() + 3) << QPointF(c.x() - 7, c.y() + 8);
    painter->setBrush(Qt::black);
    painter->drawPolygon(arrow);
    painter->drawText(QRectF(c.x() - 20, c.y() + 20, 40, fm.height()), Qt::AlignCenter, tr("N"));

    if (!attribution_.isEmpty()) {
        QFont small = font;
        small.setBold(false);
        painter->setFont(small);
        const QFontMetrics sm(small);
        const int w = sm.horizontalAdvance(attribution_) + 10;
        const QRect r(vp.width() - w - 4, vp.height() - sm.height() - 4, w, sm.height() + 2);
        painter->setPen(Qt::NoPen);
        painter->setBrush(QColor(255, 255, 255, 210));
        painter->drawRect(r);
        painter->setPen(Qt::black);
        painter->drawText(r, Qt::AlignCenter, attribution_);
    }
    painter->restore();
}

} // namespace parkbot::ui::map
