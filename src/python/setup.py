"""Build of the parafoil_am extension: the C library's own sources, compiled in.

The extension module parafoil_am._core is CPython and numpy C API code
(ext/pfam_module.c) linked with every source of the core library and the
panel module, read from the repository this folder sits in (../core,
../panel, ../../include): no shared library, no ctypes, nothing to find at run time.
With PFAM_PY_CORE_ONLY=1 in the environment the module is built from the core
alone, without the panel module's functions.
pip builds in the source tree (its default since 21.3), so the relative paths
hold; the version is the library's, read from include/parafoil_am/version.h.
"""

import glob
import os
import re

import numpy
from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join("..", "..")  # relative to HERE, where pip runs this file


def _rel(*parts):
    return os.path.join(ROOT, *parts)


def _library_version():
    with open(os.path.join(HERE, ROOT, "include", "parafoil_am", "version.h")) as f:
        text = f.read()
    parts = [re.search(r"#define PFAM_VERSION_%s (\d+)" % k, text).group(1)
             for k in ("MAJOR", "MINOR", "PATCH")]
    return ".".join(parts)


def _sources(pattern):
    found = sorted(glob.glob(os.path.join(HERE, pattern)))
    if not found:
        raise SystemExit(f"setup.py: no {pattern} beside {HERE}: build from the parafoil_am "
                         "repository (src/python)")
    return [os.path.relpath(p, HERE) for p in found]


class BuildExt(build_ext):
    """Objects of ../../src/x.c go to build/temp.../_/_/src/x.o, inside the
    build folder (distutils would put them at ../../src relative to it)."""

    def build_extensions(self):
        names = self.compiler.object_filenames

        def object_filenames(sources, strip_dir=0, output_dir=""):
            return names([s.replace("..", "_") for s in sources], strip_dir, output_dir)

        self.compiler.object_filenames = object_filenames
        super().build_extensions()


CORE_ONLY = os.environ.get("PFAM_PY_CORE_ONLY", "") not in ("", "0")
library = _sources(_rel("src", "core", "*.c"))
if not CORE_ONLY:
    library += _sources(_rel("src", "panel", "*.c")) + _sources(_rel("src", "panel", "*", "*.c"))
headers = ([os.path.join("ext", "pfam_generated.c")] +
           glob.glob(os.path.join(_rel("include", "parafoil_am"), "*.h")) +
           glob.glob(os.path.join(_rel("src", "core"), "*.h")) +
           glob.glob(os.path.join(_rel("src", "panel"), "*.h")) +
           glob.glob(os.path.join(_rel("src", "panel", "*"), "*.h")))

ext = Extension(
    "parafoil_am._core",
    sources=[os.path.join("ext", "pfam_module.c")] + library,
    depends=headers,
    include_dirs=[_rel("include"), numpy.get_include()],
    # PFAM_BUILDING as in the library's own build; the panel module's OBJ
    # reader needs POSIX (newlocale, uselocale)
    define_macros=[("PFAM_BUILDING", None), ("_POSIX_C_SOURCE", "200809L"),
                   ("NPY_NO_DEPRECATED_API", "NPY_1_7_API_VERSION")] +
                  ([("PFAM_PY_CORE_ONLY", None)] if CORE_ONLY else []),
    # libm, and POSIX threads for the panel module's fast method
    libraries=["m", "pthread"] if os.name == "posix" else [],
)

setup(
    version=_library_version(),
    ext_modules=[ext],
    cmdclass={"build_ext": BuildExt},
    options={"build_ext": {"parallel": 2}},
)
