#!/usr/bin/env python3
"""Writes the viewer configurations of a scenario's run: RViz 2's and Foxglove's, showing
every camera of the scenario (its frustum, coloured and labelled by its duty: the task its
command serves) with the robot, the truth and the estimate (docs/ros2.md "RViz 2 and
Foxglove"; issue 40).

    viewer_configs.py [--scenario FILE] [--out DIR] [--check]

Without --scenario, the paper's two cameras (wide, tele): ros2/viewplan.rviz and
ros2/foxglove/viewplan_layout.json are that output. --out DIR writes DIR/viewplan.rviz and
DIR/foxglove/viewplan_layout.json (default: the repository's ros2/); --check writes nothing
and exits 1 if either file would change. A scenario's cameras are the paper's wide and tele,
then the others under `cameras:` in the file's order (scenarios/README.md).
"""
import argparse
import json
import os
import sys

import yaml

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
NS = "/viewplan"


def cameras_of(scenario):
    if scenario is None:
        return ["wide", "tele"]
    with open(scenario, encoding="utf-8") as handle:
        document = yaml.safe_load(handle) or {}
    others = [name for name in (document.get("cameras") or {}) if name not in ("wide", "tele")]
    return ["wide", "tele", *others]


def topic_block(topic, indent):
    pad = " " * indent
    return (f"{pad}Topic:\n{pad}  Value: {topic}\n{pad}  Depth: 5\n{pad}  History Policy: Keep Last\n"
            f"{pad}  Reliability Policy: Reliable\n{pad}  Durability Policy: Volatile\n")


def marker_display(name, topic):
    return ("    - Class: rviz_default_plugins/MarkerArray\n"
            f"      Name: {name}\n      Enabled: true\n" + topic_block(topic, 6))


def rviz(cameras):
    text = ("# RViz 2 configuration for a viewplan run (docs/ros2.md \"RViz 2 and Foxglove\"), its\n"
            f"# cameras {', '.join(cameras)}. Written by tools/ros2/viewer_configs.py: edit that.\n"
            "#   rviz2 -d THIS_FILE\n"
            "# Topics in the default namespace /viewplan; QoS reliable and volatile, as the run's\n"
            "# writers offer them (a transient-local subscription would not match them).\n")
    text += """Panels:
  - Class: rviz_common/Displays
    Name: Displays
  - Class: rviz_common/Views
    Name: Views
Visualization Manager:
  Class: ""
  Displays:
    - Class: rviz_default_plugins/Grid
      Name: Grid
      Enabled: true
      Cell Size: 1
      Plane Cell Count: 20
      Reference Frame: <Fixed Frame>
    - Class: rviz_default_plugins/TF
      Name: TF (robot, head, cameras)
      Enabled: true
      Marker Scale: 0.5
      Show Arrows: false
      Show Axes: true
      Show Names: true
    - Class: rviz_default_plugins/PoseWithCovariance
      Name: Estimated head pose
      Enabled: true
"""
    text += topic_block(f"{NS}/robot/pose", 6)
    text += """      Covariance:
        Value: true
        Position:
          Value: true
          Scale: 2
        Orientation:
          Value: true
      Shape: Axes
    - Class: rviz_default_plugins/Pose
      Name: True head pose
      Enabled: true
"""
    text += topic_block(f"{NS}/robot/true_pose", 6) + "      Shape: Axes\n"
    text += marker_display("True landmarks and objects", f"{NS}/markers/truth")
    text += marker_display("Estimated landmarks and objects (2 sigma)", f"{NS}/markers/estimate")
    for camera in cameras:
        text += marker_display(f"Camera {camera} (frustum and duty)", f"{NS}/markers/camera/{camera}")
    text += """  Enabled: true
  Global Options:
    Background Color: 48; 48; 48
    Fixed Frame: world
    Frame Rate: 30
  Name: root
  Tools:
    - Class: rviz_default_plugins/MoveCamera
    - Class: rviz_default_plugins/Select
    - Class: rviz_default_plugins/FocusCamera
    - Class: rviz_default_plugins/Measure
  Value: true
  Views:
    Current:
      Class: rviz_default_plugins/Orbit
      Name: Current View
      Target Frame: head
      Distance: 12
      Pitch: 0.6
      Yaw: 3.5
      Focal Point:
        X: 2
        Y: 0
        Z: 0
    Saved: ~
"""
    return text


def foxglove(cameras):
    topics = [f"{NS}/robot/pose", f"{NS}/robot/true_pose", f"{NS}/markers/truth",
              f"{NS}/markers/estimate", *[f"{NS}/markers/camera/{camera}" for camera in cameras]]
    layout = {
        "configById": {
            "3D!viewplan": {
                "followMode": "follow-position",
                "followTf": "head",
                "cameraState": {"distance": 12, "perspective": True, "phi": 55, "thetaOffset": 200,
                                "targetOffset": [2, 0, 0], "target": [0, 0, 0],
                                "targetOrientation": [0, 0, 0, 1], "fovy": 45, "near": 0.5,
                                "far": 5000},
                "scene": {"enableStats": False},
                "transforms": {"showLabel": True, "axisScale": 0.5},
                "topics": {topic: {"visible": True} for topic in topics},
                "layers": {"grid": {"visible": True, "layerId": "foxglove.Grid", "frameId": "world",
                                    "size": 20, "divisions": 20}},
            },
            "RawMessages!pose": {"topicPath": f"{NS}/robot/pose", "diffEnabled": False,
                                 "expansion": "auto"},
            "RawMessages!joints": {"topicPath": f"{NS}/joint_states", "diffEnabled": False,
                                   "expansion": "auto"},
        },
        "globalVariables": {},
        "userNodes": {},
        "playbackConfig": {"speed": 1},
        "layout": {"direction": "row", "first": "3D!viewplan",
                   "second": {"direction": "column", "first": "RawMessages!pose",
                              "second": "RawMessages!joints"},
                   "splitPercentage": 70},
    }
    return json.dumps(layout, indent=2) + "\n"


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", help="scenario YAML file (default: the paper's two cameras)")
    parser.add_argument("--out", default=os.path.join(TOP, "ros2"), help="folder to write to")
    parser.add_argument("--check", action="store_true", help="write nothing; exit 1 if a file would change")
    args = parser.parse_args(argv)
    try:
        cameras = cameras_of(args.scenario)
    except (OSError, yaml.YAMLError) as error:
        print(f"viewer_configs.py: {error}", file=sys.stderr)
        return 2
    files = {os.path.join(args.out, "viewplan.rviz"): rviz(cameras),
             os.path.join(args.out, "foxglove", "viewplan_layout.json"): foxglove(cameras)}
    stale = []
    for path, text in files.items():
        old = open(path, encoding="utf-8").read() if os.path.exists(path) else None
        if old == text:
            continue
        if args.check:
            stale.append(path)
            continue
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8") as handle:
            handle.write(text)
    for path in stale:
        print(f"viewer_configs.py: {path} is not this script's output (run it without --check)")
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
