#include "parkbot/ui/map/world_file.hpp"

#include "parkbot/core/error.hpp"

#include <GeographicLib/UTMUPS.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

#include <cmath>

namespace parkbot::ui::map {

WorldFile parseWorldFile(const QString& text, const QString& fileName)
{
    const QStringList lines = text.split(QLatin1Char('\n'));
    double v[6] = {};
    int found = 0;
    static const char* const kNames[6] = {"A (pixel width)", "D (row rotation)", "B (column rotation)",
                                          "E (pixel height)", "C (x of the first pixel)", "F (y of the first pixel)"};
    int lineNo = 0;
    for (const QString& raw : lines) {
        ++lineNo;
        const QString line = raw.trimmed();
        if (line.isEmpty())
            continue;
        if (found == 6)
            throw Error("world file " + fileName.toStdString() + " line " + std::to_string(lineNo)
                        + ": more than six numbers (a world file has exactly A D B E C F)");
        bool ok = false;
        const double x = line.toDouble(&ok);
        if (!ok || !std::isfinite(x))
            throw Error("world file " + fileName.toStdString() + " line " + std::to_string(lineNo) + ": '"
                        + line.left(40).toStdString() + "' is not a number (expected " + kNames[found] + ")");
        v[found++] = x;
    }
    if (found < 6)
        throw Error("world file " + fileName.toStdString() + " line " + std::to_string(lineNo) + ": ends after "
                    + std::to_string(found) + " numbers; missing " + kNames[found]);
    WorldFile w{v[0], v[1], v[2], v[3], v[4], v[5]};
    if (std::abs(w.a * w.e - w.b * w.d) < 1e-30)
        throw Error("world file " + fileName.toStdString()
                    + " lines 1-4: the pixel size is zero or degenerate (A*E - B*D = 0)");
    return w;
}

WorldFile readWorldFile(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        throw Error("world file " + path.toStdString() + ": cannot read: " + file.errorString().toStdString());
    return parseWorldFile(QString::fromUtf8(file.readAll()), path);
}

std::optional<ImageCrs> ImageCrs::parse(const QString& text, QString* error)
{
    QString t = text.trimmed().toLower();
    t.remove(QLatin1Char(' '));
    t.remove(QLatin1Char('_'));
    if (t.startsWith(QLatin1String("epsg:")))
        t = t.mid(5);
    ImageCrs crs;
    if (t == QLatin1String("4326") || t == QLatin1String("wgs84") || t == QLatin1String("crs84"))
        return crs;
    bool ok = false;
    const int code = t.toInt(&ok);
    if (ok && ((code > 32600 && code <= 32660) || (code > 32700 && code <= 32760))) {
        crs.kind = Kind::Utm;
        crs.north = code < 32700;
        crs.zone = code % 100;
        return crs;
    }
    static const QRegularExpression utm(QStringLiteral("^(?:utm)?(?:zone)?(\\d{1,2})([ns])$"));
    const QRegularExpressionMatch m = utm.match(t);
    if (m.hasMatch()) {
        const int zone = m.captured(1).toInt();
        if (zone >= 1 && zone <= 60) {
            crs.kind = Kind::Utm;
            crs.zone = zone;
            crs.north = m.captured(2) == QLatin1String("n");
            return crs;
        }
    }
    if (error)
        *error = QStringLiteral("'%1' is not a coordinate system this map knows: use EPSG:4326 (WGS84 degrees), "
                                "EPSG:326zz / EPSG:327zz or 'UTM 32N' (UTM zone zz north / south)")
                     .arg(text);
    return std::nullopt;
}

QString ImageCrs::epsg() const
{
    if (kind == Kind::Wgs84)
        return QStringLiteral("EPSG:4326");
    return QStringLiteral("EPSG:%1").arg((north ? 32600 : 32700) + zone);
}

QString ImageCrs::displayName() const
{
    if (kind == Kind::Wgs84)
        return QStringLiteral("WGS84 degrees");
    return QStringLiteral("UTM zone %1%2").arg(zone).arg(north ? QLatin1Char('N') : QLatin1Char('S'));
}

std::optional<ImageCrs> guessCrs(const WorldFile& w)
{
    if (std::abs(w.c) <= 180.0 && std::abs(w.f) <= 90.0 && std::abs(w.a) < 0.01 && std::abs(w.e) < 0.01)
        return ImageCrs{};
    return std::nullopt;
}

QString findWorldFile(const QString& imagePath)
{
    const QFileInfo info(imagePath);
    const QString suffix = info.suffix().toLower();
    QStringList exts;
    if (suffix == QLatin1String("png"))
        exts << QStringLiteral("pgw");
    else if (suffix == QLatin1String("jpg") || suffix == QLatin1String("jpeg"))
        exts << QStringLiteral("jgw");
    else if (suffix == QLatin1String("tif") || suffix == QLatin1String("tiff"))
        exts << QStringLiteral("tfw");
    else if (suffix == QLatin1String("gif"))
        exts << QStringLiteral("gfw");
    if (!suffix.isEmpty())
        exts << suffix + QLatin1Char('w');
    exts << QStringLiteral("wld");
    const QDir dir = info.absoluteDir();
    const QStringList entries = dir.entryList(QDir::Files);
    for (const QString& ext : exts) {
        const QString want = info.completeBaseName() + QLatin1Char('.') + ext;
        for (const QString& entry : entries)
            if (entry.compare(want, Qt::CaseInsensitive) == 0)
                return dir.filePath(entry);
    }
    return {};
}

ImageGeoreference::ImageGeoreference(WorldFile world, ImageCrs crs)
    : world_(world)
    , crs_(crs)
{
}

GeoPoint ImageGeoreference::toGeo(double column, double row) const
{
    // The world file maps pixel centres: the centre of pixel 0 is at edge coordinate 0.5.
    const double u = column - 0.5, v = row - 0.5;
    const double x = world_.a * u + world_.b * v + world_.c;
    const double y = world_.d * u + world_.e * v + world_.f;
    if (crs_.kind == ImageCrs::Kind::Wgs84)
        return GeoPoint{y, x, 0.0};
    GeoPoint g;
    GeographicLib::UTMUPS::Reverse(crs_.zone, crs_.north, x, y, g.lat_deg, g.lon_deg);
    return g;
}

} // namespace parkbot::ui::map
