#pragma once
// Test tiles whose colour says which tile they are: red = 12*z (+6 in the tile's southern
// half, so a tile drawn upside down shows), green = x mod 256, blue = y mod 256.

#include <QBuffer>
#include <QColor>
#include <QImage>
#include <QPainter>

namespace parkbot::test {

inline QImage colourTile(int z, int x, int y, int size = 256)
{
    QImage img(size, size, QImage::Format_RGB32);
    img.fill(QColor(12 * z, x & 0xff, y & 0xff));
    QPainter p(&img);
    p.fillRect(0, size / 2, size, size - size / 2, QColor(12 * z + 6, x & 0xff, y & 0xff));
    return img;
}

inline QByteArray encodedTile(int z, int x, int y, const char* format = "PNG")
{
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    colourTile(z, x, y).save(&buffer, format, format[0] == 'J' ? 100 : -1);
    return bytes;
}

} // namespace parkbot::test
