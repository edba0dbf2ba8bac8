#!/usr/bin/env python3
"""The ROS clutter test: the library simulation of a detection scenario (`mrtt simulate`, its
mean GOSPA from summary.json), then a private roscore and clutter.launch (world and planner, no
RViz) on the same scenario and seed, judged by mrtt_ros_check_tracks against that mean. Every
process started is stopped at the end, also on failure or timeout."""

import argparse
import json
import os
import subprocess
import sys
import tempfile

from run_integration import Processes, ros_environment, start_master


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cli", required=True, help="the mrtt CLI")
    parser.add_argument("--package", required=True, help="the build's ROS package directory (build/ros)")
    parser.add_argument("--check", required=True)
    parser.add_argument("--scenario", required=True)
    parser.add_argument("--steps", type=int, default=30)
    parser.add_argument("--ratio", type=float, default=1.5)
    parser.add_argument("--timeout", type=float, default=300.0)
    args = parser.parse_args()

    with tempfile.TemporaryDirectory(prefix="mrtt-ros-") as tmp:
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
                                    f"_ratio:={args.ratio}", f"_reference_gospa:={reference}"])
            launch = start("launch", ["/usr/bin/python3", "/usr/bin/roslaunch", "mrtt_ros", "clutter.launch",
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
