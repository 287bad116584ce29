#include "parkbot/sim/item_sprites.hpp"

#include "parkbot/core/error.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

namespace parkbot::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Rgbf {
    double b, g, r;
};

Rgbf scaled(const std::uint8_t bgr[3], double k) { return {bgr[0] * k, bgr[1] * k, bgr[2] * k}; }
Rgbf mixed(Rgbf a, Rgbf b, double t) { return {a.b + (b.b - a.b) * t, a.g + (b.g - a.g) * t, a.r + (b.r - a.r) * t}; }
Rgbf times(Rgbf a, double k) { return {a.b * k, a.g * k, a.r * k}; }

/// A canvas in the item's frame: u along the long axis, v across it (metres, from the centre).
class Canvas {
public:
    Canvas(const ItemAppearance& look, double pixel_m, double reach = 1.0)
        : px_(pixel_m)
    {
        pad_ = 3;
        w_ = static_cast<int>(std::ceil(look.length_m * reach / px_)) + 2 * pad_;
        h_ = static_cast<int>(std::ceil(look.width_m * reach / px_)) + 2 * pad_;
        w_ = std::max(w_, 4);
        h_ = std::max(h_, 4);
        colour_ = cv::Mat(h_, w_, CV_32FC3, cv::Scalar(0, 0, 0));
        alpha_ = cv::Mat(h_, w_, CV_32FC1, cv::Scalar(0));
    }
    double u(int x) const { return (x + 0.5 - 0.5 * w_) * px_; }
    double v(int y) const { return (0.5 * h_ - (y + 0.5)) * px_; }
    /// Calls f(u, v) for every pixel; f returns the alpha (0: leave it) and sets the colour.
    void paint(const std::function<double(double, double, Rgbf&)>& f)
    {
        for (int y = 0; y < h_; ++y)
            for (int x = 0; x < w_; ++x) {
                Rgbf c{0, 0, 0};
                const double a = std::clamp(f(u(x), v(y), c), 0.0, 1.0);
                if (a <= 0.0)
                    continue;
                // "over" the pixel already there (layers drawn in order)
                cv::Vec3f& dst = colour_.at<cv::Vec3f>(y, x);
                float& da = alpha_.at<float>(y, x);
                const double outA = a + da * (1 - a);
                const double k = outA > 0 ? 1.0 / outA : 0.0;
                dst[0] = static_cast<float>((c.b * a + dst[0] * da * (1 - a)) * k);
                dst[1] = static_cast<float>((c.g * a + dst[1] * da * (1 - a)) * k);
                dst[2] = static_cast<float>((c.r * a + dst[2] * da * (1 - a)) * k);
                da = static_cast<float>(outA);
            }
    }
    /// Edge anti-aliasing: alpha ramps over about one pixel at a signed distance d (m, > 0 inside).
    double edge(double d) const { return std::clamp(0.5 + d / px_, 0.0, 1.0); }
    double pixel_m() const { return px_; }
    cv::Mat finish(cv::RNG& rng, double grain) const
    {
        cv::Mat noise(h_, w_, CV_32FC3);
        rng.fill(noise, cv::RNG::NORMAL, 0, grain);
        cv::Mat c = colour_ + noise, out(h_, w_, CV_8UC4);
        for (int y = 0; y < h_; ++y)
            for (int x = 0; x < w_; ++x) {
                const cv::Vec3f p = c.at<cv::Vec3f>(y, x);
                out.at<cv::Vec4b>(y, x) = {cv::saturate_cast<std::uint8_t>(p[0]), cv::saturate_cast<std::uint8_t>(p[1]),
                                           cv::saturate_cast<std::uint8_t>(p[2]),
                                           cv::saturate_cast<std::uint8_t>(alpha_.at<float>(y, x) * 255.0f)};
            }
        return out;
    }

private:
    double px_;
    int pad_ = 3, w_ = 0, h_ = 0;
    cv::Mat colour_, alpha_;
};

/// Smooth random function of one variable (sum of a few sines), amplitude ~1.
struct Wobble {
    double a[3], f[3], ph[3];
    explicit Wobble(cv::RNG& rng)
    {
        for (int i = 0; i < 3; ++i) {
            a[i] = rng.uniform(0.3, 1.0) / (i + 1);
            f[i] = rng.uniform(1.0, 3.0) * (i + 1);
            ph[i] = rng.uniform(0.0, 2 * kPi);
        }
    }
    double operator()(double t) const
    {
        double s = 0;
        for (int i = 0; i < 3; ++i)
            s += a[i] * std::sin(f[i] * t + ph[i]);
        return s / 1.8;
    }
};

/// Lighting of a cylinder lying along u, seen from above, sun from +v: bright stripe, dark far side.
double cylinderShade(double vNorm) // vNorm -1..1 across
{
    const double n = std::sqrt(std::max(0.0, 1 - vNorm * vNorm));
    return 0.45 + 0.45 * n + 0.25 * std::max(0.0, vNorm) * n;
}

double specular(double vNorm, double at, double width) { return std::exp(-std::pow((vNorm - at) / width, 2)); }

const std::uint8_t kPrint[][3] = {{30, 30, 200}, {200, 80, 20}, {20, 160, 230}, {240, 240, 240}, {40, 40, 40}, {30, 170, 60}};

cv::Mat drawBottle(const ItemAppearance& L, double px, cv::RNG& rng)
{
    Canvas cv_(L, px);
    const double hl = 0.5 * L.length_m, hw = 0.5 * L.width_m;
    const bool clear = L.bgr[0] > 150 && L.bgr[1] > 150; // clear PET: see-through
    const Rgbf body = scaled(L.bgr, 1.0);
    const std::uint8_t* label = kPrint[rng.uniform(0, 6)];
    const double labelFrom = rng.uniform(-0.15, 0.0) * L.length_m, labelTo = labelFrom + rng.uniform(0.25, 0.35) * L.length_m;
    const std::uint8_t* capColour = kPrint[rng.uniform(0, 6)];
    cv_.paint([&](double u, double v, Rgbf& c) {
        // Radius along the bottle: full body, a shoulder taper, the neck, the cap at +u.
        const double t = (u + hl) / L.length_m; // 0 base .. 1 cap
        double r = hw * (t < 0.04 ? 0.85 + 3.75 * t : 1.0);
        if (t > 0.62)
            r = hw * (1.0 - 0.62 * std::min(1.0, (t - 0.62) / 0.2));
        if (t > 0.9)
            r = 0.4 * hw;
        if (t > 1.0)
            return 0.0;
        const double a = cv_.edge(r - std::abs(v)) * cv_.edge(hl - std::abs(u));
        if (a <= 0)
            return 0.0;
        const double vn = std::clamp(v / std::max(r, 1e-6), -1.0, 1.0);
        if (t > 0.9) { // cap, ridged
            c = times(scaled(capColour, cylinderShade(vn)), 0.85 + 0.15 * std::cos(u / 0.0015));
            return a;
        }
        if (u > labelFrom && u < labelTo) { // label band, printed
            const bool stripe = std::fmod(std::abs(v) + 1.0, 0.02) < 0.007;
            c = times(stripe ? Rgbf{235, 235, 235} : scaled(label, 1.0), cylinderShade(vn));
            return a;
        }
        const double ribs = t < 0.12 ? 0.85 + 0.15 * std::cos(u / 0.003) : 1.0;
        const double spec = specular(vn, 0.45, 0.12);
        c = mixed(times(body, cylinderShade(vn) * ribs), {250, 250, 250}, 0.85 * spec);
        return a * (clear ? 0.5 + 0.45 * spec + 0.25 * std::abs(vn) : 1.0);
    });
    return cv_.finish(rng, 3.0);
}

cv::Mat drawCan(const ItemAppearance& L, double px, cv::RNG& rng)
{
    Canvas cv_(L, px);
    const double hl = 0.5 * L.length_m, hw = 0.5 * L.width_m;
    const std::uint8_t* second = kPrint[rng.uniform(0, 6)];
    const double bandAt = rng.uniform(-0.2, 0.2) * L.length_m, bandW = rng.uniform(0.015, 0.035);
    const double dentU = rng.uniform(-0.3, 0.3) * L.length_m, dentV = rng.uniform(-0.5, 0.5) * hw;
    cv_.paint([&](double u, double v, Rgbf& c) {
        const double a = cv_.edge(hw - std::abs(v)) * cv_.edge(hl - std::abs(u));
        if (a <= 0)
            return 0.0;
        const double vn = std::clamp(v / hw, -1.0, 1.0);
        const double metal = cylinderShade(vn);
        const double spec = specular(vn, 0.35, 0.1) + 0.5 * specular(vn, -0.6, 0.08);
        Rgbf base = scaled(L.bgr, 1.0);
        if (hl - std::abs(u) < 0.008) // the aluminium ends with their rim
            base = {185, 188, 192};
        else if (std::abs(u - bandAt) < bandW)
            base = scaled(second, 1.0);
        const double dent = 1.0 - 0.35 * std::exp(-(std::pow(u - dentU, 2) + std::pow(v - dentV, 2)) / (0.012 * 0.012));
        c = mixed(times(base, metal * dent), {255, 255, 255}, std::min(1.0, 0.9 * spec));
        if (std::abs(hl - std::abs(u) - 0.008) < 0.0012)
            c = times(c, 0.6);
        return a;
    });
    return cv_.finish(rng, 3.0);
}

/// A crumpled sheet: an irregular outline, creases (light and dark straight lines), texture.
cv::Mat drawSheet(const ItemAppearance& L, double px, cv::RNG& rng, double crumple, double shine, int creases,
                  const std::uint8_t* print)
{
    Canvas cv_(L, px);
    const double hl = 0.5 * L.length_m, hw = 0.5 * L.width_m;
    const Wobble outline(rng);
    struct Crease {
        double nx, ny, d, side;
    };
    std::vector<Crease> cr;
    for (int i = 0; i < creases; ++i) {
        const double ang = rng.uniform(0.0, kPi);
        cr.push_back({std::cos(ang), std::sin(ang), rng.uniform(-0.7, 0.7) * hw, rng.uniform(0, 2) ? 1.0 : -1.0});
    }
    const double printU = rng.uniform(-0.3, 0.3) * L.length_m;
    cv_.paint([&](double u, double v, Rgbf& c) {
        const double ang = std::atan2(v / hw, u / hl);
        const double rho = std::hypot(u / hl, v / hw);
        const double limit = 1.0 - crumple * (0.5 + 0.5 * outline(ang * 1.5));
        const double a = cv_.edge((limit - rho) * std::min(hl, hw));
        if (a <= 0)
            return 0.0;
        // Facets between creases: each crease tilts the sheet on one side of it.
        double shade = 0.9;
        for (const Crease& k : cr) {
            const double s = u * k.nx + v * k.ny - k.d;
            shade += 0.09 * k.side * std::tanh(s / 0.004);
            shade -= 0.18 * std::exp(-std::pow(s / 0.0015, 2)); // the fold line itself
        }
        shade = std::clamp(shade, 0.45, 1.25);
        Rgbf base = scaled(L.bgr, 1.0);
        if (print && std::abs(u - printU) < 0.018 && std::abs(v) < 0.6 * hw)
            base = scaled(print, 1.0);
        c = mixed(times(base, shade), {255, 255, 255}, std::clamp(shine * (shade - 1.0) * 4.0, 0.0, 0.8));
        return a;
    });
    return cv_.finish(rng, 4.0);
}

cv::Mat drawCup(const ItemAppearance& L, double px, cv::RNG& rng)
{
    // Standing, seen from above: the rim ring, the inside in shade, the base far below.
    Canvas cv_(L, px);
    const double r = 0.5 * std::min(L.length_m, L.width_m);
    const std::uint8_t* logo = kPrint[rng.uniform(0, 6)];
    const bool lying = rng.uniform(0.0, 1.0) < 0.5;
    cv_.paint([&](double u, double v, Rgbf& c) {
        if (lying) { // on its side: a tapering tube, open end at +u
            const double t = (u + r) / (2 * r);
            const double rr = r * (0.7 + 0.3 * t);
            const double a = cv_.edge(rr - std::abs(v)) * cv_.edge(r - std::abs(u));
            if (a <= 0)
                return 0.0;
            const double vn = std::clamp(v / rr, -1.0, 1.0);
            c = times(std::abs(u) < 0.3 * r ? scaled(logo, 1.0) : scaled(L.bgr, 1.0), cylinderShade(vn));
            if (u > r - 0.006)
                c = {60, 60, 65}; // looking into the open end
            return a;
        }
        const double d = std::hypot(u, v);
        const double a = cv_.edge(r - d);
        if (a <= 0)
            return 0.0;
        if (d > r - 0.004) // rolled rim
            c = times(scaled(L.bgr, 1.0), 1.05);
        else if (d < 0.62 * r) // the base, lit through the open top
            c = times(scaled(L.bgr, 1.0), 0.6 + 0.1 * (v / r));
        else // the inside wall: in shade on the sun's side, lit opposite
            c = times(scaled(L.bgr, 1.0), 0.55 - 0.25 * (v / d));
        return a;
    });
    return cv_.finish(rng, 3.0);
}

cv::Mat drawCap(const ItemAppearance& L, double px, cv::RNG& rng)
{
    Canvas cv_(L, px);
    const double r = 0.5 * std::min(L.length_m, L.width_m);
    const bool upsideDown = rng.uniform(0.0, 1.0) < 0.4;
    cv_.paint([&](double u, double v, Rgbf& c) {
        const double d = std::hypot(u, v);
        const double a = cv_.edge(r - d);
        if (a <= 0)
            return 0.0;
        const double ang = std::atan2(v, u);
        if (d > 0.8 * r) // the ridged skirt
            c = times(scaled(L.bgr, 1.0), 0.75 + 0.2 * std::cos(ang * 40) + 0.1 * std::sin(ang));
        else if (upsideDown) // looking into it: the liner
            c = times(Rgbf{225, 225, 220}, 0.8 + 0.1 * v / r);
        else
            c = mixed(times(scaled(L.bgr, 1.0), 0.95 + 0.1 * v / r), {255, 255, 255}, 0.5 * specular(v / r, 0.45, 0.2));
        return a;
    });
    return cv_.finish(rng, 3.0);
}

cv::Mat drawLeaf(const ItemAppearance& L, double px, cv::RNG& rng)
{
    Canvas cv_(L, px);
    const double hl = 0.5 * L.length_m, hw = 0.5 * L.width_m;
    const double curl = rng.uniform(-0.3, 0.3);
    cv_.paint([&](double u, double v, Rgbf& c) {
        const double t = (u + hl) / L.length_m;
        if (t < 0 || t > 1)
            return 0.0;
        const double mid = curl * hw * std::sin(kPi * t);
        const double half = hw * std::pow(std::sin(kPi * std::pow(t, 0.8)), 0.9);
        const double a = cv_.edge(half - std::abs(v - mid));
        if (a <= 0)
            return 0.0;
        const double across = (v - mid) / std::max(half, 1e-6);
        double shade = 0.9 + 0.15 * across;
        if (std::abs(v - mid) < 0.0012)
            shade = 1.25; // midrib
        else if (std::abs(std::fmod(u - std::abs(v - mid) * 1.2 + 1.0, 0.012) - 0.006) < 0.0007)
            shade = 1.12; // veins
        c = times(scaled(L.bgr, 1.0), shade);
        return a;
    });
    return cv_.finish(rng, 5.0);
}

cv::Mat drawTwig(const ItemAppearance& L, double px, cv::RNG& rng)
{
    Canvas cv_(L, px, 1.0);
    const double hl = 0.5 * L.length_m, hw = 0.5 * L.width_m;
    const Wobble bend(rng);
    cv_.paint([&](double u, double v, Rgbf& c) {
        const double t = u / hl;
        const double centre = 0.3 * hw * bend(t * 2.0);
        const double radius = hw * (0.9 - 0.35 * (t + 1) / 2);
        const double a = cv_.edge(radius - std::abs(v - centre)) * cv_.edge(hl - std::abs(u));
        if (a <= 0)
            return 0.0;
        const double vn = std::clamp((v - centre) / radius, -1.0, 1.0);
        const double bark = 0.85 + 0.15 * std::sin(u / 0.0025 + 3 * vn);
        c = times(scaled(L.bgr, 1.0), cylinderShade(vn) * bark);
        return a;
    });
    return cv_.finish(rng, 5.0);
}

cv::Mat drawFlower(const ItemAppearance& L, double px, cv::RNG& rng)
{
    Canvas cv_(L, px);
    const double r = 0.5 * std::min(L.length_m, L.width_m);
    const int petals = rng.uniform(8, 15);
    const double turn = rng.uniform(0.0, kPi);
    cv_.paint([&](double u, double v, Rgbf& c) {
        const double d = std::hypot(u, v), ang = std::atan2(v, u) + turn;
        if (d < 0.3 * r) { // the disc
            c = {30, 190, 235};
            c = times(c, 0.9 + 0.2 * std::sin(d / 0.0008));
            return cv_.edge(0.3 * r - d) + 0.0;
        }
        const double petal = std::pow(std::abs(std::cos(0.5 * petals * ang)), 0.6);
        const double a = cv_.edge(r * (0.45 + 0.55 * petal) - d);
        if (a <= 0)
            return 0.0;
        c = times(scaled(L.bgr, 1.0), 0.85 + 0.2 * petal);
        return a;
    });
    return cv_.finish(rng, 4.0);
}

} // namespace

ItemAppearance appearanceOf(const WorldItem& item)
{
    ItemAppearance a;
    a.kind = item.kind;
    a.length_m = item.length_m;
    a.width_m = item.width_m;
    std::copy(item.bgr, item.bgr + 3, a.bgr);
    a.lookSeed = item.lookSeed;
    return a;
}

cv::Mat renderItemSprite(const ItemAppearance& look, double pixel_m)
{
    if (!(pixel_m >= 0.0005 && pixel_m <= 0.01))
        throw Error("item sprite: pixel size " + std::to_string(pixel_m) + " m must be 0.0005 .. 0.01 m");
    if (!(look.length_m > 0.0 && look.width_m > 0.0 && look.length_m < 2.0 && look.width_m < 2.0))
        throw Error("item sprite: size must be 0 .. 2 m");
    cv::RNG rng(look.lookSeed | 1u);
    switch (look.kind) {
    case ItemKind::Bottle: return drawBottle(look, pixel_m, rng);
    case ItemKind::Can: return drawCan(look, pixel_m, rng);
    case ItemKind::Wrapper: return drawSheet(look, pixel_m, rng, 0.3, 1.0, 9, kPrint[rng.uniform(0, 6)]);
    case ItemKind::Cup: return drawCup(look, pixel_m, rng);
    case ItemKind::PaperBag: return drawSheet(look, pixel_m, rng, 0.12, 0.0, 6, nullptr);
    case ItemKind::BottleCap: return drawCap(look, pixel_m, rng);
    case ItemKind::Napkin: return drawSheet(look, pixel_m, rng, 0.22, 0.3, 7, nullptr);
    case ItemKind::Leaf: return drawLeaf(look, pixel_m, rng);
    case ItemKind::Twig: return drawTwig(look, pixel_m, rng);
    case ItemKind::Flower: return drawFlower(look, pixel_m, rng);
    }
    throw Error("item sprite: unknown kind");
}

} // namespace parkbot::sim
