#pragma once
// The part of XyzTileFetcher that lives on its worker thread: the request queue, the
// QNetworkAccessManager, retries and the disk cache. Private to comms/tiles.

#include "parkbot/comms/tiles/tile_disk_cache.hpp"
#include "parkbot/comms/tiles/tile_url_template.hpp"
#include "parkbot/comms/tiles/xyz_tile_fetcher.hpp"

#include <QHash>
#include <QList>
#include <QObject>
#include <QPointer>

#include <memory>

class QNetworkAccessManager;
class QNetworkReply;

namespace parkbot::comms::tiles {

class XyzFetchWorker : public QObject {
    Q_OBJECT
public:
    XyzFetchWorker(TileUrlTemplate urlTemplate, XyzFetcherOptions options);
    ~XyzFetchWorker() override;

    void request(int z, int x, int y);
    void cancel(int z, int x, int y);

signals:
    void tileFetched(int z, int x, int y, const QByteArray& bytes, bool fromCache);
    void tileFailed(int z, int x, int y, const QString& reason);
    void tileRetrying(int z, int x, int y, int attempt, int delay_ms, const QString& reason);

private:
    struct Job {
        int z = 0, x = 0, y = 0;
        int attempt = 0; ///< tries made
        QPointer<QNetworkReply> reply;
    };
    static quint64 key(int z, int x, int y) { return (quint64(z) << 58) | (quint64(x) << 29) | quint64(y); }
    void pump();
    void start(quint64 k);
    void finished(quint64 k, QNetworkReply* reply);
    void giveUp(const Job& job, const QString& reason);

    TileUrlTemplate template_;
    XyzFetcherOptions options_;
    TileDiskCache cache_;
    QNetworkAccessManager* network_ = nullptr; // created on the worker thread, on first use
    QHash<quint64, Job> jobs_;
    QList<quint64> queue_;
    int inFlight_ = 0;
};

} // namespace parkbot::comms::tiles
