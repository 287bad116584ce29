#pragma once
// A simulated RTK receiver. Its solution depends on the age of the corrections it was given,
// as a real one does: RTK fixed while corrections are fresh, RTK float for a while after they
// stop, then DGPS and single. Errors are first-order Gauss-Markov (correlated over seconds,
// like real multipath and atmosphere), not white. Outages and glitches happen on demand.

#include "parkbot/localization/sensor_samples.hpp"
#include "parkbot/sim/random_source.hpp"
#include "parkbot/sim/skid_steer_robot.hpp"

#include <optional>
#include <vector>

namespace parkbot::sim {

struct GnssSimParameters {
    double rate_hz = 1.0;                ///< solutions per second (the paper's F9P: 1 Hz)
    Point2 antennaLeverArm_m;            ///< antenna in the body frame (x forward, y left), metres
    double fixedMaxCorrectionAge_s = 5;  ///< RTK fixed only while corrections are younger than this
    double floatMaxCorrectionAge_s = 30; ///< then RTK float up to this age
    double dgpsMaxCorrectionAge_s = 60;  ///< then DGPS, then single
    double sigmaFixed_m = 0.01, sigmaFloat_m = 0.15, sigmaDgps_m = 0.5, sigmaSingle_m = 1.5;
    double errorCorrelation_s = 10.0;    ///< time constant of the position error
    double velocityNoise_mps = 0.02;     ///< white noise of the velocity, 1 sigma per axis
    double fixAcquisition_s = 3.0;       ///< after corrections (re)appear, float this long before fixed
};

/// A stretch of time with no solution at all (under a tree canopy, a bridge).
struct GnssOutage {
    double from_s, to_s;
};
/// A stretch where the solution is offset but still reported with its normal accuracy.
struct GnssGlitch {
    double from_s, to_s;
    Point2 offset_m;
};

class GnssReceiverSim {
public:
    GnssReceiverSim(const GnssSimParameters& parameters, RandomSource random);

    /// Corrections arrived at this time (the relay delivered an RTCM message).
    void correctionsReceived(double t_s);
    void addOutage(GnssOutage outage) { outages_.push_back(outage); }
    void addGlitch(GnssGlitch glitch) { glitches_.push_back(glitch); }

    /// Call every simulation step; returns a solution when one is due.
    std::optional<localization::GnssFix> poll(const RobotTruth& truth);
    /// The fix type the receiver would report now.
    localization::FixType currentFixType(double t_s) const;
    double correctionAge_s(double t_s) const;

private:
    double sigmaFor(localization::FixType type) const;

    GnssSimParameters p_;
    RandomSource random_;
    std::vector<GnssOutage> outages_;
    std::vector<GnssGlitch> glitches_;
    double lastCorrection_s_ = -1e9;
    double correctionsSince_s_ = -1e9; ///< start of the current unbroken run of corrections
    double nextSolution_s_ = 0.0;
    double lastErrorUpdate_s_ = -1.0;
    Point2 error_m_;                   ///< current correlated position error
    localization::FixType lastType_ = localization::FixType::None;
};

} // namespace parkbot::sim
