#!/usr/bin/python3
"""The viewer configurations (ros2/viewplan.rviz, ros2/foxglove/viewplan_layout.json) look
at what a run publishes: the topics of docs/ros2.md's table, with the types their displays
need, subscribed with QoS that matches the run's writers (reliable, volatile), in frames the
run publishes; and every marker topic of the table is shown by both. RViz and Foxglove
themselves cannot run here (no ROS 2 on Debian 12): this checks the files, not the viewers.

    viewer_config_test.py TOP
"""
import json
import re
import sys

import yaml

# What each RViz display class reads.
RVIZ_DISPLAY_TYPES = {
    "rviz_default_plugins/PoseWithCovariance": "geometry_msgs/msg/PoseWithCovarianceStamped",
    "rviz_default_plugins/Pose": "geometry_msgs/msg/PoseStamped",
    "rviz_default_plugins/MarkerArray": "visualization_msgs/msg/MarkerArray",
}
RVIZ_TOPICLESS = {"rviz_default_plugins/Grid", "rviz_default_plugins/TF"}
# Frames the run publishes on /tf (docs/ros2.md "Frames").
FRAMES = {"world", "base_footprint", "head"} | {
    f"{cam}_{suffix}" for cam in ("wide", "tele")
    for suffix in ("camera_link", "camera_optical", "left_optical", "right_optical")}


def published_topics(top):
    """{topic: type} from docs/ros2.md's topic table, <cam> and {left,right} expanded."""
    topics = {}
    with open(f"{top}/docs/ros2.md", encoding="utf-8") as handle:
        for line in handle:
            match = re.match(r"\| `(/[^`]+)` \| `([^`]+)` \|", line)
            if not match:
                continue
            names = [match.group(1)]
            for pattern, values in (("<cam>", ("wide", "tele")), ("{left,right}", ("left", "right"))):
                names = [n.replace(pattern, v) for n in names for v in values] if any(
                    pattern in n for n in names) else names
            for name in names:
                topics[name] = match.group(2)
    return topics


def check_rviz(config, topics, problems):
    manager = config["Visualization Manager"]
    if manager["Global Options"]["Fixed Frame"] not in FRAMES:
        problems.append(f"rviz: fixed frame {manager['Global Options']['Fixed Frame']} is not published")
    target = manager["Views"]["Current"].get("Target Frame", "<Fixed Frame>")
    if target != "<Fixed Frame>" and target not in FRAMES:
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


def check_foxglove(layout, topics, problems):
    shown = set()
    for panel, config in layout["configById"].items():
        if panel.startswith("3D!"):
            if config.get("followTf") not in FRAMES:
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


def main(top):
    topics = published_topics(top)
    problems = [] if len(topics) >= 10 else [f"docs/ros2.md's topic table has only {len(topics)} topics"]
    with open(f"{top}/ros2/viewplan.rviz", encoding="utf-8") as handle:
        rviz_shown = check_rviz(yaml.safe_load(handle), topics, problems)
    with open(f"{top}/ros2/foxglove/viewplan_layout.json", encoding="utf-8") as handle:
        foxglove_shown = check_foxglove(json.load(handle), topics, problems)
    markers = {name for name, kind in topics.items() if kind == "visualization_msgs/msg/MarkerArray"}
    for viewer, shown in (("rviz", rviz_shown), ("foxglove", foxglove_shown)):
        for name in sorted(markers - shown):
            problems.append(f"{viewer}: marker topic {name} is not shown")
    for problem in problems:
        print("FAIL", problem)
    print(f"{len(topics)} published topics; rviz shows {len(rviz_shown)}, foxglove {len(foxglove_shown)}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
