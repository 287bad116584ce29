#pragma once
// The field on the map: the boundary (green fill, dark outline, name and area) and the
// obstacles (hatched, outlined, named: MapLabelItem plates above the plan) of a FieldDraft, in the map's frame, plus the
// problem the operator picked in the problems panel (an orange ring round the spot and the
// edges it names, with a "!" label). The editing tools put their handles on top of it.

#include "parkbot/ui/map/map_frame.hpp"
#include "parkbot/ui/map/map_layer.hpp"
#include "parkbot/ui/models/field_draft.hpp"

#include <QFont>
#include <QGraphicsObject>
#include <QPointer>
#include <QPolygonF>

#include <optional>
#include <vector>

namespace parkbot::ui::tools {

/// A name on the map: text on an opaque plate sized to it, in screen pixels whatever the
/// zoom (ItemIgnoresTransformations), hanging below its anchor (a scene point) so the whole
/// text is always drawn. Top-level in the scene, above the plan's path and the live layers.
class MapLabelItem : public QGraphicsObject {
    Q_OBJECT
public:
    /// Above path (200), coverage (300) and trail (310), below the robot (400).
    static constexpr qreal kZ = 350;
    MapLabelItem(QString text, bool bold, QGraphicsItem* parent = nullptr);
    void setText(const QString& text, bool bold);
    QString text() const { return text_; }
    QRectF boundingRect() const override { return plate_; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    QString text_;
    QFont font_;
    QRectF plate_; ///< pixels, relative to the anchor
};

class FieldLayer : public map::MapLayer {
    Q_OBJECT
public:
    FieldLayer(models::FieldDraft* draft, const map::MapFrame& frame, QGraphicsItem* parent = nullptr);

    models::FieldDraft* draft() const { return draft_; }
    void reproject(const map::MapFrame& frame) override;

    /// Scene position of a point in the draft's ENU metres, and back.
    QPointF toScene(Point2 local_m) const;
    Point2 toLocal(QPointF scene) const;
    /// A ring in scene coordinates (the preview when one is set for it).
    QPolygonF sceneRing(models::RingRef ring) const;
    /// The draft's extent in scene coordinates (empty before anything is drawn).
    QRectF sceneExtent() const;

    /// Draws `ring` in place of the draft's ring while a drag is in progress.
    void setPreview(models::RingRef ring, const Ring& preview_m);
    void clearPreview();

    /// The problem to mark (nullopt: none). Returns the scene rect that shows it.
    QRectF setHighlight(std::optional<models::DraftProblem> problem);
    const std::optional<models::DraftProblem>& highlight() const { return highlight_; }

    /// In edit mode the rings are outlined dashed (black on white), so the operator sees
    /// at a glance that the map can change the field now.
    void setEditing(bool editing);
    bool isEditing() const { return editing_; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    ~FieldLayer() override;
    /// The name labels (field first, then one per obstacle), for tests.
    std::vector<MapLabelItem*> labels() const;

protected:
    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;

private:
    void rebuild();
    void syncLabels();
    QPolygonF toScene(const Ring& ring) const;

    QPointer<models::FieldDraft> draft_;
    map::MapFrame frame_;
    QPolygonF boundary_;
    std::vector<QPolygonF> obstacles_;
    std::optional<models::RingRef> previewRing_;
    QPolygonF preview_;
    std::optional<models::DraftProblem> highlight_;
    QRectF bounds_;
    bool editing_ = false;
    std::vector<QPointer<MapLabelItem>> labels_; ///< top-level items in our scene (the scene may delete them first)
};

} // namespace parkbot::ui::tools
