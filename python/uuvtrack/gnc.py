"""Fossen's GNC functions under their MSS / PythonVehicleSimulator (PVS) names and argument
orders, computed by uuvtrack's C++ library (include/uuvtrack/model/gnc.h)::

    from uuvtrack import gnc          # or: import uuvtrack.gnc
    R = gnc.Rzyx(phi, theta, psi)     # (3, 3) numpy array
    C = gnc.m2c(M, nu)                # (6, 6) for a (6, 6) M, (3, 3) for a (3, 3) M
    g = gnc.gvect(W, B, theta, phi, r_bg, r_bb)   # pitch BEFORE roll, W and B in N

``Smtrx(a)``, ``Hmtrx(r)``, ``ssa(angle)``, ``Rzyx(phi, theta, psi)``, ``Tzyx(phi, theta)``,
``Tzyx_inv(phi, theta)``, ``eulerang(phi, theta, psi)`` (J only), ``eulerang_inv(phi, theta,
psi)``, ``J_dot(eta, eta_dot)``, ``attitudeEuler(eta, nu, sampleTime)`` (returns the new eta,
leaves ``eta`` unchanged), ``m2c(M, nu)``, ``gvect(W, B, theta, phi, r_bg, r_bb)``.

Vectors in Fossen's order: eta = [x, y, z, phi, theta, psi] (m, rad), nu = [u, v, w, p, q, r]
(m/s, rad/s). Arguments: lists, tuples or arrays of real numbers, finite; a wrong shape or a
non-number is a ValueError naming the argument. Results are new float64 arrays (``ssa`` of a
number is a float). Reference: T. I. Fossen (2021), Handbook of Marine Craft Hydrodynamics and
Motion Control, 2nd ed. See docs/gnc.md.
"""
from uuvtrack import _load_extension

_gnc = _load_extension().gnc

Smtrx = _gnc.Smtrx
Hmtrx = _gnc.Hmtrx
ssa = _gnc.ssa
Rzyx = _gnc.Rzyx
Tzyx = _gnc.Tzyx
Tzyx_inv = _gnc.Tzyx_inv
eulerang = _gnc.eulerang
eulerang_inv = _gnc.eulerang_inv
J_dot = _gnc.J_dot
attitudeEuler = _gnc.attitudeEuler
m2c = _gnc.m2c
gvect = _gnc.gvect

__all__ = ["Smtrx", "Hmtrx", "ssa", "Rzyx", "Tzyx", "Tzyx_inv", "eulerang", "eulerang_inv",
           "J_dot", "attitudeEuler", "m2c", "gvect"]
