// parkbot ntrip URL [--user U] [--password P] [--gga LAT,LON] [--seconds N] [--out FILE] [--json]
//   receives corrections for N seconds and prints what `rtcm stats` prints plus diagnostics:
//   {"messages":{...},"crc_errors","bytes","types":{...},"bytes_per_s","base","baseline_m",
//    "warning","last_error","connections","reconnects"}
//   URL: ntrip://[USER:PASSWORD@]HOST[:PORT]/MOUNT (no MOUNT: print the source table), or a base
//   station without a caster: tcp://HOST:PORT, tcp://:PORT, udp://:PORT, serial:///dev/ttyUSB0?baud=N
#include "cli_support.hpp"
#include "command_registry.hpp"

#include "parkbot/comms/gnss/base_station_source.hpp"
#include "parkbot/comms/gnss/ntrip_client.hpp"
#include "parkbot/comms/gnss/rtcm_json.hpp"
#include "parkbot/core/error.hpp"
#include "parkbot/geo/point.hpp"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QTextStream>
#include <QThread>
#include <QTimer>

#include <memory>

namespace parkbot::cli {
namespace {

QJsonArray sourceTableJson(const gnss::SourceTable& t)
{
    QJsonArray streams;
    for (const gnss::SourceTableStream& s : t.streams) {
        QJsonObject o{{QStringLiteral("mountpoint"), QString::fromStdString(s.mountpoint)},
                      {QStringLiteral("format"), QString::fromStdString(s.format)},
                      {QStringLiteral("format_details"), QString::fromStdString(s.format_details)},
                      {QStringLiteral("nav_system"), QString::fromStdString(s.nav_system)},
                      {QStringLiteral("country"), QString::fromStdString(s.country)},
                      {QStringLiteral("nmea_required"), s.nmea_required},
                      {QStringLiteral("authentication"), QString::fromStdString(s.authentication)}};
        if (s.lat_deg && s.lon_deg) {
            o.insert(QStringLiteral("lat"), *s.lat_deg);
            o.insert(QStringLiteral("lon"), *s.lon_deg);
        }
        streams.append(o);
    }
    return streams;
}

struct Run {
    QByteArray sourceTable;
    QString failure;
    bool finished = false;
};

int ntrip(const QStringList& args)
{
    const QString command = QStringLiteral("ntrip");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Receives RTCM 3 corrections from an NTRIP caster (v1 or v2) or straight from a base station, "
        "for --seconds, and prints the counts of `parkbot rtcm stats` plus rates, ages, the base position and "
        "its distance to --gga, bytes/s and the last error. Reconnects with backoff when the link drops. "
        "URL: ntrip://[USER:PASSWORD@]HOST[:PORT]/MOUNT (no MOUNT: the caster's source table is printed), "
        "tcp://HOST:PORT, tcp://:PORT, udp://:PORT or serial:///dev/ttyUSB0?baud=N."));
    parser.addPositionalArgument(QStringLiteral("URL"), QStringLiteral("Caster or base station."));
    const QCommandLineOption user(QStringLiteral("user"), QStringLiteral("Caster user name."), QStringLiteral("U"));
    const QCommandLineOption password(QStringLiteral("password"), QStringLiteral("Caster password."), QStringLiteral("P"));
    const QCommandLineOption gga(QStringLiteral("gga"),
                                 QStringLiteral("Rover position in degrees: sent as GGA every 10 s, and the baseline to the base."),
                                 QStringLiteral("LAT,LON"));
    const QCommandLineOption seconds(QStringLiteral("seconds"), QStringLiteral("How long to receive (default 10)."),
                                     QStringLiteral("N"), QStringLiteral("10"));
    const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("Write the received stream to FILE."), QStringLiteral("FILE"));
    const QCommandLineOption version(QStringLiteral("ntrip-version"), QStringLiteral("NTRIP protocol version 1 or 2 (default 2)."),
                                     QStringLiteral("V"), QStringLiteral("2"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    parser.addOptions({user, password, gga, seconds, out, version, json});
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (parser.positionalArguments().size() != 1)
        return fail(command, QStringLiteral("expected one URL (see --help)"), kExitUsage);
    const QString url = parser.positionalArguments()[0];
    bool ok = false;
    const double durationS = toFiniteDouble(parser.value(seconds), &ok);
    if (!ok || durationS <= 0 || durationS > 7 * 86400)
        return fail(command, QStringLiteral("--seconds '%1': expected a positive number of seconds").arg(parser.value(seconds)), kExitUsage);
    const int ntripVersion = parser.value(version).toInt(&ok);
    if (!ok || (ntripVersion != 1 && ntripVersion != 2))
        return fail(command, QStringLiteral("--ntrip-version '%1': expected 1 or 2").arg(parser.value(version)), kExitUsage);
    std::optional<GeoPoint> rover;
    if (parser.isSet(gga)) {
        QString error;
        rover = parseLatLon(parser.value(gga), &error);
        if (!rover)
            return fail(command, QStringLiteral("--gga: ") + error, kExitUsage);
    }
    std::unique_ptr<QFile> outFile;
    if (parser.isSet(out)) {
        outFile = std::make_unique<QFile>(parser.value(out));
        if (!outFile->open(QIODevice::WriteOnly))
            return fail(command, parser.value(out) + QStringLiteral(": cannot write (") + outFile->errorString() + QLatin1Char(')'));
    }

    // The source lives on its own thread; this thread only collects its signals.
    std::unique_ptr<gnss::NtripClient> client;
    std::unique_ptr<gnss::BaseStationSource> base;
    QObject* source = nullptr;
    try {
        if (url.startsWith(QLatin1String("ntrip://")) || url.startsWith(QLatin1String("http://"))) {
            gnss::NtripClientConfig cfg;
            cfg.request = gnss::parseNtripUrl(url.toStdString());
            if (parser.isSet(user))
                cfg.request.user = parser.value(user).toStdString();
            if (parser.isSet(password))
                cfg.request.password = parser.value(password).toStdString();
            cfg.request.version = ntripVersion;
            if (rover)
                cfg.rover = gnss::Geodetic{rover->lat_deg, rover->lon_deg, 0.0};
            client = std::make_unique<gnss::NtripClient>(cfg);
            source = client.get();
        } else {
            base = std::make_unique<gnss::BaseStationSource>(comms::LinkUrl::parse(url.toStdString()));
            if (rover)
                base->setRoverPosition(rover->lat_deg, rover->lon_deg, 0.0);
            source = base.get();
        }
    } catch (const Error& e) {
        return fail(command, QString::fromUtf8(e.what()), kExitUsage);
    }

    QThread worker;
    worker.setObjectName(QStringLiteral("ntrip"));
    source->moveToThread(&worker);
    Run run;
    QObject ctx; // receiver in this thread: signals arrive queued
    auto onProblem = [](const QString& m) { progress(QStringLiteral("parkbot ntrip: ") + m); };
    auto onData = [&outFile](const QByteArray& b) {
        if (outFile)
            outFile->write(b);
    };
    if (client) {
        QObject::connect(client.get(), &gnss::NtripClient::problem, &ctx, onProblem);
        QObject::connect(client.get(), &gnss::NtripClient::streamData, &ctx, onData);
        QObject::connect(client.get(), &gnss::NtripClient::stateChanged, &ctx,
                         [](gnss::NtripClient::State st, const QString& m) {
                             if (st != gnss::NtripClient::State::Failed) // the final error line says it
                                 progress(QStringLiteral("parkbot ntrip: ") + m);
                         });
        QObject::connect(client.get(), &gnss::NtripClient::sourceTableReceived, &ctx,
                         [&run](const QByteArray& t) { run.sourceTable = t; });
        QObject::connect(client.get(), &gnss::NtripClient::failed, &ctx, [&run](const QString& m) {
            run.failure = m;
            QCoreApplication::exit(0);
        });
        QObject::connect(client.get(), &gnss::NtripClient::finished, &ctx, [&run] {
            run.finished = true;
            QCoreApplication::exit(0);
        });
    } else {
        QObject::connect(base.get(), &gnss::BaseStationSource::problem, &ctx, onProblem);
        QObject::connect(base.get(), &gnss::BaseStationSource::opened, &ctx, onProblem);
        QObject::connect(base.get(), &gnss::BaseStationSource::streamData, &ctx, onData);
    }
    worker.start();
    QMetaObject::invokeMethod(source, "start", Qt::QueuedConnection);
    QTimer::singleShot(static_cast<int>(durationS * 1000), &ctx, [] { QCoreApplication::exit(0); });
    QCoreApplication::exec();
    // Stop in the worker, then read the diagnostics once it is gone.
    QMetaObject::invokeMethod(source, "stop", Qt::BlockingQueuedConnection);
    worker.quit();
    worker.wait();
    QCoreApplication::processEvents(); // the last queued streamData
    if (outFile)
        outFile->close();

    const gnss::RtcmDiagnostics& d = client ? client->diagnostics() : base->diagnostics();
    const double now = client ? client->nowS() : base->nowS();
    QJsonObject o = gnss::rtcmDiagnosticsJson(d, now);
    o.insert(QStringLiteral("connections"), client ? client->connections() : base->connections());
    o.insert(QStringLiteral("reconnects"), client ? client->reconnects() : base->reconnects());
    const QString lastError = client ? client->lastError() : base->lastError();
    if (!lastError.isEmpty())
        o.insert(QStringLiteral("last_error"), lastError);
    if (!run.sourceTable.isEmpty()) {
        const auto t = gnss::parseSourceTable(std::string_view(run.sourceTable.constData(), static_cast<std::size_t>(run.sourceTable.size())));
        o.insert(QStringLiteral("sourcetable"), sourceTableJson(t));
    }
    if (parser.isSet(json)) {
        printJson(o);
    } else {
        QTextStream s(stdout);
        for (const auto& [type, st] : d.types())
            s << type << ": " << st.count << " (" << d.rate_hz(type, now) << " Hz, age " << d.age_s(type, now).value_or(-1) << " s)\n";
        s << "crc errors: " << d.counts().crc_errors << ", bytes: " << d.counts().bytes << ", bytes/s: " << d.bytesPerSecond(now) << '\n';
        if (!run.sourceTable.isEmpty())
            s << run.sourceTable;
    }
    if (!run.failure.isEmpty())
        return fail(command, run.failure);
    if (run.finished)
        return kExitOk;
    if (d.types().empty())
        return fail(command, QStringLiteral("%1: no RTCM 3 message within %2 s%3")
                                 .arg(url)
                                 .arg(durationS)
                                 .arg(lastError.isEmpty() ? QString() : QStringLiteral(" (") + lastError + QLatin1Char(')')));
    return kExitOk;
}

const CommandRegistration registration("ntrip", ntrip);

} // namespace
} // namespace parkbot::cli
