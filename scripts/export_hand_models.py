#!/usr/bin/env python3
"""Export MediaPipe's hand models (palm detector, 21-landmark model) to ONNX for cv::dnn.

Writes into models/ (gitignored; default: <project>/models):

  palm_detection_full.onnx   MediaPipe palm detector (full), 1x3x192x192 RGB in [0, 1]
  palm_detection_lite.onnx   same, lite                      outputs "regressors" 1x2016x18,
                                                             "classificators" 1x2016x1
  hand_landmark_full.onnx    MediaPipe hand landmarks (full), 1x3x224x224 RGB in [0, 1]
  hand_landmark_lite.onnx    same, lite                       outputs "landmarks" 1x63,
                                                              "presence" 1x1 (sigmoid),
                                                              "handedness" 1x1 (sigmoid),
                                                              "world_landmarks" 1x63
  hand_tflite/*.tflite       the original .tflite files (for the known-answer test)

The .tflite files come from the PyPI wheel mediapipe==0.10.14 (Apache-2.0),
fetched with `pip download --no-deps` (mediapipe itself is never installed)
and read out of the zip. The conversion is this script's own: it parses the
tflite flatbuffer with the PyPI package `tflite` and writes an NCHW ONNX graph
with the `onnx` helper API. It covers the op types of these four models
(CONV_2D, DEPTHWISE_CONV_2D, ADD, PRELU, MAX_POOL_2D, PAD, RESIZE_BILINEAR,
RESHAPE, CONCATENATION, FULLY_CONNECTED, MEAN, LOGISTIC, DEQUANTIZE of float16
weights) and refuses anything else. tflite2onnx converts the landmark models
but fails on the palm detector (an IndexError in its layout propagation through
the RESHAPE heads), so one converter for all four keeps them alike.

Opset: OpenCV 4.6 reads Clip (ReLU6, in the landmark models) only in the
attribute form (opset <= 10), and half-pixel bilinear Resize (in the palm
models) only with coordinate_transformation_mode (opset >= 11). Neither model
needs both, so each is written at the lowest opset it needs: 10 without
Resize, 11 with it, and both are valid ONNX.

Idempotent: an output is skipped when it exists and is newer than this script;
--force re-exports. Files are written atomically.
"""

import argparse
import os
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import numpy as np
import onnx
import tflite
from onnx import TensorProto, helper, numpy_helper

WHEEL = "mediapipe==0.10.14"
MODELS = {
    "palm_detection_full": "mediapipe/modules/palm_detection/palm_detection_full.tflite",
    "palm_detection_lite": "mediapipe/modules/palm_detection/palm_detection_lite.tflite",
    "hand_landmark_full": "mediapipe/modules/hand_landmark/hand_landmark_full.tflite",
    "hand_landmark_lite": "mediapipe/modules/hand_landmark/hand_landmark_lite.tflite",
}
OUTPUT_NAMES = {
    "palm": ["regressors", "classificators"],
    "hand": ["landmarks", "presence", "handedness", "world_landmarks"],
}

OPNAMES = {v: k for k, v in tflite.BuiltinOperator.__dict__.items() if not k.startswith("_")}
TFLITE_DTYPE = {0: np.float32, 1: np.float16, 2: np.int32, 4: np.int64}


def _opts(op, cls):
    o = op.BuiltinOptions()
    x = cls()
    x.Init(o.Bytes, o.Pos)
    return x


def _same_pads(in_size, k, stride, dilation):
    out = -(-in_size // stride)
    eff = (k - 1) * dilation + 1
    total = max((out - 1) * stride + eff - in_size, 0)
    return total // 2, total - total // 2


class Converter:
    def __init__(self, buf, name):
        self.m = tflite.Model.GetRootAsModel(buf, 0)
        self.g = self.m.Subgraphs(0)
        self.name = name
        self.nodes = []
        self.inits = []
        self.vals = {}  # tensor index -> ("const", array) | ("val", onnx name, layout)
        self.counter = 0
        self.needs_resize = False
        self.needs_clip = False

    # -- helpers ---------------------------------------------------------------
    def shape(self, t):
        return [int(s) for s in self.g.Tensors(t).ShapeAsNumpy()]

    def buffer_array(self, t):
        tensor = self.g.Tensors(t)
        data = self.m.Buffers(tensor.Buffer()).DataAsNumpy()
        if isinstance(data, int) or data is None or len(data) == 0:
            return None
        dt = TFLITE_DTYPE[tensor.Type()]
        return np.frombuffer(data.tobytes(), dtype=dt).reshape(self.shape(t))

    def const(self, t):
        v = self.vals.get(t)
        if v is not None and v[0] == "const":
            return v[1]
        a = self.buffer_array(t)
        if a is None:
            raise ValueError(f"{self.name}: tensor {t} is not a constant")
        return a

    def fresh(self, base):
        self.counter += 1
        return f"{base}_{self.counter}"

    def init(self, array, base):
        n = self.fresh(base)
        self.inits.append(numpy_helper.from_array(np.ascontiguousarray(array), n))
        return n

    def act(self, x, fused, out):
        if fused == 0:
            return x
        if fused == 1:
            self.nodes.append(helper.make_node("Relu", [x], [out]))
        elif fused == 3:
            self.needs_clip = True
            self.nodes.append(helper.make_node("Clip", [x], [out], min=0.0, max=6.0))
        else:
            raise ValueError(f"{self.name}: fused activation {fused} not supported")
        return out

    def value(self, t):
        v = self.vals[t]
        if v[0] != "val":
            raise ValueError(f"{self.name}: tensor {t} is a constant where a value is needed")
        return v[1], v[2]

    def op(self, op):
        code = self.m.OperatorCodes(op.OpcodeIndex())
        kind = OPNAMES[max(code.BuiltinCode(), code.DeprecatedBuiltinCode())]
        ins = [op.Inputs(j) for j in range(op.InputsLength())]
        out_t = op.Outputs(0)
        out = f"t{out_t}"
        if kind == "DEQUANTIZE":
            self.vals[out_t] = ("const", self.const(ins[0]).astype(np.float32))
            return
        if kind in ("CONV_2D", "DEPTHWISE_CONV_2D"):
            x, layout = self.value(ins[0])
            assert layout == "nchw"
            wt = self.const(ins[1]).astype(np.float32)
            b = self.const(ins[2]).astype(np.float32) if len(ins) > 2 and ins[2] >= 0 else None
            in_shape = self.shape(ins[0])
            if kind == "CONV_2D":
                o = _opts(op, tflite.Conv2DOptions)
                wo = wt.transpose(0, 3, 1, 2)  # OHWI -> OIHW
                group = 1
            else:
                o = _opts(op, tflite.DepthwiseConv2DOptions)
                assert o.DepthMultiplier() == 1 or wt.shape[3] == in_shape[3] * o.DepthMultiplier()
                wo = wt.transpose(3, 0, 1, 2)  # 1HWC -> C1HW
                group = in_shape[3]
            kh, kw = wo.shape[2], wo.shape[3]
            sh, sw = o.StrideH(), o.StrideW()
            dh, dw = o.DilationHFactor(), o.DilationWFactor()
            if o.Padding() == 0:  # SAME
                pt, pb = _same_pads(in_shape[1], kh, sh, dh)
                pl, pr = _same_pads(in_shape[2], kw, sw, dw)
            else:
                pt = pb = pl = pr = 0
            inputs = [x, self.init(wo, "w")]
            if b is not None:
                inputs.append(self.init(b, "b"))
            conv_out = out if o.FusedActivationFunction() == 0 else self.fresh("conv")
            self.nodes.append(
                helper.make_node(
                    "Conv", inputs, [conv_out], kernel_shape=[kh, kw], strides=[sh, sw],
                    dilations=[dh, dw], pads=[pt, pl, pb, pr], group=group,
                )
            )
            self.vals[out_t] = ("val", self.act(conv_out, o.FusedActivationFunction(), out), "nchw")
            return
        if kind == "ADD":
            o = _opts(op, tflite.AddOptions)
            a, la = self.value(ins[0])
            b, lb = self.value(ins[1])
            assert la == lb
            add_out = out if o.FusedActivationFunction() == 0 else self.fresh("add")
            self.nodes.append(helper.make_node("Add", [a, b], [add_out]))
            self.vals[out_t] = ("val", self.act(add_out, o.FusedActivationFunction(), out), la)
            return
        if kind == "PRELU":
            x, layout = self.value(ins[0])
            assert layout == "nchw"
            alpha = self.const(ins[1]).astype(np.float32).reshape(-1)
            self.nodes.append(helper.make_node("PRelu", [x, self.init(alpha.reshape(-1, 1, 1), "alpha")], [out]))
            self.vals[out_t] = ("val", out, "nchw")
            return
        if kind == "MAX_POOL_2D":
            x, layout = self.value(ins[0])
            o = _opts(op, tflite.Pool2DOptions)
            in_shape = self.shape(ins[0])
            kh, kw, sh, sw = o.FilterHeight(), o.FilterWidth(), o.StrideH(), o.StrideW()
            if o.Padding() == 0:
                pt, pb = _same_pads(in_shape[1], kh, sh, 1)
                pl, pr = _same_pads(in_shape[2], kw, sw, 1)
            else:
                pt = pb = pl = pr = 0
            assert o.FusedActivationFunction() == 0
            self.nodes.append(
                helper.make_node("MaxPool", [x], [out], kernel_shape=[kh, kw], strides=[sh, sw], pads=[pt, pl, pb, pr])
            )
            self.vals[out_t] = ("val", out, "nchw")
            return
        if kind == "PAD":
            x, layout = self.value(ins[0])
            assert layout == "nchw"
            p = self.const(ins[1]).astype(np.int64)  # NHWC x (begin, end)
            order = [0, 3, 1, 2]
            pads = [int(p[d, 0]) for d in order] + [int(p[d, 1]) for d in order]
            # Opset-11 Pad takes the pads as an input, opset 10 as an attribute:
            # a placeholder until the opset is known (finish_pads).
            self.nodes.append(("PAD", x, out, pads))
            self.vals[out_t] = ("val", out, "nchw")
            return
        if kind == "RESIZE_BILINEAR":
            x, layout = self.value(ins[0])
            o = _opts(op, tflite.ResizeBilinearOptions)
            in_shape = self.shape(ins[0])
            size = self.const(ins[1]).astype(np.int64).reshape(-1)
            assert not o.AlignCorners() and o.HalfPixelCenters()
            scales = np.array([1.0, 1.0, size[0] / in_shape[1], size[1] / in_shape[2]], dtype=np.float32)
            self.needs_resize = True
            roi = self.init(np.zeros([0], np.float32), "roi")
            self.nodes.append(
                helper.make_node(
                    "Resize", [x, roi, self.init(scales, "scales")], [out], mode="linear",
                    coordinate_transformation_mode="half_pixel",
                )
            )
            self.vals[out_t] = ("val", out, "nchw")
            return
        if kind == "RESHAPE":
            x, layout = self.value(ins[0])
            target = self.shape(out_t)
            if layout == "nchw":
                tr = self.fresh("nhwc")
                self.nodes.append(helper.make_node("Transpose", [x], [tr], perm=[0, 2, 3, 1]))
                x = tr
            self.nodes.append(helper.make_node("Reshape", [x, self.init(np.array(target, np.int64), "shape")], [out]))
            self.vals[out_t] = ("val", out, "plain")
            return
        if kind == "CONCATENATION":
            o = _opts(op, tflite.ConcatenationOptions)
            xs = [self.value(t) for t in ins]
            assert all(l == "plain" for _, l in xs) and o.FusedActivationFunction() == 0
            self.nodes.append(helper.make_node("Concat", [x for x, _ in xs], [out], axis=o.Axis()))
            self.vals[out_t] = ("val", out, "plain")
            return
        if kind == "MEAN":
            x, layout = self.value(ins[0])
            axes = sorted(int(a) for a in self.const(ins[1]).reshape(-1))
            o = _opts(op, tflite.ReducerOptions)
            assert layout == "nchw" and axes == [1, 2]
            gap = out if o.KeepDims() else self.fresh("gap")
            self.nodes.append(helper.make_node("GlobalAveragePool", [x], [gap]))
            if o.KeepDims():
                self.vals[out_t] = ("val", out, "nchw")
            else:
                self.nodes.append(helper.make_node("Flatten", [gap], [out], axis=1))
                self.vals[out_t] = ("val", out, "plain")
            return
        if kind == "FULLY_CONNECTED":
            x, layout = self.value(ins[0])
            o = _opts(op, tflite.FullyConnectedOptions)
            if layout == "nchw":
                s = self.shape(ins[0])
                assert s[1] == 1 and s[2] == 1
                fl = self.fresh("flat")
                self.nodes.append(helper.make_node("Flatten", [x], [fl], axis=1))
                x = fl
            wt = self.const(ins[1]).astype(np.float32)  # [out, in]
            inputs = [x, self.init(wt, "fcw")]
            if len(ins) > 2 and ins[2] >= 0:
                inputs.append(self.init(self.const(ins[2]).astype(np.float32), "fcb"))
            fc_out = out if o.FusedActivationFunction() == 0 else self.fresh("fc")
            self.nodes.append(helper.make_node("Gemm", inputs, [fc_out], transB=1))
            self.vals[out_t] = ("val", self.act(fc_out, o.FusedActivationFunction(), out), "plain")
            return
        if kind == "LOGISTIC":
            x, layout = self.value(ins[0])
            self.nodes.append(helper.make_node("Sigmoid", [x], [out]))
            self.vals[out_t] = ("val", out, layout)
            return
        raise ValueError(f"{self.name}: tflite op {kind} is not supported by this converter")

    def finish_pads(self):
        opset11 = self.needs_resize
        nodes = []
        for nd in self.nodes:
            if isinstance(nd, tuple):
                _, x, out, pads = nd
                if opset11:
                    nodes.append(helper.make_node("Pad", [x, self.init(np.array(pads, np.int64), "pads")], [out]))
                else:
                    nodes.append(helper.make_node("Pad", [x], [out], pads=pads))
            else:
                nodes.append(nd)
        self.nodes = nodes


def convert_tflite(buf, name, out_names):
    c = Converter(buf, name)
    g = c.g
    tin = g.Inputs(0)
    c.vals[tin] = ("val", "input", "nchw")
    for i in range(g.OperatorsLength()):
        c.op(g.Operators(i))
    c.finish_pads()
    # Build the graph (convert() without re-running the ops).
    n, h, w, ch = c.shape(tin)
    outputs = []
    for k in range(g.OutputsLength()):
        t = g.Outputs(k)
        x, layout = c.value(t)
        assert layout == "plain", (name, t, layout)
        c.nodes.append(helper.make_node("Identity", [x], [out_names[k]], name=out_names[k]))
        outputs.append(helper.make_tensor_value_info(out_names[k], TensorProto.FLOAT, c.shape(t)))
    assert not (c.needs_resize and c.needs_clip), name
    opset = 11 if c.needs_resize else 10
    graph = helper.make_graph(
        c.nodes, name, [helper.make_tensor_value_info("input", TensorProto.FLOAT, [n, ch, h, w])], outputs, c.inits
    )
    model = helper.make_model(
        graph, producer_name="artis export_hand_models.py", opset_imports=[helper.make_opsetid("", opset)]
    )
    model.ir_version = 6
    onnx.checker.check_model(model)
    return model


def output_names(name, buf):
    m = tflite.Model.GetRootAsModel(buf, 0)
    g = m.Subgraphs(0)
    names = [g.Tensors(g.Outputs(k)).Name().decode() for k in range(g.OutputsLength())]
    if name.startswith("palm"):
        # Identity = regressors (N x 18), Identity_1 = scores.
        assert names == ["Identity", "Identity_1"], names
        return OUTPUT_NAMES["palm"]
    assert names == ["Identity", "Identity_1", "Identity_2", "Identity_3"], names
    return OUTPUT_NAMES["hand"]


def fetch_wheel(cache):
    cache.mkdir(parents=True, exist_ok=True)
    wheels = sorted(cache.glob("mediapipe-0.10.14-*.whl"))
    if wheels:
        return wheels[0]
    cmd = [
        sys.executable, "-m", "pip", "download", "--no-deps", "--only-binary=:all:", "--python-version", "3.11",
        "--platform", "manylinux_2_17_x86_64", "--disable-pip-version-check", "-q", "-d", str(cache), WHEEL,
    ]
    subprocess.run(cmd, check=True)
    wheels = sorted(cache.glob("mediapipe-0.10.14-*.whl"))
    if not wheels:
        raise SystemExit(f"pip download {WHEEL} gave no wheel in {cache}")
    return wheels[0]


def write_atomic(path, data):
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name + ".")
    with os.fdopen(fd, "wb") as f:
        f.write(data)
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, default=Path(__file__).resolve().parent.parent / "models")
    ap.add_argument("--force", action="store_true")
    args = ap.parse_args()
    out = args.out
    tfl_dir = out / "hand_tflite"
    tfl_dir.mkdir(parents=True, exist_ok=True)
    script_time = Path(__file__).stat().st_mtime
    todo = [
        n for n in MODELS
        if args.force or not (out / f"{n}.onnx").exists() or (out / f"{n}.onnx").stat().st_mtime < script_time
        or not (tfl_dir / f"{n}.tflite").exists()
    ]
    if not todo:
        print("[export_hand_models] hand models present", file=sys.stderr)
        return
    wheel = fetch_wheel(out / ".cache")
    with zipfile.ZipFile(wheel) as z:
        for n in todo:
            buf = z.read(MODELS[n])
            write_atomic(tfl_dir / f"{n}.tflite", buf)
            model = convert_tflite(buf, n, output_names(n, buf))
            write_atomic(out / f"{n}.onnx", model.SerializeToString())
            print(f"[export_hand_models] wrote {out / (n + '.onnx')}", file=sys.stderr)


if __name__ == "__main__":
    main()
