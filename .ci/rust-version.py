#!/usr/bin/env python3
"""The workspace's rust-version is what its dependencies need, and every member inherits it.

Reads the workspace's `rust-version` (root Cargo.toml, [workspace.package]) and checks:
  * every member declares `rust-version.workspace = true` and `[lints] workspace = true`;
  * no package the host build can compile (`cargo metadata --filter-platform HOST`: normal,
    build and dev dependencies, as locked in Cargo.lock) declares a higher rust-version;
  * one of them declares exactly ours, so ours is not set higher than the dependencies
    need (our own code is held to it by clippy's `incompatible_msrv`, on by default).
Prints the dependencies that set the minimum. Exit status 1 on any failure.
"""
import json
import os
import subprocess
import sys
import tomllib


def version(text):
    """`1.85` and `1.85.0` alike, as (1, 85, 0)."""
    parts = [int(p) for p in text.split(".")]
    return tuple(parts + [0] * (3 - len(parts)))


def show(v):
    return ".".join(map(str, v[:2] if v[2] == 0 else v))


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    with open(os.path.join(root, "Cargo.toml"), "rb") as f:
        workspace = tomllib.load(f)["workspace"]
    ours = workspace["package"]["rust-version"]
    errors = []
    for member in workspace["members"]:
        with open(os.path.join(root, member, "Cargo.toml"), "rb") as f:
            manifest = tomllib.load(f)
        if manifest["package"].get("rust-version") != {"workspace": True}:
            errors.append(f"{member}/Cargo.toml: needs `rust-version.workspace = true`")
        if manifest.get("lints") != {"workspace": True}:
            errors.append(f"{member}/Cargo.toml: needs `[lints] workspace = true`")

    host = subprocess.run(
        ["rustc", "-vV"], check=True, capture_output=True, text=True
    ).stdout
    host = next(l.split(": ", 1)[1] for l in host.splitlines() if l.startswith("host: "))
    meta = json.loads(
        subprocess.run(
            ["cargo", "metadata", "--format-version", "1",
             "--filter-platform", host],
            cwd=root, check=True, capture_output=True, text=True,
        ).stdout
    )
    needed = {}
    for p in meta["packages"]:
        if p["source"] is None or not p.get("rust_version"):
            continue
        needed.setdefault(version(p["rust_version"]), []).append(f"{p['name']} {p['version']}")
    highest = max(needed)
    for v in sorted(needed, reverse=True):
        if v > version(ours):
            errors.append(f"{', '.join(needed[v])} need(s) Rust {show(v)} > rust-version {ours}")
    if highest < version(ours):
        errors.append(
            f"rust-version {ours} is above what any dependency needs "
            f"({show(highest)}: {', '.join(needed[highest])})"
        )
    for e in errors:
        print(f"rust-version check: {e}", file=sys.stderr)
    if errors:
        return 1
    print(f"rust-version {ours}: set by {', '.join(needed[highest])}; "
          f"{len(workspace['members'])} members inherit it and the workspace lints")
    return 0


if __name__ == "__main__":
    sys.exit(main())
