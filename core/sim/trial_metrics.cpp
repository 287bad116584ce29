#include "parkbot/sim/trial_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace parkbot::sim {

void TrialMetrics::add(const autonomy::AutonomyStatus& status, Point2 truePosition_m, const std::vector<Point2>& path_m)
{
    if (status.state != mission::MissionState::Running || !status.pose.valid || status.leg + 1 >= path_m.size())
        return;
    const double e = distance_m(status.pose.position_m, truePosition_m);
    const Point2 a = path_m[status.leg], b = path_m[status.leg + 1];
    const double length = distance_m(a, b);
    const double xt = length > 0 ? std::abs(cross((1.0 / length) * (b - a), truePosition_m - a)) : distance_m(a, truePosition_m);
    sumPosition2_ += e * e;
    sumCrossTrack2_ += xt * xt;
    sumEstimatedCrossTrack2_ += status.crossTrack_m * status.crossTrack_m;
    crossTrackMax_m_ = std::max(crossTrackMax_m_, xt);
    ++n_;
}

double TrialMetrics::positionRms_m() const { return n_ ? std::sqrt(sumPosition2_ / double(n_)) : 0.0; }
double TrialMetrics::crossTrackRms_m() const { return n_ ? std::sqrt(sumCrossTrack2_ / double(n_)) : 0.0; }
double TrialMetrics::estimatedCrossTrackRms_m() const
{
    return n_ ? std::sqrt(sumEstimatedCrossTrack2_ / double(n_)) : 0.0;
}

} // namespace parkbot::sim
