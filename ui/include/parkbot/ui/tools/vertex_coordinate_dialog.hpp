#pragma once
// Typing a vertex's position: latitude/longitude in degrees (WGS84) or east/north in
// metres of the field's local frame. Switching the mode converts the values shown.

#include "parkbot/geo/local_frame.hpp"

#include <QDialog>

class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace parkbot::ui::tools {

class VertexCoordinateDialog : public QDialog {
    Q_OBJECT
public:
    enum class Mode { LatLon, LocalMetres };

    VertexCoordinateDialog(const LocalFrame& frame, Point2 current_m, const QString& what, QWidget* parent = nullptr);

    Mode mode() const;
    void setMode(Mode mode);
    /// The position entered, ENU metres of the frame.
    Point2 point_m() const;
    /// First and second value: latitude, longitude (degrees) or east, north (metres).
    QDoubleSpinBox* firstBox() const { return first_; }
    QDoubleSpinBox* secondBox() const { return second_; }

private:
    void applyMode(Mode mode, Point2 p_m);

    LocalFrame frame_;
    QComboBox* modeBox_ = nullptr;
    QLabel* firstLabel_ = nullptr;
    QLabel* secondLabel_ = nullptr;
    QDoubleSpinBox* first_ = nullptr;
    QDoubleSpinBox* second_ = nullptr;
    Mode shown_ = Mode::LatLon;
};

} // namespace parkbot::ui::tools
