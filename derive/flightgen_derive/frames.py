"""Frames and Euler angles (source text, section 4.1; docs/conventions.md "Euler angles").

The rotation from earth (north-east-down) to body components is built the way
the source text builds it: as the product of the three elementary rotations of
the 3-2-1 sequence, heading ψ about z, then pitch θ about the new y, then bank
φ about the new x.
"""

from __future__ import annotations

import casadi as ca


def rotation_about_x(angle: ca.SX) -> ca.SX:
    """Component transformation for a positive rotation of the axes about x."""
    c, s = ca.cos(angle), ca.sin(angle)
    return ca.vertcat(
        ca.horzcat(1, 0, 0),
        ca.horzcat(0, c, s),
        ca.horzcat(0, -s, c),
    )


def rotation_about_y(angle: ca.SX) -> ca.SX:
    """Component transformation for a positive rotation of the axes about y."""
    c, s = ca.cos(angle), ca.sin(angle)
    return ca.vertcat(
        ca.horzcat(c, 0, -s),
        ca.horzcat(0, 1, 0),
        ca.horzcat(s, 0, c),
    )


def rotation_about_z(angle: ca.SX) -> ca.SX:
    """Component transformation for a positive rotation of the axes about z."""
    c, s = ca.cos(angle), ca.sin(angle)
    return ca.vertcat(
        ca.horzcat(c, s, 0),
        ca.horzcat(-s, c, 0),
        ca.horzcat(0, 0, 1),
    )


def earth_to_body(phi: ca.SX, theta: ca.SX, psi: ca.SX) -> ca.SX:
    """L_BE: earth-axis components to body-axis components (3-2-1 sequence)."""
    # The last rotation applied (bank) is the leftmost factor.
    return ca.mtimes(rotation_about_x(phi), ca.mtimes(rotation_about_y(theta), rotation_about_z(psi)))


def body_to_earth(phi: ca.SX, theta: ca.SX, psi: ca.SX) -> ca.SX:
    """L_EB = L_BEᵀ: body-axis components to earth-axis components."""
    # Rotation matrices are orthogonal, so the inverse is the exact transpose.
    return earth_to_body(phi, theta, psi).T
