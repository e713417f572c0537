"""The package under test is the installed one (pip, meson-python): its own libneatm inside
it, found first; NEATM_LIB still overrides it."""
import os
import subprocess
import sys

import pytest

import neatm

INSTALLED = os.environ.get("NEATM_TEST_INSTALLED")
needs_install = pytest.mark.skipif(not INSTALLED, reason="not an installed package "
                                   "(tests/test_python.sh sets NEATM_TEST_INSTALLED)")


@needs_install
def test_the_package_is_the_installed_one_not_the_source_tree(root):
    here = os.path.realpath(os.path.dirname(neatm.__file__))
    assert here == os.path.realpath(os.path.join(INSTALLED, "neatm"))
    assert not here.startswith(os.path.realpath(root) + os.sep)


@needs_install
def test_the_bundled_library_is_found_first():
    assert "NEATM_LIB" not in os.environ
    bundled = os.path.join(os.path.dirname(neatm.__file__), "libneatm.so")
    assert os.path.realpath(neatm.LIBRARY) == os.path.realpath(bundled)


def _library_with(env):
    env = {**os.environ, **env}
    return subprocess.run([sys.executable, "-c", "import neatm; print(neatm.LIBRARY)"],
                          capture_output=True, text=True, env=env, cwd="/")


def test_neatm_lib_overrides_the_bundled_library():
    build_lib = os.environ.get("NEATM_BUILD_LIB")
    if not build_lib:
        pytest.skip("NEATM_BUILD_LIB (another libneatm) not given")
    out = _library_with({"NEATM_LIB": build_lib})
    assert out.returncode == 0, out.stderr
    assert os.path.realpath(out.stdout.strip()) == os.path.realpath(build_lib)
    out = _library_with({"NEATM_LIB": "/nonexistent/libneatm.so"})
    assert out.returncode != 0
    assert "NEATM_LIB" in out.stderr and "/nonexistent/libneatm.so (no such file)" in out.stderr
