#!/usr/bin/env python3
"""artis_ros against artis_online on the same frames with the same stamps.

1. writes a bag (Python rosbag API) of the demo video run01.mp4: one
   sensor_msgs/Image (bgr8) per frame, stamped k / fps;
2. starts roscore on the loopback only (ROS_MASTER_URI=http://127.0.0.1:<free
   port>, ROS_IP=ROS_HOSTNAME=127.0.0.1, its logs in the work folder);
3. starts artis_ros (reference run00.mp4) and plays the bag from Python, one
   image after the other (each after the node's estimate of the previous
   one, so no image is dropped), collecting ~estimate and the latched
   ~actions; checks that ~overlay publishes a picture when subscribed;
4. runs artis_online on run01.mp4 and checks that every estimate equals the
   node's of the same stamp (ref_frame, action, next action, progress,
   seconds to next, confidence, per-action probabilities, the lagged step);
5. again with method track and its options as parameters (~track/fixed_lag,
   ~track/confidence, ~track/emission/impute_blocks as a list,
   ~features/stack/methods) against artis_online with the same flags; a
   bad ~track parameter makes the node exit naming it;
6. stops the node and roscore. Exit 77 (ctest: skipped) when ROS is absent.

Runs with Debian's /usr/bin/python3 (rospy, rosbag and cv2 from Debian).
"""

import argparse
import json
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time

try:
    import cv2
    import rosbag
    import rosgraph
    import rospy
    from sensor_msgs.msg import Image
except ImportError as e:  # pragma: no cover
    print(f"skipped: ROS 1 Python packages missing ({e})")
    sys.exit(77)


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def to_image(frame, stamp, seq) -> Image:
    msg = Image()
    msg.header.seq = seq
    msg.header.stamp = rospy.Time.from_sec(stamp)
    msg.header.frame_id = "camera"
    msg.height, msg.width = frame.shape[:2]
    msg.encoding = "bgr8"
    msg.is_bigendian = 0
    msg.step = frame.shape[1] * 3
    msg.data = frame.tobytes()
    return msg


def write_bag(video: str, path: str) -> list:
    cap = cv2.VideoCapture(video)
    fps = cap.get(cv2.CAP_PROP_FPS)
    stamps = []
    with rosbag.Bag(path, "w") as bag:
        k = 0
        while True:
            ok, frame = cap.read()
            if not ok:
                break
            stamp = k / fps
            msg = to_image(frame, stamp, k)
            bag.write("/camera/image_raw", msg, msg.header.stamp)
            stamps.append(stamp)
            k += 1
    return stamps


def stop(proc, name):
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            print(f"{name} did not stop on SIGINT; killing it")
            proc.kill()
            proc.wait()


def play(args, env, bag_path, params, Estimate, Actions, check_overlay):
    """Starts artis_ros with `params` (its private parameters), plays the bag
    one image after the other and returns (estimates by stamp, ~actions,
    overlay images); stops the node."""
    node_log = open(os.path.join(args.work, "artis_ros.log"), "a")
    node = subprocess.Popen([args.node, "image:=/camera/image_raw"] + params + ["__name:=artis"],
                            env=env, stdout=node_log, stderr=subprocess.STDOUT)
    got = {}
    cond = threading.Condition()
    actions = []
    overlays = []

    def on_estimate(msg):
        with cond:
            got[round(msg.header.stamp.to_sec(), 6)] = msg
            cond.notify_all()

    def on_actions(msg):
        actions[:] = list(msg.names)

    subs = [rospy.Subscriber("/artis/estimate", Estimate, on_estimate, queue_size=1000),
            rospy.Subscriber("/artis/actions", Actions, on_actions)]
    overlay_sub = None
    if check_overlay:
        overlay_sub = rospy.Subscriber("/artis/overlay", Image,
                                       lambda m: overlays.append(m), queue_size=5)
    pub = rospy.Publisher("/camera/image_raw", Image, queue_size=1000)
    try:
        # Wait for the node to subscribe (it extracts the reference first).
        deadline = time.time() + 120
        while pub.get_num_connections() == 0 or not actions:
            if node.poll() is not None:
                raise RuntimeError("artis_ros exited; see " + node_log.name)
            if time.time() > deadline:
                raise RuntimeError("artis_ros did not subscribe within 120 s")
            time.sleep(0.1)
        with rosbag.Bag(bag_path) as bag:
            for k, (_, msg, _) in enumerate(bag.read_messages(topics=["/camera/image_raw"])):
                pub.publish(msg)
                key = round(msg.header.stamp.to_sec(), 6)
                with cond:
                    if not cond.wait_for(lambda: key in got, timeout=30):
                        raise RuntimeError(f"no estimate for image {k} within 30 s")
                if k == 40 and check_overlay:
                    time.sleep(0.5)  # let the overlay subscription settle
    finally:
        for sub in subs + ([overlay_sub] if overlay_sub else []):
            sub.unregister()
        pub.unregister()
        stop(node, "artis_ros")
    return got, list(actions), overlays


def compare(got, online_cmd, stamps, failures, extra=None):
    """artis_online's estimates on the same frames equal the node's."""
    run = subprocess.run(online_cmd, capture_output=True, text=True, check=True)
    lines = [json.loads(line) for line in run.stdout.splitlines()]
    estimates = [j for j in lines if j["type"] == "estimate"]
    if len(estimates) != len(stamps) or len(got) != len(stamps):
        failures.append(f"{len(estimates)} artis_online estimates, {len(got)} node estimates, "
                        f"{len(stamps)} images")

    def same(a, b, tol=1e-6):
        if a is None:
            return b is None or math.isnan(b)
        return b is not None and abs(a - b) <= tol * max(1.0, abs(a))

    compared = 0
    for j in estimates:
        m = got.get(round(j["stamp"], 6))
        if m is None:
            failures.append(f"no node estimate for stamp {j['stamp']}")
            continue
        compared += 1
        checks = {
            "frame": j["frame"] == m.frame,
            "ref_frame": j["ref_frame"] == m.ref_frame,
            "action": j["action"] == m.action and j["action_id"] == m.action_id,
            "next_action": j["next_action"] == m.next_action,
            "progress": same(j["progress"], m.progress),
            "seconds_to_next": same(j["seconds_to_next"], m.seconds_to_next),
            "confidence": same(j["confidence"], m.confidence, 1e-5),
            # float32 in the message (the tracker's posteriors are not the
            # paper's methods' exact 0/1): equal to float32 precision.
            "action_probabilities": len(j["action_probabilities"]) ==
            len(m.action_probabilities) and all(
                same(a, float(b), 1e-5) for a, b in zip(j["action_probabilities"],
                                                        m.action_probabilities)),
            "lagged": (j["fixed_lag"], j["lagged_frame"], j["lagged_action"],
                       j["lagged_action_id"]) ==
            (m.fixed_lag, m.lagged_frame, m.lagged_action, m.lagged_action_id) and
            same(j["lagged_probability"], m.lagged_probability, 1e-5) and
            same(j["lagged_confidence"], m.lagged_confidence, 1e-5),
        }
        if extra is not None:
            checks.update(extra(j, m))
        bad = [k for k, ok in checks.items() if not ok]
        if bad:
            failures.append(f"stamp {j['stamp']}: {bad} differ: online {j} node {m}")
    return compared


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--node", required=True)
    ap.add_argument("--online", required=True)
    ap.add_argument("--msgs-python", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--work", required=True)
    args = ap.parse_args()
    if shutil.which("roscore") is None:
        print("skipped: roscore not found (Debian package python3-roslaunch)")
        return 77
    sys.path.insert(0, args.msgs_python)
    from artis_msgs.msg import Actions, Estimate  # noqa: E402

    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    ref = os.path.join(args.data, "run00.mp4")
    ref_labels = os.path.join(args.data, "run00.csv")
    actions_txt = os.path.join(args.data, "actions.txt")
    video = os.path.join(args.data, "run01.mp4")
    bag_path = os.path.join(args.work, "run01.bag")
    stamps = write_bag(video, bag_path)
    print(f"bag: {len(stamps)} images in {bag_path}")

    port = free_port()
    env = dict(os.environ)
    env.update(
        ROS_MASTER_URI=f"http://127.0.0.1:{port}",
        ROS_IP="127.0.0.1",
        ROS_HOSTNAME="127.0.0.1",
        ROS_HOME=os.path.join(args.work, "ros_home"),
        ROS_LOG_DIR=os.path.join(args.work, "ros_log"),
    )
    os.environ.update({k: env[k] for k in ("ROS_MASTER_URI", "ROS_IP", "ROS_HOSTNAME",
                                           "ROS_HOME", "ROS_LOG_DIR")})
    core_log = open(os.path.join(args.work, "roscore.log"), "w")
    core = subprocess.Popen(["roscore", "-p", str(port)], env=env, stdout=core_log,
                            stderr=subprocess.STDOUT, start_new_session=True)
    failures = []
    common = [f"_reference:={ref}", f"_ref_labels:={ref_labels}", f"_actions:={actions_txt}",
              "_fps:=30.0", "_queue_size:=100"]
    # The tracker's options as a parameter tree (artis_online's --track.*
    # names; set on the master as a launch file's YAML would: a struct, an
    # int, a string, a list) and the track method's stack by artis_match's
    # names (on the command line): every value must reach the tracker, or
    # the estimates differ from artis_online's with the same flags
    # (fixed_lag, the posterior confidence, a cheaper stack: hofmbh alone).
    track_tree = {"fixed_lag": 5, "confidence": "posterior",
                  "emission": {"impute_blocks": [100, 200]}}
    track_params = ["_method:=track", "_features/stack/methods:=hofmbh"]
    track_flags = ["--method", "track", "--track.fixed_lag", "5", "--track.confidence",
                   "posterior", "--track.emission.impute_blocks", "100,200",
                   "--features.stack.methods", "hofmbh"]
    try:
        master = rosgraph.Master("/artis_ros_test")
        for _ in range(200):
            try:
                master.getPid()
                break
            except Exception:
                time.sleep(0.1)
        else:
            raise RuntimeError("roscore did not come up; see " + core_log.name)
        rospy.init_node("artis_ros_test", anonymous=True, disable_signals=True)
        got, actions, overlays = play(args, env, bag_path, common + ["_method:=fhdof"],
                                      Estimate, Actions, check_overlay=True)
        print(f"~actions: {actions}")
        expected_actions = [a.strip() for a in open(actions_txt)
                            if a.strip() and not a.startswith("#")]
        if actions != expected_actions:
            failures.append(f"~actions {actions} != {expected_actions}")
        print(f"node: {len(got)} estimates, {len(overlays)} overlay images")
        if not overlays:
            failures.append("~overlay published nothing while subscribed")
        elif overlays[-1].encoding != "bgr8" or overlays[-1].width < 100:
            failures.append(f"~overlay image {overlays[-1].width}x{overlays[-1].height} "
                            f"{overlays[-1].encoding}")
        rospy.set_param("/artis/track", track_tree)
        got_track, _, _ = play(args, env, bag_path, common + track_params, Estimate, Actions,
                               check_overlay=False)
        print(f"node, method track: {len(got_track)} estimates")
        # A bad tracker parameter: the node exits, naming it.
        bad_log = os.path.join(args.work, "artis_ros_bad.log")
        with open(bad_log, "w") as f:
            rc = subprocess.run([args.node] + common + ["_method:=track", "_track/no_such:=1",
                                                        "__name:=artis_bad"],
                                env=env, stdout=f, stderr=subprocess.STDOUT, timeout=60).returncode
        text = open(bad_log).read()
        if rc == 0 or "no_such" not in text:
            failures.append(f"~track/no_such: exit {rc}, log {text[-300:]}")
    finally:
        stop(core, "roscore")
        try:
            os.killpg(core.pid, signal.SIGTERM)  # rosmaster / rosout children
        except ProcessLookupError:
            pass

    # artis_online on the same frames, with the same options.
    base = [args.online, ref, "--ref-labels", ref_labels, "--actions", actions_txt,
            "--source", video]
    compared = compare(got, base + ["--method", "fhdof"], stamps, failures)
    print(f"compared {compared} estimates with artis_online (fhdof)")

    def posterior_lag(j, m):
        # --track.confidence posterior: the lagged confidence is the lagged
        # step's probability (factor 1), and the lag is 5 on every line.
        return {"fixed_lag 5": m.fixed_lag == 5,
                "posterior lagged confidence": abs(m.lagged_confidence - m.lagged_probability)
                <= 1e-6}

    compared = compare(got_track, base + track_flags, stamps, failures, posterior_lag)
    print(f"compared {compared} estimates with artis_online (track)")
    for f in failures[:10]:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
