#!/usr/bin/env python3
"""The Python package installs as pip users expect (docs/python.md), offline, in a scratch folder:

1. `pip install --no-build-isolation .` into a venv with the system's site packages: `import mrtt`
   works from any folder, the example runs, `env/bin/mrtt --version` answers, every installed
   file lies in the venv, `pip uninstall mrtt` removes them all, and no ROS or DDS node was built;
2. `python3 -m build --wheel --no-isolation` makes a wheel whose binaries need no libmrtt and
   carry no run path; installed into a fresh venv in another folder, the example runs;
3. a venv without the system's site packages (so without numpy) gets pip's message about numpy,
   and with `--no-deps`, mrtt's ImportError naming numpy; never a crash.

The source is copied first (the build writes _skbuild/ beside setup.py).
Usage: check_packaging.py SOURCE_DIR PYTHON
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time
import zipfile

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print(f"FAILED: {what}", file=sys.stderr)
    return condition


def run(command, cwd, expect_ok=True):
    environment = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    environment.update(PIP_DISABLE_PIP_VERSION_CHECK="1", PIP_NO_INPUT="1")  # offline: pip asks nobody
    # What this test checks is the packaging, not the code generation (the rest of the suite tests
    # the optimised library): scikit-build passes CMAKE_ARGS on to CMake (split at spaces), and the
    # package built without -O3 (the compiler's default -O0) takes about a third less time, on the
    # suite's critical path in CI.
    environment["CMAKE_ARGS"] = "-DCMAKE_CXX_FLAGS_RELEASE=-DNDEBUG"
    done = subprocess.run([str(c) for c in command], cwd=cwd, env=environment, capture_output=True, text=True)
    if expect_ok and done.returncode != 0:
        print(f"$ {' '.join(map(str, command))}\n{done.stdout[-4000:]}{done.stderr[-4000:]}", file=sys.stderr)
        raise SystemExit(f"check_packaging: {command[0]} ... failed with exit {done.returncode}")
    return done


def copy_source(source, copy):
    listed = subprocess.run(["git", "-C", source, "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                            capture_output=True)
    if listed.returncode == 0:
        for name in filter(None, listed.stdout.decode().split("\0")):
            if (source / name).is_file():
                (copy / name).parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(source / name, copy / name)
    else:
        shutil.copytree(source, copy, ignore=shutil.ignore_patterns("build*", "out", "_skbuild", ".git", "*.egg-info"))


def dynamic_section(path):
    return run(["readelf", "-d", path], cwd=path.parent).stdout


def smoke(env, example, elsewhere, name):
    """The example runs with the venv's interpreter from a folder of its own; the CLI answers."""
    python = env / "bin" / "python"
    found = run([python, "-c", "import mrtt; print(mrtt.__file__, mrtt.__version__)"], cwd=elsewhere).stdout.split()
    check(pathlib.Path(found[0]).resolve().is_relative_to(env.resolve()), f"{name}: mrtt is imported from the venv, not {found[0]}")
    ran = run([python, example], cwd=elsewhere)
    check("greedy" in ran.stdout and "optimal" in ran.stdout, f"{name}: solve_instance.py prints greedy and optimal values")
    cli = run([env / "bin" / "mrtt", "--version"], cwd=elsewhere).stdout
    check(found[1] in cli, f"{name}: env/bin/mrtt --version says {found[1]}, got {cli.strip()!r}")
    return found[1]


def main():
    source, python = pathlib.Path(sys.argv[1]).resolve(), sys.argv[2]
    with tempfile.TemporaryDirectory(prefix="mrtt-packaging-") as scratch:
        scratch = pathlib.Path(scratch)
        src, elsewhere = scratch / "src", scratch / "elsewhere"
        src.mkdir()
        elsewhere.mkdir()
        copy_source(source, src)
        example = src / "examples" / "python" / "solve_instance.py"

        # 1. pip install . into a venv, then pip uninstall.
        env = scratch / "venv-install" / "env"
        run([python, "-m", "venv", "--system-site-packages", env], cwd=scratch)
        began = time.monotonic()
        run([env / "bin" / "pip", "install", "--no-build-isolation", "--no-index", src], cwd=scratch)
        print(f"pip install --no-build-isolation . into a venv: {time.monotonic() - began:.0f} s")
        built = [d.name for d in (src / "_skbuild").glob("*/cmake-build/*") if d.is_dir()]
        check("src" in built and "python" in built, f"pip install . built in {src / '_skbuild'}, found {built}")
        check("ros" not in built and "dds" not in built, f"pip install . builds no ROS or DDS node, built: {built}")
        version = smoke(env, example, elsewhere, "pip install .")
        shown = run([env / "bin" / "pip", "show", "-f", "mrtt"], cwd=scratch).stdout
        location = pathlib.Path(re.search(r"^Location: (.+)$", shown, re.M).group(1))
        files = [(location / f.strip()).resolve() for f in shown.split("Files:", 1)[1].splitlines() if f.strip()]
        outside = [str(f) for f in files if not f.is_relative_to(env.resolve())]
        check(files and not outside, f"pip install .: every installed file in the venv, outside: {outside[:5]}")
        run([env / "bin" / "pip", "uninstall", "-y", "mrtt"], cwd=scratch)
        left = [str(f) for f in files if f.exists()]
        check(not left, f"pip uninstall mrtt removes every file it installed, left: {left[:5]}")
        check(run([env / "bin" / "python", "-c", "import mrtt"], cwd=elsewhere, expect_ok=False).returncode != 0,
              "after pip uninstall, import mrtt fails")

        # 2. A wheel, installed into a fresh venv in another folder.
        dist = scratch / "dist"
        run([python, "-m", "build", "--wheel", "--no-isolation", "--outdir", dist, src], cwd=scratch)
        wheels = list(dist.glob("mrtt-*.whl"))
        if not check(len(wheels) == 1, f"one wheel in {dist}, got {wheels}"):
            return 1
        wheel = wheels[0]
        print(f"wheel {wheel.name}: {wheel.stat().st_size / 2**20:.1f} MiB")
        unpacked = scratch / "unpacked"
        with zipfile.ZipFile(wheel) as archive:
            archive.extractall(unpacked)
            names = archive.namelist()
        binaries = [unpacked / n for n in names if n.endswith(".so") or n == "mrtt/bin/mrtt"]
        check("mrtt/bin/mrtt" in names, "the wheel carries the mrtt CLI, mrtt/bin/mrtt")
        check(any(re.search(r"mrtt/_mrtt\..*\.so$", n) for n in names), "the wheel carries the extension mrtt/_mrtt*.so")
        for binary in binaries:
            section = dynamic_section(binary)
            needed = re.findall(r"\(NEEDED\)\s+Shared library: \[(.+?)\]", section)
            paths = "; ".join(re.findall(r"\((?:RPATH|RUNPATH)\).*", section)) or "no RPATH/RUNPATH"
            print(f"{binary.name}: NEEDED {', '.join(needed)}; {paths}")
            check(not any(n.startswith("libmrtt") for n in needed), f"{binary.name} needs no libmrtt: {needed}")
            check(not re.search(r"\((RPATH|RUNPATH)\)", section), f"{binary.name} carries no run path")
        wheel_env = scratch / "another-folder" / "env"
        run([python, "-m", "venv", "--system-site-packages", wheel_env], cwd=scratch)
        run([wheel_env / "bin" / "pip", "install", "--no-index", wheel], cwd=scratch)
        check(smoke(wheel_env, example, elsewhere, "wheel") == version, "the wheel and pip install . have one version")

        # 3. No numpy: pip's message, or mrtt's ImportError.
        bare = scratch / "bare" / "env"
        run([python, "-m", "venv", bare], cwd=scratch)
        refused = run([bare / "bin" / "pip", "install", "--no-index", wheel], cwd=scratch, expect_ok=False)
        check(refused.returncode != 0 and "numpy" in refused.stdout + refused.stderr,
              f"without numpy, pip refuses naming numpy: exit {refused.returncode}")
        run([bare / "bin" / "pip", "install", "--no-index", "--no-deps", wheel], cwd=scratch)
        imported = run([bare / "bin" / "python", "-c", "import mrtt"], cwd=elsewhere, expect_ok=False)
        check(imported.returncode == 1 and "ImportError: mrtt needs numpy" in imported.stderr,
              f"without numpy, import mrtt raises mrtt's ImportError: exit {imported.returncode}, {imported.stderr[-300:]!r}")
    print("python packaging: " + ("FAILED" if failures else "pip install ., the wheel and its refusals work"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
