// parkbot sim textures SRC OUT [--tile PX] [--tiles N] [--texel M] [--json]
// Cuts the simulated camera's grass atlas (OUT/grass-atlas.jpg + .json) from the object-free
// parts of labelled photos (SRC/images, SRC/labels in YOLO format), and the photos' objects with
// alpha masks (OUT/litter-cutouts.png + .json) for synthetic positives. The committed atlas in
// resources/sim was made with: parkbot sim textures ../shared/data/images/grass-objects resources/sim
#include "cmd_sim_textures.hpp"

#include "cli_support.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/sim/atlas_builder.hpp"
#include "parkbot/sim/litter_cutouts.hpp"

#include <QFileInfo>

namespace parkbot::cli {

int simTextures(const QStringList& args)
{
    const QString command = QStringLiteral("sim textures");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Cuts the simulator's grass atlas from photos of lawns with labelled objects: squares clear of every "
        "YOLO box (SRC/labels/NAME.txt) and of black borders that look like grass, spread from lush to dry, a few "
        "crossed by hard shadows; and cuts the labelled objects out (GrabCut in their boxes) with alpha masks. Writes "
        "OUT/grass-atlas.jpg, OUT/grass-atlas.json, OUT/litter-cutouts.png and OUT/litter-cutouts.json; the same photos "
        "give the same files."));
    const QCommandLineOption tile(QStringLiteral("tile"), QStringLiteral("Tile side in photo pixels (default 128)."),
                                  QStringLiteral("PX"), QStringLiteral("128"));
    const QCommandLineOption tiles(QStringLiteral("tiles"), QStringLiteral("Tiles to keep (default 64)."),
                                   QStringLiteral("N"), QStringLiteral("64"));
    const QCommandLineOption texel(QStringLiteral("texel"),
                                   QStringLiteral("Ground size of one photo pixel, metres (default 0.003)."),
                                   QStringLiteral("M"), QStringLiteral("0.003"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    parser.addOptions({tile, tiles, texel, json});
    parser.addPositionalArgument(QStringLiteral("SRC"), QStringLiteral("Folder with images/ and labels/."));
    parser.addPositionalArgument(QStringLiteral("OUT"), QStringLiteral("Folder to write the atlas into."));
    int code = 0;
    if (!parseArgs(parser, command, args, &code))
        return code;
    if (parser.positionalArguments().size() != 2)
        return fail(command, QStringLiteral("expected SRC and OUT folders (see --help)"), kExitUsage);
    sim::AtlasBuildOptions options;
    bool ok = false;
    options.tileSize_px = parser.value(tile).toInt(&ok);
    if (!ok || options.tileSize_px < 32 || options.tileSize_px > 448)
        return fail(command, QStringLiteral("--tile: '%1' is not a size of 32..448 px").arg(parser.value(tile)), kExitUsage);
    options.maxTiles = parser.value(tiles).toInt(&ok);
    if (!ok || options.maxTiles < 8 || options.maxTiles > 1024)
        return fail(command, QStringLiteral("--tiles: '%1' is not a count of 8..1024").arg(parser.value(tiles)), kExitUsage);
    options.texel_m = toFiniteDouble(parser.value(texel), &ok);
    if (!ok || !(options.texel_m > 0.0005 && options.texel_m < 0.05))
        return fail(command, QStringLiteral("--texel: '%1' is not a size of 0.0005..0.05 m").arg(parser.value(texel)),
                    kExitUsage);
    const QString src = parser.positionalArguments()[0], out = parser.positionalArguments()[1];
    try {
        const sim::AtlasBuildReport r = sim::buildGrassAtlas(src.toStdString(), out.toStdString(), options);
        sim::CutoutBuildOptions cutOptions;
        cutOptions.texel_m = options.texel_m;
        const sim::CutoutBuildReport cuts = sim::buildLitterCutouts(src.toStdString(), out.toStdString(), cutOptions);
        if (parser.isSet(json)) {
            printJson({{QStringLiteral("image"), QFileInfo(QString::fromStdString(r.imagePath)).absoluteFilePath()},
                       {QStringLiteral("index"), QFileInfo(QString::fromStdString(r.indexPath)).absoluteFilePath()},
                       {QStringLiteral("photos"), r.photos},
                       {QStringLiteral("photos_used"), r.photosUsed},
                       {QStringLiteral("candidates"), r.candidates},
                       {QStringLiteral("tiles"), r.tiles},
                       {QStringLiteral("dry_tiles"), r.dryTiles},
                       {QStringLiteral("shadow_tiles"), r.shadowTiles},
                       {QStringLiteral("image_bytes"), r.imageBytes},
                       {QStringLiteral("cutouts"), cuts.cutouts},
                       {QStringLiteral("labelled_boxes"), cuts.boxes},
                       {QStringLiteral("cutouts_bytes"), cuts.sheetBytes}});
        } else {
            progress(QStringLiteral("wrote %1 (%2 tiles from %3 of %4 photos: %5 dry, %6 with a shadow edge; %7 bytes)")
                         .arg(QString::fromStdString(r.imagePath))
                         .arg(r.tiles)
                         .arg(r.photosUsed)
                         .arg(r.photos)
                         .arg(r.dryTiles)
                         .arg(r.shadowTiles)
                         .arg(r.imageBytes));
            progress(QStringLiteral("wrote %1 (%2 objects cut out of %3 labelled boxes; %4 bytes)")
                         .arg(QString::fromStdString(cuts.sheetPath))
                         .arg(cuts.cutouts)
                         .arg(cuts.boxes)
                         .arg(cuts.sheetBytes));
        }
    } catch (const Error& e) {
        return fail(command, QString::fromUtf8(e.what()));
    }
    return kExitOk;
}

} // namespace parkbot::cli
