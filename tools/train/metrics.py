"""Binary classification figures with 95 % Wilson score intervals (trash = positive)."""
import math


def wilson(successes, n, z=1.959963984540054):
    """95 % Wilson score interval of a proportion; (0, 1) for n == 0."""
    if n == 0:
        return (0.0, 1.0)
    p = successes / n
    d = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / d
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, centre - half), min(1.0, centre + half))


def auc(labels, scores):
    """Area under the ROC curve (Mann-Whitney, ties counted half)."""
    pairs = sorted(zip(scores, labels))
    pos = sum(labels)
    neg = len(labels) - pos
    if pos == 0 or neg == 0:
        return float("nan")
    rank_sum, i = 0.0, 0
    while i < len(pairs):
        j = i
        while j < len(pairs) and pairs[j][0] == pairs[i][0]:
            j += 1
        mean_rank = (i + j + 1) / 2.0  # 1-based ranks i+1..j
        rank_sum += mean_rank * sum(l for _, l in pairs[i:j])
        i = j
    return (rank_sum - pos * (pos + 1) / 2.0) / (pos * neg)


def binary(labels, scores, threshold):
    tp = sum(1 for l, s in zip(labels, scores) if l == 1 and s >= threshold)
    fn = sum(1 for l, s in zip(labels, scores) if l == 1 and s < threshold)
    tn = sum(1 for l, s in zip(labels, scores) if l == 0 and s < threshold)
    fp = sum(1 for l, s in zip(labels, scores) if l == 0 and s >= threshold)
    n = tp + fn + tn + fp
    recall = tp / (tp + fn) if tp + fn else float("nan")
    specificity = tn / (tn + fp) if tn + fp else float("nan")
    precision = tp / (tp + fp) if tp + fp else float("nan")
    out = {
        "n": n,
        "accuracy": (tp + tn) / n if n else float("nan"),
        "accuracy_ci95": list(wilson(tp + tn, n)),
        "balanced_accuracy": (recall + specificity) / 2,
        "recall": recall, "recall_ci95": list(wilson(tp, tp + fn)),
        "specificity": specificity, "specificity_ci95": list(wilson(tn, tn + fp)),
        "precision": precision,
        "f1": 2 * precision * recall / (precision + recall) if precision + recall else 0.0,
        "auc": auc(labels, scores),
        "confusion": [[tn, fp], [fn, tp]],
        "majority_baseline": max(tp + fn, tn + fp) / n if n else float("nan"),
    }
    # Balanced accuracy's interval: the mean of the two class rates' Wilson bounds (conservative).
    out["balanced_accuracy_ci95"] = [(out["recall_ci95"][k] + out["specificity_ci95"][k]) / 2 for k in (0, 1)]
    return out


def false_positive_rate(labels, scores, threshold):
    neg = [s for l, s in zip(labels, scores) if l == 0]
    fp = sum(1 for s in neg if s >= threshold)
    lo, hi = wilson(fp, len(neg))
    return {"n": len(neg), "false_positives": fp, "rate": fp / len(neg) if neg else float("nan"), "ci95": [lo, hi]}


def recall(labels, scores, threshold):
    pos = [s for l, s in zip(labels, scores) if l == 1]
    tp = sum(1 for s in pos if s >= threshold)
    lo, hi = wilson(tp, len(pos))
    return {"n": len(pos), "detected": tp, "rate": tp / len(pos) if pos else float("nan"), "ci95": [lo, hi]}


def json_safe(value):
    """NaN (a rate of an empty class, a precision with no trash called) as null: JSON has no NaN,
    and a card holding one is refused by every reader, Parkbot's own included."""
    if isinstance(value, float) and math.isnan(value):
        return None
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    return value
