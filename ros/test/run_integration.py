#!/usr/bin/env python3
"""The ROS integration test: a private roscore on a free loopback port, mrtt_world and
mrtt_planner on a scenario, and mrtt_ros_check judging the run. Every process started is
stopped at the end, also on failure or timeout."""

import argparse
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
import xmlrpc.client


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def master_up(uri):
    try:
        code, _, _ = xmlrpc.client.ServerProxy(uri).getSystemState("/mrtt_ros_test")
        return code == 1
    except OSError:
        return False


def stop(process):
    """SIGINT the process group (ROS nodes shut down cleanly on it), then SIGKILL."""
    if process.poll() is not None:
        return
    for sig, wait in ((signal.SIGINT, 10), (signal.SIGKILL, 5)):
        try:
            os.killpg(process.pid, sig)
        except ProcessLookupError:
            return
        try:
            process.wait(timeout=wait)
            return
        except subprocess.TimeoutExpired:
            pass


class Processes:
    """The test's processes, each with its log in `tmp` (appended to, so a node started again
    keeps its first run's lines); stop_all() stops them, the last started first."""

    def __init__(self, tmp, env):
        self.tmp, self.env, self.started, self.logs = tmp, env, [], {}

    def start(self, name, command):
        log = open(os.path.join(self.tmp, name + ".log"), "a")
        self.logs[name] = log.name
        process = subprocess.Popen(command, env=self.env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        self.started.append(process)
        return process

    def stop_all(self):
        for process in reversed(self.started):
            stop(process)

    def print_logs(self, names):
        for name in names:
            with open(self.logs[name]) as log:
                print(f"----- {name} -----\n{log.read()}")


def start_master(start, env):
    """A roscore on a free loopback port, its URI set in env; False when none came up."""
    for _ in range(5):  # another test may take the port between choosing and binding it
        port = free_port()
        env["ROS_MASTER_URI"] = f"http://localhost:{port}"
        core = start("roscore", ["/usr/bin/python3", "/usr/bin/roscore", "-p", str(port)])
        deadline = time.monotonic() + 60
        while core.poll() is None and time.monotonic() < deadline and not master_up(env["ROS_MASTER_URI"]):
            time.sleep(0.2)
        if core.poll() is None and master_up(env["ROS_MASTER_URI"]):
            return True
        stop(core)
    return False


def ros_environment(tmp):
    """Loopback only, logs and ROS_HOME in tmp, no user site packages."""
    env = dict(os.environ, ROS_HOSTNAME="localhost", ROS_IP="127.0.0.1", ROS_HOME=tmp,
               ROS_LOG_DIR=os.path.join(tmp, "log"), PYTHONNOUSERSITE="1")
    env.pop("ROS_NAMESPACE", None)
    return env


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--planner", required=True)
    parser.add_argument("--world", required=True)
    parser.add_argument("--check", required=True)
    parser.add_argument("--scenario", required=True)
    parser.add_argument("--failed-robot", type=int, default=2)
    parser.add_argument("--fail-step", type=int, default=130)
    parser.add_argument("--recover-step", type=int, default=150)
    parser.add_argument("--timeout", type=float, default=400.0)
    args = parser.parse_args()

    with tempfile.TemporaryDirectory(prefix="mrtt-ros-") as tmp:
        # The scenario with one robot failing after the tracking check, and recovering.
        scenario = os.path.join(tmp, "scenario.yaml")
        with open(args.scenario) as src, open(scenario, "w") as dst:
            dst.write(src.read())
            dst.write(f"\nfailures:\n  - {{robot: {args.failed_robot}, step: {args.fail_step}, "
                      f"recover: {args.recover_step}}}\n")

        env = ros_environment(tmp)
        processes = Processes(tmp, env)
        start = processes.start

        try:
            if not start_master(start, env):
                print("ros_integration: roscore did not start", file=sys.stderr)
                return 1
            print(f"ros_integration: roscore on {env['ROS_MASTER_URI']}")

            robot = f"robot{args.failed_robot}"
            check = start("check", [args.check, f"_failed_robot:={robot}"])
            start("world", [args.world, f"_scenario:={scenario}"])
            start("planner", [args.planner, f"_scenario:={scenario}"])
            try:
                code = check.wait(timeout=args.timeout)
            except subprocess.TimeoutExpired:
                print(f"ros_integration: no verdict within {args.timeout} s", file=sys.stderr)
                code = 1
            for process in processes.started[1:]:
                if process is not check and process.poll() is not None:
                    print(f"ros_integration: {process.args[0]} exited early ({process.returncode})", file=sys.stderr)
                    code = 1
        finally:
            processes.stop_all()
        processes.print_logs(("check",) if code == 0 else processes.logs)
        return code


if __name__ == "__main__":
    sys.exit(main())
