#include "parkbot/ui/map/mbtiles_tile_source.hpp"

#include "mbtiles_worker.hpp"
#include "parkbot/core/error.hpp"

#include <QFileInfo>

namespace parkbot::ui::map {

MbtilesWorker::MbtilesWorker(std::unique_ptr<records::MbtilesReader> reader)
    : reader_(std::move(reader))
    , metadata_(reader_->metadata())
{
}

void MbtilesWorker::markWanted(TileId tile)
{
    QMutexLocker lock(&mutex_);
    wanted_.insert(tile);
}

void MbtilesWorker::unmark(TileId tile)
{
    QMutexLocker lock(&mutex_);
    wanted_.remove(tile);
}

void MbtilesWorker::load(TileId tile)
{
    {
        QMutexLocker lock(&mutex_);
        if (!wanted_.remove(tile))
            return; // cancelled while queued
    }
    QImage image;
    QString error;
    try {
        const std::vector<std::uint8_t> bytes = reader_->tileXyz(tile.z, tile.x, tile.y);
        if (bytes.empty())
            error = tr("%1 has no tile %2/%3/%4").arg(QString::fromStdString(reader_->path())).arg(tile.z).arg(tile.x).arg(tile.y);
        else if (!image.loadFromData(bytes.data(), static_cast<int>(bytes.size())))
            error = tr("%1: tile %2/%3/%4 is not a readable image")
                        .arg(QString::fromStdString(reader_->path()))
                        .arg(tile.z)
                        .arg(tile.x)
                        .arg(tile.y);
    } catch (const Error& e) {
        error = QString::fromUtf8(e.what());
    }
    emit loaded(tile, image, error);
}

std::unique_ptr<MbtilesTileSource> MbtilesTileSource::open(const QString& path, QString* error)
{
    try {
        if (!QFileInfo::exists(path))
            throw Error("MBTiles file " + path.toStdString() + ": no such file");
        auto reader = std::make_unique<records::MbtilesReader>(path.toStdString());
        return std::unique_ptr<MbtilesTileSource>(new MbtilesTileSource(path, new MbtilesWorker(std::move(reader))));
    } catch (const Error& e) {
        if (error)
            *error = QString::fromUtf8(e.what());
        return nullptr;
    }
}

MbtilesTileSource::MbtilesTileSource(QString path, MbtilesWorker* worker)
    : path_(std::move(path))
    , worker_(worker)
{
    qRegisterMetaType<TileId>();
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(worker_, &MbtilesWorker::loaded, this, &MbtilesTileSource::delivered);
    thread_.setObjectName(QStringLiteral("mbtiles"));
    thread_.start();
}

MbtilesTileSource::~MbtilesTileSource()
{
    thread_.quit();
    thread_.wait();
}

const records::MbtilesMetadata& MbtilesTileSource::metadata() const { return worker_->metadata(); }
int MbtilesTileSource::minZoom() const { return metadata().minZoom; }
int MbtilesTileSource::maxZoom() const { return metadata().maxZoom; }
QString MbtilesTileSource::attribution() const { return QString::fromStdString(metadata().attribution); }

void MbtilesTileSource::startLoading(TileId tile)
{
    worker_->markWanted(tile);
    QMetaObject::invokeMethod(worker_, [w = worker_, tile] { w->load(tile); }, Qt::QueuedConnection);
}

// The worker skips a tile cancelled while queued; one it had already read is dropped by serve().
void MbtilesTileSource::stopLoading(TileId tile) { worker_->unmark(tile); }

void MbtilesTileSource::delivered(TileId tile, const QImage& image, const QString& error)
{
    if (image.isNull())
        refuse(tile, error);
    else
        serve(tile, image);
}

} // namespace parkbot::ui::map
