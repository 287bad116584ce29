"""The training tool's figures (tools/train/metrics.py), without PyTorch: run by CTest as
`python3 tests/perception/test_train_metrics.py` (the standard library only)."""
import json
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "train"))
import metrics  # noqa: E402


class TrainMetrics(unittest.TestCase):
    def test_confusion_and_rates(self):
        labels = [1, 1, 1, 0, 0, 0, 0]
        scores = [0.9, 0.8, 0.2, 0.1, 0.7, 0.3, 0.0]
        m = metrics.binary(labels, scores, 0.5)
        self.assertEqual(m["confusion"], [[3, 1], [1, 2]])
        self.assertAlmostEqual(m["recall"], 2 / 3)
        self.assertAlmostEqual(m["specificity"], 3 / 4)
        self.assertAlmostEqual(m["balanced_accuracy"], (2 / 3 + 3 / 4) / 2)
        self.assertAlmostEqual(m["auc"], 10 / 12)  # 10 of the 12 (trash, no-trash) pairs in order

    def test_wilson_interval(self):
        lo, hi = metrics.wilson(0, 48)
        self.assertAlmostEqual(lo, 0.0)
        self.assertAlmostEqual(hi, 0.0741, places=4)  # 0 of 48: up to 7.4 %
        self.assertEqual(metrics.wilson(0, 0), (0.0, 1.0))

    def test_card_figures_without_a_trash_call_are_valid_json(self):
        # Regression: a model that called nothing trash had precision NaN, json.dump wrote the bare
        # word NaN into the card, and parkbot classify refused the card ("not valid JSON ... line 184").
        m = metrics.binary([1, 1, 0], [0.1, 0.2, 0.3], 0.5)
        self.assertTrue(math.isnan(m["precision"]))
        text = json.dumps(metrics.json_safe({"metrics": m, "nested": [float("nan"), 1.0]}), allow_nan=False)
        back = json.loads(text)
        self.assertIsNone(back["metrics"]["precision"])
        self.assertEqual(back["nested"], [None, 1.0])
        self.assertEqual(back["metrics"]["confusion"], [[1, 0], [2, 0]])


if __name__ == "__main__":
    unittest.main()
