#include "parkbot/ui/review/timeline_events.hpp"
#include "parkbot/ui/local_number.hpp"

#include <algorithm>
#include <limits>

namespace parkbot::ui::review {

QString TimelineEvents::kindName(TimelineEventKind kind)
{
    switch (kind) {
    case TimelineEventKind::Command: return tr("command");
    case TimelineEventKind::State: return tr("state change");
    case TimelineEventKind::Detection: return tr("detection");
    case TimelineEventKind::Pickup: return tr("pickup");
    case TimelineEventKind::LinkDrop: return tr("link drop");
    case TimelineEventKind::GeofenceHold: return tr("geofence hold");
    case TimelineEventKind::Message: return tr("message");
    }
    return {};
}

QChar TimelineEvents::kindLetter(TimelineEventKind kind)
{
    // Letters stay the same in every language: they are the legend's key, like map symbols.
    switch (kind) {
    case TimelineEventKind::Command: return QLatin1Char('C');
    case TimelineEventKind::State: return QLatin1Char('S');
    case TimelineEventKind::Detection: return QLatin1Char('D');
    case TimelineEventKind::Pickup: return QLatin1Char('P');
    case TimelineEventKind::LinkDrop: return QLatin1Char('L');
    case TimelineEventKind::GeofenceHold: return QLatin1Char('G');
    case TimelineEventKind::Message: return QLatin1Char('M');
    }
    return QLatin1Char('?');
}

bool TimelineEvents::isHoldMode(const QString& text)
{
    // HEARTBEAT mode changes as the records decode them: "robot 1: holding" (Parkbot's mission
    // state, what its failsafes such as the geofence switch to), "robot 1: HOLD" (ArduPilot Rover).
    return text.endsWith(QLatin1String(": holding")) || text.endsWith(QLatin1String(": HOLD"));
}

bool TimelineEvents::isModeChange(const QString& text)
{
    return text.startsWith(QLatin1String("robot ")) && !text.endsWith(QLatin1String(": armed")) && !text.endsWith(QLatin1String(": disarmed"));
}

std::vector<TimelineEvent> TimelineEvents::collect(const records::TrialStore& store, records::TrialId id,
                                                   const std::vector<records::TrialStore::TrackPoint>& track)
{
    std::vector<TimelineEvent> out;
    for (const auto& c : store.commands(id)) {
        QString text = tr("Command %1 (%2)").arg(QString::fromStdString(c.row.name), QString::fromStdString(c.row.source));
        if (c.result)
            text += c.result->acked ? tr(": acknowledged, result %1, %2 s").arg(c.result->result).arg(decimal(c.result->latency_s, 2))
                                    : tr(": no acknowledgement after %n resends", nullptr, c.result->resends);
        out.push_back({c.row.t_us, TimelineEventKind::Command, text});
    }
    constexpr std::int64_t kAll = std::numeric_limits<std::int64_t>::max();
    for (const auto& e : store.events(id, std::numeric_limits<std::int64_t>::min(), kAll)) {
        const QString text = QString::fromStdString(e.text);
        TimelineEventKind kind = TimelineEventKind::Message;
        if (e.kind == "detection" || e.kind == "pickup")
            continue; // from detections() below, with their outcome
        if (e.kind == "geofence" || text.contains(QLatin1String("geofence"), Qt::CaseInsensitive) || isHoldMode(text))
            kind = TimelineEventKind::GeofenceHold;
        else if (e.kind == "state" || e.kind == "stage")
            kind = TimelineEventKind::State;
        else if (e.kind == "link")
            kind = TimelineEventKind::LinkDrop;
        out.push_back({e.t_us, kind, text});
    }
    for (const auto& d : store.detections(id)) {
        out.push_back({d.row.t_us, TimelineEventKind::Detection,
                       tr("Detection %1, p(trash) %2").arg(d.row.detectionId).arg(decimal(d.row.confidence, 2))});
        if (d.pickup_t_us)
            out.push_back({*d.pickup_t_us, TimelineEventKind::Pickup,
                           tr("Pickup of detection %1: %2").arg(d.row.detectionId).arg(QString::fromStdString(d.outcome))});
    }
    for (std::size_t i = 1; i < track.size(); ++i) {
        const qint64 gap = track[i].t_us - track[i - 1].t_us;
        if (gap > kTelemetryGap_us)
            out.push_back({track[i - 1].t_us, TimelineEventKind::LinkDrop, tr("No telemetry for %1 s").arg(decimal(double(gap) / 1e6, 1))});
    }
    std::stable_sort(out.begin(), out.end(), [](const TimelineEvent& a, const TimelineEvent& b) { return a.t_us < b.t_us; });
    return out;
}

} // namespace parkbot::ui::review
