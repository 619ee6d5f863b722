"""artis_online's streaming contract (docs/ONLINE.md, docs/online.schema.json).

Every line of a real run validates against the JSON Schema; lines reach a pipe
reader as they are made (flushed per line, never in buffered bursts);
SIGINT / SIGTERM end the run with the summary line and exit 0; an error gives
an "error" line; a closed stdout (| head -1) ends the run quietly.
"""

import json
import os
import pathlib
import signal
import subprocess
import threading
import time

import pytest

jsonschema = pytest.importorskip("jsonschema")

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("ARTIS_BUILD_DIR", ROOT / "build"))
APP = BUILD / "bin" / "artis_online"
DEMO = ROOT / "data" / "demo" / "kallax"
SCHEMA = json.loads((ROOT / "docs" / "online.schema.json").read_text())


@pytest.fixture(scope="module")
def app():
    if not APP.exists():
        pytest.skip(f"{APP} is not built (cmake --build build --target artis_online_app)")
    return str(APP)


def demo_args(app, *extra, method="seqslam"):
    return [app, str(DEMO / "run00.mp4"), "--ref-labels", str(DEMO / "run00.csv"),
            "--actions", str(DEMO / "actions.txt"), "--source", str(DEMO / "run01.mp4"),
            "--method", method, *extra]


def validate(lines):
    validator = jsonschema.Draft202012Validator(SCHEMA)
    objects = []
    for i, line in enumerate(lines):
        obj = json.loads(line)
        errors = sorted(validator.iter_errors(obj), key=lambda e: e.path)
        assert not errors, f"line {i + 1} {line!r}: {errors[0].message}"
        objects.append(obj)
    return objects


def test_every_line_of_a_run_validates(app):
    run = subprocess.run(demo_args(app, "--obs-labels", str(DEMO / "run01.csv"), method="fhdof"),
                         capture_output=True, text=True, check=True)
    objects = validate(run.stdout.splitlines())
    assert [o["type"] for o in objects] == ["estimate"] * 334 + ["summary"]
    summary = objects[-1]
    assert summary["frames"] == summary["processed"] == 334
    assert summary["interrupted"] is None
    assert summary["actions"][0] == "attach side panels"
    # Stamps are the video position k / fps; the per-action probabilities are
    # one-hot at the current action.
    for o in objects[:-1]:
        assert abs(o["stamp"] - o["frame"] / 30.0) < 1e-9
        p = o["action_probabilities"]
        assert len(p) == len(summary["actions"])
        assert sum(p) == (1.0 if o["action_id"] >= 0 else 0.0)
        if o["action_id"] >= 0:
            assert p[o["action_id"]] == 1.0
    assert any(o["action"] == "use screwdriver" for o in objects[:-1])


def test_track_fixed_lag_lines_validate_and_equal_the_library(app):
    # --track.fixed_lag L: every estimate line carries the step of frame - L
    # (-1 / "" before); the lines validate and equal, frame by frame, the
    # Python recogniser's on the same frames and stamps (model-free seqslam
    # features, so no CNN model is needed).
    import numpy as np

    import artis

    lag = 5
    run = subprocess.run(demo_args(app, "--track.fixed_lag", str(lag),
                                   "--online.track_features.method", "seqslam",
                                   method="track"),
                         capture_output=True, text=True, check=True)
    objects = validate(run.stdout.splitlines())
    summary, lines = objects[-1], objects[:-1]
    assert summary["method"] == "track" and len(lines) == 334
    options = artis.OnlineRecognizerOptions.from_dict(
        {"method": "track", "tracker": {"fixed_lag": lag}, "track_features": {"method": "seqslam"}})
    rec = artis.OnlineRecognizer(str(DEMO / "run00.mp4"), str(DEMO / "run00.csv"),
                                 summary["actions"], "track", options=options, fps=30.0)
    for k, (frame, line) in enumerate(zip(artis.VideoSource(str(DEMO / "run01.mp4")), lines)):
        e = rec.push(np.asarray(frame), k / 30.0)
        assert line["fixed_lag"] == lag
        assert line["lagged_frame"] == (k - lag if k >= lag else -1)
        for key in ("lagged_frame", "lagged_action", "lagged_action_id", "action", "ref_frame"):
            assert line[key] == e[key], (k, key)
        assert line["lagged_probability"] == pytest.approx(e["lagged_probability"], abs=1e-12)
        assert line["lagged_confidence"] == pytest.approx(e["lagged_confidence"], abs=1e-12)
        assert 0.0 <= line["lagged_confidence"] <= line["lagged_probability"]
    assert sum(line["lagged_action"] != "" for line in lines) >= 334 - lag


def test_error_line(app, tmp_path):
    run = subprocess.run([app, str(DEMO / "run00.mp4"), "--ref-labels", str(DEMO / "run00.csv"),
                          "--source", str(tmp_path / "missing.mp4")],
                         capture_output=True, text=True)
    assert run.returncode != 0
    (error,) = validate(run.stdout.splitlines())
    assert error["type"] == "error" and "missing.mp4" in error["message"]


def read_lines(proc, sink):
    for line in proc.stdout:
        sink.append((time.monotonic(), line))


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_realtime_pipe_gets_lines_as_made_and_a_signal_ends_cleanly(app, sig):
    proc = subprocess.Popen(demo_args(app, "--realtime"), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, bufsize=1)
    got = []
    reader = threading.Thread(target=read_lines, args=(proc, got))
    reader.start()
    deadline = time.monotonic() + 60
    while not got and time.monotonic() < deadline:
        time.sleep(0.01)
    assert got, "no line within 60 s"
    time.sleep(3.0)  # ~90 frames at 30 fps
    seen_before_signal = len(got)
    proc.send_signal(sig)
    reader.join(timeout=30)
    proc.wait(timeout=30)
    stderr = proc.stderr.read()
    assert proc.returncode == 0, stderr
    objects = validate([line for _, line in got])
    assert objects[-1]["type"] == "summary"
    assert objects[-1]["interrupted"] == ("SIGINT" if sig == signal.SIGINT else "SIGTERM")
    assert objects[-1]["frames"] < 334, "the run was not stopped early"
    estimates = [(t, o) for (t, _), o in zip(got, objects) if o["type"] == "estimate"]
    assert objects[-1]["processed"] == len(estimates)
    # The first estimate with a full window (ref_frame >= 0) arrives within
    # 1 s of its frame's time (ds + 1 frames into the replay).
    t0, first = estimates[0]
    full = next((t, o) for t, o in estimates if o["ref_frame"] >= 0)
    assert full[0] - t0 <= (full[1]["stamp"] - first["stamp"]) + 1.0
    # Lines arrive as they are made: each within 0.25 s of its frame's
    # time on the replay clock, for nearly every line (a block-buffered
    # stdout delivers ~15 lines at once, 0.5 s late).
    lines = [(t, o) for t, o in estimates[: seen_before_signal - 1]]
    lags = [(t - t0) - (o["stamp"] - first["stamp"]) for t, o in lines]
    base = min(lags)
    late = sum(lag - base > 0.25 for lag in lags)
    assert len(lines) > 60
    assert late <= 0.1 * len(lines), f"{late} of {len(lines)} lines late"
    bursts = sum(1 for (a, _), (b, _) in zip(lines, lines[1:]) if b - a < 0.002)
    assert bursts <= 0.2 * len(lines), f"{bursts} of {len(lines)} lines came in bursts"


def test_closed_stdout_ends_quietly(app):
    run = subprocess.run(["bash", "-c", 'set -o pipefail; "$@" | head -1', "bash",
                          *demo_args(app)], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert run.stderr == ""
    (first,) = validate(run.stdout.splitlines())
    assert first["type"] == "estimate" and first["frame"] == 0


def test_overlay_video_plays(app, tmp_path):
    import shutil

    if shutil.which("ffprobe") is None:
        pytest.skip("ffprobe (Debian package ffmpeg) is absent")
    out = tmp_path / "overlay.mp4"
    run = subprocess.run(demo_args(app, "--overlay", str(out), "--quiet"), capture_output=True,
                         text=True, check=True)
    assert json.loads(run.stdout.splitlines()[-1])["processed"] == 334
    probe = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames",
                            "-show_entries", "stream=codec_name,width,height,nb_read_frames",
                            "-of", "json", str(out)], capture_output=True, text=True, check=True)
    (stream,) = json.loads(probe.stdout)["streams"]
    assert stream["codec_name"] in ("h264", "mpeg4")
    assert int(stream["nb_read_frames"]) == 334
    # Camera and reference panels of the 16:9 frames side by side, 240 high.
    assert stream["width"] == 2 * 427 and stream["height"] > 240
    assert not list(tmp_path.glob(".*tmp*")), "temporary file left"


def test_show_without_display_is_an_error_line(app):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    run = subprocess.run(demo_args(app, "--show"), capture_output=True, text=True, env=env)
    assert run.returncode != 0
    (error,) = validate(run.stdout.splitlines())
    assert "--show" in error["message"]
