"""U.S. Standard Atmosphere 1976, 0–32 km (docs/conventions.md "Atmosphere").

Layers are selected with casadi.if_else on the geopotential altitude. Below
0 m the first layer continues; above 32 km the third does.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca

EARTH_RADIUS = 6_356_766.0        # m, r0 of the geopotential altitude
STANDARD_GRAVITY = 9.80665        # m/s², g0
GAS_CONSTANT = 287.05287          # J/(kg·K), R for air
HEAT_CAPACITY_RATIO = 1.4         # γ
SEA_LEVEL_TEMPERATURE = 288.15    # K, T0
SEA_LEVEL_PRESSURE = 101_325.0    # Pa, p0
SEA_LEVEL_DENSITY = SEA_LEVEL_PRESSURE / (GAS_CONSTANT * SEA_LEVEL_TEMPERATURE)  # ρ0 ≈ 1.2250 kg/m³


@dataclass(frozen=True)
class Layer:
    """A layer of constant lapse rate, from its base (geopotential altitude) up."""

    base_altitude: float      # m
    lapse_rate: float         # K/m
    base_temperature: float   # K
    base_pressure: float      # Pa

    def temperature_at(self, altitude: float) -> float:
        return self.base_temperature + self.lapse_rate * (altitude - self.base_altitude)

    def pressure_ratio(self, temperature: float | ca.SX, altitude: float | ca.SX) -> float | ca.SX:
        """p / p_base from the hydrostatic equation and the ideal gas law."""
        if self.lapse_rate == 0.0:
            exp = math.exp if isinstance(altitude, float) else ca.exp
            return exp(-STANDARD_GRAVITY * (altitude - self.base_altitude) / (GAS_CONSTANT * self.base_temperature))
        return (temperature / self.base_temperature) ** (-STANDARD_GRAVITY / (GAS_CONSTANT * self.lapse_rate))


def _layers() -> tuple[Layer, ...]:
    # Base pressures follow from the constants above, not from the rounded
    # published table, so pressure is continuous at each layer boundary.
    definitions = ((0.0, -0.0065), (11_000.0, 0.0), (20_000.0, 0.001))
    layers: list[Layer] = []
    temperature, pressure = SEA_LEVEL_TEMPERATURE, SEA_LEVEL_PRESSURE
    for index, (base, lapse) in enumerate(definitions):
        if layers:
            below = layers[-1]
            temperature = below.temperature_at(base)
            pressure = below.base_pressure * float(below.pressure_ratio(temperature, base))
        layers.append(Layer(base, lapse, temperature, pressure))
    return tuple(layers)


LAYERS: tuple[Layer, ...] = _layers()


@dataclass(frozen=True)
class AtmosphereState:
    temperature: ca.SX       # K
    pressure: ca.SX          # Pa
    density: ca.SX           # kg/m³
    speed_of_sound: ca.SX    # m/s


def geopotential_altitude(altitude: ca.SX) -> ca.SX:
    """H = r0 h / (r0 + h) from the geometric altitude h."""
    return EARTH_RADIUS * altitude / (EARTH_RADIUS + altitude)


def layer_temperature_pressure(layer: Layer, geopotential: ca.SX) -> tuple[ca.SX, ca.SX]:
    temperature = layer.base_temperature + layer.lapse_rate * (geopotential - layer.base_altitude) \
        if layer.lapse_rate != 0.0 else ca.SX(layer.base_temperature)
    return temperature, layer.base_pressure * layer.pressure_ratio(temperature, geopotential)


def standard_atmosphere(altitude: ca.SX) -> AtmosphereState:
    """T, p, ρ, a at geometric altitude h (m above sea level)."""
    geopotential = geopotential_altitude(altitude)
    temperature, pressure = layer_temperature_pressure(LAYERS[-1], geopotential)
    # Nest from the top down: each lower layer applies below its upper boundary.
    for layer, upper in zip(reversed(LAYERS[:-1]), reversed(LAYERS[1:])):
        layer_temperature, layer_pressure = layer_temperature_pressure(layer, geopotential)
        below_boundary = geopotential < upper.base_altitude
        temperature = ca.if_else(below_boundary, layer_temperature, temperature)
        pressure = ca.if_else(below_boundary, layer_pressure, pressure)
    density = pressure / (GAS_CONSTANT * temperature)
    speed_of_sound = ca.sqrt(HEAT_CAPACITY_RATIO * GAS_CONSTANT * temperature)
    return AtmosphereState(temperature, pressure, density, speed_of_sound)
