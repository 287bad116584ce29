#include "parkbot/ui/map/image_offset_widget.hpp"

#include "parkbot/ui/map/geo_image_layer.hpp"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QPushButton>
#include <QSignalBlocker>

namespace parkbot::ui::map {

namespace {
QDoubleSpinBox* offsetBox(QWidget* parent, const QString& name, const QString& tip)
{
    auto* box = new QDoubleSpinBox(parent);
    box->setObjectName(name);
    box->setRange(-500.0, 500.0);
    box->setDecimals(2);
    box->setSingleStep(0.05);
    box->setSuffix(QStringLiteral(" m"));
    box->setToolTip(tip);
    box->setKeyboardTracking(false); // typed digits apply on Enter, not one by one
    return box;
}
} // namespace

ImageOffsetWidget::ImageOffsetWidget(GeoImageLayer* layer, QWidget* parent)
    : QWidget(parent)
    , layer_(layer)
{
    setObjectName(QStringLiteral("imageOffset"));
    east_ = offsetBox(this, QStringLiteral("imageOffsetEast"),
                      tr("Moves the background image east (negative: west) to line it up with RTK positions"));
    north_ = offsetBox(this, QStringLiteral("imageOffsetNorth"),
                       tr("Moves the background image north (negative: south) to line it up with RTK positions"));
    reset_ = new QPushButton(tr("&Reset offset"), this);
    reset_->setObjectName(QStringLiteral("imageOffsetReset"));
    reset_->setToolTip(tr("Puts the image back where its world file places it"));
    auto* form = new QFormLayout(this);
    form->addRow(tr("&East offset:"), east_);
    form->addRow(tr("&North offset:"), north_);
    form->addRow(reset_);
    connect(east_, &QDoubleSpinBox::valueChanged, this, &ImageOffsetWidget::apply);
    connect(north_, &QDoubleSpinBox::valueChanged, this, &ImageOffsetWidget::apply);
    connect(reset_, &QPushButton::clicked, this, [this] {
        if (layer_)
            layer_->setOffset_m(0.0, 0.0);
    });
    if (layer_) {
        connect(layer_, &GeoImageLayer::offsetChanged, this, &ImageOffsetWidget::showOffset);
        showOffset(layer_->offsetEast_m(), layer_->offsetNorth_m());
    }
    setEnabled(layer_ != nullptr);
}

void ImageOffsetWidget::apply()
{
    if (layer_)
        layer_->setOffset_m(east_->value(), north_->value());
}

void ImageOffsetWidget::showOffset(double east_m, double north_m)
{
    const QSignalBlocker be(east_), bn(north_);
    east_->setValue(east_m);
    north_->setValue(north_m);
}

} // namespace parkbot::ui::map
