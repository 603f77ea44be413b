"""maturin builds the package's crate (python/Cargo.toml) alone, and cargo
resolves features for the packages it builds. Every crate this build shares
with `cargo test --workspace` must therefore be asked for with the features
the workspace's test build gives it, or `maturin develop` compiles it a second
time (flightgen and flightgen-cli: minutes, in scripts/regen and in CI).
python/Cargo.toml's last block asks for them; this test finds any it lacks."""

import re
import shutil
import subprocess
from collections import defaultdict

import pytest

from conftest import ROOT

# A package line of `cargo tree --prefix none -f '{p} {f}'`: its name, its
# version, an optional source in parentheses, then its features.
PACKAGE = re.compile(r"^(\S+) (v\S+)(?: \([^)]*\))?(?: (\S*))?(?: \(\*\))?$")


def features(*selection: str) -> dict[str, set[str]]:
    """Per package (`name version`), the feature sets it is compiled with
    (a crate built for the host and for the target may have two)."""
    command = ["cargo", "tree", "--locked", "--offline", *selection, "-e", "features",
               "--prefix", "none", "-f", "{p} {f}"]
    run = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, f"{' '.join(command)} failed:\n{run.stderr}"
    tree = run.stdout
    found = defaultdict(set)
    for line in tree.splitlines():
        if match := PACKAGE.match(line):
            found[f"{match[1]} {match[2]}"].add(match[3] or "")
    return found


@pytest.mark.skipif(shutil.which("cargo") is None, reason="needs cargo on PATH")
def test_the_package_reuses_the_workspace_test_build():
    python = features("-p", "flightgen-python", "-e", "normal,build")
    workspace = features("--workspace", "-e", "normal,build,dev")
    others = features("--workspace", "--exclude", "flightgen-python", "-e", "normal,build,dev")
    differ = {
        package: (sorted(wanted), sorted(workspace[package]))
        for package, wanted in python.items()
        if package in others and not wanted <= workspace[package]
    }
    assert not differ, (
        "python/Cargo.toml asks for these crates with other features than "
        "`cargo test --workspace` compiles them with, so maturin compiles them again "
        "(package: (its features here, the workspace's)). Fix: add the workspace's "
        f"features to the last block of python/Cargo.toml: {differ}"
    )
