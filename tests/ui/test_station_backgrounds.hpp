#pragma once
// The background tests' class (its slots are in test_station_backgrounds.cpp and
// test_station_backgrounds_xyz.cpp).

#include <QObject>
#include <QTemporaryDir>

class TestStationBackgrounds : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    // MBTiles
    void mbtilesReaderReadsMetadataAndFlipsRows();
    void mbtilesTilesShowWhereTheyBelongOnTheMap();
    void missingTileShowsTheLowerZoomEnlarged();
    void jpegTilesAreDecoded();
    void tileCancelledAfterTheWorkerReadItIsNotServed();
    void nonMbtilesFilesGiveClearErrors();
    // world files and images
    void worldFileParserNamesTheLine();
    void crsTextIsUnderstood();
    void wgs84ImageLinesUpAndTheOffsetMovesIt();
    void utmImageLinesUp();
    void tiffImageWithTfwLinesUp();
    void imageErrorsAreClear();
    void offsetWidgetMovesTheImage();
    // XYZ over HTTP
    void urlTemplatesExpand();
    void fetcherRetriesCachesAndSendsUserAgent();
    void fetcherHonoursConcurrencyAndCancel();
    void fileTemplateServesATileFolder();
    void xyzTilesShowOnTheMapAndLeftTilesAreCancelled();
    // the factory
    void backgroundSpecsRoundTrip();
    // the simulator's world
    void simWorldImageLinesUpWithTheWorld();

private:
    QTemporaryDir dir_;
    QString mbtilesPath_;
};
