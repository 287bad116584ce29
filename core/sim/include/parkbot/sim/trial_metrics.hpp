#pragma once
// What a simulated trial measures against the simulator's truth while the mission runs (the
// in-process harness and PARKBOT_SIM_TRUTH; the autonomy never sees it): the estimate's position
// error, the robot's own cross-track estimate, and the true robot's distance from the path leg the
// follower is on. Local ENU metres of the plan.

#include "parkbot/autonomy/autonomy.hpp"

#include <cstddef>
#include <vector>

namespace parkbot::sim {

class TrialMetrics {
public:
    /// One control step: status is the autonomy's, truePosition_m the simulated robot's.
    /// Counted only while running and localised.
    void add(const autonomy::AutonomyStatus& status, Point2 truePosition_m, const std::vector<Point2>& path_m);

    double positionRms_m() const;
    double crossTrackRms_m() const;          ///< the true robot's
    double estimatedCrossTrackRms_m() const; ///< the autonomy's own (AutonomyStatus::crossTrack_m)
    double crossTrackMax_m() const { return crossTrackMax_m_; }
    std::size_t samples() const { return n_; }

private:
    double sumPosition2_ = 0.0, sumCrossTrack2_ = 0.0, sumEstimatedCrossTrack2_ = 0.0, crossTrackMax_m_ = 0.0;
    std::size_t n_ = 0;
};

} // namespace parkbot::sim
