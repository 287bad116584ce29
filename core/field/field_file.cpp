// Field files on disk: format detection, loading, atomic saving.
#include "parkbot/core/error.hpp"
#include "parkbot/field/field_io.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace parkbot {
namespace {

std::string lowerExtension(const std::string& path)
{
    const auto slash = path.find_last_of('/');
    const auto dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
        return {};
    std::string ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

} // namespace

FieldFormat detectFieldFormat(const std::string& path, const std::string& content)
{
    const std::string ext = lowerExtension(path);
    if (ext == "kml")
        return FieldFormat::Kml;
    if (ext == "gml" || ext == "xml")
        return FieldFormat::Gml;
    if (ext == "geojson")
        return FieldFormat::GeoJson;
    // .json and anything else: look at the content.
    const auto first = content.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && content[first] == '<')
        return content.find("<kml") != std::string::npos ? FieldFormat::Kml : FieldFormat::Gml;
    if (content.find("\"areas\"") != std::string::npos && content.find("\"features\"") == std::string::npos)
        return FieldFormat::OpenMower;
    return FieldFormat::GeoJson;
}

RawFieldDocument readFieldDocument(FieldFormat format, const std::string& content)
{
    switch (format) {
    case FieldFormat::GeoJson:
        return readGeoJson(content);
    case FieldFormat::Kml:
        return readKml(content);
    case FieldFormat::Gml:
        return readGml(content);
    case FieldFormat::OpenMower:
        return readOpenMower(content);
    }
    throw Error("unknown field format");
}

std::string writeFieldDocument(FieldFormat format, const std::vector<Field>& fields)
{
    switch (format) {
    case FieldFormat::GeoJson:
        return writeGeoJson(fields);
    case FieldFormat::Kml:
        return writeKml(fields);
    case FieldFormat::OpenMower:
        return writeOpenMower(fields);
    case FieldFormat::Gml:
        throw Error("GML is read only; write GeoJSON or KML instead");
    }
    throw Error("unknown field format");
}

FieldBuildResult loadFieldFile(const std::string& path, const FieldBuildOptions& options)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw Error(path + ": is a folder, not a field file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw Error(path + ": cannot open the file");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string content = buffer.str();
    if (content.find_first_not_of(" \t\r\n") == std::string::npos)
        throw Error(path + ": the file is empty");
    try {
        return buildFields(readFieldDocument(detectFieldFormat(path, content), content), options);
    } catch (const Error& e) {
        throw Error(path + ": " + e.what());
    }
}

void saveFieldFile(const std::string& path, FieldFormat format, const std::vector<Field>& fields)
{
    const std::string text = writeFieldDocument(format, fields);
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out)
            throw Error(path + ": cannot write (temporary file " + tmp + ")");
        out << text;
        out.flush();
        if (!out)
            throw Error(path + ": write failed");
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw Error(path + ": cannot replace the file");
    }
}

FieldFormat fieldFormatFromName(const std::string& name)
{
    if (name == "geojson")
        return FieldFormat::GeoJson;
    if (name == "kml")
        return FieldFormat::Kml;
    if (name == "gml")
        return FieldFormat::Gml;
    if (name == "openmower")
        return FieldFormat::OpenMower;
    throw Error("unknown field format '" + name + "' (geojson, kml, gml, openmower)");
}

const char* fieldFormatName(FieldFormat format)
{
    switch (format) {
    case FieldFormat::GeoJson:
        return "geojson";
    case FieldFormat::Kml:
        return "kml";
    case FieldFormat::Gml:
        return "gml";
    case FieldFormat::OpenMower:
        return "openmower";
    }
    return "geojson";
}

} // namespace parkbot
