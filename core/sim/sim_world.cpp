#include "parkbot/sim/sim_world.hpp"

#include "parkbot/core/error.hpp"
#include "parkbot/sim/grass_ground.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace parkbot::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Sizes as seen from above; colours of the usual products. Distractors have natural colours.
const KindLook kLooks[] = {
    {ItemKind::Bottle, 0.21, 0.07, ItemShape::Rectangle, {{200, 220, 225}, {60, 140, 60}, {40, 70, 120}}},
    {ItemKind::Can, 0.12, 0.066, ItemShape::Rectangle, {{40, 40, 200}, {190, 190, 195}, {160, 90, 30}}},
    {ItemKind::Wrapper, 0.11, 0.08, ItemShape::Rectangle, {{30, 200, 240}, {200, 60, 160}, {230, 230, 240}}},
    {ItemKind::Cup, 0.09, 0.09, ItemShape::Ellipse, {{245, 245, 245}, {50, 50, 210}, {210, 200, 190}}},
    {ItemKind::PaperBag, 0.30, 0.18, ItemShape::Rectangle, {{90, 140, 180}, {120, 160, 200}, {235, 235, 235}}},
    {ItemKind::BottleCap, 0.03, 0.03, ItemShape::Ellipse, {{40, 40, 210}, {200, 120, 30}, {240, 240, 240}}},
    {ItemKind::Napkin, 0.15, 0.13, ItemShape::Rectangle, {{245, 245, 245}, {235, 240, 245}, {225, 225, 230}}},
    {ItemKind::Leaf, 0.07, 0.04, ItemShape::Ellipse, {{30, 110, 150}, {20, 160, 190}, {30, 80, 110}}},
    {ItemKind::Twig, 0.16, 0.012, ItemShape::Rectangle, {{30, 60, 90}, {40, 70, 100}, {25, 50, 70}}},
    {ItemKind::Flower, 0.03, 0.03, ItemShape::Ellipse, {{240, 245, 250}, {30, 220, 240}, {200, 120, 220}}},
};

std::uint64_t mix(std::uint64_t x)
{
    x ^= x >> 33;
    x *= 0xff51afd7ed558ccdULL;
    x ^= x >> 33;
    x *= 0xc4ceb9fe1a85ec53ULL;
    return x ^ (x >> 33);
}

/// Value noise: smooth interpolation of hashed lattice values in [0, 1).
double valueNoise(std::uint64_t seed, double x, double y, std::uint64_t salt)
{
    const double fx = std::floor(x), fy = std::floor(y);
    const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
    const auto corner = [&](std::int64_t cx, std::int64_t cy) {
        const std::uint64_t h = mix(static_cast<std::uint64_t>(cx) * 0x9E3779B97F4A7C15ULL ^
                                    static_cast<std::uint64_t>(cy) * 0xC2B2AE3D27D4EB4FULL ^ (seed + salt));
        return double(h >> 11) * (1.0 / 9007199254740992.0);
    };
    const double tx = x - fx, ty = y - fy;
    const double sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
    const double a = corner(ix, iy) + sx * (corner(ix + 1, iy) - corner(ix, iy));
    const double b = corner(ix, iy + 1) + sx * (corner(ix + 1, iy + 1) - corner(ix, iy + 1));
    return a + sy * (b - a);
}

/// The lawn's dry/lush patches over metres: 0 lush .. 1 dry.
double drynessAt(std::uint64_t seed, Point2 p)
{
    return std::clamp((valueNoise(seed, p.x / 4.0, p.y / 4.0, 1) - 0.2) * 1.6, 0.0, 1.0);
}

} // namespace

const KindLook& kindLook(ItemKind kind)
{
    for (const KindLook& l : kLooks)
        if (l.kind == kind)
            return l;
    return kLooks[0];
}

std::string itemKindName(ItemKind kind)
{
    switch (kind) {
    case ItemKind::Bottle: return "bottle";
    case ItemKind::Can: return "can";
    case ItemKind::Wrapper: return "wrapper";
    case ItemKind::Cup: return "cup";
    case ItemKind::PaperBag: return "paper-bag";
    case ItemKind::BottleCap: return "bottle-cap";
    case ItemKind::Napkin: return "napkin";
    case ItemKind::Leaf: return "leaf";
    case ItemKind::Twig: return "twig";
    case ItemKind::Flower: return "flower";
    }
    return "unknown";
}

/// True when one of the name's words (split at anything but a letter) is a tree word.
static bool isTreeName(const std::string& name, const std::vector<std::string>& words)
{
    std::string word;
    const auto matches = [&] { return !word.empty() && std::find(words.begin(), words.end(), word) != words.end(); };
    for (char c : name) {
        if (std::isalpha(static_cast<unsigned char>(c))) {
            word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            continue;
        }
        if (matches())
            return true;
        word.clear();
    }
    return matches();
}

bool isTrash(ItemKind kind) { return kind != ItemKind::Leaf && kind != ItemKind::Twig && kind != ItemKind::Flower; }

SimWorld::SimWorld(const Field& field, const WorldParameters& parameters)
    : field_(field)
    , p_(parameters)
{
    if (p_.trashCount < 0 || p_.distractorCount < 0 || p_.trashCount + p_.distractorCount > 100000)
        throw Error("world: item counts must be 0..100000 in all");
    for (const Obstacle& o : field_.obstacles()) {
        if (!isTreeName(o.name, p_.treeWords))
            continue;
        const Box2 box = boundingBox(o.ring);
        // The trunk is the obstacle; the canopy reaches beyond it.
        trees_.push_back({{0.5 * (box.min.x + box.max.x), 0.5 * (box.min.y + box.max.y)},
                          std::max(1.5, 1.5 * std::max(box.width(), box.height()))});
    }
    if (p_.photoGrass) {
        std::shared_ptr<const GrassAtlas> atlas;
        if (p_.assetsDirectory.empty())
            atlas = std::shared_ptr<const GrassAtlas>(&GrassAtlas::standard(), [](const GrassAtlas*) {});
        else
            atlas = std::make_shared<const GrassAtlas>(GrassAtlas::load(p_.assetsDirectory));
        // Captures the seed, not the world: worlds are copied (SimRig keeps its own).
        const std::uint64_t seed = p_.seed;
        ground_ = std::make_shared<const GrassGround>(std::move(atlas), seed, [seed](Point2 q) { return drynessAt(seed, q); });
    }
    RandomSource random(p_.seed, 100);
    int id = 0;
    const auto place = [&](ItemKind kind) {
        const KindLook& look = kindLook(kind);
        WorldItem item;
        item.id = id++;
        item.kind = kind;
        item.position_m = randomFreePoint(random);
        item.yaw_rad = random.uniform(-kPi, kPi);
        const double scale = random.uniform(0.85, 1.15);
        item.length_m = look.length_m * scale;
        item.width_m = look.width_m * scale;
        item.shape = look.shape;
        const auto* colour = look.palette[static_cast<int>(random.uniform(0, 3)) % 3];
        std::copy(colour, colour + 3, item.bgr);
        // From the seed and id, not a draw: the items' places stay what they were before looks had seeds.
        item.lookSeed = mix(p_.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(item.id) + 0x51ED);
        items_.push_back(item);
    };
    for (int i = 0; i < p_.trashCount; ++i)
        place(p_.capsOnly ? ItemKind::BottleCap : kTrashKinds[i % std::size(kTrashKinds)]);
    for (int i = 0; i < p_.distractorCount; ++i)
        place(kDistractorKinds[i % std::size(kDistractorKinds)]);
}

Point2 SimWorld::randomFreePoint(RandomSource& random) const
{
    const Box2 box = boundingBox(field_.boundary());
    const PolygonWithHoles poly = field_.polygon();
    for (int attempt = 0; attempt < 100000; ++attempt) {
        const Point2 p{random.uniform(box.min.x, box.max.x), random.uniform(box.min.y, box.max.y)};
        if (!containsPoint(poly.outer, p))
            continue;
        bool ok = true;
        for (const Ring& hole : poly.holes)
            ok = ok && !containsPoint(hole, p);
        // Keep clear of the edges so the item is wholly on the lawn.
        for (std::size_t i = 0; ok && i < poly.outer.size(); ++i) {
            const Point2 a = poly.outer[i], b = poly.outer[(i + 1) % poly.outer.size()];
            const Point2 d = b - a;
            const double t = std::clamp(dot(p - a, d) / std::max(dot(d, d), 1e-12), 0.0, 1.0);
            ok = distance_m(p, a + t * d) >= p_.edgeClearance_m;
        }
        if (ok)
            return p;
    }
    throw Error("world: found no free place for an item on field '" + field_.name() + "'");
}

Point2 SimWorld::shadowOffset_m() const
{
    // Shadows fall away from the sun.
    return {-p_.shadowLength_m * std::cos(p_.sunAzimuthCcwFromEast_rad),
            -p_.shadowLength_m * std::sin(p_.sunAzimuthCcwFromEast_rad)};
}

double SimWorld::noise(double x, double y, std::uint64_t salt) const { return valueNoise(p_.seed, x, y, salt); }

double SimWorld::dryness(Point2 p) const { return drynessAt(p_.seed, p); }

void SimWorld::grassColour(Point2 p, std::uint8_t bgr[3]) const
{
    if (ground_)
        ground_->colour(p, bgr);
    else
        proceduralGrassColour(p, bgr);
}

void SimWorld::proceduralGrassColour(Point2 p, std::uint8_t bgr[3]) const
{
    // Patches over metres (dry vs lush), tufts over centimetres, blades over millimetres.
    const double patch = noise(p.x / 4.0, p.y / 4.0, 1);
    const double tuft = noise(p.x / 0.04, p.y / 0.04, 2);
    const double blade = noise(p.x / 0.004, p.y / 0.012, 3);
    const double dry = std::clamp((patch - 0.55) * 2.5, 0.0, 1.0); // yellowish where > 0.55
    const double light = 0.65 + 0.2 * tuft + 0.3 * (blade - 0.5);
    const double g = (150 - 30 * dry) * light, r = (55 + 85 * dry) * light, b = (35 + 10 * dry) * light;
    bgr[0] = static_cast<std::uint8_t>(std::clamp(b, 0.0, 255.0));
    bgr[1] = static_cast<std::uint8_t>(std::clamp(g, 0.0, 255.0));
    bgr[2] = static_cast<std::uint8_t>(std::clamp(r, 0.0, 255.0));
}

double SimWorld::treeLight(Point2 p) const
{
    const Point2 off = shadowOffset_m();
    double light = 1.0;
    for (const Tree& t : trees_) {
        const double d = distance_m(p, t.centre_m + off);
        if (d < t.canopyRadius_m) // soft edge over the outer 20 % of the canopy
            light = std::min(light, 0.45 + 0.55 * std::clamp((d / t.canopyRadius_m - 0.8) / 0.2, 0.0, 1.0));
    }
    return light;
}

std::vector<int> SimWorld::itemsNear(Point2 p, double radius_m) const
{
    std::vector<std::pair<double, int>> found;
    for (const WorldItem& item : items_)
        if (!item.pickedUp && distance_m(item.position_m, p) <= radius_m)
            found.emplace_back(distance_m(item.position_m, p), item.id);
    std::sort(found.begin(), found.end());
    std::vector<int> ids;
    for (const auto& [d, id] : found)
        ids.push_back(id);
    return ids;
}

void SimWorld::pickUp(int itemId, double t_s)
{
    if (itemId < 0 || itemId >= static_cast<int>(items_.size()))
        throw Error("world: no item " + std::to_string(itemId));
    items_[static_cast<std::size_t>(itemId)].pickedUp = true;
    items_[static_cast<std::size_t>(itemId)].pickedAt_s = t_s;
}

int SimWorld::trashCount() const
{
    return static_cast<int>(std::count_if(items_.begin(), items_.end(), [](const WorldItem& i) { return isTrash(i.kind); }));
}

} // namespace parkbot::sim
