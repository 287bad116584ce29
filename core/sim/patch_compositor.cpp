#include "parkbot/sim/patch_compositor.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/sim/random_source.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace parkbot::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Premultiplied float BGRA of a BGRA sprite (so resampling does not bleed the transparent black in).
cv::Mat premultiplied(const cv::Mat& bgra)
{
    cv::Mat f;
    bgra.convertTo(f, CV_32FC4, 1.0 / 255.0);
    for (int y = 0; y < f.rows; ++y) {
        auto* p = f.ptr<cv::Vec4f>(y);
        for (int x = 0; x < f.cols; ++x)
            for (int k = 0; k < 3; ++k)
                p[x][k] *= p[x][3];
    }
    return f;
}

} // namespace

cv::Mat compositeSprite(cv::Mat& image, const cv::Mat& spriteBgra, double spritePixel_m, const ItemPlacement& where)
{
    if (image.empty() || image.type() != CV_8UC3)
        throw Error("compositor: the ground image must be a non-empty 8-bit BGR image");
    if (spriteBgra.empty() || spriteBgra.type() != CV_8UC4)
        throw Error("compositor: the sprite must be a non-empty 8-bit BGRA image");
    if (!(spritePixel_m > 0.0) || !(where.pixel_m > 0.0))
        throw Error("compositor: pixel sizes must be positive");
    cv::Mat sprite = premultiplied(spriteBgra);
    double sp = spritePixel_m;
    // Much finer than the image: average down first (a bilinear warp would alias the detail).
    if (sp / where.pixel_m < 0.5) {
        const double k = sp / where.pixel_m * 2.0;
        cv::Mat small;
        cv::resize(sprite, small, {}, k, k, cv::INTER_AREA);
        sp *= static_cast<double>(sprite.cols) / small.cols;
        sprite = small;
    }
    const double s = sp / where.pixel_m, c = std::cos(where.yaw_rad), sn = std::sin(where.yaw_rad);
    const double scx = 0.5 * (sprite.cols - 1), scy = 0.5 * (sprite.rows - 1);
    // Sprite +x (the item's long axis) goes to image direction (cos, -sin): counter-clockwise
    // on screen with image y down; sprite +y to (sin, cos).
    const double a = s * c, b = s * sn, d = -s * sn, e = s * c;
    cv::Matx23d m(a, b, where.centre_px.x - (a * scx + b * scy), d, e, where.centre_px.y - (d * scx + e * scy));
    // Only the item's bounding box (plus the shadow's reach) is worked on.
    const double reach = 0.5 * std::hypot(sprite.cols, sprite.rows) * s + 4.0 + 0.01 / where.pixel_m;
    const cv::Rect box = cv::Rect(static_cast<int>(std::floor(where.centre_px.x - reach)),
                                  static_cast<int>(std::floor(where.centre_px.y - reach)),
                                  static_cast<int>(2 * reach) + 2, static_cast<int>(2 * reach) + 2) &
                         cv::Rect(0, 0, image.cols, image.rows);
    cv::Mat mask(image.size(), CV_8UC1, cv::Scalar(0));
    if (box.empty())
        return mask;
    cv::Matx23d local = m;
    local(0, 2) -= box.x;
    local(1, 2) -= box.y;
    cv::Mat warped;
    cv::warpAffine(sprite, warped, local, box.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
    // Contact shadow: the outline, softened and pushed a few millimetres away from the sun.
    cv::Mat alpha;
    cv::extractChannel(warped, alpha, 3);
    cv::Mat shadow;
    const double dirNorm = std::max(1e-9, std::hypot(where.shadowDirection.x, where.shadowDirection.y));
    const double shift_px = 0.005 / where.pixel_m;
    cv::Matx23d shiftM(1, 0, shift_px * where.shadowDirection.x / dirNorm, 0, 1, shift_px * where.shadowDirection.y / dirNorm);
    cv::warpAffine(alpha, shadow, shiftM, alpha.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
    const double sigma_px = std::max(0.7, 0.004 / where.pixel_m);
    cv::GaussianBlur(shadow, shadow, {0, 0}, sigma_px);
    cv::Mat roi = image(box);
    cv::Mat maskRoi = mask(box);
    for (int y = 0; y < box.height; ++y) {
        auto* px = roi.ptr<cv::Vec3b>(y);
        const auto* w = warped.ptr<cv::Vec4f>(y);
        const auto* sh = shadow.ptr<float>(y);
        auto* mk = maskRoi.ptr<std::uint8_t>(y);
        for (int x = 0; x < box.width; ++x) {
            const double dark = 1.0 - where.shadowStrength * std::min(1.0f, sh[x]);
            const double al = std::clamp(static_cast<double>(w[x][3]), 0.0, 1.0);
            for (int k = 0; k < 3; ++k)
                px[x][k] = cv::saturate_cast<std::uint8_t>(w[x][k] * 255.0 + (1.0 - al) * px[x][k] * dark);
            mk[x] = cv::saturate_cast<std::uint8_t>(al * 255.0);
        }
    }
    return mask;
}

SyntheticItem compositeItem(const cv::Mat& grassBgr, ItemKind kind, std::uint64_t seed, const SyntheticItemOptions& o)
{
    if (grassBgr.empty() || grassBgr.type() != CV_8UC3)
        throw Error("compositor: the grass image must be a non-empty 8-bit BGR image");
    if (!(o.patchSize_m > 0.0) || !(o.sizeScaleMin > 0.0 && o.sizeScaleMax >= o.sizeScaleMin))
        throw Error("compositor: patch size and size scales must be positive (min <= max)");
    RandomSource random(seed, 300);
    const KindLook& look = kindLook(kind);
    SyntheticItem out;
    out.appearance.kind = kind;
    const double scale = random.uniform(o.sizeScaleMin, o.sizeScaleMax + 1e-12);
    out.appearance.length_m = look.length_m * scale;
    out.appearance.width_m = look.width_m * scale;
    const auto* colour = look.palette[static_cast<int>(random.uniform(0, 3)) % 3];
    std::copy(colour, colour + 3, out.appearance.bgr);
    out.appearance.lookSeed = seed * 0x9E3779B97F4A7C15ULL + 0x5EED;
    out.placement.pixel_m = o.patchSize_m / grassBgr.cols;
    const double spritePixel_m = std::clamp(0.5 * out.placement.pixel_m, 0.0005, 0.01);
    const cv::Mat sprite = renderItemSprite(out.appearance, spritePixel_m);
    const auto drawPose = [&] {
        if (o.acrossEdge) {
            const double side = random.uniform(0, 1) < 0.5 ? -1.0 : 1.0;
            const double across = side * random.uniform(o.maxCentreOffset, 0.5), along = random.uniform(-0.5, 0.5);
            const bool acrossX = random.uniform(0, 1) < 0.5;
            out.placement.centre_px = {(0.5 + (acrossX ? across : along)) * grassBgr.cols - 0.5,
                                       (0.5 + (acrossX ? along : across)) * grassBgr.rows - 0.5};
        } else {
            out.placement.centre_px = {(0.5 + random.uniform(-o.maxCentreOffset, o.maxCentreOffset)) * grassBgr.cols - 0.5,
                                       (0.5 + random.uniform(-o.maxCentreOffset, o.maxCentreOffset)) * grassBgr.rows - 0.5};
        }
        out.placement.yaw_rad = random.uniform(-kPi, kPi);
    };
    drawPose();
    if (o.acrossEdge) {
        // The item's whole area in image pixels, against what a placement leaves inside the image:
        // a sliver is no picture of an item, so such a pose is drawn again (16 poses at most; the
        // last one is kept, with its share).
        cv::Mat spriteAlpha;
        cv::extractChannel(sprite, spriteAlpha, 3);
        const double scale_px = spritePixel_m / out.placement.pixel_m;
        const double whole = cv::sum(spriteAlpha)[0] * scale_px * scale_px;
        for (int pose = 1;; ++pose) {
            cv::Mat blank(grassBgr.size(), CV_8UC3, cv::Scalar::all(0));
            ItemPlacement dry = out.placement;
            dry.shadowStrength = 0.0;
            out.visibleShare = whole > 0 ? std::min(1.0, cv::sum(compositeSprite(blank, sprite, spritePixel_m, dry))[0] / whole) : 0.0;
            if (out.visibleShare >= o.minVisibleShare || pose == 16)
                break;
            drawPose();
        }
    }
    const double sun = random.uniform(-kPi, kPi);
    out.placement.shadowDirection = {std::cos(sun), std::sin(sun)};
    out.bgr = grassBgr.clone();
    out.mask = compositeSprite(out.bgr, sprite, spritePixel_m, out.placement);
    return out;
}

} // namespace parkbot::sim
