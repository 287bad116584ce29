#include "parkbot/records/utc_time.hpp"

#include "parkbot/core/error.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>

namespace parkbot::records {

std::int64_t nowUtcMicros()
{
    using namespace std::chrono;
    return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

std::string isoUtcFromMicros(std::int64_t t_us)
{
    std::int64_t secs = t_us / 1000000;
    std::int64_t rem = t_us % 1000000;
    if (rem < 0) {
        rem += 1000000;
        --secs;
    }
    const std::time_t tt = static_cast<std::time_t>(secs);
    std::tm tm{};
    gmtime_r(&tt, &tm);
    char buf[96];
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                  tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(rem / 1000));
    return buf;
}

std::int64_t microsFromIsoUtc(const std::string& iso)
{
    int y = 0, mo = 0, d = 0, h = 0, mi = 0;
    double s = 0;
    int used = 0;
    if (std::sscanf(iso.c_str(), "%4d-%2d-%2dT%2d:%2d:%lf%n", &y, &mo, &d, &h, &mi, &s, &used) != 6
        || (used != static_cast<int>(iso.size()) && !(used + 1 == static_cast<int>(iso.size()) && iso.back() == 'Z')))
        throw Error("not an ISO 8601 UTC time: '" + iso + "' (expected YYYY-MM-DDTHH:MM:SS[.fff]Z)");
    std::tm tm{};
    tm.tm_year = y - 1900;
    tm.tm_mon = mo - 1;
    tm.tm_mday = d;
    tm.tm_hour = h;
    tm.tm_min = mi;
    tm.tm_sec = 0;
    const std::int64_t base = static_cast<std::int64_t>(timegm(&tm));
    return base * 1000000 + static_cast<std::int64_t>(s * 1e6 + 0.5);
}

std::string nowIsoUtc() { return isoUtcFromMicros(nowUtcMicros()); }

} // namespace parkbot::records
