#pragma once
// What the replay's timeline marks (QtCore): one TimelineEvent per command sent, state change
// (mode, arming, the supervisor's stages), detection, pickup result, link drop and geofence
// hold of a trial, gathered from the records store. Each kind has a translated name and a
// letter (the timeline draws a distinct shape with the letter, never colour alone).
//
// Sources: commands(); events() of kind state / stage -> state change, link -> link drop,
// geofence (or any text naming the geofence), and a mode change to holding / HOLD (where the
// failsafes put the robot) -> geofence hold, status / operator / error ->
// message; detections() for detections and their pickups (the events table's detection and
// pickup rows repeat these and are skipped); and gaps of more than kTelemetryGap_us in the
// pose track, which are link drops whether or not the link said so.

#include "parkbot/records/trial_store.hpp"

#include <QCoreApplication>
#include <QString>

#include <vector>

namespace parkbot::ui::review {

enum class TimelineEventKind { Command, State, Detection, Pickup, LinkDrop, GeofenceHold, Message };
inline constexpr int kTimelineEventKindCount = 7;

struct TimelineEvent {
    qint64 t_us = 0; ///< µs since the UNIX epoch (UTC)
    TimelineEventKind kind = TimelineEventKind::Message;
    QString text;    ///< one line for the tooltip and the list
};

class TimelineEvents {
    Q_DECLARE_TR_FUNCTIONS(TimelineEvents)
public:
    /// A pose gap longer than this is a link drop (telemetry comes at 5..50 Hz).
    static constexpr qint64 kTelemetryGap_us = 3'000'000;

    /// Translated kind name ("command", "state change", ...).
    static QString kindName(TimelineEventKind kind);
    /// The single letter drawn in the kind's marker: C S D P L G M.
    static QChar kindLetter(TimelineEventKind kind);

    /// A recorded mode change into the hold mode ("robot 1: holding", "robot 1: HOLD").
    static bool isHoldMode(const QString& text);
    /// A recorded HEARTBEAT mode change ("robot N: <mode>", not armed / disarmed).
    static bool isModeChange(const QString& text);

    /// The trial's events in time order. track: the trial's pose track (for telemetry gaps);
    /// may be empty. Throws parkbot::Error from the store.
    static std::vector<TimelineEvent> collect(const records::TrialStore& store, records::TrialId id,
                                              const std::vector<records::TrialStore::TrackPoint>& track);
};

} // namespace parkbot::ui::review
