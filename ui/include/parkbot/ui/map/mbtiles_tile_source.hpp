#pragma once
// Tiles from an offline MBTiles 1.3 file: records' MbtilesReader does the SQL; here it runs on
// a worker thread, which also decodes the PNG/JPEG bytes, and the QImage comes back to the
// GUI thread by a queued signal. The file is opened (and its metadata read) in the
// constructor, so a bad file is reported at once.

#include "parkbot/ui/map/tile_source.hpp"

#include <QThread>

#include <memory>

namespace parkbot::records {
struct MbtilesMetadata;
}

namespace parkbot::ui::map {

class MbtilesWorker;

class MbtilesTileSource : public TileSource {
    Q_OBJECT
public:
    /// Opens path read-only; nullptr with *error (naming the file and what is wrong) when it
    /// is not a readable raster MBTiles file.
    static std::unique_ptr<MbtilesTileSource> open(const QString& path, QString* error);
    ~MbtilesTileSource() override;

    int minZoom() const override;
    int maxZoom() const override;
    QString attribution() const override;
    QString spec() const override { return path_; }

    /// The file's metadata (name, format, bounds...).
    const records::MbtilesMetadata& metadata() const;

protected:
    void startLoading(TileId tile) override;
    void stopLoading(TileId tile) override;

private:
    MbtilesTileSource(QString path, MbtilesWorker* worker);
    void delivered(TileId tile, const QImage& image, const QString& error);

    QString path_;
    QThread thread_;
    MbtilesWorker* worker_;
};

} // namespace parkbot::ui::map
