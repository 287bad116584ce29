#include "xyz_fetch_worker.hpp"

#include <QNetworkAccessManager>
#include <QNetworkReply>
#include <QNetworkRequest>
#include <QTimer>

namespace parkbot::comms::tiles {
namespace {

/// True when the body starts like an image a map can show (PNG, JPEG, WebP, GIF): an HTML
/// error page served with 200 must not end up in the cache.
bool looksLikeImage(const QByteArray& b)
{
    return b.startsWith("\x89PNG") || b.startsWith("\xFF\xD8\xFF")
        || (b.size() >= 12 && b.startsWith("RIFF") && b.mid(8, 4) == "WEBP") || b.startsWith("GIF8");
}

} // namespace

XyzFetchWorker::XyzFetchWorker(TileUrlTemplate urlTemplate, XyzFetcherOptions options)
    : template_(std::move(urlTemplate))
    , options_(std::move(options))
    , cache_(options_.cacheFolder, options_.cacheMaxAge_s)
{
}

XyzFetchWorker::~XyzFetchWorker()
{
    for (Job& job : jobs_)
        if (job.reply)
            job.reply->abort();
}

void XyzFetchWorker::request(int z, int x, int y)
{
    const quint64 k = key(z, x, y);
    if (jobs_.contains(k))
        return;
    if (const auto hit = cache_.read(z, x, y); hit && !hit->stale) {
        emit tileFetched(z, x, y, hit->bytes, true);
        return;
    }
    jobs_.insert(k, Job{z, x, y, 0, {}});
    queue_.append(k);
    pump();
}

void XyzFetchWorker::cancel(int z, int x, int y)
{
    const quint64 k = key(z, x, y);
    const auto it = jobs_.find(k);
    if (it == jobs_.end())
        return;
    QPointer<QNetworkReply> reply = it->reply;
    jobs_.erase(it);       // first, so the abort's finished() finds no job
    queue_.removeAll(k);
    if (reply)
        reply->abort();
}

void XyzFetchWorker::pump()
{
    while (inFlight_ < options_.maxConcurrent && !queue_.isEmpty())
        start(queue_.takeFirst());
}

void XyzFetchWorker::start(quint64 k)
{
    const auto it = jobs_.find(k);
    if (it == jobs_.end())
        return;
    if (!network_)
        network_ = new QNetworkAccessManager(this);
    QNetworkRequest request(template_.url(it->z, it->x, it->y));
    request.setHeader(QNetworkRequest::UserAgentHeader, options_.userAgent);
    request.setTransferTimeout(options_.transferTimeout_ms);
    request.setAttribute(QNetworkRequest::RedirectPolicyAttribute, QNetworkRequest::NoLessSafeRedirectPolicy);
    QNetworkReply* reply = network_->get(request);
    it->reply = reply;
    ++it->attempt;
    ++inFlight_;
    connect(reply, &QNetworkReply::finished, this, [this, k, reply] { finished(k, reply); });
}

void XyzFetchWorker::finished(quint64 k, QNetworkReply* reply)
{
    --inFlight_;
    reply->deleteLater();
    const auto it = jobs_.find(k);
    if (it == jobs_.end() || it->reply != reply) { // cancelled meanwhile
        pump();
        return;
    }
    Job job = *it;
    const int status = reply->attribute(QNetworkRequest::HttpStatusCodeAttribute).toInt();
    const QByteArray body = reply->readAll();
    const QString url = reply->url().toString();
    QString reason;
    bool retry = true;
    if (reply->error() == QNetworkReply::NoError && looksLikeImage(body)) {
        jobs_.erase(it);
        QString writeError;
        cache_.write(job.z, job.x, job.y, body, &writeError); // a full disk still shows the tile
        emit tileFetched(job.z, job.x, job.y, body, false);
        pump();
        return;
    }
    if (status == 404 || status == 410 || (status == 0 && reply->error() == QNetworkReply::ContentNotFoundError)) {
        reason = status ? QStringLiteral("%1: the server has no such tile (HTTP %2)").arg(url).arg(status)
                        : QStringLiteral("%1: no such tile (%2)").arg(url, reply->errorString());
        retry = false;
    } else if (reply->error() == QNetworkReply::NoError) {
        reason = QStringLiteral("%1: the reply is not an image (HTTP %2, %3 bytes)").arg(url).arg(status).arg(body.size());
    } else if (status >= 400 && status < 500 && status != 408 && status != 429) {
        reason = QStringLiteral("%1: HTTP %2").arg(url).arg(status);
        retry = false; // the request itself is wrong (e.g. 403 without a key): retrying cannot help
    } else {
        reason = status ? QStringLiteral("%1: HTTP %2 (%3)").arg(url).arg(status).arg(reply->errorString())
                        : QStringLiteral("%1: %2").arg(url, reply->errorString());
    }
    if (retry && job.attempt <= options_.maxRetries) {
        const int delay = options_.firstRetryDelay_ms << (job.attempt - 1);
        it->reply = nullptr;
        emit tileRetrying(job.z, job.x, job.y, job.attempt, delay, reason);
        QTimer::singleShot(delay, this, [this, k] {
            if (jobs_.contains(k) && !queue_.contains(k)) {
                queue_.append(k);
                pump();
            }
        });
    } else {
        jobs_.erase(it);
        giveUp(job, retry ? QStringLiteral("%1 (after %2 tries)").arg(reason).arg(job.attempt) : reason);
    }
    pump();
}

void XyzFetchWorker::giveUp(const Job& job, const QString& reason)
{
    if (const auto stale = cache_.read(job.z, job.x, job.y)) {
        emit tileFetched(job.z, job.x, job.y, stale->bytes, true);
        return;
    }
    emit tileFailed(job.z, job.x, job.y, reason);
}

} // namespace parkbot::comms::tiles
