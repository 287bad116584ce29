#include "parkbot/ui/live/trial_recording.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/records/rows.hpp"
#include "parkbot/records/trial_recorder.hpp"
#include "parkbot/records/utc_time.hpp"

#include <QJsonDocument>

namespace parkbot::ui::live {

comms::station::TrialRecordHooks recordTrialsIn(records::TrialRecorder& recorder, const QString& softwareVersion,
                                                std::function<void(records::TrialHeader&)> describe)
{
    comms::station::TrialRecordHooks hooks;
    hooks.begin = [&recorder, version = softwareVersion.toStdString(), describe](const QString& fieldName,
                                                                                 const QString& geojson) -> qint64 {
        if (!recorder.isOpen())
            throw Error("the records database is not open");
        records::TrialHeader h;
        h.startedUtc = records::nowIsoUtc();
        h.fieldName = fieldName.toStdString();
        h.fieldGeoJson = geojson.toStdString();
        h.softwareVersion = version;
        if (describe)
            describe(h);
        const qint64 id = recorder.beginTrial(h);
        if (id == 0)
            throw Error(recorder.failure().toStdString());
        return id;
    };
    hooks.end = [&recorder](qint64, const QString& outcome, const QJsonObject& summary) {
        records::TrialEnd e;
        e.endedUtc = records::nowIsoUtc();
        e.outcome = outcome.toStdString();
        e.summaryJson = QJsonDocument(summary).toJson(QJsonDocument::Compact).toStdString();
        recorder.endTrial(e);
    };
    return hooks;
}

} // namespace parkbot::ui::live
