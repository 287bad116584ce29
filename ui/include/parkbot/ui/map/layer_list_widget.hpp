#pragma once
// The layer list: one checkable row per layer of a MapView, top layer first; unchecking
// hides the layer. Stays in step as layers are added.

#include <QListWidget>

namespace parkbot::ui::map {

class MapView;
class MapLayer;

class LayerListWidget : public QListWidget {
    Q_OBJECT
public:
    explicit LayerListWidget(MapView* view, QWidget* parent = nullptr);

    /// Visibility by layer id, for the settings.
    QStringList hiddenLayerIds() const;
    void setHiddenLayerIds(const QStringList& ids);

private:
    void rebuild();
    MapView* view_;
    bool rebuilding_ = false;
};

} // namespace parkbot::ui::map
