"""The build of the Python package (pyproject.toml): scikit-build runs the project's CMake with
only what the package holds, the library linked statically into the extension and the CLI, and
installs both into the package (mrtt/_mrtt*.so, mrtt/bin/mrtt; the `mrtt` entry point runs the
latter)."""

import pathlib
import re
import sys

from skbuild import setup

# The project's one version, from the top-level CMakeLists.txt.
cmake_lists = (pathlib.Path(__file__).parent / "CMakeLists.txt").read_text()
version = re.search(r"project\(mrtt VERSION ([0-9.]+)", cmake_lists).group(1)

setup(
    version=version,
    packages=["mrtt"],
    package_dir={"": "python"},
    cmake_args=[
        f"-DPython3_EXECUTABLE={sys.executable}",
        "-DCMAKE_BUILD_TYPE=Release",
        "-DBUILD_SHARED_LIBS=OFF",
        "-DMRTT_BUILD_TESTS=OFF",
        "-DMRTT_BUILD_EXAMPLES=OFF",
        "-DMRTT_BUILD_ROS=OFF",
        "-DMRTT_BUILD_DDS=OFF",
        "-DMRTT_INSTALL_DEVELOPMENT=OFF",
        "-DMRTT_PYTHON_INSTALL_DIR=python",
        "-DMRTT_CLI_INSTALL_DIR=python/mrtt/bin",
        "-DMRTT_PYTHON_INSTALL_FOR_PATH_PYTHON=OFF",
    ],
)
