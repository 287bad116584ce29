// Pure parts of the link, with synthetic clocks and seeded random inputs: rate meter,
// sequence-gap loss, stream rates, fence/mission items.
#include "parkbot/comms/link/link_statistics.hpp"
#include "parkbot/comms/vehicle/mav_enums.hpp"
#include "parkbot/comms/vehicle/mission_items.hpp"
#include "parkbot/comms/vehicle/stream_rates.hpp"
#include "parkbot/core/error.hpp"

#include <QTest>

#include <cmath>
#include <random>

using namespace parkbot::comms;
using namespace parkbot::comms::vehicle;

class TestLinkUnits : public QObject {
    Q_OBJECT
private slots:
    void rateMeter();
    void sequenceGapsRandomised();
    void lateFrameIsNotLoss();
    void streamRates();
    void fenceItemsRandomised();
    void fenceItemErrorsSayWhere_data();
    void fenceItemErrorsSayWhere();
};

void TestLinkUnits::rateMeter()
{
    link::RateMeter m;
    for (int i = 0; i < 100; ++i)
        m.add(50, 10.0 + i * 0.02); // 2500 B/s for 2 s
    QVERIFY2(std::abs(m.rate_Bps(12.0) - 2500.0) < 30.0, qPrintable(QString::number(m.rate_Bps(12.0))));
    link::RateMeter young; // running for less than the window: divided by its age
    for (int i = 0; i < 50; ++i)
        young.add(50, 5.0 + i * 0.02);
    QVERIFY2(std::abs(young.rate_Bps(6.0) - 2500.0) < 30.0, qPrintable(QString::number(young.rate_Bps(6.0))));
    QCOMPARE(m.total(), std::uint64_t(5000));
    QCOMPARE(m.rate_Bps(20.0), 0.0); // silence empties the window
    m.add(10, 20.5);
    QVERIFY(std::abs(m.rate_Bps(20.6) - 10.0 / 1.9) < 0.01);
}

void TestLinkUnits::sequenceGapsRandomised()
{
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        std::mt19937_64 rng(seed);
        std::bernoulli_distribution drop(0.3);
        link::LinkStatistics st;
        std::uint8_t seq = static_cast<std::uint8_t>(rng());
        std::uint64_t dropped = 0, delivered = 0;
        bool first = true;
        for (int i = 0; i < 5000; ++i, ++seq) { // wraps around 256 many times
            // Never drop 128+ in a row (indistinguishable from a reordering, by design).
            if (!first && drop(rng)) {
                ++dropped;
                continue;
            }
            st.onFrame(1, 1, seq);
            ++delivered;
            first = false;
        }
        // Drops after the last delivered frame cannot be seen yet.
        std::uint64_t trailing = 0;
        const auto s = st.snapshot(0);
        QCOMPARE(s.framesIn, delivered);
        QVERIFY(s.framesLost <= dropped);
        trailing = dropped - s.framesLost;
        QVERIFY2(trailing < 20, qPrintable(QString::number(trailing)));
        QVERIFY(std::abs(s.loss - 0.3) < 0.03);
    }
    // Independent senders do not mix.
    link::LinkStatistics st;
    st.onFrame(1, 1, 10);
    st.onFrame(2, 1, 200);
    st.onFrame(1, 1, 11);
    st.onFrame(2, 1, 201);
    QCOMPARE(st.snapshot(0).framesLost, std::uint64_t(0));
}

void TestLinkUnits::lateFrameIsNotLoss()
{
    link::LinkStatistics st;
    st.onFrame(1, 1, 254);
    st.onFrame(1, 1, 0);   // 255 missing for now (wrap)
    QCOMPARE(st.snapshot(0).framesLost, std::uint64_t(1));
    st.onFrame(1, 1, 255); // it arrives late
    QCOMPARE(st.snapshot(0).framesLost, std::uint64_t(0));
    st.onFrame(1, 1, 0);   // a duplicate
    const auto s = st.snapshot(0);
    QCOMPARE(s.framesLost, std::uint64_t(0));
    QCOMPARE(s.framesDuplicate, std::uint64_t(2));
}

void TestLinkUnits::streamRates()
{
    StreamRates r;
    r.setDefault(33, 200000); // 5 Hz
    int n = 0;
    for (int i = 0; i < 1000; ++i)
        n += r.due(33, i * 0.001) ? 1 : 0; // 1 s offered at 1 kHz
    QCOMPARE(n, 5);
    QVERIFY(r.request(33, 1000000));
    QCOMPARE(r.interval_us(33), std::int64_t(1000000));
    QVERIFY(r.request(33, 0));
    QCOMPARE(r.interval_us(33), std::int64_t(200000)); // 0 = back to the default
    QVERIFY(r.request(33, -1));
    QVERIFY(!r.due(33, 100.0));
    QVERIFY(!r.request(30, 100000)); // not produced
    QVERIFY(!r.request(33, -5));
    QCOMPARE(r.interval_us(33), std::int64_t(-1));
}

void TestLinkUnits::fenceItemsRandomised()
{
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> lat(-80, 80), lon(-180, 180);
    std::uniform_int_distribution<int> vertices(3, 30), holes(0, 5);
    for (int round = 0; round < 50; ++round) {
        FencePolygons f;
        const auto ring = [&] {
            std::vector<parkbot::GeoPoint> r(static_cast<std::size_t>(vertices(rng)));
            for (auto& p : r)
                p = {lat(rng), lon(rng), 0};
            return r;
        };
        f.inclusion = ring();
        for (int h = holes(rng); h > 0; --h)
            f.exclusions.push_back(ring());
        const auto items = fenceToItems(f);
        for (std::size_t i = 0; i < items.size(); ++i) {
            QCOMPARE(items[i].seq, std::uint16_t(i));
            QCOMPARE(items[i].mission_type, std::uint8_t(MissionType::Fence));
        }
        const FencePolygons back = itemsToFence(items);
        QCOMPARE(back.inclusion.size(), f.inclusion.size());
        QCOMPARE(back.exclusions.size(), f.exclusions.size());
        // With the sub-degE7 params: to ~1e-13 degrees (well under a micrometre).
        for (std::size_t i = 0; i < f.inclusion.size(); ++i) {
            QVERIFY(std::abs(back.inclusion[i].lat_deg - f.inclusion[i].lat_deg) <= 1e-13);
            QVERIFY(std::abs(back.inclusion[i].lon_deg - f.inclusion[i].lon_deg) <= 1e-13);
        }
        // A sender that leaves param3/param4 0 or NaN (generic MAVLink): the degE7 positions.
        auto plain = items;
        for (std::size_t i = 0; i < plain.size(); ++i) {
            plain[i].param3 = i % 2 ? 0.0f : std::nanf("");
            plain[i].param4 = i % 2 ? std::nanf("") : 0.0f;
        }
        const FencePolygons rounded = itemsToFence(plain);
        for (std::size_t i = 0; i < f.inclusion.size(); ++i) {
            QVERIFY(std::abs(rounded.inclusion[i].lat_deg - f.inclusion[i].lat_deg) <= 0.5e-7);
            QVERIFY(std::abs(rounded.inclusion[i].lon_deg - f.inclusion[i].lon_deg) <= 0.5e-7);
        }
    }
}

void TestLinkUnits::fenceItemErrorsSayWhere_data()
{
    QTest::addColumn<int>("breakWhat");
    QTest::addColumn<QString>("message");
    QTest::newRow("wrong command") << 0 << "fence item 3: command 16";
    QTest::newRow("count mismatch") << 1 << "fence item 4: expected vertex 2 of 3";
    QTest::newRow("truncated") << 2 << "only 2 items left";
    QTest::newRow("no inclusion") << 3 << "no inclusion polygon";
    QTest::newRow("two inclusions") << 4 << "a second inclusion polygon";
    QTest::newRow("sub-degE7 out of range") << 5 << "fence item 2: param4 (longitude) 3.000000 is not the vertex's position beyond degE7";
}

void TestLinkUnits::fenceItemErrorsSayWhere()
{
    QFETCH(int, breakWhat);
    QFETCH(QString, message);
    FencePolygons f;
    f.inclusion = {{47, 8, 0}, {47, 8.001, 0}, {47.001, 8, 0}};
    f.exclusions = {{{47.0001, 8.0001, 0}, {47.0001, 8.0002, 0}, {47.0002, 8.0001, 0}}};
    auto items = fenceToItems(f);
    switch (breakWhat) {
    case 0: items[3].command = cmd::kNavWaypoint; break;
    case 1: items[4].param1 = 4; break;
    case 2: items.pop_back(); break;
    case 3: items.erase(items.begin(), items.begin() + 3); break;
    case 4:
        for (auto& it : items)
            it.command = cmd::kFencePolygonVertexInclusion;
        break;
    case 5: items[2].param4 = 3.0f; break;
    }
    try {
        itemsToFence(items);
        QFAIL("accepted");
    } catch (const parkbot::Error& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(message), e.what());
    }
    FencePolygons tooSmall;
    tooSmall.inclusion = {{47, 8, 0}, {47, 8.001, 0}};
    QVERIFY_THROWS_EXCEPTION(parkbot::Error, fenceToItems(tooSmall));
}

QTEST_GUILESS_MAIN(TestLinkUnits)
#include "test_link_units.moc"
