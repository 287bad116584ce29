#include "parkbot/ui/live/trial_recording.hpp"

#include "parkbot/records/trial_thresholds.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/records/plan_record.hpp"
#include "parkbot/records/record_writer.hpp"
#include "parkbot/records/rows.hpp"
#include "parkbot/records/trial_store.hpp"
#include "parkbot/records/trial_recorder.hpp"
#include "parkbot/records/utc_time.hpp"

#include "parkbot/perception/decision_rule.hpp"

#include <QJsonDocument>
#include <QJsonObject>

#ifdef Q_OS_UNIX
#include <pwd.h>
#include <unistd.h>
#endif

namespace parkbot::ui::live {

QString operatorUserName()
{
    // The login name the station runs under (USER on Unix, USERNAME on Windows).
    for (const char* name : {"USER", "LOGNAME", "USERNAME"}) {
        const QString v = qEnvironmentVariable(name);
        if (!v.isEmpty())
            return v;
    }
#ifdef Q_OS_UNIX
    if (const passwd* pw = ::getpwuid(::geteuid())) // a service or container without USER
        return QString::fromLocal8Bit(pw->pw_name);
#endif
    return {};
}

QString thresholdsJson(const perception::DecisionParameters& d)
{
    return QString::fromUtf8(QJsonDocument(records::thresholdsObject(d)).toJson(QJsonDocument::Compact));
}

comms::station::TrialRecordHooks recordTrialsIn(records::TrialRecorder& recorder, const QString& softwareVersion,
                                                std::function<void(records::TrialHeader&)> describe,
                                                const comms::station::RunController* plans)
{
    comms::station::TrialRecordHooks hooks;
    hooks.begin = [&recorder, version = softwareVersion.toStdString(), describe, plans](const QString& fieldName,
                                                                                        const QString& geojson) -> qint64 {
        if (!recorder.isOpen())
            throw Error("the records database is not open");
        records::TrialHeader h;
        h.startedUtc = records::nowIsoUtc();
        h.fieldName = fieldName.toStdString();
        h.fieldGeoJson = geojson.toStdString();
        h.softwareVersion = version;
        h.operatorName = operatorUserName().toStdString();
        h.thresholdsJson = thresholdsJson().toStdString();
        if (describe)
            describe(h);
        if (plans && plans->stationPlan() && plans->plannedField() && recorder.writer())
            recorder.writer()->withStore([&](records::TrialStore& s) {
                if (h.fieldVersionId == 0)
                    h.fieldVersionId = s.fieldVersionFor(h.fieldName, h.fieldGeoJson, plans->plannedField()->area_m2());
                h.planId = s.planFor(records::planRecordFor(*plans->plannedField(), *plans->stationPlan(),
                                                            plans->plannedParams(), h.fieldVersionId));
            });
        const qint64 id = recorder.beginTrial(h);
        if (id == 0)
            throw Error(recorder.failure().toStdString());
        return id;
    };
    hooks.end = [&recorder](qint64, const QString& outcome, const QJsonObject& summary) {
        records::TrialEnd e;
        e.endedUtc = records::nowIsoUtc();
        e.outcome = outcome.toStdString();
        e.error = summary.value(QStringLiteral("error")).toString().toStdString();
        e.summaryJson = QJsonDocument(summary).toJson(QJsonDocument::Compact).toStdString();
        recorder.endTrial(e);
    };
    return hooks;
}

} // namespace parkbot::ui::live
