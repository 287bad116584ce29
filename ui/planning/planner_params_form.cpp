#include "parkbot/ui/planning/planner_params_form.hpp"

#include "parkbot/ui/local_number.hpp"
#include "parkbot/ui/planning/plan_scene.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

#include <cmath>

namespace parkbot::ui::planning {

using parkbot::planning::Pattern;
using parkbot::planning::PlannerParams;

namespace {

QDoubleSpinBox* spin(QWidget* parent, const char* name, double lo, double hi, double step, int decimals, double value,
                     const QString& suffix, const QString& tip)
{
    auto* s = new QDoubleSpinBox(parent);
    s->setObjectName(QLatin1String(name));
    s->setRange(lo, hi);
    s->setSingleStep(step);
    s->setDecimals(decimals);
    s->setValue(value);
    s->setSuffix(suffix);
    s->setToolTip(tip);
    s->setAccelerated(true);
    // Values when typed in full (Enter, leaving the box), not at each key: typing 0.15 passed
    // through 0.1, and every value re-plans the robot's field on the GUI thread.
    s->setKeyboardTracking(false);
    return s;
}

// The spin boxes round to their decimals; values the box cannot show count as equal when
// they round to the same figure.
bool sameShown(double a, double b, int decimals)
{
    const double scale = std::pow(10.0, decimals);
    return std::llround(a * scale) == std::llround(b * scale);
}

} // namespace

PlannerParamsForm::PlannerParamsForm(QWidget* parent)
    : QGroupBox(tr("Parameters"), parent)
{
    setObjectName(QStringLiteral("plannerParamsForm"));
    const PlannerParams d;
    auto* form = new QFormLayout(this);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);

    uploadNote_ = new QLabel(this);
    uploadNote_->setObjectName(QStringLiteral("uploadNote"));
    uploadNote_->setWordWrap(true);
    uploadNote_->setText(tr("Upload sends these values to the robot, which plans with them (not with the start "
                            "point: the robot starts at the default start)."));
    robotValuesButton_ = new QPushButton(tr("R&obot's values"), this);
    robotValuesButton_->setObjectName(QStringLiteral("robotValuesButton"));
    robotValuesButton_->setToolTip(tr("Put back the mission's values: the lanes, clearance and speed the robot is made for"));
    form->addRow(uploadNote_);
    form->addRow(QString(), robotValuesButton_);
    uploadNote_->setVisible(false);
    robotValuesButton_->setVisible(false);

    cellSpin_ = spin(this, "cellSpin", 0.06, 5.0, 0.05, 2, d.cell_m, tr(" m"),
                     tr("Cell size = side of the camera's detection zone, metres (0.06 to 5)"));
    form->addRow(tr("&Cell size:"), cellSpin_);
    patternCombo_ = new QComboBox(this);
    patternCombo_->setObjectName(QStringLiteral("patternCombo"));
    patternCombo_->addItem(tr("Scan (straight lanes)"), QStringLiteral("scan"));
    patternCombo_->addItem(tr("Spiral"), QStringLiteral("spiral"));
    patternCombo_->setToolTip(tr("Scan: lanes along the lane direction, few turns. Spiral: Spiral-STC."));
    form->addRow(tr("&Pattern:"), patternCombo_);
    angleSpin_ = spin(this, "angleSpin", -180.0, 180.0, 5.0, 1, d.angle_deg, tr(" °"),
                      tr("Lane direction, degrees counter-clockwise from east (-180 to 180)"));
    autoAngle_ = new QCheckBox(tr("&Auto"), this);
    autoAngle_->setObjectName(QStringLiteral("autoAngleCheck"));
    autoAngle_->setToolTip(tr("Try the boundary's edge directions and a sweep; keep the grid with most cells and fewest runs"));
    auto* angleRow = new QHBoxLayout;
    angleRow->addWidget(angleSpin_, 1);
    angleRow->addWidget(autoAngle_);
    // A label of our own for the row: addRow(QString, QLayout) has no buddy to give Alt+G to.
    auto* angleLabel = new QLabel(tr("Lane an&gle:"), this);
    angleLabel->setBuddy(angleSpin_);
    form->addRow(angleLabel, angleRow);
    // Three decimals: the mission's clearance is 0.115 m (half of what 0.27 m lanes leave of 0.3 m).
    clearanceSpin_ = spin(this, "clearanceSpin", 0.0, 2.0, 0.05, 3, d.clearance_m, tr(" m"),
                          tr("Extra distance kept from boundary and obstacles: half the robot's width minus half "
                             "the detection zone, metres (0 to 2)"));
    form->addRow(tr("C&learance:"), clearanceSpin_);
    robotWidthLabel_ = new QLabel(this);
    robotWidthLabel_->setObjectName(QStringLiteral("robotWidthLabel"));
    form->addRow(tr("Robot width:"), robotWidthLabel_);
    startLabel_ = new QLabel(this);
    startLabel_->setObjectName(QStringLiteral("startLabel"));
    startLabel_->setWordWrap(true);
    pickStartButton_ = new QPushButton(tr("Pick on &map"), this);
    pickStartButton_->setObjectName(QStringLiteral("pickStartButton"));
    pickStartButton_->setToolTip(tr("Click the robot's position on the map; the tour starts and ends at the free cell nearest to it"));
    clearStartButton_ = new QPushButton(tr("&Default"), this);
    clearStartButton_->setObjectName(QStringLiteral("clearStartButton"));
    clearStartButton_->setToolTip(tr("Start at the free cell nearest the first boundary vertex (largest connected part)"));
    auto* startRow = new QHBoxLayout;
    startRow->addWidget(pickStartButton_);
    startRow->addWidget(clearStartButton_);
    form->addRow(tr("Start:"), startLabel_);
    form->addRow(QString(), startRow);
    speedSpin_ = spin(this, "speedSpin", 0.05, 5.0, 0.05, 2, d.speed_mps, tr(" m/s"),
                      tr("Driving speed for the time estimate, m/s (0.05 to 5)"));
    form->addRow(tr("&Speed:"), speedSpin_);
    turnTimeSpin_ = spin(this, "turnTimeSpin", 0.0, 60.0, 0.5, 1, d.turnTime_s, tr(" s"),
                         tr("Time per turn for the time estimate, seconds (0 to 60)"));
    form->addRow(tr("&Turn time:"), turnTimeSpin_);

    for (QDoubleSpinBox* s : {cellSpin_, angleSpin_, clearanceSpin_, speedSpin_, turnTimeSpin_})
        connect(s, &QDoubleSpinBox::valueChanged, this, &PlannerParamsForm::updateDerived);
    connect(patternCombo_, &QComboBox::currentIndexChanged, this, &PlannerParamsForm::updateDerived);
    connect(autoAngle_, &QCheckBox::toggled, this, &PlannerParamsForm::updateDerived);
    connect(robotValuesButton_, &QPushButton::clicked, this, [this] {
        if (robotDefaults_)
            setParams(*robotDefaults_);
    });
    updateDerived();
}

PlannerParams PlannerParamsForm::params() const
{
    PlannerParams p;
    p.cell_m = cellSpin_->value();
    p.pattern = parkbot::planning::patternFromName(patternCombo_->currentData().toString().toStdString());
    p.autoAngle = autoAngle_->isChecked();
    p.angle_deg = angleSpin_->value();
    p.clearance_m = clearanceSpin_->value();
    p.speed_mps = speedSpin_->value();
    p.turnTime_s = turnTimeSpin_->value();
    return p;
}

void PlannerParamsForm::setParams(const PlannerParams& p)
{
    {
        // One changed() for the whole set: each box alone would re-plan the live field once.
        const QSignalBlocker blocker(this);
        cellSpin_->setValue(p.cell_m);
        patternCombo_->setCurrentIndex(p.pattern == Pattern::Spiral ? 1 : 0);
        autoAngle_->setChecked(p.autoAngle);
        angleSpin_->setValue(p.angle_deg);
        clearanceSpin_->setValue(p.clearance_m);
        speedSpin_->setValue(p.speed_mps);
        turnTimeSpin_->setValue(p.turnTime_s);
    }
    updateDerived();
}

void PlannerParamsForm::setRobotDefaults(const PlannerParams& p)
{
    robotDefaults_ = p;
    uploadNote_->setVisible(true);
    robotValuesButton_->setVisible(true);
    setParams(p);
}

bool PlannerParamsForm::isAtRobotDefaults() const
{
    if (!robotDefaults_)
        return false;
    const PlannerParams& d = *robotDefaults_;
    const PlannerParams v = params();
    return sameShown(v.cell_m, d.cell_m, cellSpin_->decimals()) && v.pattern == d.pattern && v.autoAngle == d.autoAngle &&
           sameShown(v.angle_deg, d.angle_deg, angleSpin_->decimals()) &&
           sameShown(v.clearance_m, d.clearance_m, clearanceSpin_->decimals()) &&
           sameShown(v.speed_mps, d.speed_mps, speedSpin_->decimals()) &&
           sameShown(v.turnTime_s, d.turnTime_s, turnTimeSpin_->decimals());
}

void PlannerParamsForm::setStartText(const QString& text) { startLabel_->setText(text); }

void PlannerParamsForm::updateDerived()
{
    angleSpin_->setEnabled(!autoAngle_->isChecked());
    robotWidthLabel_->setText(tr("%1 m (cell + 2 × clearance)").arg(decimal(robotWidth_m(cellSpin_->value(), clearanceSpin_->value()), 2)));
    robotValuesButton_->setEnabled(robotDefaults_ && !isAtRobotDefaults());
    if (!signalsBlocked())
        emit changed();
}

} // namespace parkbot::ui::planning
