#include "parkbot/comms/gnss/rtcm2.hpp"

#include <bit>

namespace parkbot::gnss {
namespace {

constexpr std::uint32_t kP30 = 0x40000000u;       // D30* of the previous word
constexpr std::uint32_t kDataMask = 0x3fffffc0u;  // d1..d24
constexpr std::uint32_t kPreamble = 0x66;
// Which bits (D29*, D30*, d1..d24) enter each parity bit D25..D30 (GPS ICD-200 table 20-XIV).
constexpr std::uint32_t kParity[6] = {0xbb1f3480u, 0x5d8f9a40u, 0xaec7cd00u, 0x5763e680u, 0x6bb1f340u, 0x8b7a89c0u};

std::uint32_t reverse6(std::uint32_t c)
{
    std::uint32_t r = 0;
    for (int i = 0; i < 6; ++i)
        r |= ((c >> i) & 1u) << (5 - i);
    return r;
}

bool preamble(std::uint32_t w)
{
    return ((w >> 22) & 0xFF) == kPreamble;
}

bool parityOk(std::uint32_t w)
{
    return rtcm2Parity(w) == (w & 0x3F);
}

std::uint32_t data24(std::uint32_t w)
{
    return (w >> 6) & 0xFFFFFF;
}

} // namespace

unsigned rtcm2Parity(std::uint32_t word)
{
    unsigned p = 0;
    for (std::uint32_t mask : kParity)
        p = (p << 1) | (std::popcount(word & mask) & 1u);
    return p;
}

std::vector<Rtcm2Message> Rtcm2Framer::feed(std::span<const std::uint8_t> bytes)
{
    std::vector<Rtcm2Message> out;
    for (std::uint8_t c : bytes)
        feedByte(c, out);
    return out;
}

// Bit-serial synchronisation as gpsd's isgps.c does it: hunt bit by bit for a preamble with
// good parity, then take 30-bit words while the parity holds.
void Rtcm2Framer::feedByte(std::uint8_t byte, std::vector<Rtcm2Message>& out)
{
    ++stats_.bytes;
    if ((byte & 0xC0) != 0x40) {
        ++stats_.non_data_bytes;
        return;
    }
    const std::uint32_t c = reverse6(byte & 0x3F);
    auto put = [&] {
        if (offset_ > 0)
            word_ |= c << offset_;
        else
            word_ |= c >> -offset_;
    };
    if (!locked_) {
        offset_ = -5;
        words_.clear();
        while (offset_ <= 0) {
            word_ <<= 1;
            put();
            if (preamble(word_) && parityOk(word_)) {
                locked_ = true;
                break;
            }
            ++offset_;
        }
    }
    if (!locked_)
        return;
    put();
    if (offset_ <= 0) {
        if (word_ & kP30)
            word_ ^= kDataMask;
        if (parityOk(word_) && (!words_.empty() || preamble(word_))) {
            words_.push_back(word_);
            if (words_.size() >= 2) {
                const std::uint32_t w2 = data24(words_[1]);
                const std::size_t length = (w2 >> 3) & 0x1F;
                if (words_.size() == length + 2) {
                    const std::uint32_t w1 = data24(words_[0]);
                    Rtcm2Message m;
                    m.type = static_cast<int>((w1 >> 10) & 0x3F);
                    m.station_id = static_cast<int>(w1 & 0x3FF);
                    m.zcount_s = static_cast<double>((w2 >> 11) & 0x1FFF) * 0.6;
                    m.sequence = static_cast<int>((w2 >> 8) & 0x7);
                    m.health = static_cast<int>(w2 & 0x7);
                    for (std::size_t i = 2; i < words_.size(); ++i)
                        m.data_words.push_back(data24(words_[i]));
                    out.push_back(std::move(m));
                    ++stats_.messages;
                    words_.clear();
                }
            }
        } else {
            if (!words_.empty() || !parityOk(word_))
                ++stats_.parity_losses;
            locked_ = false;
            words_.clear();
        }
        word_ <<= 30; // keep the two low bits: they are D29*, D30* for the next word
        offset_ += 30;
        put();
    }
    offset_ -= 6;
}

} // namespace parkbot::gnss
