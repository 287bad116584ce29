#pragma once
// The whole simulated robot in its world: body, gyro, encoders, GNSS receiver, camera and rake,
// stepped together on the simulation clock. The onboard process (and in-process tests) feed
// its samples to the autonomy and its drive commands back; the rig keeps the ground truth and
// scores the trial the way the paper does (Table IV): navigation = litter the camera's patch
// passed over, detection = of those, pickup = of the detected, total = picked of all.

#include "parkbot/autonomy/autonomy.hpp"
#include "parkbot/autonomy/pickup_actuator.hpp"
#include "parkbot/sim/camera_renderer.hpp"
#include "parkbot/sim/gnss_receiver_sim.hpp"
#include "parkbot/sim/inertial_models.hpp"
#include "parkbot/sim/rake_model.hpp"
#include "parkbot/sim/sim_world.hpp"
#include "parkbot/sim/skid_steer_robot.hpp"

#include <optional>
#include <set>

namespace parkbot::sim {

struct RigParameters {
    std::uint64_t seed = 1;
    double step_s = 0.02;         ///< physics and inertial sensors at 50 Hz
    double cameraRate_hz = autonomy::kDefaultCameraRate_hz; ///< frames per second (the mission's speed follows it)
    double rtcmInterval_s = 1.0;  ///< corrections arrive this often while the relay runs
    SkidSteerParameters body;
    GyroParameters gyro;
    EncoderParameters encoders;
    GnssSimParameters gnss;
    CameraParameters camera;
    RakeParameters rake;
    double batteryDrain_percentPerHour = 20.0;
};

/// What one rig step produced for the autonomy.
struct RigSamples {
    localization::GyroSample gyro;
    localization::OdometrySample odometry;
    std::optional<localization::GnssFix> gnss;
    bool frameDue = false;        ///< the camera has a frame now: renderFrame() gives it
    double battery_percent = 100.0;
};

struct TrialScore {
    int trash = 0;            ///< litter items in the world
    // Table IV nests (driven over ⊇ detected ⊇ picked of detected), one criterion for all
    // stages: any part of the item under the camera's patch.
    int drivenOver = 0;       ///< litter the camera's patch passed over (any part of it)
    int detected = 0;         ///< of those, with a detection while the patch was on it
    int picked = 0;           ///< litter removed, however (includes removedOutsideChain())
    int pickedOfDetected = 0; ///< of the detected litter, picked up (pickup rate and total)
    int distractorsPicked = 0;
    int falseDetections = 0;  ///< detections with no litter in the patch
    double navigation() const { return trash ? double(drivenOver) / trash : 0.0; }
    double detection() const { return drivenOver ? double(detected) / drivenOver : 0.0; }
    double pickup() const { return detected ? double(pickedOfDetected) / detected : 0.0; }
    /// navigation x detection x pickup: the litter removed through the whole chain.
    double total() const { return trash ? double(pickedOfDetected) / trash : 0.0; }
    /// Litter removed without having been driven over and detected (the rake took a neighbour):
    /// reported beside the figures, never counted in total().
    int removedOutsideChain() const { return picked - pickedOfDetected; }
};

class SimRig final : public autonomy::PickupActuator {
public:
    /// start_m, startYaw_rad: where the robot is put down (true pose).
    SimRig(const SimWorld& world, const RigParameters& parameters, Point2 start_m, double startYaw_rad);

    /// Advances one physics step with the given drive command and returns the sensor samples.
    RigSamples step(double speed_mps, double yawRate_radps);
    /// The frame the camera takes now (call when RigSamples::frameDue; rendering is the costly part).
    cv::Mat renderFrame();
    /// Stops the rig's own base station (the relay went away) or resumes it.
    void setCorrections(bool flowing) { corrections_ = flowing; }
    /// Corrections delivered from outside (RTCM relayed over the link) reach the receiver now.
    void correctionsArrived() { gnss_.correctionsReceived(now_s()); }
    void addGnssOutage(GnssOutage o) { gnss_.addOutage(o); }
    void addGnssGlitch(GnssGlitch g) { gnss_.addGlitch(g); }

    // PickupActuator: the rake works under the camera's patch where the robot has stopped.
    void start(double t_s, Point2 target_m) override;
    std::optional<autonomy::PickupOutcome> poll(double t_s) override;
    /// Records a detection (to score it against the truth under the patch).
    void noteDetection(double t_s);

    const RobotTruth& truth() const { return robot_.truth(); }
    const SimWorld& world() const { return world_; }
    double now_s() const { return robot_.truth().t_s; }
    TrialScore score() const;
    /// Ids of the litter the patch passed over / that had a detection while in view (for reports).
    const std::set<int>& drivenOverIds() const { return drivenOver_; }
    const std::set<int>& detectedIds() const { return detected_; }
    const GnssReceiverSim& receiver() const { return gnss_; }

private:
    /// True when p lies in the camera's patch, grown by margin_m on every side.
    bool patchCovers(const RobotTruth& pose, Point2 p, double margin_m = 0.0) const;
    /// How far an item reaches from its centre (m): half its longer side.
    static double itemReach_m(const WorldItem& item);

    RigParameters p_;
    SimWorld world_;
    SkidSteerRobot robot_;
    GyroModel gyro_;
    WheelEncoderModel encoders_;
    GnssReceiverSim gnss_;
    CameraRenderer camera_;
    RakeModel rake_;
    bool corrections_ = true;
    double nextRtcm_s_ = 0.0;
    double nextFrame_s_ = 0.0;
    std::optional<double> rakeDone_s_;
    std::set<int> drivenOver_, detected_;
    int falseDetections_ = 0, distractorsPicked_ = 0;
};

} // namespace parkbot::sim
