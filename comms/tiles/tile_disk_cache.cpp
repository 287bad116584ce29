#include "parkbot/comms/tiles/tile_disk_cache.hpp"

#include <QCryptographicHash>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>

namespace parkbot::comms::tiles {

TileDiskCache::TileDiskCache(QString folder, qint64 maxAge_s)
    : folder_(std::move(folder))
    , maxAge_s_(maxAge_s)
{
}

QString TileDiskCache::pathFor(int z, int x, int y) const
{
    return QStringLiteral("%1/%2/%3/%4.tile").arg(folder_).arg(z).arg(x).arg(y);
}

std::optional<TileDiskCache::Entry> TileDiskCache::read(int z, int x, int y) const
{
    QFile file(pathFor(z, x, y));
    if (!file.open(QIODevice::ReadOnly))
        return std::nullopt;
    Entry e;
    e.bytes = file.readAll();
    if (e.bytes.isEmpty())
        return std::nullopt;
    const QDateTime modified = QFileInfo(file).lastModified();
    e.stale = modified.secsTo(QDateTime::currentDateTime()) > maxAge_s_;
    return e;
}

bool TileDiskCache::write(int z, int x, int y, const QByteArray& bytes, QString* error) const
{
    const QString path = pathFor(z, x, y);
    if (!QDir().mkpath(QFileInfo(path).absolutePath())) {
        if (error)
            *error = QStringLiteral("cannot create tile cache folder %1").arg(QFileInfo(path).absolutePath());
        return false;
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        if (error)
            *error = QStringLiteral("cannot write tile cache file %1: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

QString TileDiskCache::defaultFolderFor(const QString& templateText)
{
    const QByteArray hash = QCryptographicHash::hash(templateText.toUtf8(), QCryptographicHash::Sha1).toHex().left(16);
    return QStandardPaths::writableLocation(QStandardPaths::CacheLocation) + QStringLiteral("/tiles/")
        + QString::fromLatin1(hash);
}

} // namespace parkbot::comms::tiles
