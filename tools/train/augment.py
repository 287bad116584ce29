"""Training augmentation, on whole batches (uint8 tensors N x 3 x P x P, RGB, P the input size:
the crops are stored resized to it with INTER_AREA, as core/perception's OnnxClassifier does).

As the paper's Table I: rotation, hue, brightness, saturation; plus synthetic shadows (a soft
straight edge or blob darkening part of the crop, the false-positive case the paper reports), a
mirror flip, a little zoom and sensor noise. The camera looks straight down, so any rotation is
as likely as another. Every draw comes from the generator passed in (seeded).
"""
import math
import torch
import torch.nn.functional as F

ROTATION_DEG = 180.0      # uniform in +-180
ZOOM = (0.85, 1.1)        # field-of-view factor (beyond 1: reflected border)
BRIGHTNESS = (0.65, 1.35) # multiply
SATURATION = (0.6, 1.4)   # blend with grey
HUE_TURN = 0.05           # +- share of a full hue turn (18 degrees)
SHADOW_P = 0.45           # share of crops given a synthetic shadow
SHADOW_DARKNESS = (0.35, 0.7)
NOISE_SD = 0.02


def _uniform(n, lo, hi, g):
    return lo + (hi - lo) * torch.rand(n, generator=g)


def geometry(batch, out_px, g, train=True):
    """Rotate, flip and zoom about the centre; corners the rotation brings in are the crop's own
    grass reflected. Without train: the crop as stored."""
    n, _, p, _ = batch.shape
    x = batch.float() / 255.0
    if train:
        angle = _uniform(n, -ROTATION_DEG, ROTATION_DEG, g) * math.pi / 180
        zoom = _uniform(n, *ZOOM, g)
        flip = torch.where(torch.rand(n, generator=g) < 0.5, -1.0, 1.0)
    else:
        angle, zoom, flip = torch.zeros(n), torch.ones(n), torch.ones(n)
    s = zoom
    cos, sin = torch.cos(angle) * s, torch.sin(angle) * s
    theta = torch.stack([torch.stack([cos * flip, -sin, torch.zeros(n)], 1),
                         torch.stack([sin * flip, cos, torch.zeros(n)], 1)], 1)
    grid = F.affine_grid(theta, (n, 3, out_px, out_px), align_corners=False)
    return F.grid_sample(x, grid, mode="bilinear", padding_mode="reflection", align_corners=False)


def colour(x, g):
    """Brightness, saturation and hue (a rotation about the grey axis), per crop."""
    n = x.shape[0]
    x = x * _uniform(n, *BRIGHTNESS, g).view(n, 1, 1, 1)
    grey = (0.299 * x[:, 0:1] + 0.587 * x[:, 1:2] + 0.114 * x[:, 2:3])
    sat = _uniform(n, *SATURATION, g).view(n, 1, 1, 1)
    x = grey + (x - grey) * sat
    # Hue: rotate the chroma around the (1,1,1) axis by the angle (Rodrigues' formula).
    a = _uniform(n, -HUE_TURN, HUE_TURN, g) * 2 * math.pi
    c, s = torch.cos(a), torch.sin(a)
    k = 1.0 / 3.0
    r = math.sqrt(k)
    m = torch.stack([
        torch.stack([c + (1 - c) * k, k * (1 - c) - r * s, k * (1 - c) + r * s], 1),
        torch.stack([k * (1 - c) + r * s, c + (1 - c) * k, k * (1 - c) - r * s], 1),
        torch.stack([k * (1 - c) - r * s, k * (1 - c) + r * s, c + (1 - c) * k], 1)], 1)  # n x 3 x 3
    x = torch.einsum("nij,njhw->nihw", m, x)
    return x


def shadows(x, g):
    """A soft-edged shadow on some crops: a half-plane (a trunk's or a building's edge) or an ellipse."""
    n, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h).view(1, h, 1)
    xs = torch.linspace(-1, 1, w).view(1, 1, w)
    apply = (torch.rand(n, generator=g) < SHADOW_P).float().view(n, 1, 1)
    angle = _uniform(n, 0, 2 * math.pi, g).view(n, 1, 1)
    offset = _uniform(n, -0.7, 0.7, g).view(n, 1, 1)
    soft = _uniform(n, 0.02, 0.25, g).view(n, 1, 1)
    edge = torch.sigmoid((xs * torch.cos(angle) + ys * torch.sin(angle) - offset) / soft)
    cx, cy = _uniform(n, -0.8, 0.8, g).view(n, 1, 1), _uniform(n, -0.8, 0.8, g).view(n, 1, 1)
    rx, ry = _uniform(n, 0.3, 1.0, g).view(n, 1, 1), _uniform(n, 0.3, 1.0, g).view(n, 1, 1)
    blob = torch.sigmoid((1 - ((xs - cx) / rx) ** 2 - ((ys - cy) / ry) ** 2) / soft)
    kind = (torch.rand(n, generator=g) < 0.6).float().view(n, 1, 1)
    mask = kind * edge + (1 - kind) * blob
    dark = _uniform(n, *SHADOW_DARKNESS, g).view(n, 1, 1)
    factor = 1 - apply * dark * mask
    # Shade is bluish (lit by the sky, not the sun): darken red and green a little more.
    tint = torch.tensor([1.0, 1.0, 0.85]).view(1, 3, 1, 1)  # RGB order
    return x * (1 - (1 - factor.unsqueeze(1)) * tint)


def noise(x, g):
    return x + NOISE_SD * torch.randn(x.shape, generator=g)


def train_batch(batch, out_px, g):
    x = geometry(batch, out_px, g, train=True)
    x = colour(x, g)
    x = shadows(x, g)
    x = noise(x, g)
    return x.clamp(0, 1)


def eval_batch(batch):
    return batch.float() / 255.0


DESCRIPTION = (f"rotation +-{ROTATION_DEG:.0f} deg, mirror, zoom {ZOOM[0]}-{ZOOM[1]}, brightness x{BRIGHTNESS[0]}-{BRIGHTNESS[1]}, "
               f"saturation x{SATURATION[0]}-{SATURATION[1]}, hue +-{HUE_TURN * 360:.0f} deg, synthetic shadow on "
               f"{SHADOW_P:.0%} (darkness {SHADOW_DARKNESS[0]}-{SHADOW_DARKNESS[1]}), noise sd {NOISE_SD}")
