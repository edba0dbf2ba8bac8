#!/usr/bin/env python3
"""Runs DDS nodes and a check on a private DDS domain, then stops them (docs/ros2.md).

  run_dds.py [--timeout S] --node "CMD ..." [--node ...] --check "CMD ..."

The domain id comes from this process's id (ROS_DOMAIN_ID = 1 + pid % 200), so ctest runs side by
side (-j, or another worktree's) do not share one; each check also counts the endpoints it
matched, which a second run on the same domain would double. Every node is stopped with SIGINT,
then SIGKILL after 5 s, also when the check fails or overruns the timeout. Exit: the check's
status, or 1 when a node exited early.
"""

import argparse
import os
import shlex
import signal
import subprocess
import sys
import tempfile


def stop(process):
    if process.poll() is None:
        process.send_signal(signal.SIGINT)
        try:
            process.wait(5)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--node", action="append", default=[])
    parser.add_argument("--check", required=True)
    parser.add_argument("--timeout", type=float, default=300.0)
    args = parser.parse_args()
    env = dict(os.environ, ROS_DOMAIN_ID=str(1 + os.getpid() % 200))
    print(f"run_dds: ROS_DOMAIN_ID={env['ROS_DOMAIN_ID']}", flush=True)
    nodes = []
    with tempfile.TemporaryDirectory() as home:
        env.setdefault("HOME", home)
        try:
            for command in args.node:
                nodes.append(subprocess.Popen(shlex.split(command), env=env))
            try:
                status = subprocess.run(shlex.split(args.check), env=env, timeout=args.timeout).returncode
            except subprocess.TimeoutExpired:
                print(f"run_dds: the check overran {args.timeout} s", file=sys.stderr)
                status = 1
            for command, node in zip(args.node, nodes):
                if node.poll() is not None:
                    print(f"run_dds: node exited early ({node.returncode}): {command}", file=sys.stderr)
                    status = status or 1
        finally:
            for node in nodes:
                stop(node)
    return status


if __name__ == "__main__":
    sys.exit(main())
