"""Type stubs of flightgen.kernels: every generated kernel is an attribute
(`kernels.names()` lists them), a `Kernel` callable on numpy arrays."""

from typing import Any, Dict, List, Tuple, Union

import numpy as np

Output = Union[np.ndarray, Tuple[np.ndarray, ...]]

def names() -> List[str]: ...
def info(name: str) -> Dict[str, List[Dict[str, Any]]]: ...

class Kernel:
    name: str
    def __init__(self, name: str) -> None: ...
    def __call__(self, *inputs: Any) -> Output: ...

def __getattr__(name: str) -> Kernel: ...
