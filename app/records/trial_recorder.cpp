#include "parkbot/records/trial_recorder.hpp"

#include "parkbot/records/utc_time.hpp"

#include <QMetaObject>
#include <QPointer>

namespace parkbot::records {

TrialRecorder::TrialRecorder(QObject* parent)
    : QObject(parent)
{
}

TrialRecorder::~TrialRecorder() = default;

void TrialRecorder::reportFailure(const QString& message)
{
    if (failedShown_)
        return;
    failedShown_ = true;
    failure_ = message;
    emit recordingFailed(message);
}

bool TrialRecorder::open(const QString& path, const Options& options)
{
    path_ = path;
    failedShown_ = false;
    failure_.clear();
    try {
        auto store = std::make_unique<SqliteTrialStore>(path.toStdString(), options.store);
        recovered_ = store->recoveredOnOpen();
        writer_ = std::make_unique<RecordWriter>(std::move(store), options.writer);
    } catch (const std::exception& e) {
        writer_.reset();
        reportFailure(tr("Recording is off: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    QPointer<TrialRecorder> self(this);
    writer_->setFailureHandler([self](const std::string& message) {
        // On the writer thread: the signal goes out on the recorder's thread.
        const QString text = QString::fromStdString(message);
        QMetaObject::invokeMethod(
            self.data(),
            [self, text] {
                if (self)
                    self->reportFailure(tr("Recording stopped, supervision continues: %1").arg(text));
            },
            Qt::QueuedConnection);
    });
    return true;
}

TrialId TrialRecorder::beginTrial(const TrialHeader& header)
{
    if (!writer_ || writer_->failed())
        return 0;
    return writer_->beginTrial(header);
}

bool TrialRecorder::endTrial(const TrialEnd& end) { return writer_ && writer_->endTrial(end); }

void TrialRecorder::recordFrame(Direction direction, std::int64_t t_us, std::uint32_t msgid, std::uint8_t sysid,
                                std::vector<std::uint8_t> bytes)
{
    if (writer_)
        writer_->add(FrameRow{t_us, direction, msgid, sysid, std::move(bytes)});
}

void TrialRecorder::recordPose(const PoseRow& row)
{
    if (writer_)
        writer_->add(row);
}
void TrialRecorder::recordClassification(const ClassificationRow& row)
{
    if (writer_)
        writer_->add(row);
}
void TrialRecorder::recordDetection(const DetectionRow& row)
{
    if (writer_)
        writer_->add(row);
}
void TrialRecorder::recordPickup(const PickupRow& row)
{
    if (writer_)
        writer_->add(row);
}
void TrialRecorder::recordThumbnail(std::int64_t detectionId, std::vector<std::uint8_t> jpeg)
{
    if (writer_)
        writer_->add(ThumbnailRow{detectionId, std::move(jpeg)});
}
void TrialRecorder::recordLinkStats(const LinkStatsRow& row)
{
    if (writer_)
        writer_->add(row);
}
void TrialRecorder::recordGroundTruth(const GroundTruthRow& row)
{
    if (writer_)
        writer_->add(row);
}
void TrialRecorder::recordCommandResult(const CommandResultRow& row)
{
    if (writer_)
        writer_->add(row);
}

bool TrialRecorder::recordCommand(const CommandRow& row)
{
    if (!writer_)
        return false;
    writer_->add(row);
    return writer_->commitNow();
}

bool TrialRecorder::recordEvent(const EventRow& row)
{
    if (!writer_)
        return false;
    writer_->add(row);
    return writer_->commitNow();
}

bool TrialRecorder::commitNow() { return writer_ && writer_->commitNow(); }

namespace {
/// then(committed), later, on recorder's thread (not at all once the recorder is gone).
std::function<void(bool)> onThread(TrialRecorder* recorder, std::function<void(bool)> then)
{
    QPointer<TrialRecorder> self(recorder);
    return [self, then = std::move(then)](bool committed) {
        QMetaObject::invokeMethod(
            self.data(),
            [self, then, committed] {
                if (self)
                    then(committed);
            },
            Qt::QueuedConnection);
    };
}
} // namespace

void TrialRecorder::recordCommandThen(const CommandRow& row, std::function<void(bool committed)> then)
{
    if (!writer_) {
        QMetaObject::invokeMethod(this, [then] { then(false); }, Qt::QueuedConnection);
        return;
    }
    writer_->add(row);
    writer_->commitAsync(onThread(this, std::move(then)));
}

void TrialRecorder::recordEventThen(const EventRow& row, std::function<void(bool committed)> then)
{
    if (!writer_) {
        QMetaObject::invokeMethod(this, [then] { then(false); }, Qt::QueuedConnection);
        return;
    }
    writer_->add(row);
    writer_->commitAsync(onThread(this, std::move(then)));
}

bool TrialRecorder::recordBatch(RowBatch&& rows, bool durable)
{
    if (!writer_)
        return false;
    for (auto& r : rows.frames)
        writer_->add(std::move(r));
    for (auto& r : rows.poses)
        writer_->add(std::move(r));
    for (auto& r : rows.classifications)
        writer_->add(std::move(r));
    for (auto& r : rows.detections)
        writer_->add(std::move(r));
    for (auto& r : rows.pickups)
        writer_->add(std::move(r));
    for (auto& r : rows.thumbnails)
        writer_->add(std::move(r));
    for (auto& r : rows.commands)
        writer_->add(std::move(r));
    for (auto& r : rows.commandResults)
        writer_->add(std::move(r));
    for (auto& r : rows.events)
        writer_->add(std::move(r));
    for (auto& r : rows.linkStats)
        writer_->add(std::move(r));
    for (auto& r : rows.groundTruth)
        writer_->add(std::move(r));
    return durable ? writer_->commitNow() : !writer_->failed();
}

void TrialRecorder::recordOperatorNote(const QString& text)
{
    recordEvent(EventRow{nowUtcMicros(), "operator", 6, text.toStdString()});
}

} // namespace parkbot::records
