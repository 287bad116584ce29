#include "parkbot/comms/tiles/tile_url_template.hpp"

#include <QRegularExpression>

namespace parkbot::comms::tiles {

TileUrlTemplate::TileUrlTemplate(QString text)
    : text_(std::move(text))
{
    static const QRegularExpression custom(QStringLiteral("\\{s:([A-Za-z0-9]+)\\}"));
    const QRegularExpressionMatch m = custom.match(text_);
    if (m.hasMatch()) {
        subdomains_ = m.captured(1);
        subdomainToken_ = m.captured(0);
    }
}

bool TileUrlTemplate::looksLikeTemplate(const QString& text) { return text.contains(QLatin1String("{z}")); }

std::optional<TileUrlTemplate> TileUrlTemplate::parse(const QString& text, QString* error)
{
    const auto failWith = [&](const QString& why) -> std::optional<TileUrlTemplate> {
        if (error)
            *error = QStringLiteral("tile URL template '%1': %2").arg(text, why);
        return std::nullopt;
    };
    const QString t = text.trimmed();
    if (!t.contains(QLatin1String("{z}")))
        return failWith(QStringLiteral("has no {z}"));
    if (!t.contains(QLatin1String("{x}")))
        return failWith(QStringLiteral("has no {x}"));
    if (!t.contains(QLatin1String("{y}")) && !t.contains(QLatin1String("{-y}")))
        return failWith(QStringLiteral("has no {y} or {-y}"));
    TileUrlTemplate tpl(t);
    const QUrl probe = tpl.url(1, 0, 0);
    if (!probe.isValid())
        return failWith(QStringLiteral("is not a valid URL (%1)").arg(probe.errorString()));
    const QString scheme = probe.scheme().toLower();
    if (scheme != QLatin1String("http") && scheme != QLatin1String("https") && scheme != QLatin1String("file"))
        return failWith(QStringLiteral("scheme must be http, https or file, not '%1'").arg(probe.scheme()));
    return tpl;
}

QUrl TileUrlTemplate::url(int z, int x, int y) const
{
    QString s = text_;
    s.replace(QLatin1String("{z}"), QString::number(z));
    s.replace(QLatin1String("{x}"), QString::number(x));
    s.replace(QLatin1String("{-y}"), QString::number((1 << z) - 1 - y));
    s.replace(QLatin1String("{y}"), QString::number(y));
    if (s.contains(subdomainToken_))
        s.replace(subdomainToken_, QString(subdomains_.at((x + y) % subdomains_.size())));
    return QUrl(s);
}

} // namespace parkbot::comms::tiles
