#pragma once
// A georeferenced image the operator owns (a drone orthophoto, the simulator's world) as the
// map background: PNG/JPEG/TIFF with its world file (world_file.hpp), drawn placed by its
// corners in the map's ENU scene. The image is cut into pieces of kPieceSize_px, each placed
// by its own four corners (exact for big images too: the scene is not the image's grid), and
// kept as a pyramid of halved copies so a whole-field view draws a small copy, not 50 MP.
// An operator-set offset (east/north metres) shifts it to line up with RTK positions.

#include "parkbot/ui/map/map_frame.hpp"
#include "parkbot/ui/map/map_layer.hpp"
#include "parkbot/ui/map/world_file.hpp"

#include <QImage>
#include <QPolygonF>
#include <QTransform>
#include <QVector>

#include <memory>

namespace parkbot::ui::map {

class GeoImageLayer : public MapLayer {
    Q_OBJECT
public:
    static constexpr int kPieceSize_px = 512;
    /// Larger images are refused (memory: 4 bytes per pixel plus a third for the pyramid).
    static constexpr qint64 kMaxPixels = 400LL * 1000 * 1000;

    GeoImageLayer(QImage image, ImageGeoreference georef, QString id = QStringLiteral("background"),
                  QGraphicsItem* parent = nullptr);

    /// Loads imagePath and its world file (findWorldFile). crsText: "" to guess WGS84 from
    /// the numbers, else as ImageCrs::parse. nullptr with *error (what and which file) when
    /// the image or world file cannot be read, the CRS is not known or the result is off
    /// the globe.
    static std::unique_ptr<GeoImageLayer> open(const QString& imagePath, const QString& crsText, QString* error);

    const QImage& image() const { return levels_.front(); }
    const ImageGeoreference& georeference() const { return georef_; }
    QString imagePath() const { return imagePath_; }

    /// Shifts the image on the map by east_m / north_m metres (to line it up with RTK).
    void setOffset_m(double east_m, double north_m);
    double offsetEast_m() const { return pos().x(); }
    double offsetNorth_m() const { return -pos().y(); }

    /// Pyramid levels (0 = full size) and the one drawn at a scale (px per metre).
    int levelCount() const { return static_cast<int>(levels_.size()); }
    int levelFor(double pixelsPerMetre) const;
    /// Ground size of one full-size pixel, metres (from the corners).
    double groundResolution_m() const { return resolution_m_; }
    /// Scene position (without the offset) of a full-size image point (edge coordinates).
    QPointF sceneOfPixel(double column, double row) const;
    /// The image's outline in the scene (offset included), e.g. for "fit to background".
    QPolygonF sceneOutline() const;

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
    void reproject(const MapFrame& frame) override;

signals:
    void offsetChanged(double east_m, double north_m);

protected:
    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;

private:
    struct Piece {
        int level = 0;
        QRect source;      ///< in the level's image
        QTransform toScene; ///< level pixels -> scene (item) coordinates
        QRectF sceneBounds;
    };
    void buildPieces();

    QVector<QImage> levels_;
    ImageGeoreference georef_;
    MapFrame frame_;
    QVector<Piece> pieces_;
    QRectF bounds_;
    double resolution_m_ = 1.0;
    QString imagePath_;
};

} // namespace parkbot::ui::map
