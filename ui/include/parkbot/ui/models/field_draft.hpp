#pragma once
// The field being edited: a name, a local frame, a boundary ring and named obstacle rings,
// all in ENU metres (x east, y north) of the draft's frame. Unlike parkbot::Field a draft
// may be invalid (half drawn, self-intersecting): every change re-runs the core's checker
// (buildFields) and the problems it finds are kept, located on the draft's rings.
//
// Only the undo commands (ui/tools/field_commands.hpp) and whole-state loads change a
// draft, so every change can be undone.

#include "parkbot/field/field.hpp"
#include "parkbot/field/problem.hpp"
#include "parkbot/geo/local_frame.hpp"

#include <QObject>
#include <QString>

#include <optional>
#include <string>
#include <vector>

namespace parkbot::ui::models {

/// Which ring of a draft: the boundary, or obstacle `index` (0-based).
struct RingRef {
    enum class Kind { Boundary, Obstacle };
    Kind kind = Kind::Boundary;
    int index = 0; ///< obstacle index; 0 for the boundary

    static RingRef boundary() { return {}; }
    static RingRef obstacle(int i) { return {Kind::Obstacle, i}; }
    bool isBoundary() const { return kind == Kind::Boundary; }
    friend bool operator==(RingRef a, RingRef b) { return a.kind == b.kind && a.index == b.index; }
};

/// Everything a draft holds, as a value: for cancel snapshots, dirty checks and files.
struct FieldDraftState {
    std::string name;
    GeoPoint origin;                 ///< origin of the draft's local frame, WGS84
    Ring boundary;                   ///< ENU metres, open ring; empty until drawn
    std::vector<Obstacle> obstacles; ///< ENU metres, open rings, any orientation
};
bool operator==(const FieldDraftState& a, const FieldDraftState& b);

/// A problem of the draft's latest check, located on its rings where the core says.
struct DraftProblem {
    Problem problem;
    std::optional<RingRef> ring; ///< nullopt: about the field as a whole
    std::optional<int> vertex;   ///< a vertex of that ring
    std::optional<int> edge;     ///< an edge of that ring (vertex edge to edge + 1)
    std::optional<int> otherEdge;
    std::optional<Point2> at_m;  ///< the spot, ENU metres of the draft's frame
};

class FieldDraft : public QObject {
    Q_OBJECT
public:
    explicit FieldDraft(GeoPoint origin = {}, QObject* parent = nullptr);

    const FieldDraftState& state() const { return state_; }
    /// Replaces the whole draft (a file opened, edits cancelled). Emits changed().
    void setState(FieldDraftState state);

    const std::string& name() const { return state_.name; }
    void setName(const std::string& name);
    const LocalFrame& frame() const { return frame_; }

    bool hasBoundary() const { return !state_.boundary.empty(); }
    int obstacleCount() const { return static_cast<int>(state_.obstacles.size()); }
    /// True when r names an existing ring (the boundary counts once drawn).
    bool contains(RingRef r) const;
    /// The ring's vertices (empty for a ring that does not exist).
    const Ring& ring(RingRef r) const;
    /// All existing rings: the boundary (if drawn) first, then the obstacles.
    std::vector<RingRef> rings() const;
    /// "Boundary" or "Obstacle 2 'oak'" (translated), for lists and menus.
    QString ringLabel(RingRef r) const;

    // Edits. The undo commands call these; each emits changed() once and re-checks.
    void setRing(RingRef r, Ring ring);
    void insertObstacle(int index, Obstacle obstacle);
    void removeObstacle(int index);

    /// Problems of the latest check, errors first.
    const std::vector<DraftProblem>& problems() const { return problems_; }
    int errorCount() const;
    /// The checked field, when the draft has no errors.
    const std::optional<Field>& toField() const { return field_; }
    bool isValid() const { return field_.has_value(); }
    /// Free area as drawn (boundary minus obstacles, m^2); the checked field's area when valid.
    double area_m2() const;
    /// False while a ring crosses itself (its shoelace area means nothing then).
    bool areaDefined() const;
    /// Boundary perimeter, metres (0 before a boundary is drawn).
    double perimeter_m() const;

    /// The id the checker gets as a ring's "where" (stable, not shown).
    static std::string ringId(RingRef r);

signals:
    /// Any change of geometry, name or frame (after the new problems are in place).
    void changed();
    void problemsChanged();
    void validityChanged(bool valid);
    void statsChanged(double area_m2, double perimeter_m);

private:
    void recheck();
    Ring* mutableRing(RingRef r);

    FieldDraftState state_;
    LocalFrame frame_;
    std::vector<DraftProblem> problems_;
    std::optional<Field> field_;
};

} // namespace parkbot::ui::models
