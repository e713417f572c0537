"""Every struct mirrored in neatm/_lib.py has the size, and every field the offset, that the C
compiler gives the public headers: a field added, removed or retyped in a header fails here
rather than corrupting memory."""
import ctypes
import os
import shutil
import subprocess

import pytest

from neatm import _lib


def fields(struct, prefix=""):
    """(C member designator, ctypes offset) of every field, nested structs and their
    arrays' first element included."""
    out = []
    for name, ctype, *_ in struct._fields_:
        offset = getattr(struct, name).offset
        out.append((prefix + name, offset))
        inner, dims = ctype, 0
        while issubclass(inner, ctypes.Array):
            inner, dims = inner._type_, dims + 1
        if issubclass(inner, ctypes.Structure):
            out += [(prefix + name + "[0]" * dims + "." + sub, offset + off)
                    for sub, off in fields(inner)]
    return out


def test_every_struct_and_field_matches_the_headers(root, tmp_path):
    cc = shutil.which("cc") or shutil.which("gcc")
    if not cc:
        pytest.skip("no C compiler to read the headers with")
    want = []
    lines = ['#include <neatm/neatm.h>', '#include <stddef.h>', '#include <stdio.h>',
             'int main(void) {']
    for struct, cname in _lib.C_NAMES.items():
        want.append("sizeof %s %d" % (cname, ctypes.sizeof(struct)))
        lines.append('printf("sizeof %s %%zu\\n", sizeof(%s));' % (cname, cname))
        for member, offset in fields(struct):
            want.append("%s.%s %d" % (cname, member, offset))
            lines.append('printf("%s.%s %%zu\\n", offsetof(%s, %s));'
                         % (cname, member, cname, member))
    lines.append("return 0; }")
    (tmp_path / "layout.c").write_text("\n".join(lines) + "\n")
    # The headers of the tree, and the build's generated one (neatm/version.h).
    generated = os.environ.get("NEATM_BUILD_INCLUDE", os.path.join(root, "build", "include"))
    subprocess.run([cc, "-std=c99", "-I", os.path.join(root, "include"), "-I", generated,
                    "-o", str(tmp_path / "layout"), str(tmp_path / "layout.c")], check=True)
    got = subprocess.run([str(tmp_path / "layout")], check=True, capture_output=True,
                         text=True).stdout.split("\n")[:-1]
    assert len(want) > 200  # every field of every struct, nested ones too
    assert got == want

