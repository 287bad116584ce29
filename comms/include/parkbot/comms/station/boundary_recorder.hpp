#pragma once
// Recording a boundary (or an obstacle) by driving the robot along it: the robot's positions
// come in with their fix class; a point is kept every spacing_m (0.2 m) of travel, and only
// with an RTK fixed solution: on any lesser fix the recorder pauses itself and says why, and
// goes on when the fix is back. The operator pauses/resumes, undoes the last points and closes
// the ring (>= 3 points, not all on a line); the ring comes out in WGS84 through ringClosed(),
// for the field editor to open as a new field or obstacle. QtCore only.

#include "parkbot/comms/gnss/fix_class.hpp"
#include "parkbot/comms/mavlink/messages_telemetry.hpp"
#include "parkbot/geo/local_frame.hpp"
#include "parkbot/geo/point.hpp"

#include <QList>
#include <QMetaType>
#include <QObject>
#include <QString>

#include <optional>
#include <vector>

Q_DECLARE_METATYPE(QList<parkbot::GeoPoint>)

namespace parkbot::comms::station {

class BoundaryRecorder : public QObject {
    Q_OBJECT
public:
    enum class State { Idle, Recording, Paused, Closed };
    Q_ENUM(State)
    struct Options {
        double spacing_m = 0.2;                               ///< travel between kept points
        gnss::FixClass requiredFix = gnss::FixClass::RtkFixed; ///< lesser fixes pause recording
    };

    explicit BoundaryRecorder(QObject* parent = nullptr) : BoundaryRecorder(Options{}, parent) {}
    explicit BoundaryRecorder(Options options, QObject* parent = nullptr);

    /// Starts a new recording (the points so far are dropped).
    void start();
    /// Operator pause / resume (positions while paused are not kept).
    void pause();
    void resume();
    /// Removes the last n points (fewer when there are fewer); returns how many went.
    int undo(int n);
    /// Closes the ring: with >= 3 points that enclose an area, emits ringClosed and returns true;
    /// otherwise returns false with *error (one line) and stays as it was.
    bool close(QString* error = nullptr);
    /// Back to Idle with no points.
    void reset();

    State state() const { return state_; }
    /// True while Recording but waiting for the required fix (the status says which fix there is).
    bool waitingForFix() const { return state_ == State::Recording && fixPaused_; }
    int pointCount() const { return static_cast<int>(points_.size()); }
    /// Length of the recorded line (of the closed ring once closed), metres.
    double length_m() const;
    const std::vector<GeoPoint>& points() const { return points_; }
    /// One line for the operator: state, why it is paused, points and length.
    QString status() const;
    const Options& options() const { return o_; }

public slots:
    /// One robot position (WGS84) with its fix class.
    void addPosition(parkbot::GeoPoint position, parkbot::gnss::FixClass fix);
    /// The same from GPS_RAW_INT (lat/lon in degE7, fix_type per MAVLink GPS_FIX_TYPE).
    void addGpsRaw(const parkbot::comms::mavlink::msg::GpsRawInt& raw);

signals:
    /// Points, state or status changed.
    void changed();
    /// The closed ring, WGS84, first point not repeated at the end, in driving order.
    void ringClosed(const QList<parkbot::GeoPoint>& ring);

private:
    Point2 local(GeoPoint p) const { return frame_->toLocal2(p); }
    double segmentLength(std::size_t i) const;

    Options o_;
    State state_ = State::Idle;
    bool fixPaused_ = false;
    std::optional<gnss::FixClass> lastFix_;
    std::vector<GeoPoint> points_;
    std::optional<LocalFrame> frame_; ///< around the first point
};

/// FixClass of a MAVLink GPS_FIX_TYPE (0-1 none, 2-3 single, 4 DGPS, 5 RTK float, 6 RTK fixed).
gnss::FixClass fixClassFromGpsFixType(std::uint8_t fixType);

} // namespace parkbot::comms::station
