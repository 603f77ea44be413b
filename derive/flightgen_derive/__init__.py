"""flightgen derivation: flight-vehicle equations of motion as CasADi SX
functions, exported as the straight-line JSON IR described in ARCHITECTURE.md."""
