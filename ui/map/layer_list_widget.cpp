#include "parkbot/ui/map/layer_list_widget.hpp"

#include "parkbot/ui/map/map_layer.hpp"
#include "parkbot/ui/map/map_view.hpp"

namespace parkbot::ui::map {

LayerListWidget::LayerListWidget(MapView* view, QWidget* parent)
    : QListWidget(parent)
    , view_(view)
{
    setObjectName(QStringLiteral("layerList"));
    connect(view_, &MapView::layerAdded, this, &LayerListWidget::rebuild);
    connect(view_, &MapView::layerRemoved, this, &LayerListWidget::rebuild);
    connect(this, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        if (rebuilding_)
            return;
        if (MapLayer* l = view_->layer(item->data(Qt::UserRole).toString()))
            l->setVisible(item->checkState() == Qt::Checked);
    });
    rebuild();
}

void LayerListWidget::rebuild()
{
    rebuilding_ = true;
    clear();
    const QList<MapLayer*> layers = view_->layers();
    for (auto it = layers.rbegin(); it != layers.rend(); ++it) {
        auto* item = new QListWidgetItem((*it)->name(), this);
        item->setData(Qt::UserRole, (*it)->id());
        item->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        item->setCheckState((*it)->isVisible() ? Qt::Checked : Qt::Unchecked);
        item->setToolTip(tr("Show or hide the layer \"%1\"").arg((*it)->name()));
    }
    rebuilding_ = false;
}

QStringList LayerListWidget::hiddenLayerIds() const
{
    QStringList ids;
    for (MapLayer* l : view_->layers())
        if (!l->isVisible())
            ids << l->id();
    return ids;
}

void LayerListWidget::setHiddenLayerIds(const QStringList& ids)
{
    for (MapLayer* l : view_->layers())
        l->setVisible(!ids.contains(l->id()));
    rebuild();
}

} // namespace parkbot::ui::map
