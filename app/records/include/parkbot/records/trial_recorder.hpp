#pragma once
// The Qt face of recording (station GUI and `parkbot trial`): owns the RecordWriter thread on
// one records database and turns its failures into recordingFailed(QString), emitted on the
// recorder's thread. Row methods only hand rows to the writer (a mutex and a vector append:
// microseconds, never disk I/O), except recordCommand() and recordEvent(), which return only
// once the row is committed (commands before they are sent, events before they are shown).
//
// Recording never stops supervision: after a failure every method keeps returning at once
// (rows are dropped and counted) and the caller carries on; the operator sees the message.

#include "parkbot/records/record_writer.hpp"
#include "parkbot/records/rows.hpp"
#include "parkbot/records/sqlite_trial_store.hpp"

#include <QByteArray>
#include <QObject>
#include <QString>

#include <functional>
#include <memory>

namespace parkbot::records {

class TrialRecorder : public QObject {
    Q_OBJECT
public:
    struct Options {
        SqliteStoreOptions store;
        RecordWriter::Options writer;
    };

    explicit TrialRecorder(QObject* parent = nullptr);
    ~TrialRecorder() override;

    /// Opens (creating, migrating) the database and recovers interrupted trials. On failure
    /// (read-only file, not a database, no space) emits recordingFailed and returns false.
    bool open(const QString& path, const Options& options);
    bool open(const QString& path) { return open(path, Options{}); }
    bool isOpen() const { return writer_ != nullptr; }
    QString path() const { return path_; }
    /// Trials the open found interrupted (and marked so).
    const std::vector<TrialId>& recoveredTrials() const { return recovered_; }

    /// Starts a trial; 0 when not open or the database refused (recordingFailed emitted).
    TrialId beginTrial(const TrialHeader& header);
    /// Commits everything and completes the trial's row; false after a failure.
    bool endTrial(const TrialEnd& end);
    TrialId trialId() const { return writer_ ? writer_->trial() : 0; }
    bool isRecording() const { return trialId() != 0 && !hasFailed(); }
    bool hasFailed() const { return failedShown_ || (writer_ && writer_->failed()); }
    QString failure() const { return failure_; }

    // Streams: handed to the writer, committed within 100 ms.
    void recordFrame(Direction direction, std::int64_t t_us, std::uint32_t msgid, std::uint8_t sysid,
                     std::vector<std::uint8_t> bytes);
    void recordPose(const PoseRow& row);
    void recordClassification(const ClassificationRow& row);
    void recordDetection(const DetectionRow& row);
    void recordPickup(const PickupRow& row);
    void recordThumbnail(std::int64_t detectionId, std::vector<std::uint8_t> jpeg);
    void recordLinkStats(const LinkStatsRow& row);
    void recordGroundTruth(const GroundTruthRow& row);
    void recordCommandResult(const CommandResultRow& row);
    /// Durable: returns once committed (true) or once recording has failed (false).
    bool recordCommand(const CommandRow& row);
    bool recordEvent(const EventRow& row);
    /// Makes every row handed over so far durable (false after a failure).
    bool commitNow();
    /// For the GUI thread, which must not wait for a disk: hands the command (event) over and
    /// calls then(committed) on this recorder's thread once it is on the disk (or recording
    /// failed); the caller sends the command (shows the event) in then. Never blocks.
    void recordCommandThen(const CommandRow& row, std::function<void(bool committed)> then);
    void recordEventThen(const EventRow& row, std::function<void(bool committed)> then);
    /// Adds several rows at once (a decoded frame); durable when asked.
    bool recordBatch(RowBatch&& rows, bool durable);

    /// The writer (for statistics: committedRows, droppedRows); null when not open.
    RecordWriter* writer() const { return writer_.get(); }

public slots:
    /// Convenience slot for a timeline note by the operator (kind "operator", durable).
    void recordOperatorNote(const QString& text);

signals:
    /// Recording has stopped: the message says why and where (file, SQLite's reason).
    void recordingFailed(const QString& message);

private:
    void reportFailure(const QString& message);

    std::unique_ptr<RecordWriter> writer_;
    QString path_;
    QString failure_;
    bool failedShown_ = false;
    std::vector<TrialId> recovered_;
};

} // namespace parkbot::records
