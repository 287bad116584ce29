#include "synthetic_litter.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace parkbot::dataset {
namespace {

cv::Scalar pick(SeededRandom& random, std::initializer_list<cv::Scalar> palette)
{
    const auto i = static_cast<std::size_t>(random.uniformInt(0, static_cast<int>(palette.size()) - 1));
    return *(palette.begin() + static_cast<std::ptrdiff_t>(i));
}

// Canvas with room for a rotated item of w x h px.
LitterItem canvas(double w, double h, const char* kind)
{
    const int side = static_cast<int>(std::ceil(std::hypot(w, h))) + 6;
    LitterItem item;
    item.bgr = cv::Mat(side, side, CV_8UC3, cv::Scalar(0, 0, 0));
    item.alpha = cv::Mat::zeros(side, side, CV_32F);
    item.kind = kind;
    return item;
}

void fillRotatedRect(LitterItem& item, cv::Point2f centre, cv::Size2f size, float angle, const cv::Scalar& colour,
                     float alpha)
{
    cv::Point2f p[4];
    cv::RotatedRect(centre, size, angle).points(p);
    std::vector<cv::Point> poly(p, p + 4);
    cv::fillConvexPoly(item.bgr, poly, colour, cv::LINE_AA);
    cv::fillConvexPoly(item.alpha, poly, cv::Scalar(alpha), cv::LINE_AA);
}

// Surface texture and the camera's softness, so items are not flatter than the grass.
void finish(LitterItem& item, SeededRandom& random, double noiseSd)
{
    cv::Mat noise(item.bgr.size(), CV_16SC3);
    // OpenCV's own RNG, seeded from ours: cv::randn would draw from the thread's global state,
    // which carries over from one build to the next in the same process.
    cv::RNG rng(random.next());
    rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(noiseSd));
    cv::Mat base;
    item.bgr.convertTo(base, CV_16SC3);
    base += noise;
    base.convertTo(item.bgr, CV_8UC3);
    const double blur = random.uniform(0.4, 1.0);
    cv::GaussianBlur(item.bgr, item.bgr, cv::Size(0, 0), blur);
    cv::GaussianBlur(item.alpha, item.alpha, cv::Size(0, 0), blur);
}

LitterItem renderCap(double pxPerMm, SeededRandom& random)
{
    const double r = random.uniform(13, 16.5) * pxPerMm;
    LitterItem item = canvas(2 * r, 2 * r, "cap");
    const cv::Point2f c(item.bgr.cols / 2.0F, item.bgr.rows / 2.0F);
    const cv::Scalar colour = pick(random, {{240, 240, 240}, {40, 40, 200}, {180, 90, 20}, {40, 150, 40},
                                            {20, 120, 240}, {30, 200, 230}, {30, 30, 30}, {200, 200, 200}});
    const int ri = static_cast<int>(std::lround(r));
    cv::circle(item.bgr, c, ri, colour * 0.75, cv::FILLED, cv::LINE_AA);                    // the rim
    cv::circle(item.bgr, c, std::max(1, static_cast<int>(r * 0.8)), colour, cv::FILLED, cv::LINE_AA); // the top
    cv::ellipse(item.bgr, c, cv::Size(std::max(1, ri * 6 / 10), std::max(1, ri * 6 / 10)), -40, 0, 90,
                cv::Scalar(255, 255, 255) * 0.9 + colour * 0.1, std::max(1, ri / 6), cv::LINE_AA); // highlight
    cv::circle(item.alpha, c, ri, cv::Scalar(1.0), cv::FILLED, cv::LINE_AA);
    finish(item, random, 6);
    return item;
}

LitterItem renderCan(double pxPerMm, SeededRandom& random)
{
    const double d = 66 * pxPerMm, len = random.uniform(85, 122) * pxPerMm; // crushed cans are shorter
    LitterItem item = canvas(len, d, "can");
    const cv::Scalar colour = pick(random, {{40, 40, 190}, {160, 60, 20}, {190, 190, 190}, {40, 120, 30}, {30, 30, 30}});
    const cv::Point2f c(item.bgr.cols / 2.0F, item.bgr.rows / 2.0F);
    // Cylinder lying down: bands across its width from dark edge to bright middle (metal).
    const int bands = 9;
    for (int i = 0; i < bands; ++i) {
        const double t = (i + 0.5) / bands - 0.5; // -0.5..0.5 across the diameter
        const double shade = 0.55 + 0.6 * std::cos(t * 3.0);
        const float off = static_cast<float>(t * d);
        fillRotatedRect(item, c + cv::Point2f(0, off), cv::Size2f(static_cast<float>(len), static_cast<float>(d / bands + 1)),
                        0, colour * shade, 1.0F);
    }
    // Silver ends.
    for (const float sign : {-1.0F, 1.0F})
        fillRotatedRect(item, c + cv::Point2f(sign * static_cast<float>(len / 2 - 3 * pxPerMm), 0),
                        cv::Size2f(static_cast<float>(6 * pxPerMm), static_cast<float>(d)), 0, cv::Scalar(200, 200, 205), 1.0F);
    finish(item, random, 5);
    return item;
}

LitterItem renderBottle(double pxPerMm, SeededRandom& random)
{
    const double d = random.uniform(58, 70) * pxPerMm, len = random.uniform(170, 230) * pxPerMm;
    LitterItem item = canvas(len, d, "bottle");
    const cv::Point2f c(item.bgr.cols / 2.0F, item.bgr.rows / 2.0F);
    const cv::Scalar tint = pick(random, {{235, 225, 215}, {220, 235, 200}, {240, 240, 240}});
    // Clear plastic: partly transparent body with bright highlights, an opaque label and cap.
    fillRotatedRect(item, c, cv::Size2f(static_cast<float>(len * 0.8), static_cast<float>(d)), 0, tint, 0.55F);
    fillRotatedRect(item, c + cv::Point2f(static_cast<float>(len * 0.45), 0),
                    cv::Size2f(static_cast<float>(len * 0.12), static_cast<float>(d * 0.45)), 0, tint, 0.6F);
    fillRotatedRect(item, c + cv::Point2f(0, static_cast<float>(-d * 0.25)),
                    cv::Size2f(static_cast<float>(len * 0.75), static_cast<float>(d * 0.12)), 0, cv::Scalar(255, 255, 255), 0.85F);
    const cv::Scalar label = pick(random, {{30, 30, 200}, {200, 120, 20}, {40, 160, 40}, {250, 250, 250}});
    fillRotatedRect(item, c + cv::Point2f(static_cast<float>(-len * 0.05), 0),
                    cv::Size2f(static_cast<float>(len * 0.28), static_cast<float>(d)), 0, label, 1.0F);
    fillRotatedRect(item, c + cv::Point2f(static_cast<float>(len * 0.52), 0),
                    cv::Size2f(static_cast<float>(len * 0.05), static_cast<float>(d * 0.5)), 0,
                    pick(random, {{200, 80, 20}, {240, 240, 240}, {40, 40, 200}}), 1.0F);
    finish(item, random, 4);
    return item;
}

LitterItem renderSheet(double pxPerMm, SeededRandom& random, bool paper)
{
    const double size = random.uniform(50, 120) * pxPerMm;
    LitterItem item = canvas(size, size, paper ? "paper" : "wrapper");
    const cv::Point2f c(item.bgr.cols / 2.0F, item.bgr.rows / 2.0F);
    std::vector<cv::Point> poly;
    const int corners = random.uniformInt(5, 9);
    for (int i = 0; i < corners; ++i) {
        const double a = (i + random.uniform(-0.3, 0.3)) * 2 * M_PI / corners;
        const double rr = size / 2 * random.uniform(0.55, 1.0);
        poly.emplace_back(static_cast<int>(c.x + rr * std::cos(a)), static_cast<int>(c.y + rr * std::sin(a) * random.uniform(0.5, 1.0)));
    }
    const cv::Scalar colour = paper ? pick(random, {{245, 245, 245}, {225, 235, 240}, {200, 220, 230}})
                                    : pick(random, {{30, 30, 220}, {220, 150, 30}, {30, 200, 240}, {180, 40, 160},
                                                    {210, 210, 210}, {40, 180, 60}});
    cv::fillPoly(item.bgr, std::vector<std::vector<cv::Point>>{poly}, colour, cv::LINE_AA);
    cv::fillPoly(item.alpha, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(1.0), cv::LINE_AA);
    // Creases: light and dark lines across the sheet, and a printed stripe on wrappers.
    cv::Mat inside;
    cv::compare(item.alpha, 0.5, inside, cv::CMP_GT);
    for (int i = 0; i < random.uniformInt(3, 7); ++i) {
        const cv::Point a(random.uniformInt(0, item.bgr.cols - 1), random.uniformInt(0, item.bgr.rows - 1));
        const cv::Point b(random.uniformInt(0, item.bgr.cols - 1), random.uniformInt(0, item.bgr.rows - 1));
        cv::Mat line = item.bgr.clone();
        cv::line(line, a, b, colour * (random.chance(0.5) ? 0.7 : 1.15), std::max(1, static_cast<int>(2 * pxPerMm)), cv::LINE_AA);
        line.copyTo(item.bgr, inside);
    }
    if (!paper) {
        cv::Mat stripe = item.bgr.clone();
        cv::line(stripe, cv::Point(0, item.bgr.rows / 2), cv::Point(item.bgr.cols, item.bgr.rows / 2 + random.uniformInt(-10, 10)),
                 pick(random, {{255, 255, 255}, {20, 20, 20}, {0, 215, 255}}), std::max(2, static_cast<int>(size / 8)));
        stripe.copyTo(item.bgr, inside);
    }
    finish(item, random, paper ? 4 : 7);
    return item;
}

LitterItem renderButt(double pxPerMm, SeededRandom& random)
{
    const double d = random.uniform(7, 8.5) * pxPerMm, len = random.uniform(22, 34) * pxPerMm;
    LitterItem item = canvas(len, d, "butt");
    const cv::Point2f c(item.bgr.cols / 2.0F, item.bgr.rows / 2.0F);
    const float filter = static_cast<float>(std::min(len * 0.6, 20 * pxPerMm));
    fillRotatedRect(item, c, cv::Size2f(static_cast<float>(len), static_cast<float>(d)), 0, cv::Scalar(235, 240, 245), 1.0F);
    fillRotatedRect(item, c + cv::Point2f(static_cast<float>(len / 2) - filter / 2, 0), cv::Size2f(filter, static_cast<float>(d)), 0,
                    pick(random, {{70, 140, 210}, {200, 210, 220}}), 1.0F);
    fillRotatedRect(item, c - cv::Point2f(static_cast<float>(len / 2 - pxPerMm), 0),
                    cv::Size2f(static_cast<float>(2 * pxPerMm), static_cast<float>(d)), 0, cv::Scalar(60, 60, 70), 1.0F);
    finish(item, random, 4);
    return item;
}

} // namespace

LitterItem cutOutObject(const cv::Mat& photoBgr, const cv::Rect& box_px)
{
    const cv::Rect bounds(0, 0, photoBgr.cols, photoBgr.rows);
    const cv::Rect box = box_px & bounds;
    const int grow = std::max(4, std::max(box.width, box.height) / 5);
    const cv::Rect ring = cv::Rect(box.x - grow, box.y - grow, box.width + 2 * grow, box.height + 2 * grow) & bounds;

    // The grass's colour: mean and spread in Lab of the ring around the box.
    cv::Mat lab;
    cv::cvtColor(photoBgr(ring), lab, cv::COLOR_BGR2Lab);
    lab.convertTo(lab, CV_32FC3);
    cv::Mat ringMask(ring.size(), CV_8U, cv::Scalar(255));
    ringMask(cv::Rect(box.x - ring.x, box.y - ring.y, box.width, box.height)).setTo(0);
    cv::Scalar mean, sd;
    cv::meanStdDev(lab, mean, sd, ringMask);
    const cv::Mat boxLab = lab(cv::Rect(box.x - ring.x, box.y - ring.y, box.width, box.height));

    LitterItem item;
    item.kind = "cutout";
    item.bgr = photoBgr(box).clone();
    item.alpha = cv::Mat::zeros(box.size(), CV_32F);
    cv::Mat ellipse = cv::Mat::zeros(box.size(), CV_32F);
    cv::ellipse(ellipse, cv::Point(box.width / 2, box.height / 2), cv::Size(box.width / 2, box.height / 2), 0, 0, 360,
                cv::Scalar(1.0), cv::FILLED);
    for (int y = 0; y < box.height; ++y)
        for (int x = 0; x < box.width; ++x) {
            const auto v = boxLab.at<cv::Vec3f>(y, x);
            double d2 = 0;
            for (int k = 0; k < 3; ++k) {
                const double z = (v[k] - mean[k]) / std::max(sd[k], 3.0);
                d2 += z * z;
            }
            // Soft: 2 sd from the grass -> 0, 3.5 sd -> 1.
            item.alpha.at<float>(y, x) = static_cast<float>(std::clamp((std::sqrt(d2) - 2.0) / 1.5, 0.0, 1.0));
        }
    cv::morphologyEx(item.alpha, item.alpha, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
    item.alpha = item.alpha.mul(ellipse);
    // Grass too like the object (dry lawn, dark waste in shade): the ellipse is the better mask.
    if (cv::sum(item.alpha)[0] < 0.25 * cv::sum(ellipse)[0])
        item.alpha = ellipse;
    cv::GaussianBlur(item.alpha, item.alpha, cv::Size(0, 0), 1.2);
    return item;
}

LitterItem renderLitter(const std::string& kind, double pxPerMm, SeededRandom& random)
{
    if (kind == "cap")
        return renderCap(pxPerMm, random);
    if (kind == "can")
        return renderCan(pxPerMm, random);
    if (kind == "bottle")
        return renderBottle(pxPerMm, random);
    if (kind == "wrapper")
        return renderSheet(pxPerMm, random, false);
    if (kind == "paper")
        return renderSheet(pxPerMm, random, true);
    return renderButt(pxPerMm, random);
}

cv::Rect compositeWithShadow(cv::Mat& grass, const LitterItem& item, cv::Point2d centre_px, double angle_deg, double scale,
                             SeededRandom& random)
{
    // Rotate and scale the item onto a canvas the size of the grass, centred at centre_px.
    cv::Mat m = cv::getRotationMatrix2D(cv::Point2f(item.bgr.cols / 2.0F, item.bgr.rows / 2.0F), angle_deg, scale);
    m.at<double>(0, 2) += centre_px.x - item.bgr.cols / 2.0;
    m.at<double>(1, 2) += centre_px.y - item.bgr.rows / 2.0;
    cv::Mat colour, alpha;
    cv::warpAffine(item.bgr, colour, m, grass.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    cv::warpAffine(item.alpha, alpha, m, grass.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);

    // Cast shadow: the mask moved away from the light and blurred, darkening the grass under it.
    const double itemSize = std::max(item.bgr.cols, item.bgr.rows) * scale;
    const double direction = random.uniform(0, 2 * M_PI), length = random.uniform(0.04, 0.15) * itemSize + 1;
    cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, length * std::cos(direction), 0, 1, length * std::sin(direction));
    cv::Mat shadow;
    cv::warpAffine(alpha, shadow, shift, grass.size());
    cv::GaussianBlur(shadow, shadow, cv::Size(0, 0), std::max(1.0, 0.05 * itemSize));
    const double darkness = random.uniform(0.25, 0.55);

    cv::Mat g;
    grass.convertTo(g, CV_32FC3);
    cv::Mat c;
    colour.convertTo(c, CV_32FC3);
    for (int y = 0; y < g.rows; ++y)
        for (int x = 0; x < g.cols; ++x) {
            const float a = alpha.at<float>(y, x), s = static_cast<float>(1.0 - darkness * shadow.at<float>(y, x));
            auto& px = g.at<cv::Vec3f>(y, x);
            px = px * s * (1.0F - a) + c.at<cv::Vec3f>(y, x) * a;
        }
    g.convertTo(grass, CV_8UC3);

    cv::Mat visible;
    cv::compare(alpha, 0.3, visible, cv::CMP_GT);
    return cv::boundingRect(visible);
}

} // namespace parkbot::dataset
