#include "tile_http_server.hpp"

#include "tile_colours.hpp"

#include <QRegularExpression>
#include <QTcpSocket>
#include <QTimer>

namespace parkbot::test {

TileHttpServer::TileHttpServer(QObject* parent)
    : QObject(parent)
{
    connect(&server_, &QTcpServer::newConnection, this, [this] {
        while (QTcpSocket* s = server_.nextPendingConnection())
            serve(s);
    });
}

bool TileHttpServer::start() { return server_.listen(QHostAddress::LocalHost, 0); }

QString TileHttpServer::urlTemplate() const
{
    return QStringLiteral("http://127.0.0.1:%1/{z}/{x}/{y}.png").arg(port());
}

int TileHttpServer::totalRequests() const
{
    int n = 0;
    for (int c : counts_)
        n += c;
    return n;
}

void TileHttpServer::serve(QTcpSocket* socket)
{
    connect(socket, &QTcpSocket::disconnected, socket, &QObject::deleteLater);
    auto buffer = std::make_shared<QByteArray>();
    connect(socket, &QTcpSocket::readyRead, this, [this, socket, buffer] {
        buffer->append(socket->readAll());
        const int end = buffer->indexOf("\r\n\r\n");
        if (end < 0)
            return;
        const QByteArray head = buffer->left(end);
        buffer->remove(0, end + 4); // GET has no body
        const QList<QByteArray> lines = head.split('\n');
        const QList<QByteArray> request = lines.value(0).trimmed().split(' ');
        for (const QByteArray& line : lines)
            if (line.toLower().startsWith("user-agent:"))
                userAgent_ = QString::fromUtf8(line.mid(11).trimmed());
        const QString path = QString::fromUtf8(request.value(1));
        counts_[path] += 1;
        ++inFlight_;
        maxInFlight_ = std::max(maxInFlight_, inFlight_);
        if (replyDelay_ms > 0)
            QTimer::singleShot(replyDelay_ms, socket, [this, socket, path] { reply(socket, path); });
        else
            reply(socket, path);
    });
}

void TileHttpServer::reply(QTcpSocket* socket, const QString& path)
{
    --inFlight_;
    QByteArray status = "200 OK", type = "image/png", body;
    static const QRegularExpression tilePath(QStringLiteral("^/(\\d+)/(\\d+)/(\\d+)\\.png$"));
    const QRegularExpressionMatch m = tilePath.match(path);
    if (alwaysFail.contains(path)) {
        status = "500 Internal Server Error";
    } else if (failFirst.value(path) >= counts_.value(path)) {
        status = "503 Service Unavailable";
    } else if (missing.contains(path) || !m.hasMatch()) {
        status = "404 Not Found";
    } else {
        body = encodedTile(m.captured(1).toInt(), m.captured(2).toInt(), m.captured(3).toInt());
    }
    if (body.isEmpty()) {
        type = "text/html";
        body = "<html><body>" + status + "</body></html>";
    }
    QByteArray response = "HTTP/1.1 " + status + "\r\nContent-Type: " + type
        + "\r\nContent-Length: " + QByteArray::number(body.size()) + "\r\nConnection: close\r\n\r\n" + body;
    socket->write(response);
    socket->disconnectFromHost();
}

} // namespace parkbot::test
