#!/usr/bin/env python3
"""Reference outputs of MediaPipe's original .tflite hand models (LiteRT) for
the known-answer test tests/hands/hand_tracker_test.cc.

  hands_reference.py MODEL_DIR CASE_DIR

MODEL_DIR holds hand_tflite/{palm_detection_full,hand_landmark_lite,...}.tflite
(scripts/export_hand_models.py). CASE_DIR holds what the C++ test wrote:

  palm_<k>.bin       1x3x192x192 float32 (NCHW) input of the palm detector
  palm_<k>.txt       model name, then the letterbox padding: left top right bottom
  lm_<k>.bin         1x3x224x224 float32 (NCHW) input of the landmark model
  lm_<k>.txt         model name, then x_center y_center width height rotation
                     image_width image_height (the crop, MediaPipe's NormalizedRect)

and receives, from the .tflite models and this file's own numpy version of
MediaPipe's post-processing (SSD anchors, decoding, weighted NMS, letterbox
removal, landmark projection):

  palm_<k>.ref       one palm per line: score xmin ymin width height kx0 ky0 ... kx6 ky6
  lm_<k>.ref         presence handedness, then 21 lines x y z (image pixels)

Exit status 77 when LiteRT (ai-edge-litert / tflite-runtime) is not installed.
"""

import math
import sys
from pathlib import Path

import numpy as np

try:
    from ai_edge_litert.interpreter import Interpreter
except ImportError:  # pragma: no cover
    try:
        from tflite_runtime.interpreter import Interpreter
    except ImportError:
        print("hands_reference.py: neither ai-edge-litert nor tflite-runtime is installed", file=sys.stderr)
        sys.exit(77)


def anchors():
    # SsdAnchorsCalculator: 4 layers, strides 8, 16, 16, 16, 192 x 192,
    # offsets 0.5, aspect ratio 1 plus the interpolated one, fixed size.
    strides = [8, 16, 16, 16]
    out = []
    layer = 0
    while layer < len(strides):
        last = layer
        per_cell = 0
        while last < len(strides) and strides[last] == strides[layer]:
            per_cell += 2
            last += 1
        fm = math.ceil(192 / strides[layer])
        for y in range(fm):
            for x in range(fm):
                for _ in range(per_cell):
                    out.append(((x + 0.5) / fm, (y + 0.5) / fm))
        layer = last
    return np.array(out, np.float64)


def iou(a, b):
    ix = min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0])
    iy = min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1])
    if ix <= 0 or iy <= 0:
        return 0.0
    inter = ix * iy
    return inter / (a[2] * a[3] + b[2] * b[3] - inter)


def palm_post(reg, logit, pad, min_score=0.5, nms=0.3):
    anc = anchors()
    assert len(anc) == reg.shape[0] == 2016
    score = 1 / (1 + np.exp(-np.clip(logit.astype(np.float64), -100, 100)))
    dets = []
    for i in np.nonzero(score >= min_score)[0]:
        r = reg[i].astype(np.float64) / 192.0
        ax, ay = anc[i]
        xc, yc, w, h = r[0] + ax, r[1] + ay, r[2], r[3]
        kp = []
        for k in range(7):
            kp += [r[4 + 2 * k] + ax, r[5 + 2 * k] + ay]
        dets.append([score[i], xc - w / 2, yc - h / 2, w, h] + kp)
    order = sorted(range(len(dets)), key=lambda i: -dets[i][0])
    out = []
    while order:
        top = dets[order[0]]
        cand = [i for i in order if iou(top[1:5], dets[i][1:5]) > nms]
        rest = [i for i in order if iou(top[1:5], dets[i][1:5]) <= nms]
        tot = sum(dets[i][0] for i in cand)
        x0 = sum(dets[i][1] * dets[i][0] for i in cand) / tot
        y0 = sum(dets[i][2] * dets[i][0] for i in cand) / tot
        x1 = sum((dets[i][1] + dets[i][3]) * dets[i][0] for i in cand) / tot
        y1 = sum((dets[i][2] + dets[i][4]) * dets[i][0] for i in cand) / tot
        kp = [sum(dets[i][5 + j] * dets[i][0] for i in cand) / tot for j in range(14)]
        out.append([top[0], x0, y0, x1 - x0, y1 - y0] + kp)
        order = rest
    left, top_, right, bottom = pad
    sx, sy = 1 - left - right, 1 - top_ - bottom
    for d in out:
        d[1] = (d[1] - left) / sx
        d[2] = (d[2] - top_) / sy
        d[3] /= sx
        d[4] /= sy
        for k in range(7):
            d[5 + 2 * k] = (d[5 + 2 * k] - left) / sx
            d[6 + 2 * k] = (d[6 + 2 * k] - top_) / sy
    return out


def run(model, x_nchw):
    it = Interpreter(model_path=str(model))
    it.allocate_tensors()
    it.set_tensor(it.get_input_details()[0]["index"], np.ascontiguousarray(x_nchw.transpose(0, 2, 3, 1)))
    it.invoke()
    return [it.get_tensor(d["index"]) for d in it.get_output_details()]


def main():
    model_dir, case_dir = Path(sys.argv[1]), Path(sys.argv[2])
    for f in sorted(case_dir.glob("palm_*.bin")):
        meta = f.with_suffix(".txt").read_text().split()
        x = np.fromfile(f, np.float32).reshape(1, 3, 192, 192)
        reg, logit = run(model_dir / "hand_tflite" / f"{meta[0]}.tflite", x)
        dets = palm_post(reg.reshape(2016, 18), logit.reshape(2016), [float(v) for v in meta[1:5]])
        with open(f.with_suffix(".ref"), "w") as out:
            for d in dets:
                out.write(" ".join(f"{v:.9g}" for v in d) + "\n")
    for f in sorted(case_dir.glob("lm_*.bin")):
        meta = f.with_suffix(".txt").read_text().split()
        xc, yc, w, h, rot, iw, ih = [float(v) for v in meta[1:8]]
        x = np.fromfile(f, np.float32).reshape(1, 3, 224, 224)
        lm, presence, handed, _world = run(model_dir / "hand_tflite" / f"{meta[0]}.tflite", x)
        lm = lm.reshape(21, 3).astype(np.float64) / 224.0
        c, s = math.cos(rot), math.sin(rot)
        with open(f.with_suffix(".ref"), "w") as out:
            out.write(f"{float(presence.reshape(-1)[0]):.9g} {float(handed.reshape(-1)[0]):.9g}\n")
            for px, py, pz in lm:
                dx, dy = px - 0.5, py - 0.5
                nx = (c * dx - s * dy) * w + xc
                ny = (s * dx + c * dy) * h + yc
                out.write(f"{nx * iw:.9g} {ny * ih:.9g} {pz * w * iw:.9g}\n")


if __name__ == "__main__":
    main()
