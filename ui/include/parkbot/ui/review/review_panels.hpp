#pragma once
// The review window's standard panels (issue 12, "Review"): plots, detections, the Table IV
// figures with ground truth, and the comparison of two trials. Each follows the replay's time
// cursor and asks it to seek; each is loaded when a trial opens. Kept apart from
// ReviewWindow so the window stays testable on its own and the station adds them in one call.

namespace parkbot::records {
class TrialStore;
}

namespace parkbot::ui::review {

class CompareTrialsWidget;
class DetectionsReviewList;
class ReviewPlotsPanel;
class ReviewWindow;
class TrialFiguresWidget;

struct ReviewPanels {
    ReviewPlotsPanel* plots = nullptr;
    DetectionsReviewList* detections = nullptr;
    TrialFiguresWidget* figures = nullptr;
    CompareTrialsWidget* compare = nullptr;
};

/// Adds the four panels to window. writable: where notes and ground truth edits go
/// (usually window.store(); nullptr leaves the figures read-only).
ReviewPanels addStandardReviewPanels(ReviewWindow& window, records::TrialStore* writable);

} // namespace parkbot::ui::review
