#include "parkbot/ui/tools/vertex_coordinate_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace parkbot::ui::tools {

VertexCoordinateDialog::VertexCoordinateDialog(const LocalFrame& frame, Point2 current_m, const QString& what,
                                               QWidget* parent)
    : QDialog(parent)
    , frame_(frame)
{
    setWindowTitle(tr("Vertex coordinates"));
    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(tr("Position of %1:").arg(what), this);
    intro->setWordWrap(true);
    layout->addWidget(intro);

    auto* form = new QFormLayout;
    modeBox_ = new QComboBox(this);
    modeBox_->addItem(tr("Latitude / longitude (WGS84 degrees)"));
    modeBox_->addItem(tr("East / north (metres from the field origin)"));
    modeBox_->setToolTip(tr("How the position is typed"));
    form->addRow(tr("&Coordinates:"), modeBox_);
    first_ = new QDoubleSpinBox(this);
    second_ = new QDoubleSpinBox(this);
    first_->setObjectName(QStringLiteral("firstCoordinate"));
    second_->setObjectName(QStringLiteral("secondCoordinate"));
    firstLabel_ = new QLabel(this);
    secondLabel_ = new QLabel(this);
    firstLabel_->setBuddy(first_);
    secondLabel_->setBuddy(second_);
    form->addRow(firstLabel_, first_);
    form->addRow(secondLabel_, second_);
    layout->addLayout(form);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);

    applyMode(Mode::LatLon, current_m);
    connect(modeBox_, &QComboBox::currentIndexChanged, this, [this](int index) {
        applyMode(index == 0 ? Mode::LatLon : Mode::LocalMetres, point_m());
    });
}

VertexCoordinateDialog::Mode VertexCoordinateDialog::mode() const
{
    return shown_;
}

void VertexCoordinateDialog::setMode(Mode mode)
{
    modeBox_->setCurrentIndex(mode == Mode::LatLon ? 0 : 1); // converts through the signal
}

Point2 VertexCoordinateDialog::point_m() const
{
    if (shown_ == Mode::LocalMetres)
        return {first_->value(), second_->value()};
    return frame_.toLocal2(GeoPoint{first_->value(), second_->value(), frame_.origin().height_m});
}

void VertexCoordinateDialog::applyMode(Mode mode, Point2 p_m)
{
    shown_ = mode;
    const QSignalBlocker b1(first_), b2(second_);
    if (mode == Mode::LatLon) {
        const GeoPoint g = frame_.toGeo2(p_m);
        firstLabel_->setText(tr("&Latitude (°):"));
        secondLabel_->setText(tr("L&ongitude (°):"));
        first_->setRange(-90, 90);
        second_->setRange(-180, 180);
        first_->setDecimals(8); // ~1 mm
        second_->setDecimals(8);
        first_->setSingleStep(1e-6);
        second_->setSingleStep(1e-6);
        first_->setValue(g.lat_deg);
        second_->setValue(g.lon_deg);
        first_->setToolTip(tr("Latitude in degrees, north positive"));
        second_->setToolTip(tr("Longitude in degrees, east positive"));
    } else {
        firstLabel_->setText(tr("&East (m):"));
        secondLabel_->setText(tr("&North (m):"));
        for (QDoubleSpinBox* box : {first_, second_}) {
            box->setRange(-100000, 100000);
            box->setDecimals(3);
            box->setSingleStep(0.1);
        }
        first_->setValue(p_m.x);
        second_->setValue(p_m.y);
        first_->setToolTip(tr("Metres east of the field's origin"));
        second_->setToolTip(tr("Metres north of the field's origin"));
    }
}

} // namespace parkbot::ui::tools
