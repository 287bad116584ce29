"""The training tool's loss (tools/train/train.py crop_weighted_loss), with PyTorch: registered in
CTest only where Debian's python3-torch is installed (scripts/bootstrap --training), as
`/usr/bin/python3 tests/perception/test_train_loss.py`."""
import os
import sys
import unittest

import torch

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "train"))
import train  # noqa: E402


class CropWeightedLoss(unittest.TestCase):
    def setUp(self):
        g = torch.Generator().manual_seed(7)
        self.scores = torch.randn(64, 2, generator=g)
        self.y = torch.randint(0, 2, (64,), generator=g)
        self.class_weight = torch.tensor([1.4, 0.75])

    def test_weights_of_one_are_torchs_weighted_mean(self):
        plain = torch.nn.CrossEntropyLoss(weight=self.class_weight, label_smoothing=0.05)(self.scores, self.y)
        ones = train.crop_weighted_loss(self.scores, self.y, self.class_weight, torch.ones(64))
        self.assertAlmostEqual(float(plain), float(ones), places=6)

    def test_a_heavier_crop_pulls_the_loss_towards_its_own(self):
        per_crop = torch.nn.functional.cross_entropy(self.scores, self.y, weight=self.class_weight,
                                                     label_smoothing=0.05, reduction="none")
        worst = int(torch.argmax(per_crop / self.class_weight[self.y]))
        base = float(train.crop_weighted_loss(self.scores, self.y, self.class_weight, torch.ones(64)))
        w = torch.ones(64)
        w[worst] = 8.0
        heavier = float(train.crop_weighted_loss(self.scores, self.y, self.class_weight, w))
        self.assertGreater(heavier, base)
        # With one crop at an overwhelming weight the loss is that crop's own (per unit of its class weight).
        w[worst] = 1e6
        alone = float(train.crop_weighted_loss(self.scores, self.y, self.class_weight, w))
        self.assertAlmostEqual(alone, float(per_crop[worst] / self.class_weight[self.y[worst]]), places=3)

    def test_the_weight_is_checked_on_the_command_line(self):
        with self.assertRaises(SystemExit):
            train.parse_args(["data", "--arch", "compact", "--out", "m.onnx", "--shadow-negative-weight", "0"])
        a = train.parse_args(["data", "--arch", "compact", "--out", "m.onnx", "--shadow-negative-weight", "4"])
        self.assertEqual(a.shadow_negative_weight, 4.0)
        self.assertEqual(train.parse_args(["data", "--arch", "compact", "--out", "m.onnx"]).shadow_negative_weight, 1.0)


if __name__ == "__main__":
    unittest.main()
