#include "parkbot/comms/tiles/xyz_tile_fetcher.hpp"

#include "parkbot/core/error.hpp"
#include "xyz_fetch_worker.hpp"

#include <algorithm>

namespace parkbot::comms::tiles {

XyzTileFetcher::XyzTileFetcher(const QString& urlTemplate, const XyzFetcherOptions& options, QObject* parent)
    : QObject(parent)
    , template_(urlTemplate.trimmed())
    , options_(options)
{
    QString error;
    auto parsed = TileUrlTemplate::parse(template_, &error);
    if (!parsed)
        throw Error(error.toStdString());
    if (options_.cacheFolder.isEmpty())
        options_.cacheFolder = TileDiskCache::defaultFolderFor(template_);
    options_.maxConcurrent = std::max(1, options_.maxConcurrent);
    options_.maxRetries = std::clamp(options_.maxRetries, 0, 10);
    options_.firstRetryDelay_ms = std::max(1, options_.firstRetryDelay_ms);
    worker_ = new XyzFetchWorker(*parsed, options_);
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    connect(worker_, &XyzFetchWorker::tileFetched, this, &XyzTileFetcher::tileFetched);
    connect(worker_, &XyzFetchWorker::tileFailed, this, &XyzTileFetcher::tileFailed);
    connect(worker_, &XyzFetchWorker::tileRetrying, this, &XyzTileFetcher::tileRetrying);
    thread_.setObjectName(QStringLiteral("xyz-tiles"));
    thread_.start();
}

XyzTileFetcher::~XyzTileFetcher()
{
    thread_.quit();
    thread_.wait();
}

QString XyzTileFetcher::cacheFolder() const { return options_.cacheFolder; }

void XyzTileFetcher::request(int z, int x, int y)
{
    QMetaObject::invokeMethod(worker_, [w = worker_, z, x, y] { w->request(z, x, y); }, Qt::QueuedConnection);
}

void XyzTileFetcher::cancel(int z, int x, int y)
{
    QMetaObject::invokeMethod(worker_, [w = worker_, z, x, y] { w->cancel(z, x, y); }, Qt::QueuedConnection);
}

} // namespace parkbot::comms::tiles
