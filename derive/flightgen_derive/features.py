"""The cargo feature of the `flightgen` crate each of its kernels sits behind.

An embedder compiles only the kernel families it uses (README.md, "Without
std, and only the kernels you use"): each IR file of the repository's
registry names its family in `cargo_feature`, and codegen puts the kernel's
module, its re-export and its registry entry behind that feature, and its
batched twins behind `batched` as well. A user's own kernels (project.py)
name no feature and are always compiled.

The families are the hand-written derivations of this repository, by the
prefix of their kernels' names, and the control laws (control_laws.py: the
DAVE-ML laws and those of derive/laws); every other kernel comes from a DAVE-ML or JSBSim model (derive/daveml,
derive/jsbsim), so that a new such model needs no line here. The features
themselves are declared in core/Cargo.toml, whose `all-kernels` lists them;
tests/tests/features.rs holds the two to the same set.
"""

from __future__ import annotations

import dataclasses
from typing import Iterable

from .kernel import Kernel

# The start of a kernel's name (no prefix starts another: `nesc_f16_xdot` is
# not an `f16_` kernel).
PREFIXES: tuple[tuple[str, str], ...] = (
    ("rigid_body_", "rigid-body"),
    ("aircraft_", "aircraft"),
    ("f16_", "f16"),
    ("earth_", "earth"),
    ("table_", "tables"),
)
CONTROL_LAWS = "control-laws"
MODELS = "daveml"


def feature_of(name: str, laws: frozenset[str]) -> str:
    """The family of kernel `name`; `laws` are the control laws' kernels."""
    if name in laws:
        return CONTROL_LAWS
    return next((feature for prefix, feature in PREFIXES if name.startswith(prefix)), MODELS)


def with_features(kernels: Iterable[Kernel], laws: Iterable[str]) -> tuple[Kernel, ...]:
    """The registry's kernels, each with its feature; `laws` names the
    control laws, each of which is the kernels `<law>` and `<law>_jacobian`."""
    law_names = frozenset(name for law in laws for name in (law, f"{law}_jacobian"))
    return tuple(dataclasses.replace(k, cargo_feature=feature_of(k.name, law_names)) for k in kernels)
