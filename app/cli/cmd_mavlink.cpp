// parkbot mavlink decode FILE [--tlog] [--json] [--frames]
//   {"frames","by_id":{"0":n,...},"crc_errors","unknown_ids","signed"}
//   frames: every frame found (known and unknown ids); by_id counts them per message id;
//   crc_errors: candidate frames of a known id whose checksum failed; unknown_ids: frames
//   whose id Parkbot does not define (counted, passed on raw, never decoded); signed: frames
//   carrying a signature. --frames prints one JSON line per frame first (decoded fields for
//   known ids).
#include "cli_support.hpp"
#include "command_registry.hpp"

#include "parkbot/comms/mavlink/message_json.hpp"
#include "parkbot/comms/mavlink/parser.hpp"
#include "parkbot/comms/mavlink/registry.hpp"
#include "parkbot/comms/mavlink/tlog.hpp"
#include "parkbot/core/error.hpp"

#include <QFile>
#include <QJsonObject>
#include <QTextStream>

#include <cstdio>

namespace parkbot::cli {
namespace {

using namespace parkbot::comms::mavlink;

QJsonObject summaryJson(const ParserStats& s)
{
    QJsonObject byId;
    for (const auto& [id, n] : s.byId)
        byId.insert(QString::number(id), static_cast<qint64>(n));
    return {{QStringLiteral("frames"), static_cast<qint64>(s.frames)},
            {QStringLiteral("by_id"), byId},
            {QStringLiteral("crc_errors"), static_cast<qint64>(s.crcErrors)},
            {QStringLiteral("unknown_ids"), static_cast<qint64>(s.unknownIds)},
            {QStringLiteral("signed"), static_cast<qint64>(s.signedFrames)},
            {QStringLiteral("v1_frames"), static_cast<qint64>(s.framesV1)},
            {QStringLiteral("sequence_drops"), static_cast<qint64>(s.seqDrops)},
            {QStringLiteral("bytes_discarded"), static_cast<qint64>(s.bytesDiscarded)}};
}

void printFrame(const Parser::Parsed& p, std::uint64_t time_us, bool hasTime)
{
    nlohmann::json line{{"msgid", p.frame.msgid}, {"sysid", p.frame.sysid}, {"compid", p.frame.compid},
                        {"seq", p.frame.seq},     {"signed", p.frame.isSigned()}, {"known", p.known}};
    if (hasTime)
        line["t_us"] = time_us;
    if (p.known) {
        line["name"] = findMessageInfo(p.frame.msgid)->name;
        line["fields"] = payloadJson(p.frame.msgid, p.frame.payload);
    }
    std::fputs((line.dump() + "\n").c_str(), stdout);
}

int decodeCommand(const QStringList& args)
{
    const QString command = QStringLiteral("mavlink decode");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Counts the MAVLink 1/2 frames in a file: a raw byte stream, or with --tlog a tlog (8-byte big-endian "
        "microsecond timestamp before each frame, as QGroundControl writes). Garbage is skipped and counted."));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    const QCommandLineOption tlog(QStringLiteral("tlog"), QStringLiteral("The file is a tlog."));
    const QCommandLineOption frames(QStringLiteral("frames"),
                                    QStringLiteral("First print one JSON line per frame, fields decoded."));
    parser.addOptions({json, tlog, frames});
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Byte stream or tlog file."));
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (parser.positionalArguments().size() != 1)
        return fail(command, QStringLiteral("expected one FILE (see --help)"), kExitUsage);
    const QString path = parser.positionalArguments()[0];
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return fail(command, QStringLiteral("%1: cannot be read (%2)").arg(path, file.errorString()));
    const QByteArray data = file.readAll();
    const std::vector<std::uint8_t> bytes(data.begin(), data.end());

    ParserStats stats;
    if (parser.isSet(tlog)) {
        const TlogContents c = parseTlog(bytes);
        stats = c.stats;
        if (parser.isSet(frames))
            for (const TlogRecord& r : c.records)
                printFrame(r.parsed, r.unixTime_us, true);
    } else {
        Parser p;
        const bool print = parser.isSet(frames);
        const auto sink = [&](Parser::Parsed&& f) {
            if (print)
                printFrame(f, 0, false);
        };
        p.feed(bytes, sink);
        p.flush(sink);
        stats = p.stats();
    }
    // A non-empty file without a single frame is the wrong file, not an empty log.
    if (stats.frames == 0 && !bytes.empty())
        return fail(command, QStringLiteral("%1: no MAVLink frame in %2 bytes (%3)")
                                 .arg(path)
                                 .arg(bytes.size())
                                 .arg(parser.isSet(tlog) ? QStringLiteral("not a tlog? try without --tlog")
                                                         : QStringLiteral("not a MAVLink byte stream")));
    const QJsonObject summary = summaryJson(stats);
    if (parser.isSet(json)) {
        printJson(summary);
    } else {
        QTextStream out(stdout);
        out << stats.frames << " frames (" << stats.framesV1 << " MAVLink 1, " << stats.signedFrames << " signed), "
            << stats.crcErrors << " CRC errors, " << stats.unknownIds << " with unknown ids, " << stats.seqDrops
            << " lost by sequence\n";
        for (const auto& [id, n] : stats.byId) {
            const MessageInfo* info = findMessageInfo(id);
            out << "  " << id << ' ' << (info ? QString::fromStdString(info->name) : QStringLiteral("(unknown)")) << ": "
                << n << '\n';
        }
    }
    return kExitOk;
}

int mavlinkCommand(const QStringList& args)
{
    return dispatchSubcommand(QStringLiteral("mavlink"), args,
                              {{"decode", "parkbot mavlink decode FILE [--tlog] [--json] [--frames]", decodeCommand}});
}

const CommandRegistration registration("mavlink", mavlinkCommand);

} // namespace
} // namespace parkbot::cli
