#pragma once
// The simulated park: a field's lawn whose look varies over the field, its obstacles, trees
// whose canopies cast shadows, and items scattered with a seed: litter the robot must pick up
// and distractors it must leave (leaves, twigs, flowers). The world holds the ground truth;
// the robot only ever sees it through the camera (camera_renderer.hpp).

#include "parkbot/field/field.hpp"
#include "parkbot/sim/random_source.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace parkbot::sim {

enum class ItemKind { Bottle, Can, Wrapper, Cup, PaperBag, BottleCap, Napkin, Leaf, Twig, Flower };
std::string itemKindName(ItemKind kind);
bool isTrash(ItemKind kind);
inline constexpr ItemKind kTrashKinds[] = {ItemKind::Bottle, ItemKind::Can,       ItemKind::Wrapper, ItemKind::Cup,
                                           ItemKind::PaperBag, ItemKind::BottleCap, ItemKind::Napkin};
inline constexpr ItemKind kDistractorKinds[] = {ItemKind::Leaf, ItemKind::Twig, ItemKind::Flower};

/// Shape of an item as the camera sees it from above.
enum class ItemShape { Rectangle, Ellipse };

/// A kind's nominal look: its size from above (scaled 0.85..1.15 per item), outline, and the
/// colours of the usual products (one drawn per item).
struct KindLook {
    ItemKind kind;
    double length_m, width_m;
    ItemShape shape;
    std::uint8_t palette[3][3]; ///< BGR
};
const KindLook& kindLook(ItemKind kind);

struct WorldItem {
    int id = 0;
    ItemKind kind = ItemKind::Bottle;
    Point2 position_m;          ///< centre, local ENU
    double yaw_rad = 0.0;       ///< orientation of its long axis
    double length_m = 0.1, width_m = 0.05;
    ItemShape shape = ItemShape::Rectangle;
    std::uint8_t bgr[3] = {255, 255, 255};
    std::uint64_t lookSeed = 1; ///< draws its print, folds and crumples (item_sprites.hpp)
    bool pickedUp = false;
    double pickedAt_s = -1.0;
};

/// A tree's canopy: a disc whose shadow falls `shadow` away from it.
struct Tree {
    Point2 centre_m;
    double canopyRadius_m = 2.0;
};

struct WorldParameters {
    int trashCount = 10;
    int distractorCount = 10;
    std::uint64_t seed = 1;
    double edgeClearance_m = 0.05;  ///< items lie at least this far inside the lawn
    double sunAzimuthCcwFromEast_rad = 0.6; ///< direction the light comes from
    double shadowLength_m = 3.0;    ///< how far a canopy's shadow is displaced on the ground
    /// Obstacles named with one of these words (case-insensitive, whole words of the name,
    /// e.g. "oak", "old-maple", "Tree 3") are trees: their canopies shade the lawn.
    std::vector<std::string> treeWords = {"tree", "oak", "maple", "beech", "birch", "lime", "linden", "chestnut",
                                          "pine", "plane", "elm", "ash", "willow", "poplar", "cedar", "yew"};
    /// The lawn's look: tiles of real grass photos from the atlas (grass_atlas.hpp), or the
    /// older procedural colours (kept for comparisons; the colour classifier was tuned on them).
    bool photoGrass = true;
    /// Where the grass atlas is; empty: defaultSimAssetsDirectory().
    std::string assetsDirectory;
    /// Only bottle caps as litter (a seeded batch to measure small-item recall).
    bool capsOnly = false;
};

class GrassAtlas;
class GrassGround;

class SimWorld {
public:
    /// Throws parkbot::Error when the field has no room for the items.
    SimWorld(const Field& field, const WorldParameters& parameters);

    const Field& field() const { return field_; }
    const std::vector<WorldItem>& items() const { return items_; }
    const std::vector<Tree>& trees() const { return trees_; }
    const WorldParameters& parameters() const { return p_; }
    /// Ground shadow displacement (where a canopy's shadow lies relative to the canopy), metres.
    Point2 shadowOffset_m() const;

    /// Grass colour (BGR) at a point, before shadows: tiles of photographed grass chosen by slow
    /// patches (dry vs lush) over metres, the same at the same place however often it is seen.
    void grassColour(Point2 p_m, std::uint8_t bgr[3]) const;
    /// How dry the lawn is around a point, 0 lush .. 1 dry (varies over metres).
    double dryness(Point2 p_m) const;
    /// Light factor at a point from tree shadows: 1 in the sun, < 1 in shade.
    double treeLight(Point2 p_m) const;

    /// Items not yet picked up whose centre is within radius of p (nearest first).
    std::vector<int> itemsNear(Point2 p_m, double radius_m) const;
    /// Marks an item as picked up (it leaves the camera's view).
    void pickUp(int itemId, double t_s);
    int trashCount() const;

private:
    double noise(double x, double y, std::uint64_t salt) const;
    Point2 randomFreePoint(RandomSource& random) const;

    void proceduralGrassColour(Point2 p_m, std::uint8_t bgr[3]) const;

    Field field_;
    WorldParameters p_;
    std::shared_ptr<const GrassGround> ground_; ///< photo grass (null with photoGrass off)
    std::vector<WorldItem> items_;
    std::vector<Tree> trees_;
};

} // namespace parkbot::sim
