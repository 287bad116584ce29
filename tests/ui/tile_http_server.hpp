#pragma once
// A real HTTP/1.1 tile server on 127.0.0.1 for the XYZ tests (never the internet): serves
// GET /{z}/{x}/{y}.png as a PNG whose colour encodes z/x/y (tile_colours.hpp), can fail the
// first requests of a path (503), always fail a path (500), answer 404, and delay replies to
// show the client's concurrency limit. Counts requests and remembers the User-Agent.

#include <QByteArray>
#include <QHash>
#include <QSet>
#include <QString>
#include <QTcpServer>

class QTcpSocket;

namespace parkbot::test {

class TileHttpServer : public QObject {
    Q_OBJECT
public:
    explicit TileHttpServer(QObject* parent = nullptr);
    /// Listens on 127.0.0.1 (a free port); false when it cannot.
    bool start();
    quint16 port() const { return server_.serverPort(); }
    QString urlTemplate() const;

    QHash<QString, int> failFirst;  ///< path -> how many first requests get 503
    QSet<QString> alwaysFail;       ///< paths that always get 500
    QSet<QString> missing;          ///< paths that get 404
    int replyDelay_ms = 0;

    int requests(const QString& path) const { return counts_.value(path); }
    int totalRequests() const;
    int maxInFlight() const { return maxInFlight_; }
    QString lastUserAgent() const { return userAgent_; }

private:
    void serve(QTcpSocket* socket);
    void reply(QTcpSocket* socket, const QString& path);

    QTcpServer server_;
    QHash<QString, int> counts_;
    int inFlight_ = 0;
    int maxInFlight_ = 0;
    QString userAgent_;
};

} // namespace parkbot::test
