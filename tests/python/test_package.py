"""The package itself: its public names, their stubs and docstrings, and the status codes."""

import ast
import inspect
import os
import pathlib
import subprocess
import sys

import mrtt
from mrtt import _mrtt


def stub_names(path: pathlib.Path) -> dict[str, set[str]]:
    """Top-level names of a stub file, with the members of each class."""
    names: dict[str, set[str]] = {}
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")}
        elif isinstance(node, ast.AnnAssign):
            names[node.target.id] = set()
    return names


def test_every_compiled_name_has_a_stub_and_a_docstring():
    stubs = stub_names(pathlib.Path(_mrtt.__file__).with_name("_mrtt.pyi"))
    public = {name for name in dir(_mrtt) if not name.startswith("_")} | {"__version__"}
    assert public <= set(stubs)
    for name in public - {"__version__"}:
        obj = getattr(_mrtt, name)
        assert inspect.getdoc(obj), name
        if inspect.isclass(obj):
            members = {m for m in vars(obj) if not m.startswith("_")}
            assert members == stubs[name], name


def test_the_package_exports_the_extension_and_its_own_helpers():
    compiled = {name for name in dir(_mrtt) if not name.startswith("_")}
    assert compiled | {"RobotStatus", "compare_frame", "__version__"} == set(mrtt.__all__)
    assert all(getattr(mrtt, name) is getattr(_mrtt, name) for name in compiled)
    assert mrtt.__version__.count(".") == 2
    assert (pathlib.Path(mrtt.__file__).parent / "py.typed").exists()


def test_robot_status_codes_match_the_simulation():
    run = mrtt.simulate("failures", steps=40)
    codes = set(run.status[1:].ravel().tolist())
    assert codes <= {int(status) for status in mrtt.RobotStatus}
    # Idle robots execute an action but belong to no team; assigned ones always have a target.
    assigned = run.status == mrtt.RobotStatus.ASSIGNED
    assert (run.target[assigned] >= 0).all() and (run.target[~assigned] == -1).all()


def run_python(*args: str) -> subprocess.CompletedProcess:
    """This interpreter on `args`, importing mrtt from where this test does."""
    package_dir = str(pathlib.Path(mrtt.__file__).parent.parent)
    env = dict(os.environ, PYTHONPATH=package_dir)
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, env=env, timeout=120)


def test_without_numpy_import_fails_at_once_saying_what_to_install():
    # -S: no site packages, so no numpy; PYTHONPATH still finds mrtt.
    run = run_python("-S", "-c", "import mrtt")
    assert run.returncode == 1, run.stderr  # a Python exception, not a signal
    assert "ImportError: mrtt needs numpy" in run.stderr
    assert "pip install numpy" in run.stderr


def test_an_array_that_cannot_be_made_raises_instead_of_crashing():
    # numpy imported with mrtt, then made unavailable: every array of a Simulation fails to allocate.
    code = (
        "import sys, mrtt\n"
        "sys.modules['numpy.core.multiarray'] = None\n"
        "try:\n"
        "    mrtt.simulate('paper-limited', steps=2)\n"
        "except ImportError:\n"
        "    print('raised')\n"
    )
    run = run_python("-c", code)
    assert run.returncode == 0, f"exit {run.returncode}: {run.stderr}"  # was SIGABRT: a double free
    assert run.stdout == "raised\n"
