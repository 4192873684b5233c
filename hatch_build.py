"""Build hook: compiles the harness's C extensions (the per-tick steps) beside their sources.

Each extension is one C file inside the package, built with the interpreter's own compiler
settings (setuptools' ``build_ext``): an editable install puts it beside its source (by a
rename, so a running process keeps the file it loaded), a wheel carries it. The SHA-256 of the
shared header (``harness/_compiled.h``) and the file is compiled in (``HARNESS_SOURCE_SHA256``):
at import the harness compares it with the sources beside it and flies the Python reference
when they differ (a source edited since the build) or when no extension was built (no C
compiler on the machine) — ``harness.compiled`` says which. A source that does not compile
fails the install.

Floating point is compiled as Python computes it: IEEE double, no fused multiply-add, no
fast-math, the same libm calls, so a compiled step gives the reference's bits.
"""

import hashlib
import os
import shutil
import sys
import tempfile
from pathlib import Path
from typing import Any

from hatchling.builders.hooks.plugin.interface import BuildHookInterface

COMPILE_ARGS = ["-O2", "-std=c11", "-ffp-contract=off", "-fno-fast-math"]
HEADER = "harness/_compiled.h"  # what every extension includes


def source_sha256(header: Path, source: Path) -> str:
    """The SHA-256 compiled into an extension: of the shared header and its C source (the
    same as ``harness.compiled`` computes at import)."""
    return hashlib.sha256(header.read_bytes() + source.read_bytes()).hexdigest()


def extensions(root: Path) -> dict[str, str]:
    """Every extension of the package: module name → its C source relative to ``root`` (each
    ``harness/**/_*.c``; ``harness.compiled.EXTENSIONS`` lists the same, a test holds it)."""
    return {
        ".".join(p.relative_to(root).with_suffix("").parts): p.relative_to(root).as_posix()
        for p in sorted((root / "harness").rglob("_*.c"))
    }


def build_extensions(root: Path, out: Path) -> dict[str, Path]:
    """Compile every extension into ``out``; returns each built file by its path inside the
    package (``harness/control/_energy_step.cpython-311-x86_64-linux-gnu.so``, ...).

    Raises
    ------
    Exception
        A source did not compile (setuptools' error, after the compiler's own messages).
    """
    from setuptools import Distribution, Extension
    from setuptools.command.build_ext import build_ext

    modules = [
        Extension(
            name,
            [source],
            extra_compile_args=COMPILE_ARGS,
            define_macros=[
                ("HARNESS_SOURCE_SHA256", f'"{source_sha256(root / HEADER, root / source)}"')
            ],
        )
        for name, source in extensions(root).items()
    ]
    here = Path.cwd()
    os.chdir(root)
    try:
        with tempfile.TemporaryDirectory() as tmp:
            dist = Distribution({"name": "harness-extensions", "ext_modules": modules})
            cmd = build_ext(dist)
            cmd.build_temp = tmp
            cmd.build_lib = str(out)
            cmd.ensure_finalized()
            cmd.run()
            names = [cmd.get_ext_filename(m.name) for m in modules]
            return {name: out / name for name in names}
    finally:
        os.chdir(here)


def install_in_place(root: Path, built: dict[str, Path]) -> None:
    """Move each built file beside its source by a rename: a process that has the old file
    loaded keeps it (a copy over it would change the code under its feet)."""
    for rel, path in built.items():
        target = root / rel
        staged = target.with_name(target.name + ".new")
        shutil.copyfile(path, staged)
        os.replace(staged, target)


def has_compiler() -> bool:
    """Whether the interpreter's C compiler (sysconfig's ``CC``) is on this machine."""
    import sysconfig

    cc = (sysconfig.get_config_var("CC") or "cc").split()
    return bool(cc) and shutil.which(cc[0]) is not None


class ExtensionsHook(BuildHookInterface):  # type: ignore[misc]
    """hatchling's hook: the extensions built before the wheel (or editable wheel) is."""

    PLUGIN_NAME = "custom"

    def initialize(self, version: str, build_data: dict[str, Any]) -> None:
        """Build the extensions: an editable install puts them beside their sources, a wheel
        carries them (tagged for this interpreter). With no C compiler the build goes on
        without them (the harness flies its Python reference); a source that does not
        compile fails the build."""
        if not has_compiler():
            print("harness: no C compiler: the Python steps run", file=sys.stderr)
            return
        root = Path(self.root)
        self._out = Path(tempfile.mkdtemp(prefix="harness-ext-"))
        built = build_extensions(root, self._out)
        if version == "editable":
            install_in_place(root, built)
            return
        build_data["pure_python"] = False
        build_data["infer_tag"] = True
        for rel, path in built.items():
            build_data["force_include"][str(path)] = rel

    def finalize(self, version: str, build_data: dict[str, Any], artifact_path: str) -> None:
        """Remove the build's scratch folder."""
        out = getattr(self, "_out", None)
        if out is not None:
            shutil.rmtree(out, ignore_errors=True)
