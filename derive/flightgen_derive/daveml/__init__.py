"""DAVE-ML 2.0 (ANSI/AIAA S-119) import: a model file → CasADi SX.

    from flightgen_derive import daveml
    model = daveml.load(Path("derive/daveml/nesc-f16/aero.dml"))
    function = model.function("nesc_f16_aero")     # SI inputs → SI outputs

One concern per module: `parse` (XML with line numbers), `mathml` (MathML
content → expression tree → SX), `tables` (breakpoints, gridded tables,
functions and their edge rules), `model` (the variable graph, inputs,
outputs, constants), `checkdata` (static shots), `units` (DAVE-ML unit
strings ↔ SI), `write` (a model back to DAVE-ML text), `manifest` (the
project's imported models, derive/daveml/*/model.toml) and `samples`
(check data for the Rust tests). The supported subset and every error are in
docs/daveml.md; anything outside it is a `DavemlError` naming the file, the
line and the element — nothing is skipped silently.
"""

from .errors import DavemlError
from .model import Model, load

__all__ = ["DavemlError", "Model", "load"]
