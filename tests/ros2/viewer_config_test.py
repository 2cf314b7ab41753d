#!/usr/bin/python3
"""The viewer configurations look at what a run publishes: the topics of docs/ros2.md's
table, with the types their displays need, subscribed with QoS that matches the run's
writers (reliable, volatile), in frames the run publishes; and every marker topic of the
table, for every camera of the scenario, is shown by both. Checked: the repository's
ros2/viewplan.rviz and ros2/foxglove/viewplan_layout.json (the paper's two cameras), which
must be tools/ros2/viewer_configs.py's output, and the configurations that script writes for
scenarios/plaza_3_cameras.yaml (a third camera, "shoulder"). RViz and Foxglove themselves
cannot run here (no ROS 2 on Debian 12): this checks the files, not the viewers.

    viewer_config_test.py TOP
"""
import json
import re
import subprocess
import sys
import tempfile

import yaml

# What each RViz display class reads.
RVIZ_DISPLAY_TYPES = {
    "rviz_default_plugins/PoseWithCovariance": "geometry_msgs/msg/PoseWithCovarianceStamped",
    "rviz_default_plugins/Pose": "geometry_msgs/msg/PoseStamped",
    "rviz_default_plugins/MarkerArray": "visualization_msgs/msg/MarkerArray",
}
RVIZ_TOPICLESS = {"rviz_default_plugins/Grid", "rviz_default_plugins/TF"}


def frames_of(cameras):
    """The frames the run publishes on /tf (docs/ros2.md "Frames")."""
    return {"world", "base_footprint", "head"} | {
        f"{cam}_{suffix}" for cam in cameras
        for suffix in ("camera_link", "camera_optical", "left_optical", "right_optical")}


def published_topics(top, cameras):
    """{topic: type} from docs/ros2.md's topic table, <cam> and {left,right} expanded."""
    topics = {}
    with open(f"{top}/docs/ros2.md", encoding="utf-8") as handle:
        for line in handle:
            match = re.match(r"\| `(/[^`]+)` \| `([^`]+)` \|", line)
            if not match:
                continue
            names = [match.group(1)]
            for pattern, values in (("<cam>", cameras), ("{left,right}", ("left", "right"))):
                names = [n.replace(pattern, v) for n in names for v in values] if any(
                    pattern in n for n in names) else names
            for name in names:
                topics[name] = match.group(2)
    return topics


def check_rviz(config, topics, frames, problems):
    manager = config["Visualization Manager"]
    if manager["Global Options"]["Fixed Frame"] not in frames:
        problems.append(f"rviz: fixed frame {manager['Global Options']['Fixed Frame']} is not published")
    target = manager["Views"]["Current"].get("Target Frame", "<Fixed Frame>")
    if target != "<Fixed Frame>" and target not in frames:
        problems.append(f"rviz: view target frame {target} is not published")
    shown = set()
    for display in manager["Displays"]:
        kind = display["Class"]
        if kind in RVIZ_TOPICLESS:
            continue
        if kind not in RVIZ_DISPLAY_TYPES:
            problems.append(f"rviz: display class {kind} is not one this test knows")
            continue
        topic = display["Topic"]
        name = topic["Value"]
        shown.add(name)
        if topics.get(name) != RVIZ_DISPLAY_TYPES[kind]:
            problems.append(f"rviz: {display['Name']} reads {name} as {RVIZ_DISPLAY_TYPES[kind]}; "
                            f"the run publishes {topics.get(name, 'no such topic')}")
        if topic.get("Reliability Policy") != "Reliable" or topic.get("Durability Policy") != "Volatile":
            problems.append(f"rviz: {name} is not subscribed reliable and volatile")
    return shown


def check_foxglove(layout, topics, frames, problems):
    shown = set()
    for panel, config in layout["configById"].items():
        if panel.startswith("3D!"):
            if config.get("followTf") not in frames:
                problems.append(f"foxglove: {panel} follows frame {config.get('followTf')}, not published")
            for name in config.get("topics", {}):
                shown.add(name)
                if name not in topics:
                    problems.append(f"foxglove: {panel} shows {name}, which the run does not publish")
        elif "topicPath" in config:
            if config["topicPath"] not in topics:
                problems.append(f"foxglove: {panel} reads {config['topicPath']}, which is not published")
    panels = json.dumps(layout["layout"])
    for panel in layout["configById"]:
        if panel not in panels:
            problems.append(f"foxglove: panel {panel} is configured but not in the layout")
    return shown


def check(top, folder, cameras, label):
    """The problems of the two configurations in `folder` for a run with `cameras`."""
    topics = published_topics(top, cameras)
    frames = frames_of(cameras)
    problems = [] if len(topics) >= 10 else [f"docs/ros2.md's topic table has only {len(topics)} topics"]
    with open(f"{folder}/viewplan.rviz", encoding="utf-8") as handle:
        rviz_shown = check_rviz(yaml.safe_load(handle), topics, frames, problems)
    with open(f"{folder}/foxglove/viewplan_layout.json", encoding="utf-8") as handle:
        foxglove_shown = check_foxglove(json.load(handle), topics, frames, problems)
    markers = {name for name, kind in topics.items() if kind == "visualization_msgs/msg/MarkerArray"}
    for viewer, shown in (("rviz", rviz_shown), ("foxglove", foxglove_shown)):
        for name in sorted(markers - shown):
            problems.append(f"{viewer}: marker topic {name} is not shown")
    print(f"{label}: {len(topics)} published topics; rviz shows {len(rviz_shown)}, "
          f"foxglove {len(foxglove_shown)}")
    return [f"{label}: {problem}" for problem in problems]


def main(top):
    generator = [sys.executable, f"{top}/tools/ros2/viewer_configs.py"]
    problems = check(top, f"{top}/ros2", ("wide", "tele"), "ros2/ (the paper's cameras)")
    if subprocess.run([*generator, "--check"]).returncode != 0:
        problems.append("ros2/'s configurations are not tools/ros2/viewer_configs.py's output")
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([*generator, "--scenario", f"{top}/scenarios/plaza_3_cameras.yaml",
                        "--out", out], check=True)
        problems += check(top, out, ("wide", "tele", "shoulder"), "plaza_3_cameras")
    for problem in problems:
        print("FAIL", problem)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
