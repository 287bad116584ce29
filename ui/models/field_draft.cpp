#include "parkbot/ui/models/field_draft.hpp"

#include "parkbot/field/field_builder.hpp"
#include "parkbot/field/raw_field.hpp"

#include <algorithm>
#include <cmath>

namespace parkbot::ui::models {

namespace {

bool sameRing(const Ring& a, const Ring& b) { return a == b; }

RawRing rawRing(const Ring& ring, const std::string& where)
{
    RawRing raw;
    raw.coords.reserve(ring.size());
    for (const Point2& p : ring)
        raw.coords.push_back({p.x, p.y});
    raw.mustBeClosed = false; // a draft's rings are open; closing is implied
    raw.where = where;
    return raw;
}

std::optional<RingRef> ringFromId(const std::string& where)
{
    if (where == FieldDraft::ringId(RingRef::boundary()))
        return RingRef::boundary();
    const std::string prefix = "obstacle ";
    if (where.rfind(prefix, 0) == 0) {
        try {
            return RingRef::obstacle(std::stoi(where.substr(prefix.size())));
        } catch (const std::exception&) {
            return std::nullopt;
        }
    }
    return std::nullopt;
}

std::optional<int> asInt(const std::optional<std::size_t>& v)
{
    return v ? std::optional<int>(static_cast<int>(*v)) : std::nullopt;
}

} // namespace

bool operator==(const FieldDraftState& a, const FieldDraftState& b)
{
    if (a.name != b.name || a.origin.lat_deg != b.origin.lat_deg || a.origin.lon_deg != b.origin.lon_deg
        || a.origin.height_m != b.origin.height_m || !sameRing(a.boundary, b.boundary)
        || a.obstacles.size() != b.obstacles.size())
        return false;
    for (std::size_t i = 0; i < a.obstacles.size(); ++i)
        if (a.obstacles[i].name != b.obstacles[i].name || !sameRing(a.obstacles[i].ring, b.obstacles[i].ring))
            return false;
    return true;
}

FieldDraft::FieldDraft(GeoPoint origin, QObject* parent)
    : QObject(parent)
    , frame_(origin)
{
    state_.origin = origin;
    recheck();
}

void FieldDraft::setState(FieldDraftState state)
{
    frame_ = LocalFrame(state.origin); // throws for an invalid origin before anything changes
    state_ = std::move(state);
    recheck();
}

void FieldDraft::setName(const std::string& name)
{
    if (name == state_.name)
        return;
    state_.name = name;
    recheck();
}

bool FieldDraft::contains(RingRef r) const
{
    if (r.isBoundary())
        return hasBoundary();
    return r.index >= 0 && r.index < obstacleCount();
}

const Ring& FieldDraft::ring(RingRef r) const
{
    static const Ring kEmpty;
    if (r.isBoundary())
        return state_.boundary;
    return contains(r) ? state_.obstacles[static_cast<std::size_t>(r.index)].ring : kEmpty;
}

std::vector<RingRef> FieldDraft::rings() const
{
    std::vector<RingRef> out;
    if (hasBoundary())
        out.push_back(RingRef::boundary());
    for (int i = 0; i < obstacleCount(); ++i)
        out.push_back(RingRef::obstacle(i));
    return out;
}

QString FieldDraft::ringLabel(RingRef r) const
{
    if (r.isBoundary())
        return tr("Boundary");
    const QString name = contains(r) ? QString::fromStdString(state_.obstacles[static_cast<std::size_t>(r.index)].name)
                                     : QString();
    const QString plain = tr("Obstacle %1").arg(r.index + 1);
    return name.isEmpty() || name == plain ? plain : tr("Obstacle %1 '%2'").arg(r.index + 1).arg(name);
}

Ring* FieldDraft::mutableRing(RingRef r)
{
    if (r.isBoundary())
        return &state_.boundary;
    return contains(r) ? &state_.obstacles[static_cast<std::size_t>(r.index)].ring : nullptr;
}

void FieldDraft::setRing(RingRef r, Ring ring)
{
    Ring* target = mutableRing(r);
    if (!target)
        return;
    *target = std::move(ring);
    recheck();
}

void FieldDraft::insertObstacle(int index, Obstacle obstacle)
{
    index = std::clamp(index, 0, obstacleCount());
    state_.obstacles.insert(state_.obstacles.begin() + index, std::move(obstacle));
    recheck();
}

void FieldDraft::removeObstacle(int index)
{
    if (index < 0 || index >= obstacleCount())
        return;
    state_.obstacles.erase(state_.obstacles.begin() + index);
    recheck();
}

int FieldDraft::errorCount() const
{
    return static_cast<int>(std::count_if(problems_.begin(), problems_.end(),
                                          [](const DraftProblem& p) { return p.problem.severity == Severity::Error; }));
}

double FieldDraft::area_m2() const
{
    if (field_)
        return field_->area_m2();
    double a = std::abs(signedArea_m2(state_.boundary));
    for (const Obstacle& o : state_.obstacles)
        a -= std::abs(signedArea_m2(o.ring));
    return std::max(0.0, a);
}

bool FieldDraft::areaDefined() const
{
    return hasBoundary()
        && std::none_of(problems_.begin(), problems_.end(),
                        [](const DraftProblem& p) { return p.problem.code == "self-intersection"; });
}

double FieldDraft::perimeter_m() const
{
    return state_.boundary.size() >= 2 ? parkbot::perimeter_m(state_.boundary) : 0.0;
}

std::string FieldDraft::ringId(RingRef r)
{
    return r.isBoundary() ? std::string("boundary") : "obstacle " + std::to_string(r.index);
}

void FieldDraft::recheck()
{
    const bool wasValid = field_.has_value();
    problems_.clear();
    field_.reset();

    if (!hasBoundary()) {
        DraftProblem p;
        p.problem = {Severity::Error, "no-boundary", "",
                     tr("No boundary yet: draw the outline of the field.").toStdString()};
        problems_.push_back(std::move(p));
    } else {
        // The core's own checker, on local metres around the draft's origin: the same
        // rules as every file import and as `parkbot field check`.
        RawFieldDocument doc;
        doc.name = state_.name;
        doc.format = "editor";
        doc.kind = CoordinateKind::LocalMetres;
        RawPolygon boundary;
        boundary.name = state_.name;
        boundary.outer = rawRing(state_.boundary, ringId(RingRef::boundary()));
        doc.boundaries.push_back(std::move(boundary));
        for (int i = 0; i < obstacleCount(); ++i) {
            RawPolygon o;
            o.name = state_.obstacles[static_cast<std::size_t>(i)].name;
            if (o.name.empty())
                o.name = "obstacle " + std::to_string(i + 1);
            o.outer = rawRing(state_.obstacles[static_cast<std::size_t>(i)].ring, ringId(RingRef::obstacle(i)));
            doc.obstacles.push_back(std::move(o));
        }
        FieldBuildOptions options;
        options.localOrigin = state_.origin;
        FieldBuildResult result = buildFields(doc, options);
        for (Problem& problem : result.problems) {
            DraftProblem p;
            p.ring = ringFromId(problem.where);
            p.vertex = asInt(problem.location.vertex);
            p.edge = asInt(problem.location.edge);
            p.otherEdge = asInt(problem.location.otherEdge);
            p.at_m = problem.location.at_m;
            if (!p.at_m && p.ring && p.vertex && contains(*p.ring)) {
                const Ring& r = ring(*p.ring);
                if (*p.vertex < static_cast<int>(r.size()))
                    p.at_m = r[static_cast<std::size_t>(*p.vertex)];
            }
            p.problem = std::move(problem);
            problems_.push_back(std::move(p));
        }
        if (result.ok())
            field_ = std::move(result.fields.front());
    }
    std::stable_sort(problems_.begin(), problems_.end(), [](const DraftProblem& a, const DraftProblem& b) {
        return static_cast<int>(a.problem.severity) < static_cast<int>(b.problem.severity);
    });

    emit problemsChanged();
    if (wasValid != field_.has_value())
        emit validityChanged(field_.has_value());
    emit statsChanged(area_m2(), perimeter_m());
    emit changed();
}

} // namespace parkbot::ui::models
