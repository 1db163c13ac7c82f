# SPDX-License-Identifier: MIT
"""Makes the package's NAME-VERSION.dist-info (METADATA, entry_points.txt)
from pyproject.toml's [project] table, for the build tree and the install
(python/CMakeLists.txt): importlib.metadata finds it beside the package,
and with it xarray the engine "davn".

    dist_info.py PYPROJECT_TOML VERSION OUT_DIR

VERSION is davn's (CMake's project()); a pyproject.toml of another version,
or an OUT_DIR not named NAME-VERSION.dist-info, is refused. The folder is
made beside OUT_DIR and renamed into place once complete.
"""
import os
import shutil
import sys
import tempfile
import tomllib

# The [project] keys written below; any other would be lost, so it is refused.
KNOWN = {"name", "version", "description", "requires-python", "license", "dependencies",
         "optional-dependencies", "entry-points"}


def fail(message):
    print(f"dist_info.py: {message}", file=sys.stderr)
    sys.exit(1)


def metadata(project):
    """Core metadata 2.1 (the METADATA file) of a [project] table."""
    lines = ["Metadata-Version: 2.1", f"Name: {project['name']}", f"Version: {project['version']}"]
    if "description" in project:
        lines.append(f"Summary: {project['description']}")
    if "requires-python" in project:
        lines.append(f"Requires-Python: {project['requires-python']}")
    if "text" in project.get("license", {}):
        lines.append(f"License: {project['license']['text']}")
    lines += [f"Requires-Dist: {d}" for d in project.get("dependencies", [])]
    for extra, deps in project.get("optional-dependencies", {}).items():
        lines.append(f"Provides-Extra: {extra}")
        lines += [f'Requires-Dist: {d}; extra == "{extra}"' for d in deps]
    return "\n".join(lines) + "\n"


def entry_points(project):
    """entry_points.txt: one INI section per group."""
    out = []
    for group, points in project.get("entry-points", {}).items():
        out.append(f"[{group}]")
        out += [f"{name} = {target}" for name, target in points.items()]
        out.append("")
    return "\n".join(out)


def main(argv):
    if len(argv) != 4:
        fail("usage: dist_info.py PYPROJECT_TOML VERSION OUT_DIR")
    pyproject, version, out = argv[1], argv[2], os.path.abspath(argv[3])
    try:
        with open(pyproject, "rb") as f:
            project = tomllib.load(f).get("project")
    except (OSError, tomllib.TOMLDecodeError) as e:
        fail(f"cannot read {pyproject}: {e}")
    if not isinstance(project, dict):
        fail(f"{pyproject}: no [project] table")
    for key in ("name", "version"):
        if key not in project:
            fail(f"{pyproject}: [project] has no {key}")
    unknown = set(project) - KNOWN
    if unknown:
        fail(f"{pyproject}: [project] keys {', '.join(sorted(unknown))} are not written by dist_info.py")
    if project["version"] != version:
        fail(f"{pyproject}: version {project['version']!r}, but CMakeLists.txt's project() says {version!r}; "
             "make them agree")
    want = f"{project['name']}-{version}.dist-info"
    if os.path.basename(out) != want:
        fail(f"{out}: the metadata folder of {pyproject} is named {want}")

    parent = os.path.dirname(out)
    os.makedirs(parent, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix=f".{want}.", dir=parent)
    try:
        for name, text in (("METADATA", metadata(project)), ("entry_points.txt", entry_points(project))):
            with open(os.path.join(tmp, name), "w", encoding="utf-8") as f:
                f.write(text)
        os.chmod(tmp, 0o755)  # mkdtemp's 0700 would be installed as it is
        shutil.rmtree(out, ignore_errors=True)
        os.rename(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


if __name__ == "__main__":
    main(sys.argv)
