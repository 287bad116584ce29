// parkbot sim world-image FIELD [--seed S] [--resolution M] [--margin M] --out FILE.png [--json]
// The simulated world as a georeferenced image (PNG/JPEG/TIFF + world file in WGS84), for the
// station's map background. Same field and seed as `parkbot-onboard --sim`: it lines up.
#include "cli_support.hpp"
#include "cmd_sim_textures.hpp"
#include "command_registry.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"
#include "parkbot/sim/world_image.hpp"

#include <QElapsedTimer>
#include <QFileInfo>

namespace parkbot::cli {
namespace {

int worldImage(const QStringList& args)
{
    const QString command = QStringLiteral("sim world-image");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Renders the simulated world of FIELD (lawn, gravel path, obstacles, tree canopies and their shadows; "
        "never the litter) from above as an image with a world file beside it (WGS84 degrees, EPSG:4326), "
        "for parkbot-station --background FILE. It lines up with the simulated robot for the same field "
        "and --seed."));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Seed of the simulated world (default 1)."),
                                  QStringLiteral("S"), QStringLiteral("1"));
    const QCommandLineOption resolution(QStringLiteral("resolution"),
                                        QStringLiteral("Ground size of one pixel, metres (default 0.1)."),
                                        QStringLiteral("M"), QStringLiteral("0.1"));
    const QCommandLineOption margin(QStringLiteral("margin"),
                                    QStringLiteral("Border drawn around the field, metres (default 6)."),
                                    QStringLiteral("M"), QStringLiteral("6"));
    const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("Image to write (.png, .jpg or .tif)."),
                                 QStringLiteral("FILE"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    parser.addOptions({seed, resolution, margin, out, json});
    parser.addPositionalArgument(QStringLiteral("FIELD"), QStringLiteral("Field file."));
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (parser.positionalArguments().size() != 1)
        return fail(command, QStringLiteral("expected one FIELD file (see --help)"), kExitUsage);
    if (!parser.isSet(out))
        return fail(command, QStringLiteral("--out FILE is required"), kExitUsage);
    bool ok = false;
    sim::WorldParameters wp;
    wp.seed = parser.value(seed).toULongLong(&ok);
    if (!ok)
        return fail(command, QStringLiteral("--seed: '%1' is not a non-negative integer").arg(parser.value(seed)), kExitUsage);
    sim::WorldImageOptions options;
    options.resolution_m = toFiniteDouble(parser.value(resolution), &ok);
    if (!ok)
        return fail(command, QStringLiteral("--resolution: '%1' is not a number").arg(parser.value(resolution)), kExitUsage);
    options.margin_m = toFiniteDouble(parser.value(margin), &ok);
    if (!ok)
        return fail(command, QStringLiteral("--margin: '%1' is not a number").arg(parser.value(margin)), kExitUsage);
    // The image shows no items: none are placed (their positions never change the lawn).
    wp.trashCount = 0;
    wp.distractorCount = 0;
    const QString file = parser.positionalArguments()[0];
    const QString outPath = parser.value(out);
    try {
        const FieldBuildResult loaded = loadFieldFile(file.toStdString());
        if (!loaded.ok()) {
            for (const Problem& p : loaded.problems)
                if (p.severity == Severity::Error)
                    return fail(command, file + QStringLiteral(": ") + QString::fromStdString(describe(p)));
            return fail(command, file + QStringLiteral(": no usable field"));
        }
        const Field& field = loaded.fields.front(); // the one parkbot-onboard --sim runs
        QElapsedTimer timer;
        timer.start();
        const sim::SimWorld world(field, wp);
        const sim::WorldImage image = sim::writeWorldImage(world, options, outPath.toStdString());
        const QString worldFile = QString::fromStdString(sim::worldFilePathFor(outPath.toStdString()));
        if (parser.isSet(json)) {
            printJson({{QStringLiteral("image"), QFileInfo(outPath).absoluteFilePath()},
                       {QStringLiteral("world_file"), QFileInfo(worldFile).absoluteFilePath()},
                       {QStringLiteral("crs"), QStringLiteral("EPSG:4326")},
                       {QStringLiteral("width_px"), image.bgr.cols},
                       {QStringLiteral("height_px"), image.bgr.rows},
                       {QStringLiteral("resolution_m"), image.resolution_m},
                       {QStringLiteral("field"), QString::fromStdString(field.name())},
                       {QStringLiteral("seed"), static_cast<qint64>(wp.seed)},
                       {QStringLiteral("render_ms"), static_cast<qint64>(timer.elapsed())}});
        } else {
            progress(QStringLiteral("wrote %1 (%2 x %3 px, %4 m/px) and %5 (WGS84)")
                         .arg(outPath)
                         .arg(image.bgr.cols)
                         .arg(image.bgr.rows)
                         .arg(image.resolution_m)
                         .arg(worldFile));
        }
    } catch (const Error& e) {
        return fail(command, QString::fromUtf8(e.what()));
    }
    return kExitOk;
}

int simCommand(const QStringList& args)
{
    return dispatchSubcommand(
        QStringLiteral("sim"), args,
        {{"world-image", "parkbot sim world-image FIELD [--seed S] [--resolution M] [--margin M] --out FILE.png [--json]",
          worldImage},
         {"textures", "parkbot sim textures SRC OUT [--tile PX] [--tiles N] [--texel M] [--json]", simTextures}});
}

const CommandRegistration registration("sim", simCommand);

} // namespace
} // namespace parkbot::cli
