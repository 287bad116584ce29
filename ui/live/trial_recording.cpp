#include "parkbot/ui/live/trial_recording.hpp"

#include "parkbot/records/trial_rows.hpp"

#include <QDateTime>
#include <QJsonDocument>

namespace parkbot::ui::live {

namespace {
std::string nowUtc() { return QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString(); }
} // namespace

comms::station::TrialRecordHooks recordTrialsIn(records::Database& db, const QString& softwareVersion)
{
    comms::station::TrialRecordHooks hooks;
    hooks.begin = [&db, version = softwareVersion.toStdString()](const QString& fieldName, const QString& geojson) -> qint64 {
        return records::beginTrial(db, {nowUtc(), fieldName.toStdString(), geojson.toStdString(), version});
    };
    hooks.end = [&db](qint64 id, const QString& outcome, const QJsonObject& summary) {
        QJsonObject notes = summary;
        notes.insert(QStringLiteral("outcome"), outcome);
        records::endTrial(db, id, nowUtc(), QJsonDocument(notes).toJson(QJsonDocument::Compact).toStdString());
    };
    return hooks;
}

} // namespace parkbot::ui::live
