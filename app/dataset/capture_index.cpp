#include "capture_index.hpp"

#include "parkbot/core/error.hpp"

#include <cstdio>
#include <ctime>
#include <fstream>

namespace parkbot::dataset {

namespace {

std::vector<std::string> splitCsv(const std::string& line)
{
    std::vector<std::string> out(1);
    for (char c : line) {
        if (c == ',')
            out.emplace_back();
        else
            out.back() += c;
    }
    return out;
}

/// "YYYY-MM-DDTHH:MM:SS.mmmZ" -> UNIX ms; false when malformed.
bool parseUtc(const std::string& text, std::int64_t* utc_ms)
{
    std::tm tm{};
    int ms = 0;
    char z = 0;
    if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d.%3d%c", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour, &tm.tm_min,
                    &tm.tm_sec, &ms, &z) != 8 ||
        z != 'Z')
        return false;
    tm.tm_year -= 1900;
    tm.tm_mon -= 1;
    *utc_ms = static_cast<std::int64_t>(timegm(&tm)) * 1000 + ms;
    return true;
}

} // namespace

std::string formatUtc(std::int64_t utc_ms)
{
    const std::time_t s = static_cast<std::time_t>(utc_ms / 1000);
    std::tm tm{};
    gmtime_r(&s, &tm);
    char base[32], out[40];
    std::strftime(base, sizeof base, "%Y-%m-%dT%H:%M:%S", &tm);
    std::snprintf(out, sizeof out, "%s.%03dZ", base, static_cast<int>(utc_ms % 1000));
    return out;
}

std::string formatCaptureRow(const CaptureRow& r)
{
    char row[600];
    std::snprintf(row, sizeof row, "%s,%s,%s,%.3f,%.8f,%.8f,%.3f,%.3f,%.1f,%s,%.1f,%.3f\n", r.file.c_str(), r.label.c_str(),
                  formatUtc(r.utc_ms).c_str(), r.robotTime_s, r.lat_deg, r.lon_deg, r.east_m, r.north_m, r.heading_deg,
                  r.fix.c_str(), r.lumaMean, r.darkShare);
    return row;
}

std::vector<CaptureRow> readCaptureIndex(const std::filesystem::path& dir, bool missingIsEmpty)
{
    const std::filesystem::path path = dir / kCaptureIndexName;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (missingIsEmpty && !std::filesystem::exists(path))
            return {};
        throw Error(path.string() + ": cannot read (not a capture folder?)");
    }
    std::vector<CaptureRow> rows;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        const std::string where = path.string() + ":" + std::to_string(number) + ": ";
        if (number == 1) {
            if (line != kCaptureIndexHeader)
                throw Error(where + "not a Parkbot capture index (expected the header '" + kCaptureIndexHeader + "')");
            continue;
        }
        if (line.empty())
            continue;
        const std::vector<std::string> f = splitCsv(line);
        if (f.size() != 12)
            throw Error(where + "expected 12 fields, got " + std::to_string(f.size()));
        CaptureRow r;
        r.file = f[0];
        r.label = f[1];
        if (r.label != "trash" && r.label != "no-trash")
            throw Error(where + "label '" + r.label + "' is not trash or no-trash");
        if (!parseUtc(f[2], &r.utc_ms))
            throw Error(where + "utc '" + f[2] + "' is not YYYY-MM-DDTHH:MM:SS.mmmZ");
        const auto number_ = [&](int i, double* v) {
            try {
                std::size_t used = 0;
                *v = std::stod(f[i], &used);
                if (used != f[i].size())
                    throw std::invalid_argument("trailing");
            } catch (const std::exception&) {
                throw Error(where + "field " + std::to_string(i + 1) + " '" + f[i] + "' is not a number");
            }
        };
        number_(3, &r.robotTime_s);
        number_(4, &r.lat_deg);
        number_(5, &r.lon_deg);
        number_(6, &r.east_m);
        number_(7, &r.north_m);
        number_(8, &r.heading_deg);
        r.fix = f[9];
        number_(10, &r.lumaMean);
        number_(11, &r.darkShare);
        rows.push_back(std::move(r));
    }
    return rows;
}

} // namespace parkbot::dataset
