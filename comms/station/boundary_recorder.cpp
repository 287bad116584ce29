#include "parkbot/comms/station/boundary_recorder.hpp"

#include <cmath>

namespace parkbot::comms::station {

gnss::FixClass fixClassFromGpsFixType(std::uint8_t fixType)
{
    switch (fixType) {
    case 0:
    case 1: return gnss::FixClass::None;
    case 2:
    case 3: return gnss::FixClass::Single;
    case 4: return gnss::FixClass::Dgps;
    case 5: return gnss::FixClass::RtkFloat;
    case 6: return gnss::FixClass::RtkFixed;
    default: return gnss::FixClass::Single; // 7 static, 8 PPP: a position, not RTK
    }
}

BoundaryRecorder::BoundaryRecorder(Options options, QObject* parent) : QObject(parent), o_(options)
{
    qRegisterMetaType<QList<parkbot::GeoPoint>>();
}

void BoundaryRecorder::start()
{
    points_.clear();
    frame_.reset();
    state_ = State::Recording;
    fixPaused_ = !lastFix_ || *lastFix_ < o_.requiredFix;
    emit changed();
}

void BoundaryRecorder::pause()
{
    if (state_ != State::Recording)
        return;
    state_ = State::Paused;
    emit changed();
}

void BoundaryRecorder::resume()
{
    if (state_ != State::Paused)
        return;
    state_ = State::Recording;
    emit changed();
}

int BoundaryRecorder::undo(int n)
{
    if (state_ == State::Closed || state_ == State::Idle || n <= 0)
        return 0;
    const int removed = std::min(n, pointCount());
    points_.resize(points_.size() - static_cast<std::size_t>(removed));
    if (points_.empty())
        frame_.reset();
    if (removed > 0)
        emit changed();
    return removed;
}

bool BoundaryRecorder::close(QString* error)
{
    const auto refuse = [error](const QString& why) {
        if (error)
            *error = why;
        return false;
    };
    if (state_ == State::Idle || state_ == State::Closed)
        return refuse(tr("nothing is being recorded: press Start first"));
    if (points_.size() < 3)
        return refuse(tr("a ring needs at least 3 points, %1 recorded").arg(pointCount()));
    // Shoelace area in the local frame: points on one line enclose nothing.
    double twiceArea = 0;
    for (std::size_t i = 0; i < points_.size(); ++i)
        twiceArea += cross(local(points_[i]), local(points_[(i + 1) % points_.size()]));
    if (std::abs(twiceArea) / 2 < o_.spacing_m * o_.spacing_m)
        return refuse(tr("the %1 points lie on a line and enclose no area: drive around the area").arg(pointCount()));
    state_ = State::Closed;
    emit changed();
    emit ringClosed(QList<GeoPoint>(points_.begin(), points_.end()));
    return true;
}

void BoundaryRecorder::reset()
{
    points_.clear();
    frame_.reset();
    state_ = State::Idle;
    fixPaused_ = false;
    emit changed();
}

double BoundaryRecorder::segmentLength(std::size_t i) const
{
    return distance_m(local(points_[i]), local(points_[(i + 1) % points_.size()]));
}

double BoundaryRecorder::length_m() const
{
    if (points_.size() < 2)
        return 0.0;
    double sum = 0;
    for (std::size_t i = 0; i + 1 < points_.size(); ++i)
        sum += segmentLength(i);
    if (state_ == State::Closed)
        sum += segmentLength(points_.size() - 1);
    return sum;
}

QString BoundaryRecorder::status() const
{
    const QString tally = tr("%1 points, %2 m").arg(pointCount()).arg(length_m(), 0, 'f', 1);
    switch (state_) {
    case State::Idle: return tr("Not recording");
    case State::Paused: return tr("Paused by the operator: %1").arg(tally);
    case State::Closed: return tr("Ring closed: %1").arg(tally);
    case State::Recording:
        if (fixPaused_)
            return tr("Paused: the fix is %1, recording needs %2: %3")
                .arg(QString::fromLatin1(gnss::fixClassName(lastFix_.value_or(gnss::FixClass::None)).data()),
                     QString::fromLatin1(gnss::fixClassName(o_.requiredFix).data()), tally);
        return tr("Recording (a point every %1 m): %2").arg(o_.spacing_m, 0, 'f', 1).arg(tally);
    }
    return {};
}

void BoundaryRecorder::addPosition(GeoPoint position, gnss::FixClass fix)
{
    const bool wasPaused = fixPaused_;
    const bool fixChanged = lastFix_ != fix;
    lastFix_ = fix;
    if (state_ != State::Recording)
        return;
    fixPaused_ = fix < o_.requiredFix;
    if (fixPaused_) {
        if (!wasPaused || fixChanged) // the status names the fix it waits on
            emit changed();
        return;
    }
    if (!frame_) {
        frame_.emplace(position);
        points_.push_back(position);
        emit changed();
        return;
    }
    // A millimetre of slack: steps of exactly spacing_m must not be lost to rounding.
    if (distance_m(local(points_.back()), local(position)) >= o_.spacing_m - 1e-3) {
        points_.push_back(position);
        emit changed();
    } else if (wasPaused) {
        emit changed();
    }
}

void BoundaryRecorder::addGpsRaw(const mavlink::msg::GpsRawInt& raw)
{
    addPosition(GeoPoint{raw.lat * 1e-7, raw.lon * 1e-7, raw.alt * 1e-3}, fixClassFromGpsFixType(raw.fix_type));
}

} // namespace parkbot::comms::station
