#!/usr/bin/env python3
"""Document the library with rustdoc, warnings denied, against the dependencies the
build step already compiled.

`cargo doc` type-checks every dependency again in check mode (its own artifacts, apart
from the build's), which costs as much as building most of them. rustdoc reads a
dependency's metadata from its `.rmeta` as well, so this script asks cargo for the
artifacts of `cargo test --no-run` (fresh after the build step; `cargo build --lib`
would build the dependencies again, without the features that the dev-dependencies
unify into them) and for the names the library gives its direct dependencies, then
runs rustdoc on `src/lib.rs` with the `--extern` and `-L` flags cargo's own rustdoc
call would get. The lints are the same: rustdoc's, the crate's `#![deny(...)]`
attributes and `-D warnings`.

Environment: CARGO_TARGET_DIR (as `.ci/run` sets it); RUSTDOCFLAGS is appended.
"""
import json
import os
import shlex
import subprocess
import sys


def main():
    rustc = subprocess.check_output(["rustc", "-vV"], text=True)
    host = next(l.split()[1] for l in rustc.splitlines() if l.startswith("host:"))
    meta = json.loads(
        subprocess.check_output(
            ["cargo", "metadata", "--format-version=1", "--filter-platform", host]
        )
    )
    root = meta["resolve"]["root"]
    package = next(p for p in meta["packages"] if p["id"] == root)
    lib = next(t for t in package["targets"] if "lib" in t["kind"])
    node = next(n for n in meta["resolve"]["nodes"] if n["id"] == root)
    # Normal (not dev or build) dependencies: package id -> the name the code uses.
    direct = {
        d["pkg"]: d["name"]
        for d in node["deps"]
        if any(k["kind"] is None for k in d["dep_kinds"])
    }

    build = subprocess.run(
        ["cargo", "test", "--no-run", "--message-format=json"],
        stdout=subprocess.PIPE,
        check=True,
        text=True,
    )
    externs = {}
    for line in build.stdout.splitlines():
        message = json.loads(line)
        if message.get("reason") != "compiler-artifact":
            continue
        name = direct.get(message["package_id"])
        if name is None:
            continue
        files = message["filenames"]
        # Metadata is all rustdoc needs; a proc-macro has only its shared library.
        pick = [f for f in files if f.endswith(".rmeta")] or files
        externs[name] = pick[0]
    missing = set(direct.values()) - set(externs)
    if missing:
        sys.exit(f"rustdoc.py: no build artifact for {sorted(missing)}")

    target = os.environ.get("CARGO_TARGET_DIR", "target")
    deps = os.path.join(target, "debug", "deps")
    command = [
        "rustdoc",
        "--edition",
        lib["edition"],
        "--crate-type",
        "lib",
        "--crate-name",
        lib["name"].replace("-", "_"),
        lib["src_path"],
        "-o",
        os.path.join(target, "doc"),
        "-L",
        f"dependency={deps}",
        "--crate-version",
        package["version"],
    ]
    for name, path in sorted(externs.items()):
        command += ["--extern", f"{name}={path}"]
    command += shlex.split(os.environ.get("RUSTDOCFLAGS", ""))
    sys.exit(subprocess.run(command).returncode)


if __name__ == "__main__":
    main()
