#pragma once
// Field files for the editor, through the core's readers and writers: open any supported
// file (GeoJSON, KML, GML, OpenMower map.json) into a draft state, save a checked field
// in a writable format, and recognise a field file dropped on the window.
//
// A file whose geometry the checker refuses (a self-intersecting boundary, say) still
// opens: its rings go into the draft as the file gives them, so the operator can see the
// problems on the map and fix them.

#include "parkbot/field/field_io.hpp"
#include "parkbot/ui/models/field_draft.hpp"

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

class QMimeData;

namespace parkbot::ui::models {

struct OpenedField {
    bool ok = false;
    QString error;            ///< why it could not be opened (names the file), when !ok
    FieldDraftState state;    ///< the first field of the file, local metres of its frame
    FieldFormat format = FieldFormat::GeoJson;
    QStringList notes;        ///< file-level notes (other fields ignored, origin assumed, ...)
};

class FieldFiles {
    Q_DECLARE_TR_FUNCTIONS(FieldFiles)
public:
    /// Lower-case suffixes opened: geojson, json, kml, gml, xml.
    static QStringList openSuffixes();
    /// File dialog filters.
    static QString openFilter();
    static QString saveFilter();
    /// The format a save filter (from saveFilter()) or, when empty, a file name asks for;
    /// nullopt for GML (read only) and unknown suffixes.
    static std::optional<FieldFormat> saveFormatFor(const QString& path, const QString& selectedFilter = {});
    /// path with the format's suffix added when it has no field suffix ("bigfield" ->
    /// "bigfield.geojson"): a file saved without one was not listed by the Open dialog.
    static QString withSuffixFor(const QString& path, FieldFormat format);
    /// The field as saving it to GeoJSON and reading the file back gives it (the file's origin,
    /// 9 decimals): what `parkbot plan` plans once it is saved. A field drawn in the station
    /// (around the map's origin) planned to another digest than its saved file. Returns the
    /// field unchanged if the trip fails (it cannot for a valid field).
    static Field asSavedGeoJson(const Field& field);

    /// Reads a field file. Local metres without a datum (e.g. f2c-test_ring.json) are put
    /// around fallbackOrigin, with a note saying so.
    static OpenedField open(const QString& path, GeoPoint fallbackOrigin = {});
    /// The same for GeoJSON text (a field library version).
    static OpenedField fromGeoJson(const std::string& geojson, const QString& what);
    /// Writes a checked field. Returns an empty string on success, else the error text.
    static QString save(const QString& path, FieldFormat format, const Field& field);

    /// True when the name has a suffix open() reads.
    static bool isFieldFileName(const QString& path);
    /// For drag and drop: the local field file a drag carries, or an empty string with
    /// *error set (not a local file, several files, not a field format).
    static QString fieldFileFromMime(const QMimeData* mime, QString* error = nullptr);

private:
    static OpenedField fromDocument(const RawFieldDocument& doc, FieldFormat format, const QString& what,
                                    GeoPoint fallbackOrigin);
};

} // namespace parkbot::ui::models
