#pragma once
// Fetches XYZ map tiles over HTTP(S) on its own worker thread (a QNetworkAccessManager
// there), through an on-disk cache (tile_disk_cache.hpp). At most maxConcurrent requests
// run at once (tile servers ask for few: OpenStreetMap's policy allows 2); every request
// carries a User-Agent. A failed tile (network error, HTTP 5xx/429, a body that is not an
// image) is retried after firstRetryDelay_ms, doubling, up to maxRetries times; HTTP 404/410
// means the server has no such tile and is not retried. When every try failed, a stale
// cached copy is used if there is one.
//
// Used from one (the GUI) thread: request()/cancel() return at once, results come back as
// queued signals. The bytes are the encoded image as served (PNG/JPEG/WebP): decoding is the
// caller's (comms has no QtGui).

#include <QByteArray>
#include <QObject>
#include <QString>
#include <QThread>

namespace parkbot::comms::tiles {

class XyzFetchWorker;

struct XyzFetcherOptions {
    QString userAgent = QStringLiteral("Parkbot-station (park litter robot; offline-first map)");
    int maxConcurrent = 2;
    int maxRetries = 3;            ///< tries after the first
    int firstRetryDelay_ms = 1000; ///< then doubled per retry
    int transferTimeout_ms = 15000;
    QString cacheFolder;           ///< empty: TileDiskCache::defaultFolderFor(template)
    qint64 cacheMaxAge_s = 7 * 24 * 3600;
};

class XyzTileFetcher : public QObject {
    Q_OBJECT
public:
    /// urlTemplate: as TileUrlTemplate::parse accepts; throws parkbot::Error when invalid.
    XyzTileFetcher(const QString& urlTemplate, const XyzFetcherOptions& options = {}, QObject* parent = nullptr);
    ~XyzTileFetcher() override;

    const QString& urlTemplate() const { return template_; }
    const XyzFetcherOptions& options() const { return options_; }
    QString cacheFolder() const;

    /// Asks for tile (z, x, y) (y from the north); a second request of a pending tile is ignored.
    void request(int z, int x, int y);
    /// Drops a pending request (aborts it when in flight); no signal follows for it.
    void cancel(int z, int x, int y);

signals:
    /// fromCache: served from the disk cache without a request (or stale, after failures).
    void tileFetched(int z, int x, int y, const QByteArray& bytes, bool fromCache);
    /// Every try failed (or the server has no such tile); reason says why (URL and status).
    void tileFailed(int z, int x, int y, const QString& reason);
    /// One try failed and will be retried after delay_ms.
    void tileRetrying(int z, int x, int y, int attempt, int delay_ms, const QString& reason);

private:
    QString template_;
    XyzFetcherOptions options_;
    QThread thread_;
    XyzFetchWorker* worker_ = nullptr;
};

} // namespace parkbot::comms::tiles
