#pragma once
// The planning desk's "Parameters" box: cell size, pattern, lane angle (or auto), clearance,
// the robot width they imply, the start row, and the time estimate's speed and turn time,
// each with its unit and range. It holds values only: the PlanningPanel owns the start point
// and decides what the buttons do.
//
// setRobotDefaults() makes the box the robot's: its values become the mission's, a note says
// that Upload sends them (the start point is not sent: the robot starts its own tour at the
// default start), and "Robot's values" puts them back after the operator changed some.

#include "parkbot/planning/coverage_planner.hpp"

#include <QGroupBox>

#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace parkbot::ui::planning {

class PlannerParamsForm : public QGroupBox {
    Q_OBJECT
public:
    explicit PlannerParamsForm(QWidget* parent = nullptr);

    /// The values as set (no start point: the panel adds its own).
    parkbot::planning::PlannerParams params() const;
    /// Sets every value the box shows (the start and the limits are not its).
    void setParams(const parkbot::planning::PlannerParams& p);
    /// The robot's mission values: set now, kept for "Robot's values", and the upload note shown.
    void setRobotDefaults(const parkbot::planning::PlannerParams& p);
    /// Whether the values are the robot's defaults (false when none were given).
    bool isAtRobotDefaults() const;

    /// The start row's text, and its buttons (the panel enables and connects them).
    void setStartText(const QString& text);
    QPushButton* pickStartButton() const { return pickStartButton_; }
    QPushButton* clearStartButton() const { return clearStartButton_; }

signals:
    /// Any value changed (by the operator or by setParams).
    void changed();

private:
    void updateDerived();

    std::optional<parkbot::planning::PlannerParams> robotDefaults_;
    QDoubleSpinBox* cellSpin_ = nullptr;
    QComboBox* patternCombo_ = nullptr;
    QDoubleSpinBox* angleSpin_ = nullptr;
    QCheckBox* autoAngle_ = nullptr;
    QDoubleSpinBox* clearanceSpin_ = nullptr;
    QLabel* robotWidthLabel_ = nullptr;
    QLabel* startLabel_ = nullptr;
    QPushButton* pickStartButton_ = nullptr;
    QPushButton* clearStartButton_ = nullptr;
    QDoubleSpinBox* speedSpin_ = nullptr;
    QDoubleSpinBox* turnTimeSpin_ = nullptr;
    QLabel* uploadNote_ = nullptr;
    QPushButton* robotValuesButton_ = nullptr;
};

} // namespace parkbot::ui::planning
