#include "parkbot/ui/review/replay_controller.hpp"

#include "parkbot/ui/livemap/detection_layer.hpp"
#include "parkbot/ui/livemap/robot_layer.hpp"
#include "parkbot/ui/livemap/trail_layer.hpp"
#include "parkbot/ui/map/map_view.hpp"
#include "parkbot/ui/models/field_draft.hpp"
#include "parkbot/ui/models/field_files.hpp"
#include "parkbot/ui/tools/field_layer.hpp"

#include <QImage>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <exception>

namespace parkbot::ui::review {

namespace {

GeoPoint geo(double lat, double lon) { return GeoPoint{lat, lon, 0.0}; }

/// Keeps the points at least minSpacing_m from the last kept one (and the last point): the
/// polyline through them is within minSpacing_m of the full one. Local equirectangular
/// distances, exact to far below a millimetre over a few centimetres.
std::vector<records::TrialStore::TrackPoint> thinTrack(const std::vector<records::TrialStore::TrackPoint>& track, double minSpacing_m)
{
    std::vector<records::TrialStore::TrackPoint> out;
    if (track.empty())
        return out;
    constexpr double kMetresPerDegree = 111'320.0;
    const double lonScale = std::cos(track.front().lat_deg * M_PI / 180.0);
    const double min2 = minSpacing_m * minSpacing_m;
    out.push_back(track.front());
    for (std::size_t i = 1; i < track.size(); ++i) {
        const double dy = (track[i].lat_deg - out.back().lat_deg) * kMetresPerDegree;
        const double dx = (track[i].lon_deg - out.back().lon_deg) * kMetresPerDegree * lonScale;
        if (dx * dx + dy * dy >= min2 || i + 1 == track.size())
            out.push_back(track[i]);
    }
    return out;
}

} // namespace

ReplayController::ReplayController(map::MapView* view, QObject* parent)
    : QObject(parent)
    , view_(view)
{
    draft_ = new models::FieldDraft(view->frame().origin(), this);
    field_ = new tools::FieldLayer(draft_, view->frame());
    trail_ = new livemap::TrailLayer(view->frame());
    detections_ = new livemap::DetectionLayer(view->frame());
    robot_ = new livemap::RobotLayer(view->frame());
    for (map::MapLayer* l : std::initializer_list<map::MapLayer*>{field_, trail_, detections_, robot_})
        view->addLayer(l);
    connect(&clock_, &ReplayClock::timeChanged, this, &ReplayController::showTime);
}

ReplayController::~ReplayController()
{
    // The layers belong to the view's scene: take ours off the map (the field layer points at
    // our draft). When the view went first, its scene deleted them already.
    if (view_)
        for (map::MapLayer* l : std::initializer_list<map::MapLayer*>{robot_, detections_, trail_, field_})
            view_->removeLayer(l);
}

void ReplayController::fail(const QString& text, QString* error)
{
    close();
    if (error)
        *error = text;
    emit errorOccurred(text);
}

bool ReplayController::open(const records::TrialStore& store, records::TrialId id, QString* error)
{
    close();
    try {
        const auto row = store.trial(id);
        if (!row) {
            fail(tr("Trial %1 is not in the records database (deleted?)").arg(id), error);
            return false;
        }
        const auto span = store.timeSpan(id);
        if (!span) {
            fail(tr("Trial %1 has no recorded rows to replay").arg(id), error);
            return false;
        }
        track_ = store.track(id, span->first, span->second);
        trailTrack_ = thinTrack(track_, livemap::TrailLayer::kMinTolerance_m);
        detectionRows_ = store.detections(id, false);
        std::stable_sort(detectionRows_.begin(), detectionRows_.end(),
                         [](const auto& a, const auto& b) { return a.row.t_us < b.row.t_us; });
        events_ = TimelineEvents::collect(store, id, track_);
        for (const TimelineEvent& e : events_) {
            if (e.kind == TimelineEventKind::GeofenceHold)
                holds_.push_back({e.t_us, true, TimelineEvents::isHoldMode(e.text) ? tr("holding") : e.text});
            else if (e.kind == TimelineEventKind::State && TimelineEvents::isModeChange(e.text))
                holds_.push_back({e.t_us, false, {}});
        }
        trial_ = *row;
        store_ = &store;
        id_ = id;

        // The field as recorded with the trial; a field that no longer parses still replays.
        fieldProblem_.clear();
        std::optional<GeoPoint> origin;
        if (!trial_.fieldGeoJson.empty()) {
            const models::OpenedField f = models::FieldFiles::fromGeoJson(trial_.fieldGeoJson, tr("the field of trial %1").arg(id));
            if (f.ok) {
                draft_->setState(f.state);
                origin = f.state.origin;
            } else {
                fieldProblem_ = f.error;
            }
        } else {
            fieldProblem_ = tr("No field was recorded with this trial.");
        }
        if (!origin && !track_.empty())
            origin = geo(track_.front().lat_deg, track_.front().lon_deg);
        if (origin && view_)
            view_->setOrigin(*origin);

        // What the whole trial covers: the field's extent and the track's lat/lon box.
        sceneRect_ = field_->sceneExtent();
        if (!track_.empty() && view_) {
            double lat0 = track_.front().lat_deg, lat1 = lat0, lon0 = track_.front().lon_deg, lon1 = lon0;
            for (const auto& p : track_) {
                lat0 = std::min(lat0, p.lat_deg);
                lat1 = std::max(lat1, p.lat_deg);
                lon0 = std::min(lon0, p.lon_deg);
                lon1 = std::max(lon1, p.lon_deg);
            }
            const QRectF box = QRectF(view_->frame().toScene(geo(lat1, lon0)), view_->frame().toScene(geo(lat0, lon1))).normalized();
            sceneRect_ = sceneRect_.isEmpty() ? box : sceneRect_.united(box);
        }
        reportedSeekError_ = false;
        emit opened(id);
        clock_.setSpan(span->first, span->second); // emits timeChanged(start): the first frame
        return true;
    } catch (const std::exception& e) {
        fail(tr("Could not open trial %1 for replay: %2").arg(id).arg(QString::fromUtf8(e.what())), error);
        return false;
    }
}

void ReplayController::close()
{
    const bool wasOpen = store_ != nullptr;
    store_ = nullptr;
    id_ = 0;
    trial_ = {};
    track_.clear();
    track_.shrink_to_fit();
    trailTrack_.clear();
    trailTrack_.shrink_to_fit();
    detectionRows_.clear();
    events_.clear();
    holds_.clear();
    pose_.reset();
    trailShown_ = trailTarget_ = detectionsShown_ = pickupsShown_ = 0;
    sceneRect_ = {};
    fieldProblem_.clear();
    clock_.clearSpan();
    trail_->clear();
    detections_->clear();
    robot_->clearPose();
    robot_->setHold(false);
    draft_->setState({});
    if (wasOpen)
        emit closed();
}

void ReplayController::showTime(qint64 t_us)
{
    if (!store_)
        return;
    try {
        pose_ = store_->poseAt(id_, t_us);
    } catch (const std::exception& e) {
        // Report once per trial: at 60 Hz a broken database would flood the messages.
        if (!reportedSeekError_)
            emit errorOccurred(tr("Replay of trial %1 could not read the pose at this time: %2").arg(id_).arg(QString::fromUtf8(e.what())));
        reportedSeekError_ = true;
        pose_.reset();
    }
    if (pose_)
        robot_->setPose(GeoPoint{pose_->lat_deg, pose_->lon_deg, pose_->alt_m}, pose_->heading_deg, pose_->hAcc_m.value_or(0.0));
    else
        robot_->clearPose();
    updateHold(t_us);
    updateTrail(t_us);
    updateDetections(t_us);
    emit timeShown(t_us);
}

void ReplayController::updateTrail(qint64 t_us)
{
    // The trail holds the points at or before t: forward, append the new ones; back, start afresh.
    const auto end = std::upper_bound(trailTrack_.begin(), trailTrack_.end(), t_us,
                                      [](qint64 t, const records::TrialStore::TrackPoint& p) { return t < p.t_us; });
    trailTarget_ = static_cast<std::size_t>(end - trailTrack_.begin());
    if (trailTarget_ < trailShown_) {
        trail_->clear();
        trailShown_ = 0;
    }
    extendTrail();
}

void ReplayController::extendTrail()
{
    const qint64 t0 = clock_.start_us();
    const std::size_t until = std::min(trailTarget_, trailShown_ + kTrailSlice);
    for (std::size_t i = trailShown_; i < until; ++i)
        trail_->append(geo(trailTrack_[i].lat_deg, trailTrack_[i].lon_deg), double(trailTrack_[i].t_us - t0) / 1e6);
    trailShown_ = until;
    if (trailShown_ < trailTarget_ && !trailScheduled_) {
        // The rest in the next turn of the event loop: paints and input come in between.
        trailScheduled_ = true;
        QTimer::singleShot(0, this, [this] {
            trailScheduled_ = false;
            if (store_)
                extendTrail();
        });
    }
}

void ReplayController::updateHold(qint64 t_us)
{
    const auto after = std::upper_bound(holds_.begin(), holds_.end(), t_us, [](qint64 t, const HoldChange& h) { return t < h.t_us; });
    if (after == holds_.begin()) {
        if (robot_->isHeld())
            robot_->setHold(false);
        return;
    }
    const HoldChange& h = *(after - 1);
    if (h.held != robot_->isHeld() || h.reason != robot_->holdReason())
        robot_->setHold(h.held, h.reason);
}

void ReplayController::updateDetections(qint64 t_us)
{
    std::size_t nDet = 0, nPick = 0;
    for (const auto& d : detectionRows_) {
        if (d.row.t_us > t_us)
            break;
        ++nDet;
        if (d.pickup_t_us && *d.pickup_t_us <= t_us)
            ++nPick;
    }
    if (nDet == detectionsShown_ && nPick == pickupsShown_)
        return;
    // Few per trial (tens): redraw them all rather than track what changed.
    detections_->clear();
    const qint64 t0 = clock_.start_us();
    for (std::size_t i = 0; i < nDet; ++i) {
        const auto& d = detectionRows_[i];
        const auto detId = static_cast<quint32>(d.row.detectionId);
        QImage thumb;
        if (d.hasThumbnail) {
            try {
                const std::vector<std::uint8_t> jpeg = store_->thumbnail(id_, d.row.detectionId);
                thumb.loadFromData(jpeg.data(), static_cast<int>(jpeg.size()), "JPEG");
            } catch (const std::exception&) {
                // the marker still shows; its tooltip goes without the picture
            }
        }
        detections_->addDetection(detId, double(d.row.t_us - t0) / 1e6, geo(d.row.lat_deg, d.row.lon_deg), d.row.confidence, thumb);
        if (d.pickup_t_us && *d.pickup_t_us <= t_us)
            detections_->addPickupResult(detId, double(*d.pickup_t_us - t0) / 1e6, geo(d.row.lat_deg, d.row.lon_deg), d.outcome == "picked");
    }
    detectionsShown_ = nDet;
    pickupsShown_ = nPick;
}

void ReplayController::fitToTrial()
{
    if (view_ && !sceneRect_.isEmpty())
        view_->fitSceneRect(sceneRect_);
}

} // namespace parkbot::ui::review
