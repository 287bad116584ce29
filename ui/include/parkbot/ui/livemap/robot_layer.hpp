#pragma once
// The robot on the map: an arrow-shaped symbol pointing along its heading (shape, not only
// colour), the horizontal-accuracy circle of its position fix (radius in metres, so it
// grows with the zoom), the camera's 0.3 m x 0.3 m detection patch ahead of it, and a
// geofence-hold indication (the symbol turns into a stop octagon and a labelled plate says
// why). Fed with plain values: live telemetry and the trial replay call the same slots.
//
// Frames: positions are WGS84 and kept as such (reproject() recomputes the scene position);
// heading_deg is clockwise from north, which is exactly QGraphicsItem::rotation() on this
// north-up scene.

#include "parkbot/geo/point.hpp"
#include "parkbot/ui/map/map_frame.hpp"
#include "parkbot/ui/map/map_layer.hpp"

#include <QString>

class QGraphicsEllipseItem;
class QGraphicsRectItem;

namespace parkbot::ui::livemap {

class RobotSymbolItem;
class HoldLabelItem;

class RobotLayer : public map::MapLayer {
    Q_OBJECT
public:
    static constexpr double kPatchSide_m = 0.3;           ///< the camera's detection zone
    static constexpr double kDefaultCameraAhead_m = 0.35; ///< patch centre ahead of the robot
    static constexpr double kBodyLength_m = 0.7;          ///< symbol length at close zoom
    static constexpr double kMinSymbol_px = 34.0;         ///< symbol length at any zoom, at least

    explicit RobotLayer(const map::MapFrame& frame, QGraphicsItem* parent = nullptr);

    bool hasPose() const { return hasPose_; }
    GeoPoint position() const { return position_; }
    double heading_deg() const { return heading_deg_; }
    double horizontalAccuracy_m() const { return hAcc_m_; }
    double cameraAhead_m() const { return cameraAhead_m_; }
    double cameraRight_m() const { return cameraRight_m_; }
    bool isHeld() const { return held_; }
    QString holdReason() const { return holdReason_; }
    /// Centre of the camera patch (where the camera looks), WGS84: feed it to
    /// CoverageLayer::sweepPatch.
    GeoPoint patchCentre() const;

    /// The symbol: scenePos() is the robot's position, rotation() its heading in degrees.
    QGraphicsItem* robotItem() const;
    QGraphicsEllipseItem* accuracyItem() const { return accuracy_; }
    QGraphicsRectItem* patchItem() const { return patch_; }

    void reproject(const map::MapFrame& frame) override;

public slots:
    /// heading_deg clockwise from north; hAcc_m <= 0 or not finite hides the circle.
    void setPose(const parkbot::GeoPoint& position, double heading_deg, double hAcc_m);
    /// As above with the camera patch centre cameraAhead_m ahead of the robot.
    void setPose(const parkbot::GeoPoint& position, double heading_deg, double hAcc_m, double cameraAhead_m);
    /// Where the patch centre lies relative to the robot's reference point, metres.
    void setCameraOffset(double ahead_m, double right_m = 0.0);
    /// Geofence (or other) hold: held robots show a stop octagon and the reason.
    void setHold(bool held, const QString& reason = {});
    /// No pose known (link lost for good, new trial): hides the robot.
    void clearPose();

protected:
    void viewScaleChanged() override;

private:
    void place();

    map::MapFrame frame_;
    GeoPoint position_;
    double heading_deg_ = 0.0;
    double hAcc_m_ = 0.0;
    double cameraAhead_m_ = kDefaultCameraAhead_m;
    double cameraRight_m_ = 0.0;
    bool hasPose_ = false;
    bool held_ = false;
    QString holdReason_;

    RobotSymbolItem* symbol_ = nullptr;
    QGraphicsRectItem* patch_ = nullptr;
    QGraphicsEllipseItem* accuracy_ = nullptr;
    HoldLabelItem* holdLabel_ = nullptr;
};

} // namespace parkbot::ui::livemap
