#!/usr/bin/env python3
"""Writes the tiny ONNX fixtures of tests/perception (run once; the outputs are committed, so
the tests need no Python):

  fixture_tiny.onnx + fixture_tiny.card.json
      input 1x3x32x32 RGB in [0, 1]; a 3x3 convolution that passes each channel through, ReLU,
      global average pool and a linear layer with 2 logits, set by hand so that the result is
      known in closed form: logit(trash) - logit(no-trash) = 10 (R - G) + 10 (B - G) + 2 with
      R, G, B the frame's mean channels in [0, 1]. Green grass scores ~0, white ~0.88, red ~1.
  fixture_batch1.onnx + fixture_batch1.card.json
      the same network with its batch fixed at 1 (a constant Reshape): one region at a time.
  fixture_relu6_opset11.onnx + fixture_relu6_opset11.card.json
      a ReLU6 exported at opset 11 (a 3-input Clip), which OpenCV 4.6 cannot import.

Usage (Debian's python3-torch and python3-onnx, scripts/bootstrap --training):
  /usr/bin/python3 tests/perception/data/make_fixture_model.py
"""
import json
import os

import onnx
import torch
from onnx import numpy_helper

HERE = os.path.dirname(os.path.abspath(__file__))
SIZE = 32


class Tiny(torch.nn.Module):
    def __init__(self, batch_one=False):
        super().__init__()
        self.batch_one = batch_one
        self.conv = torch.nn.Conv2d(3, 3, 3, padding=1)
        self.fc = torch.nn.Linear(3, 2)
        with torch.no_grad():
            self.conv.weight.zero_()
            self.conv.bias.zero_()
            for c in range(3):
                self.conv.weight[c, c, 1, 1] = 1.0
            self.fc.weight.copy_(torch.tensor([[0.0, 0.0, 0.0], [10.0, -20.0, 10.0]]))
            self.fc.bias.copy_(torch.tensor([0.0, 2.0]))

    def forward(self, x):
        x = torch.relu(self.conv(x))
        x = torch.nn.functional.adaptive_avg_pool2d(x, 1)
        # batch_one: a Reshape to a constant 1 x 3, as some exports write it (no batch but 1).
        x = x.reshape(1, 3) if self.batch_one else x.flatten(1)
        return self.fc(x)


def replace_identity_initializers(model):
    """torch 1.13 puts Identity nodes on shared initializers, which OpenCV 4.6 refuses:
    each becomes a copy of the initializer under the Identity's output name."""
    graph = model.graph
    inits = {i.name: i for i in graph.initializer}
    keep = []
    for node in graph.node:
        if node.op_type == "Identity" and node.input[0] in inits:
            copy = numpy_helper.from_array(numpy_helper.to_array(inits[node.input[0]]), node.output[0])
            graph.initializer.append(copy)
        else:
            keep.append(node)
    del graph.node[:]
    graph.node.extend(keep)
    return model


def export(module, path, opset):
    module.eval()
    dummy = torch.zeros(1, 3, SIZE, SIZE)
    torch.onnx.export(module, dummy, path, opset_version=opset, input_names=["image"], output_names=["logits"],
                      do_constant_folding=True)
    model = replace_identity_initializers(onnx.load(path))
    onnx.checker.check_model(model)
    onnx.save(model, path)


def main():
    torch.manual_seed(0)
    tiny = Tiny()
    export(tiny, os.path.join(HERE, "fixture_tiny.onnx"), 10)
    # The closed form the tests check against, computed by torch itself.
    probe = torch.zeros(1, 3, SIZE, SIZE)
    probe[0, 0], probe[0, 1], probe[0, 2] = 0.2, 0.6, 0.2
    p_green = torch.softmax(tiny(probe), 1)[0, 1].item()
    card = {
        "name": "fixture-tiny",
        "input": {"width": SIZE, "height": SIZE, "channel_order": "RGB", "scale": 1.0 / 255.0,
                  "mean": [0.0, 0.0, 0.0], "std": [1.0, 1.0, 1.0]},
        "output": {"layout": "softmax", "trash_index": 1},
        "class_names": ["no-trash", "trash"],
        "threshold": 0.5,
        "dataset": {"name": "none (weights set by hand)", "hash": "sha256:none"},
        "training_command": "/usr/bin/python3 tests/perception/data/make_fixture_model.py",
        "metrics": {"p_trash_rgb_0.2_0.6_0.2": round(p_green, 6)},
    }
    with open(os.path.join(HERE, "fixture_tiny.card.json"), "w") as f:
        json.dump(card, f, indent=2)
        f.write("\n")

    export(Tiny(batch_one=True), os.path.join(HERE, "fixture_batch1.onnx"), 10)
    with open(os.path.join(HERE, "fixture_batch1.card.json"), "w") as f:
        json.dump(dict(card, name="fixture-batch1"), f, indent=2)
        f.write("\n")

    relu6 = torch.nn.Sequential(torch.nn.Conv2d(3, 2, 3), torch.nn.ReLU6(), torch.nn.AdaptiveAvgPool2d(1),
                                torch.nn.Flatten())
    export(relu6, os.path.join(HERE, "fixture_relu6_opset11.onnx"), 11)
    relu6_card = dict(card, name="fixture-relu6-opset11", metrics={})
    relu6_card["input"] = dict(card["input"])
    with open(os.path.join(HERE, "fixture_relu6_opset11.card.json"), "w") as f:
        json.dump(relu6_card, f, indent=2)
        f.write("\n")


if __name__ == "__main__":
    main()
