#!/usr/bin/env python3
"""The ROS clutter tests: the library simulation of a detection scenario (`mrtt simulate`, its
mean GOSPA from summary.json), then a private roscore and clutter.launch (world and planner, no
RViz) on the same scenario and seed, judged by mrtt_ros_check_tracks against that mean. With
--decentralized ALGORITHM: the scenario's copy with a lossless all-to-all communication section
and that algorithm, run by clutter_decentralized.launch (world, radio, a robot node per robot),
judged on robot 0's /robot0/tracks and on every robot's teams. Every process started is stopped
at the end, also on failure or timeout."""

import argparse
import json
import os
import subprocess
import sys
import tempfile

from run_integration import Processes, ros_environment, start_master


def decentralized_copy(scenario, algorithm, directory):
    """The scenario with `algorithm` and a lossless all-to-all communication section."""
    with open(scenario) as original:
        text = original.read()
    if "\ncommunication:" in text or "\ntracker:\n" not in text:
        raise SystemExit(f"{scenario}: expected a tracker section and no communication section")
    text = text.replace("\ntracker:\n", f"\ntracker:\n  algorithm: {algorithm}\n", 1)
    text += "\ncommunication:\n  comm_range: inf\n  drop_probability: 0\n"
    copy = os.path.join(directory, "clutter-decentralized.yaml")
    with open(copy, "w") as out:
        out.write(text)
    return copy


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cli", required=True, help="the mrtt CLI")
    parser.add_argument("--package", required=True, help="the build's ROS package directory (build/ros)")
    parser.add_argument("--check", required=True)
    parser.add_argument("--scenario", required=True)
    parser.add_argument("--steps", type=int, default=30)
    parser.add_argument("--ratio", type=float, default=1.5)
    parser.add_argument("--timeout", type=float, default=300.0)
    parser.add_argument("--decentralized", metavar="ALGORITHM", help="robot nodes planning with this algorithm")
    args = parser.parse_args()

    with tempfile.TemporaryDirectory(prefix="mrtt-ros-") as tmp:
        launch_file, check_topics = "clutter.launch", []
        if args.decentralized:
            args.scenario = decentralized_copy(args.scenario, args.decentralized, tmp)
            launch_file, check_topics = "clutter_decentralized.launch", ["_tracks:=/robot0/tracks", "_teams:=true"]
        simulated = os.path.join(tmp, "simulate")
        subprocess.run([args.cli, "simulate", args.scenario, "--steps", str(args.steps), "--out", simulated],
                       check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(simulated, "summary.json")) as summary:
            reference = json.load(summary)["detections"]["mean_gospa"]
        print(f"ros_clutter: library mean GOSPA over {args.steps} steps: {reference:.4f} m")

        env = ros_environment(tmp)
        env["ROS_PACKAGE_PATH"] = f"{args.package}:/usr/share"
        processes = Processes(tmp, env)
        start = processes.start
        try:
            if not start_master(start, env):
                print("ros_clutter: roscore did not start", file=sys.stderr)
                return 1
            check = start("check", [args.check, f"_scenario:={args.scenario}", f"_steps:={args.steps}",
                                    f"_ratio:={args.ratio}", f"_reference_gospa:={reference}"] + check_topics)
            launch = start("launch", ["/usr/bin/python3", "/usr/bin/roslaunch", "mrtt_ros", launch_file,
                                      f"scenario:={args.scenario}", "rviz:=false"])
            try:
                code = check.wait(timeout=args.timeout)
            except subprocess.TimeoutExpired:
                print(f"ros_clutter: no verdict within {args.timeout} s", file=sys.stderr)
                code = 1
            if launch.poll() is not None:
                print(f"ros_clutter: roslaunch exited early ({launch.returncode})", file=sys.stderr)
                code = 1
        finally:
            processes.stop_all()
        processes.print_logs(("check",) if code == 0 else processes.logs)
        return code


if __name__ == "__main__":
    sys.exit(main())
