"""The native part of `pip install .`: configure robodyn with CMake, build the pybind11 module
(target robodyn_python) and put it, the pure-Python files and the models into the wheel.

CMake, a C++20 compiler and the Debian -dev packages that tools/install-deps lists must be
present; pip only drives the build. Environment:
  ROBODYN_PIP_BUILD_DIR  the CMake build folder (default: build-pip next to this file, so
                         a second install and ccache reuse the objects)
  ROBODYN_PIP_JOBS       parallel compile jobs (default: the number of CPUs)
"""
import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE = pathlib.Path(__file__).resolve().parent


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(os.environ.get("ROBODYN_PIP_BUILD_DIR", SOURCE / "build-pip"))
        generator = ["-G", "Ninja"] if shutil.which("ninja") else []
        subprocess.run(["cmake", "-S", str(SOURCE), "-B", str(build), *generator,
                        "-DCMAKE_BUILD_TYPE=Release", "-DROBODYN_BUILD_TESTS=OFF",
                        "-DROBODYN_BUILD_BENCHMARKS=OFF", "-DROBODYN_BUILD_EXAMPLES=OFF",
                        f"-DPython3_EXECUTABLE={sys.executable}"], check=True)
        jobs = os.environ.get("ROBODYN_PIP_JOBS", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", str(build), "--target", "robodyn_python", "-j", jobs],
                       check=True)
        built = pathlib.Path(self.get_ext_fullpath(ext.name))
        built.parent.mkdir(parents=True, exist_ok=True)
        native = next((build / "python" / "robodyn").glob("_robodyn*.so"))
        shutil.copy2(native, built)
        models = built.parent / "models"
        shutil.rmtree(models, ignore_errors=True)
        shutil.copytree(SOURCE / "models", models)


setup(ext_modules=[Extension("robodyn._robodyn", sources=[])], cmdclass={"build_ext": CMakeBuild})
