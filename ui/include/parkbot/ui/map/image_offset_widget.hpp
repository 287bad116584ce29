#pragma once
// The operator's control to line a georeferenced image up with RTK positions: east and north
// offsets in metres (spin boxes, 5 cm steps with the arrow keys, 1 m with Page Up/Down) and a
// Reset button, bound to one GeoImageLayer both ways.

#include <QPointer>
#include <QWidget>

class QDoubleSpinBox;
class QPushButton;

namespace parkbot::ui::map {

class GeoImageLayer;

class ImageOffsetWidget : public QWidget {
    Q_OBJECT
public:
    explicit ImageOffsetWidget(GeoImageLayer* layer, QWidget* parent = nullptr);

    QDoubleSpinBox* eastBox() const { return east_; }
    QDoubleSpinBox* northBox() const { return north_; }

private:
    void apply();
    void showOffset(double east_m, double north_m);

    QPointer<GeoImageLayer> layer_;
    QDoubleSpinBox* east_;
    QDoubleSpinBox* north_;
    QPushButton* reset_;
};

} // namespace parkbot::ui::map
