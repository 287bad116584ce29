#include "parkbot/planning/plan_render.hpp"

#include "parkbot/core/error.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace parkbot::planning {

void renderPlanPng(const Field& field, const CoveragePlan& plan, const std::string& path, int maxSide_px)
{
    const Box2 box = boundingBox(field.boundary());
    const double margin_m = std::max(box.width(), box.height()) * 0.03 + 0.5;
    const double span = std::max(box.width(), box.height()) + 2 * margin_m;
    const double scale = std::max(64, maxSide_px) / span; // pixels per metre
    const int w = static_cast<int>(std::ceil((box.width() + 2 * margin_m) * scale));
    const int h = static_cast<int>(std::ceil((box.height() + 2 * margin_m) * scale));
    cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
    // Sub-pixel coordinates (shift 4 = 1/16 px) keep thin lanes apart.
    constexpr int kShift = 4;
    auto px = [&](Point2 p) {
        return cv::Point(static_cast<int>(std::lround((p.x - box.min.x + margin_m) * scale * 16)),
                         static_cast<int>(std::lround((box.max.y + margin_m - p.y) * scale * 16)));
    };
    auto ringPts = [&](const Ring& r) {
        std::vector<cv::Point> pts;
        for (Point2 p : r)
            pts.push_back(px(p));
        return pts;
    };
    std::vector<std::vector<cv::Point>> fieldPoly{ringPts(field.boundary())};
    cv::fillPoly(img, fieldPoly, cv::Scalar(220, 240, 220), cv::LINE_AA, kShift);

    const CoverageGrid& g = plan.grid;
    const double d = g.spec.cell_m;
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
            const CellState s = g.at(i, j);
            if (s == CellState::Blocked)
                continue;
            const double u = g.u0_m + i * d, v = g.v0_m + j * d;
            const cv::Point q[4] = {px(g.toLocal({u, v})), px(g.toLocal({u + d, v})), px(g.toLocal({u + d, v + d})),
                                    px(g.toLocal({u, v + d}))};
            const cv::Scalar colour = s == CellState::Covered ? cv::Scalar(150, 215, 150) : cv::Scalar(60, 60, 230);
            cv::fillConvexPoly(img, q, 4, colour, cv::LINE_8, kShift);
        }
    for (const Obstacle& o : field.obstacles()) {
        std::vector<std::vector<cv::Point>> poly{ringPts(o.ring)};
        cv::fillPoly(img, poly, cv::Scalar(110, 110, 110), cv::LINE_AA, kShift);
    }
    cv::polylines(img, fieldPoly, true, cv::Scalar(0, 0, 0), 2, cv::LINE_AA, kShift);
    const int lineWidth = std::clamp(static_cast<int>(d * scale * 0.25), 1, 3);
    std::vector<std::vector<cv::Point>> pathPts{ringPts(plan.waypoints_local)};
    cv::polylines(img, pathPts, false, cv::Scalar(170, 60, 20), lineWidth, cv::LINE_AA, kShift);
    cv::circle(img, px(plan.start), static_cast<int>(std::max(4.0, d * scale) * 16), cv::Scalar(0, 0, 220), 2,
               cv::LINE_AA, kShift);
    try {
        if (!cv::imwrite(path, img))
            throw Error("plan picture " + path + ": cannot write the PNG file");
    } catch (const cv::Exception& e) {
        throw Error("plan picture " + path + ": " + e.what());
    }
}

} // namespace parkbot::planning
