#pragma once
// A trial's Table IV figures as the review shows them (QtCore only): which truth they come
// from (the operator's count entered afterwards wins over what was recorded at the end of
// the trial, e.g. the simulation's truth), the nesting rules an operator's count must obey
// (driven over ⊇ detected ⊇ picked, docs/records.md) and the texts of n/N, %, durations.

#include "parkbot/records/rows.hpp"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace parkbot::ui::review {

enum class FiguresSource {
    None,     ///< no truth: figures unknown
    Recorded, ///< the trial's row (the simulation's truth at its end, or an earlier import)
    Operator, ///< the operator's count entered afterwards (ground_truth source operator)
};

struct ReviewFigures {
    records::TableIv figures;
    FiguresSource source = FiguresSource::None;
    std::optional<records::GroundTruthRow> operatorTruth; ///< the latest operator row, when any
};

/// The figures to show for a trial and where they come from.
ReviewFigures reviewFiguresOf(const records::TrialRow& trial, const std::vector<records::GroundTruthRow>& truth);

/// What is wrong with an operator's count (translated, one message per problem; empty: fine).
QStringList validateOperatorTruth(const records::GroundTruthRow& truth, const std::vector<records::GroundTruthItemRow>& items);

/// "9/10"; "–" when there is no denominator.
QString fractionText(int n, int d);
/// "90 %" (no decimals) or "–" for nullopt.
QString percentText(const std::optional<double>& ratio);
/// "1 h 02 min 05 s", "4 min 07.3 s", "12.4 s"; "–" for nullopt.
QString durationText(const std::optional<double>& seconds);
/// "Simulation truth / recorded", "Operator's count", "No ground truth" (translated).
QString figuresSourceText(FiguresSource source);

} // namespace parkbot::ui::review
