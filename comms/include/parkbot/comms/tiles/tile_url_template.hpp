#pragma once
// An XYZ tile URL template, as slippy maps use: https://tile.openstreetmap.org/{z}/{x}/{y}.png.
// Placeholders: {z} zoom, {x} column, {y} row from the north edge (XYZ), {-y} the TMS row
// (2^z - 1 - y, from the south edge), {s} a subdomain (chosen per tile from "abc", or from
// the list given as {s:abcd}, so one tile always comes from the same host and is cached once).

#include <QString>
#include <QUrl>

#include <optional>

namespace parkbot::comms::tiles {

class TileUrlTemplate {
public:
    /// Parses text; nullopt with *error set when it is not an http(s)/file URL with {z}, {x}
    /// and {y} or {-y}.
    static std::optional<TileUrlTemplate> parse(const QString& text, QString* error);
    /// True when text looks like a template (has {z}); says nothing about its validity.
    static bool looksLikeTemplate(const QString& text);

    const QString& text() const { return text_; }
    /// The URL of tile (z, x, y), y from the north edge.
    QUrl url(int z, int x, int y) const;

private:
    explicit TileUrlTemplate(QString text);
    QString text_;
    QString subdomains_ = QStringLiteral("abc");
    QString subdomainToken_ = QStringLiteral("{s}");
};

} // namespace parkbot::comms::tiles
