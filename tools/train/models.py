"""The architectures `parkbot train --arch` offers.

compact          Parkbot's default: 7 conv layers (3x3, batch norm, ReLU), global average pool, 2 scores.
                 ~0.25 M parameters; learns from a few thousand crops from scratch and runs in about a
                 millisecond per frame in OpenCV dnn at 80 px.
mobilenetv2      torchvision MobileNetV2 (width 1.0), from scratch.
resnet50         torchvision ResNet50, from scratch.
efficientnet_b0  torchvision EfficientNet-B0, from scratch.
No pretrained weights: none can be downloaded on the machines Parkbot is built on.
"""
import torch
from torch import nn

ARCHITECTURES = ("compact", "mobilenetv2", "resnet50", "efficientnet_b0")


def _conv(cin, cout, stride):
    return nn.Sequential(nn.Conv2d(cin, cout, 3, stride, 1, bias=False), nn.BatchNorm2d(cout), nn.ReLU(inplace=True))


class CompactNet(nn.Module):
    """Seven 3x3 convolutions, four of them stride 2: the receptive field covers a bottle cap at 96 px."""

    def __init__(self, classes=2, width=(12, 24, 32, 48, 64, 96, 128), dropout=0.2):
        super().__init__()
        strides = (2, 2, 1, 2, 1, 2, 1)
        layers, cin = [], 3
        for cout, s in zip(width, strides):
            layers.append(_conv(cin, cout, s))
            cin = cout
        self.features = nn.Sequential(*layers)
        self.pool = nn.AdaptiveAvgPool2d(1)
        self.dropout = nn.Dropout(dropout)
        self.head = nn.Linear(cin, classes)

    def forward(self, x):
        x = self.pool(self.features(x)).flatten(1)
        return self.head(self.dropout(x))


class Ensemble(nn.Module):
    """Several trained networks as one graph: the mean of their scores (logits), so one ONNX file
    and one card, at the cost of one forward pass per member."""

    def __init__(self, members):
        super().__init__()
        self.members = nn.ModuleList(members)

    def forward(self, x):
        out = self.members[0](x)
        for m in self.members[1:]:
            out = out + m(x)
        return out * (1.0 / len(self.members))


def build(arch, classes=2):
    import torchvision
    if arch == "compact":
        return CompactNet(classes)
    if arch == "mobilenetv2":
        return torchvision.models.mobilenet_v2(num_classes=classes)
    if arch == "resnet50":
        return torchvision.models.resnet50(num_classes=classes)
    if arch == "efficientnet_b0":
        return torchvision.models.efficientnet_b0(num_classes=classes)
    raise ValueError(f"--arch {arch}: not one of {', '.join(ARCHITECTURES)}")


def parameter_count(model):
    return sum(p.numel() for p in model.parameters())
