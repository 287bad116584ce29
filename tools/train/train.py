#!/usr/bin/env python3
"""Trains a trash / no-trash classifier on a `parkbot dataset build` folder and exports it as ONNX
that OpenCV 4.6 dnn imports, with its model card (MODEL.card.json) beside it.

    parkbot train DATASET --arch compact --out M.onnx [--epochs N] [--seed S] [--input PX]
    (or: python3 tools/train/train.py DATASET --arch ... --out ...)

DATASET is the paper's layout (train/ val/ test/, each with trash/ and no-trash/); its manifest.csv,
when present, gives the tags (shadow, small, synthetic) the figures are split by. Training uses
train/, picks the epoch and the threshold on val/, and reports test/ once at the end. Seeded and
deterministic on CPU for a given --threads. Needs Debian's python3-torch, python3-torchvision,
python3-onnx, python3-opencv (scripts/bootstrap --training).
"""
import argparse
import copy
import csv
import hashlib
import json
import math
import os
import random
import sys
import time

import numpy as np

MEAN = [0.485, 0.456, 0.406]  # RGB, of 8-bit value x 1/255
STD = [0.229, 0.224, 0.225]
SETS = ("train", "val", "test")
LABELS = {"no-trash": 0, "trash": 1}


def parse_args(argv):
    from models import ARCHITECTURES
    p = argparse.ArgumentParser(prog="parkbot train", description=__doc__.split("\n\n")[0])
    p.add_argument("dataset")
    p.add_argument("--arch", required=True, choices=ARCHITECTURES)
    p.add_argument("--out", required=True, help="ONNX file to write; the card goes beside it (M.card.json)")
    p.add_argument("--epochs", type=int, default=None, help="default: 12 for compact, 2 for the others")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--input", type=int, default=None, help="network input side, px (default 80 compact, 64 others)")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--batch", type=int, default=64)
    p.add_argument("--lr", type=float, default=None, help="peak learning rate (default 3e-3 compact, 1e-3 others)")
    p.add_argument("--time-budget", type=float, default=None, metavar="MIN",
                   help="stop after this many minutes of training (the schedule is shortened to fit)")
    p.add_argument("--epoch-crops", type=int, default=0, metavar="N",
                   help="train on N random crops of train/ per epoch (default 0: all), for slow architectures")
    p.add_argument("--synthetic-per-epoch", type=int, default=-1, metavar="N",
                   help="use all real train crops but only N random synthetic ones per epoch (default -1: all)")
    p.add_argument("--val-every", type=int, default=1, metavar="K",
                   help="score val/ every K epochs and keep the best (0: keep the last epoch)")
    p.add_argument("--members", type=int, default=1, metavar="K",
                   help="train K networks (seeds S, S+1, ...), each keeping its best val epoch, and export one "
                        "graph that averages their scores (default 1)")
    p.add_argument("--shadow-negative-weight", type=float, default=1.0, metavar="W",
                   help="weight of a shadowed-grass negative crop in the loss, against 1 for every other crop "
                        "(default 1: the class weights alone)")
    p.add_argument("--name", default=None, help="model name in the card (default: the file's stem)")
    p.add_argument("--report", default=None, help="CSV of every val/test crop's p(trash)")
    p.add_argument("--command", default=None, help=argparse.SUPPRESS)  # set by `parkbot train`
    a = p.parse_args(argv)
    if a.epochs is None:
        a.epochs = 12 if a.arch == "compact" else 2
    if a.input is None:
        a.input = 80 if a.arch == "compact" else 64
    if a.lr is None:
        a.lr = 3e-3 if a.arch == "compact" else 1e-3
    if a.input < 32 or a.input > 512:
        p.error(f"--input {a.input}: must be 32..512")
    if a.epochs < 1:
        p.error("--epochs must be at least 1")
    if not 0.0 < a.shadow_negative_weight <= 20.0:
        p.error(f"--shadow-negative-weight {a.shadow_negative_weight}: must be in (0, 20]")
    if a.members < 1 or a.members > 8:
        p.error(f"--members {a.members}: must be 1..8")
    return a


def fail(message):
    print(f"parkbot train: {message}", file=sys.stderr)
    sys.exit(1)


def read_items(dataset):
    """[(relative file, label 0/1, set, tags set)] from manifest.csv, or from the folders."""
    manifest = os.path.join(dataset, "manifest.csv")
    items = []
    if os.path.exists(manifest):
        with open(manifest, newline="") as f:
            for line_no, row in enumerate(csv.DictReader(f), start=2):
                try:
                    items.append((row["file"], LABELS[row["label"]], row["set"],
                                  set(t for t in row["tags"].split(";") if t)))
                except KeyError as e:
                    fail(f"{manifest}:{line_no}: missing or bad field {e}")
    else:
        for s in SETS:
            for name, label in LABELS.items():
                folder = os.path.join(dataset, s, name)
                if os.path.isdir(folder):
                    for fname in sorted(os.listdir(folder)):
                        if fname.lower().endswith((".jpg", ".jpeg", ".png")):
                            items.append((f"{s}/{name}/{fname}", label, s, set()))
    for s in ("train", "val"):
        if not any(i[2] == s for i in items):
            fail(f"{dataset}: no {s}/ images (expected {s}/trash and {s}/no-trash)")
    return items


def load_images(dataset, items, input_px):
    """uint8 N x 3 x P x P RGB, resized with INTER_AREA as OnnxClassifier does."""
    import cv2
    out = np.zeros((len(items), 3, input_px, input_px), np.uint8)
    for k, (rel, *_rest) in enumerate(items):
        path = os.path.join(dataset, rel)
        img = cv2.imread(path, cv2.IMREAD_COLOR)
        if img is None:
            fail(f"{path}: cannot decode the image")
        img = cv2.resize(img, (input_px, input_px), interpolation=cv2.INTER_AREA)
        out[k] = cv2.cvtColor(img, cv2.COLOR_BGR2RGB).transpose(2, 0, 1)
    return out


def dataset_hash(dataset, items):
    h = hashlib.sha256()
    for name in ("manifest.csv", "split.csv"):
        path = os.path.join(dataset, name)
        if os.path.exists(path):
            with open(path, "rb") as f:
                h.update(f.read())
    for rel in sorted(i[0] for i in items):
        h.update(rel.encode())
        with open(os.path.join(dataset, rel), "rb") as f:
            h.update(f.read())
    return "sha256:" + h.hexdigest()


def normalise(x):
    import torch
    mean = torch.tensor(MEAN).view(1, 3, 1, 1)
    std = torch.tensor(STD).view(1, 3, 1, 1)
    return (x - mean) / std


def predict(model, images, batch=128):
    """p(trash) for uint8 images, eval mode."""
    import torch
    import augment
    model.eval()
    ps = []
    with torch.no_grad():
        for i in range(0, len(images), batch):
            x = normalise(augment.eval_batch(torch.from_numpy(images[i:i + batch])))
            ps.append(torch.softmax(model(x), 1)[:, 1])
    return torch.cat(ps).tolist() if ps else []


def calibrate(labels, scores, shadow_mask):
    """Threshold on val: the best balanced accuracy among those with shadowed-grass FPR <= 2 %
    (all thresholds when none reaches it); ties go to the one nearest 0.5."""
    import metrics
    best = None
    for t in [x / 100 for x in range(5, 96)]:
        m = metrics.binary(labels, scores, t)
        sh = [s for s, l, sm in zip(scores, labels, shadow_mask) if sm and l == 0]
        fpr = sum(1 for s in sh if s >= t) / len(sh) if sh else 0.0
        key = (fpr <= 0.02, round(m["balanced_accuracy"], 6), -abs(t - 0.5))
        if best is None or key > best[0]:
            best = (key, t)
    return best[1]


def figures(labels, scores, tags, threshold):
    import metrics
    out = {"all": metrics.binary(labels, scores, threshold)}
    shadow = [(l, s) for l, s, t in zip(labels, scores, tags) if "shadow" in t]
    if any(l == 0 for l, _ in shadow):
        out["shadow_negatives"] = metrics.false_positive_rate([l for l, _ in shadow], [s for _, s in shadow], threshold)
    small = [(l, s) for l, s, t in zip(labels, scores, tags) if "small" in t]
    if any(l == 1 for l, _ in small):
        out["small_positives"] = metrics.recall([l for l, _ in small], [s for _, s in small], threshold)
    synthetic = [(l, s) for l, s, t in zip(labels, scores, tags) if "synthetic" in t]
    if synthetic:
        out["synthetic_positives"] = metrics.recall([l for l, _ in synthetic], [s for _, s in synthetic], threshold)
    real = [(l, s) for l, s, t in zip(labels, scores, tags) if "synthetic" not in t]
    if synthetic and real:
        out["real_only"] = metrics.binary([l for l, _ in real], [s for _, s in real], threshold)
    return out


def opencv_check(onnx_path, images, torch_scores, input_px):
    """Imports the ONNX with OpenCV dnn (as core/perception does), compares with torch and times
    one 300x300 frame on one thread (resize, colour, scale, normalise, forward)."""
    try:
        import cv2
    except ImportError:
        return {"opencv": "python3-opencv not installed: not checked"}
    cv2.setNumThreads(1)
    net = cv2.dnn.readNetFromONNX(onnx_path)
    mean = np.array(MEAN, np.float32).reshape(1, 1, 3)
    std = np.array(STD, np.float32).reshape(1, 1, 3)

    def run(rgb_u8):
        x = (rgb_u8.astype(np.float32) / 255.0 - mean) / std
        net.setInput(cv2.dnn.blobFromImage(x))
        s = net.forward()[0]
        e = np.exp(s - s.max())
        return float(e[1] / e.sum())

    n = min(64, len(images))
    diffs = [abs(run(images[k].transpose(1, 2, 0)) - torch_scores[k]) for k in range(n)]
    frame = np.random.RandomState(0).randint(0, 255, (300, 300, 3), np.uint8)
    t0 = time.perf_counter()
    for _ in range(5):
        run(cv2.cvtColor(cv2.resize(frame, (input_px, input_px), interpolation=cv2.INTER_AREA), cv2.COLOR_BGR2RGB))
    reps = int(min(200, max(10, 10.0 / max(1e-4, (time.perf_counter() - t0) / 5))))  # about 10 s
    t0 = time.perf_counter()
    for _ in range(reps):
        run(cv2.cvtColor(cv2.resize(frame, (input_px, input_px), interpolation=cv2.INTER_AREA), cv2.COLOR_BGR2RGB))
    ms = (time.perf_counter() - t0) * 1000 / reps
    return {"opencv_imports": True, "opencv_max_abs_diff_p": max(diffs) if diffs else 0.0,
            "ms_per_frame_opencv_1thread_python": ms}


def crop_weighted_loss(scores, y, class_weight, crop_weight, label_smoothing=0.05):
    """torch's class-weighted, label-smoothed cross-entropy with each crop's term also multiplied
    by crop_weight, divided as the weighted mean is (by the weights the batch holds), so all
    weights 1 give exactly torch.nn.CrossEntropyLoss(weight=class_weight)."""
    import torch.nn.functional as F
    per_crop = F.cross_entropy(scores, y, weight=class_weight, label_smoothing=label_smoothing, reduction="none")
    return (per_crop * crop_weight).sum() / (class_weight[y] * crop_weight).sum()


def train_member(a, seed, time_budget, items, images, labels, idx):
    """One network from scratch with its own seed; the epoch kept is the best on val."""
    import torch
    import augment
    import metrics
    import models
    torch.manual_seed(seed)
    g = torch.Generator().manual_seed(seed)
    tr = idx["train"]
    model = models.build(a.arch)
    opt = torch.optim.AdamW(model.parameters(), lr=a.lr, weight_decay=5e-4)
    synthetic = np.array(["synthetic" in items[k][3] for k in tr], bool)
    real_tr, synth_tr = tr[~synthetic], tr[synthetic]
    per_epoch_synth = len(synth_tr) if a.synthetic_per_epoch < 0 else min(len(synth_tr), a.synthetic_per_epoch)
    epoch_pool = len(real_tr) + per_epoch_synth
    epoch_size = min(epoch_pool, a.epoch_crops) if a.epoch_crops > 0 else epoch_pool
    # Class weights from what an epoch holds (all real crops plus the synthetic draw).
    # Synthetic crops may be of either label (litter pasted on grass, distractors that are not litter).
    counts = torch.bincount(torch.from_numpy(labels[real_tr]).long(), minlength=2).float()
    if len(synth_tr):
        synth_counts = torch.bincount(torch.from_numpy(labels[synth_tr]).long(), minlength=2).float()
        counts += synth_counts * (per_epoch_synth / len(synth_tr))
    if (counts == 0).any():
        fail(f"{a.dataset}: train/ needs both trash and no-trash images")
    class_weight = counts.sum() / (2 * counts)
    loss_fn = torch.nn.CrossEntropyLoss(weight=class_weight, label_smoothing=0.05)
    # Shadowed grass is where a false alarm costs most (the robot stops for nothing under every
    # tree): its crops can weigh more than the rest. Weight 1 keeps the plain loss, bit for bit.
    shadow_negative = np.array([labels[k] == 0 and "shadow" in items[k][3] for k in range(len(items))], bool)

    def batch_loss(scores, y, sel):
        if a.shadow_negative_weight == 1.0:
            return loss_fn(scores, y)
        crop_weight = torch.where(torch.from_numpy(shadow_negative[sel]), a.shadow_negative_weight, 1.0)
        return crop_weighted_loss(scores, y, class_weight, crop_weight)
    steps_per_epoch = math.ceil(epoch_size / a.batch)
    planned_epochs = a.epochs
    best = (-1.0, None, 0)
    val_labels = labels[idx["val"]].tolist()
    t0 = time.time()
    step = 0
    epoch = 0
    while epoch < planned_epochs:
        model.train()
        if per_epoch_synth < len(synth_tr):  # every real crop, a fresh draw of the synthetic ones
            pool = np.concatenate([real_tr, synth_tr[torch.randperm(len(synth_tr), generator=g).numpy()[:per_epoch_synth]]])
        else:
            pool = tr
        order = pool[torch.randperm(len(pool), generator=g).numpy()][:epoch_size]
        total = 0.0
        for b in range(steps_per_epoch):
            sel = order[b * a.batch:(b + 1) * a.batch]
            x = normalise(augment.train_batch(torch.from_numpy(images[sel]), a.input, g))
            y = torch.from_numpy(labels[sel]).long()
            # Cosine schedule over the planned steps after a one-epoch linear warm-up.
            total_steps = planned_epochs * steps_per_epoch
            warm = steps_per_epoch
            lr = a.lr * (step + 1) / warm if step < warm else \
                a.lr * 0.5 * (1 + math.cos(math.pi * (step - warm) / max(1, total_steps - warm)))
            for group in opt.param_groups:
                group["lr"] = lr
            opt.zero_grad()
            loss = batch_loss(model(x), y, sel)
            loss.backward()
            opt.step()
            total += float(loss) * len(sel)
            step += 1
        epoch += 1
        elapsed = time.time() - t0
        if a.val_every > 0 and (epoch % a.val_every == 0 or epoch == planned_epochs):
            val_scores = predict(model, images[idx["val"]])
            val = metrics.binary(val_labels, val_scores, 0.5)
            print(f"train: epoch {epoch}/{planned_epochs} loss {total / epoch_size:.4f} val balanced accuracy "
                  f"{val['balanced_accuracy']:.4f} ({elapsed:.0f} s)", file=sys.stderr)
            if val["balanced_accuracy"] > best[0]:
                best = (val["balanced_accuracy"], copy.deepcopy(model.state_dict()), epoch)
        else:
            print(f"train: epoch {epoch}/{planned_epochs} loss {total / epoch_size:.4f} ({elapsed:.0f} s)", file=sys.stderr)
            best = (0.0, copy.deepcopy(model.state_dict()), epoch)
        if time_budget is not None and epoch == 1:
            fits = max(1, int(time_budget * 60 / elapsed))
            if fits < planned_epochs:
                print(f"train: --time-budget {time_budget} min fits {fits} epochs: schedule shortened", file=sys.stderr)
                planned_epochs = fits
    model.load_state_dict(best[1])
    if a.members > 1:
        print(f"train: member seed {seed}: best epoch {best[2]}, val balanced accuracy {best[0]:.4f}", file=sys.stderr)
    return {"model": model, "seed": seed, "best_epoch": best[2], "val_balanced_accuracy_at_0.5": best[0],
            "planned_epochs": planned_epochs, "epochs_run": epoch, "epoch_size": epoch_size,
            "seconds": round(time.time() - t0, 1)}


def main(argv):
    a = parse_args(argv)
    import torch
    import augment
    import metrics
    import models
    import onnx_export

    random.seed(a.seed)
    np.random.seed(a.seed)
    torch.set_num_threads(a.threads)
    torch.use_deterministic_algorithms(True)

    if not os.path.isdir(a.dataset):
        fail(f"{a.dataset}: no such folder")
    items = read_items(a.dataset)
    t_load = time.time()
    images = load_images(a.dataset, items, a.input)
    labels = np.array([i[1] for i in items])
    sets = np.array([i[2] for i in items])
    print(f"train: {len(items)} crops loaded in {time.time() - t_load:.0f} s "
          + " ".join(f"{s}={int((sets == s).sum())}" for s in SETS), file=sys.stderr)
    idx = {s: np.where(sets == s)[0] for s in SETS}
    budget = None if a.time_budget is None else a.time_budget / a.members
    runs = [train_member(a, a.seed + k, budget, items, images, labels, idx) for k in range(a.members)]
    train_seconds = sum(r["seconds"] for r in runs)
    planned_epochs, epoch, epoch_size = runs[0]["planned_epochs"], runs[0]["epochs_run"], runs[0]["epoch_size"]
    model = runs[0]["model"] if a.members == 1 else models.Ensemble([r["model"] for r in runs])
    val_tags = [items[k][3] for k in idx["val"]]
    val_labels = labels[idx["val"]].tolist()

    val_scores = predict(model, images[idx["val"]])
    threshold = calibrate(val_labels, val_scores, ["shadow" in t for t in val_tags])
    result = {"val": figures(val_labels, val_scores, val_tags, threshold)}
    test_scores = []
    if len(idx["test"]):
        test_scores = predict(model, images[idx["test"]])
        test_labels = labels[idx["test"]].tolist()
        result["test"] = figures(test_labels, test_scores, [items[k][3] for k in idx["test"]], threshold)
        result["test_at_0.5"] = metrics.binary(test_labels, test_scores, 0.5)

    out_dir = os.path.dirname(os.path.abspath(a.out))
    os.makedirs(out_dir, exist_ok=True)
    replaced = onnx_export.export(model, a.input, a.out)
    check = opencv_check(a.out, images[idx["test"]] if len(idx["test"]) else images[idx["val"]],
                         test_scores if len(idx["test"]) else val_scores, a.input)
    name = a.name or os.path.splitext(os.path.basename(a.out))[0]
    command = a.command or ("python3 tools/train/train.py " + " ".join(argv))
    card = {
        "name": name,
        "architecture": a.arch if a.members == 1 else f"{a.members} x {a.arch}, scores averaged",
        "input": {"width": a.input, "height": a.input, "channel_order": "RGB", "scale": 1.0 / 255.0,
                  "mean": MEAN, "std": STD},
        "output": {"layout": "softmax", "trash_index": 1},
        "class_names": ["no-trash", "trash"],
        "threshold": threshold,
        "dataset": {"name": os.path.basename(os.path.normpath(a.dataset)), "path": a.dataset,
                    "hash": dataset_hash(a.dataset, items),
                    "crops": {s: int(len(idx[s])) for s in SETS}},
        "training_command": command,
        "training": {"seed": a.seed, "threads": a.threads, "epochs_planned": planned_epochs, "epochs_run": epoch, "crops_per_epoch": epoch_size,
                     "best_epoch": runs[0]["best_epoch"], "seconds": round(train_seconds, 1), "batch": a.batch, "lr": a.lr,
                     "shadow_negative_weight": a.shadow_negative_weight,
                     "augmentation": augment.DESCRIPTION, "from_scratch": True,
                     "onnx_opset": onnx_export.OPSET, "identity_nodes_replaced": replaced,
                     **({} if a.members == 1 else {"members": [
                         {"seed": r["seed"], "best_epoch": r["best_epoch"], "seconds": r["seconds"],
                          "val_balanced_accuracy_at_0.5": r["val_balanced_accuracy_at_0.5"]} for r in runs]})},
        "metrics": {**result, "parameters": models.parameter_count(model), "onnx_bytes": os.path.getsize(a.out), **check},
    }
    card_path = os.path.splitext(a.out)[0] + ".card.json"
    with open(card_path, "w") as f:
        json.dump(metrics.json_safe(card), f, indent=2, sort_keys=False, allow_nan=False)
        f.write("\n")
    if a.report:
        with open(a.report, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["file", "label", "set", "p_trash", "tags"])
            for s, scores in (("val", val_scores), ("test", test_scores)):
                for k, p in zip(idx[s], scores):
                    w.writerow([items[k][0], "trash" if labels[k] else "no-trash", s, f"{p:.6f}", ";".join(sorted(items[k][3]))])
    t = result.get("test", result["val"])["all"]
    print(f"train: wrote {a.out} and {card_path}: threshold {threshold:.2f}, "
          f"{'test' if 'test' in result else 'val'} accuracy {t['accuracy']:.4f} balanced {t['balanced_accuracy']:.4f} "
          f"(n {t['n']}), {train_seconds:.0f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    sys.exit(main(sys.argv[1:]))
