"""What a control law senses over a round Earth, beside the output kernel's
values: the quantities an autopilot feeds back (docs/conventions.md,
"Sensed quantities").

    α = atan2(w_a, u_a),   β = atan2(v_a, √(u_a² + w_a²)) = asin(v_a/V),
    V_e = V √(ρ/ρ₀)                      (equivalent airspeed, ρ₀ the 1976
                                          atmosphere's sea-level density),
    ω_BN = ω_BI − C_BN ω_NI^N            (the body's rates relative to the
                                          local NED frame, which turns at the
                                          Earth's rate plus the transport rate,
                                          earth_trim.local_frame_rate),
    χ = atan2(v_E, v_N),  V_g = √(v_N² + v_E²)   (ground track and speed).

The rates relative to NED are the ones the NESC F-16's autopilot damps
(simupy-flight's p_B, q_B, r_B): zero in the wings-level trim, whose
attitude is steady relative to NED. Near the pole the transport rate's
v_E tan φ/(R_N + h) makes them differ from the Earth-relative rates by
0.03 rad/s at 89.95° N and 170 m/s (case 15).
"""

from __future__ import annotations

import casadi as ca

from . import atmosphere, earth, earth_trim

SENSED: tuple[tuple[str, str], ...] = (
    ("alpha", "rad"), ("beta", "rad"), ("equivalent_airspeed", "m/s"),
    ("p_n", "rad/s"), ("q_n", "rad/s"), ("r_n", "rad/s"),
    ("course", "rad"), ("ground_speed", "m/s"),
)


def sensed(planet: earth.Planet, x: ca.SX, wind_ned: ca.SX) -> ca.SX:
    """The SENSED vector at state `x` in the steady wind `wind_ned`."""
    y = earth.outputs(planet, x, wind_ned)
    at = {name: y[k] for k, (name, _) in enumerate(earth.OUTPUTS)}
    u, v, w = at["u_a"], at["v_a"], at["w_a"]
    s = earth.EarthState.from_vector(x)
    # C_BN from q_BE and the NED frame, as earth.outputs has it: no Euler
    # angles, so nothing singular at θ = ±90°.
    c_ne = earth.ned_frame(earth.geodetic_from_ecef(planet, s.position), s.position)
    c_bn = ca.mtimes(earth.body_from_ecef(s.quaternion), c_ne.T)
    v_ned = ca.vertcat(at["v_n"], at["v_e"], at["v_d"])
    frame_rate = earth_trim.local_frame_rate(planet, at["lat"], at["h"], v_ned)
    ned_relative = s.angular_rate - ca.mtimes(c_bn, frame_rate)
    return ca.vertcat(
        ca.atan2(w, u), ca.atan2(v, ca.sqrt(u * u + w * w)),
        at["airspeed"] * ca.sqrt(at["density"] / atmosphere.SEA_LEVEL_DENSITY),
        ned_relative,
        ca.atan2(at["v_e"], at["v_n"]), ca.sqrt(at["v_n"] ** 2 + at["v_e"] ** 2),
    )
