#!/usr/bin/env python3
"""The decentralized ROS integration test: a private roscore on a free loopback port, mrtt_world,
mrtt_radio and one mrtt_robot per robot of a decentralized scenario, with a partition scheduled on
the radio; one robot node is killed and restarted during the run. mrtt_ros_check_decentralized
judges it. Every process started is stopped at the end, also on failure or timeout."""

import argparse
import os
import re
import subprocess
import sys
import tempfile
import time

from run_integration import Processes, ros_environment, start_master, stop


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--robot", required=True)
    parser.add_argument("--world", required=True)
    parser.add_argument("--radio", required=True)
    parser.add_argument("--check", required=True)
    parser.add_argument("--scenario", required=True)
    parser.add_argument("--robots", type=int, default=12)
    parser.add_argument("--killed-robot", type=int, default=5)
    parser.add_argument("--kill-after", type=float, default=12.0, help="s after the robots start")
    parser.add_argument("--restart-after", type=float, default=18.0)
    parser.add_argument("--partition", default="50,75", help="scenario steps from,to")
    parser.add_argument("--duration", type=float, default=50.0, help="simulated seconds")
    parser.add_argument("--round-period", type=float, help="s; default: the robot node's")
    parser.add_argument("--timeout", type=float, default=240.0)
    args = parser.parse_args()

    with tempfile.TemporaryDirectory(prefix="mrtt-ros-") as tmp:
        # The scenario with the radio split into robots 0-5 and 6-11 for a while.
        start_step, end_step = (int(s) for s in args.partition.split(","))
        half = args.robots // 2
        groups = f"[{list(range(half))}, {list(range(half, args.robots))}]"
        with open(args.scenario) as src:
            text = src.read()
        text, count = re.subn(r"^communication: \{(.*)\}$",
                              rf"communication: {{\1, partitions: [{{from_step: {start_step}, to_step: {end_step}, groups: {groups}}}]}}",
                              text, flags=re.M)
        if count != 1:
            print("ros_decentralized: the scenario has no one-line communication section", file=sys.stderr)
            return 1
        scenario = os.path.join(tmp, "scenario.yaml")
        with open(scenario, "w") as dst:
            dst.write(text)

        env = ros_environment(tmp)
        processes = Processes(tmp, env)
        start = processes.start

        def start_robot(i):
            pacing = [f"_round_period:={args.round_period}"] if args.round_period else []
            return start(f"robot{i}", [args.robot, f"__name:=mrtt_robot{i}", f"_scenario:={scenario}", f"_robot:={i}"] + pacing)

        code = 1
        try:
            if not start_master(start, env):
                print("ros_decentralized: roscore did not start", file=sys.stderr)
                return 1
            print(f"ros_decentralized: roscore on {env['ROS_MASTER_URI']}")
            began = time.monotonic()
            check = start("check", [args.check, f"_scenario:={scenario}", f"_killed_robot:=robot{args.killed_robot}",
                                    f"_duration:={args.duration}"])
            start("radio", [args.radio, f"_scenario:={scenario}"])
            robots = [start_robot(i) for i in range(args.robots)]
            start("world", [args.world, f"_scenario:={scenario}"])
            robots_started = time.monotonic()
            killed = args.killed_robot
            time.sleep(max(0.0, robots_started + args.kill_after - time.monotonic()))
            print(f"ros_decentralized: killing robot{killed}'s node")
            killed_node = robots[killed]
            stop(killed_node)
            time.sleep(max(0.0, robots_started + args.restart_after - time.monotonic()))
            print(f"ros_decentralized: restarting robot{killed}'s node")
            robots[killed] = start_robot(killed)
            try:
                code = check.wait(timeout=max(1.0, args.timeout - (time.monotonic() - began)))
            except subprocess.TimeoutExpired:
                print(f"ros_decentralized: no verdict within {args.timeout} s", file=sys.stderr)
                code = 1
            for process in processes.started:
                if process not in (check, killed_node) and process.poll() is not None:
                    print(f"ros_decentralized: {' '.join(process.args[:2])} exited early ({process.returncode})", file=sys.stderr)
                    code = 1
        finally:
            processes.stop_all()
        processes.print_logs(("check",) if code == 0 else processes.logs)
        return code


if __name__ == "__main__":
    sys.exit(main())
