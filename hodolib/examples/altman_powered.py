"""Altman, Sections 1.5-1.6: a powered arc and an impulse, worked examples of the book's own.

The report prints no numbers for its powered-flight equations, so these examples are the
book's: the reference arc P1 (the ellipse C = 1, R = 0.5 from phi = 1 rad, thrust T = 0.01
at gamma = 0.3 rad from the local horizon, V_e = 1, for 20 time units), integrated with
the hodographic equations of Table 1-4 and with the Cartesian equations of motion; and an
impulse applied to the same orbit by integrating (1-96) to (1-98) (as corrected) over
ln m at fixed nu (1-99), and by adding the velocity jump of the rocket equation. In each,
the two computations are compared with each other. No number is printed by the report, so
``printed`` is empty.
"""

import numpy as np
from scipy.integrate import solve_ivp

from hodolib.examples.registry import comparison, register
from hodolib.hodograph.parameters import hodograph_parameters, hodograph_state
from hodolib.hodograph.powered import integrate_cartesian, integrate_hodographic
from hodolib.hodograph.thrust import constant_angle
from hodolib.hodograph.velocity import polar_unit_vectors

__all__ = ["IMPULSE", "P1", "impulse_example", "powered_arc_example"]

#: The powered arc P1, by its start (C, R, Psi, phi), mass, thrust, angle, exhaust speed, span.
P1 = dict(C=1.0, R=0.5, Psi=0.0, phi=1.0, m=1.0, thrust=0.01, gamma=0.3, V_e=1.0, span=20.0)

#: The impulse, on O1 at phi = 1, dv = 0.2 at gamma = 0.3 from the local horizon, V_e = 1.
IMPULSE = dict(C=1.0, R=0.5, Psi=0.0, phi=1.0, gamma=0.3, dv=0.2, V_e=1.0)

_TOL = dict(rtol=1e-13, atol=1e-13)


def powered_arc_example():
    """P1 by Table 1-4 and by the Cartesian equations: final C, R, Psi, phi, m.

    Examples
    --------
    >>> out = powered_arc_example()
    >>> round(out["computed"]["m_final"], 12), out["agreement"] < 1e-9
    (0.8, True)
    """
    p = P1
    program = constant_angle(p["thrust"], p["gamma"], p["V_e"], 0.0, p["span"])
    t = np.linspace(0.0, p["span"], 21)
    hodo = integrate_hodographic(p["C"], p["R"], p["Psi"], p["phi"], p["m"], program, t, **_TOL)
    r0, v0 = hodograph_state(p["C"], p["R"], p["Psi"], p["phi"])
    cart = integrate_cartesian(r0, v0, p["m"], program, t, **_TOL)
    hp = hodograph_parameters(cart.r[-1], cart.v[-1])
    final = {
        "C_final": float(hodo.C[-1]),
        "R_final": float(hodo.R[-1]),
        "Psi_final": float(hodo.Psi[-1]),
        "phi_final": float(hodo.phi[-1]),
        "m_final": float(hodo.m[-1]),
    }
    psi_c = float(hp.Psi) + 2 * np.pi * np.round((hodo.Psi[-1] - float(hp.Psi)) / (2 * np.pi))
    agreement = max(
        abs(final["C_final"] - float(hp.C)),
        abs(final["R_final"] - float(hp.R)),
        abs(final["Psi_final"] - psi_c),
        abs(final["m_final"] - float(cart.m[-1])),
    )
    return comparison(
        "altman:example:powered-arc-P1",
        final,
        {},
        {},
        "the report prints no numbers; the hodographic and Cartesian integrations (DOP853, "
        "rtol = atol = 1e-13) agree to the 'agreement' entry",
        agreement=float(agreement),
        cartesian={"C_final": float(hp.C), "R_final": float(hp.R), "Psi_final": psi_c},
    )


def impulse_example():
    """An impulse by (1-96) to (1-99) (corrected) and by the exact velocity jump.

    Examples
    --------
    >>> out = impulse_example()
    >>> out["agreement"] < 1e-10, round(out["computed"]["mass_ratio"], 12)
    (True, 0.818730753078)
    """
    p = IMPULSE
    nu0 = p["phi"] + p["Psi"]
    g, ve = p["gamma"], p["V_e"]

    def rates(x, y):  # y = (R, ln C, Psi), x = ln m; (1-96), (1-97), (1-98) corrected
        R, C, Psi = y[0], np.exp(y[1]), y[2]
        phi = nu0 - Psi
        vn = C + R * np.cos(phi)
        return [
            -ve * (np.cos(phi - g) + C / vn * np.cos(phi) * np.cos(g)),
            ve * np.cos(g) / vn,
            -ve / R * (C / vn * np.sin(phi) * np.cos(g) + np.sin(phi - g)),
        ]

    sol = solve_ivp(
        rates, (0.0, -p["dv"] / ve), [p["R"], np.log(p["C"]), p["Psi"]], method="DOP853", **_TOL
    )
    R1, lnC1, Psi1 = sol.y[:, -1]
    r0, v0 = hodograph_state(p["C"], p["R"], p["Psi"], p["phi"])
    j_r, j_nu = polar_unit_vectors(nu0)
    hp = hodograph_parameters(r0, v0 + p["dv"] * (np.cos(g) * j_nu + np.sin(g) * j_r))
    computed = {
        "C_after": float(np.exp(lnC1)),
        "R_after": float(R1),
        "Psi_after": float(Psi1),
        "nu": float(nu0),
        "mass_ratio": float(np.exp(-p["dv"] / ve)),
    }
    agreement = max(
        abs(computed["C_after"] - float(hp.C)),
        abs(computed["R_after"] - float(hp.R)),
        abs(computed["Psi_after"] - float(hp.Psi)),
    )
    return comparison(
        "altman:example:impulse",
        computed,
        {},
        {},
        "the report prints no numbers; the impulse equations integrated over ln m (DOP853, "
        "rtol = atol = 1e-13) and the exact velocity jump agree to the 'agreement' entry",
        agreement=float(agreement),
        exact={"C_after": float(hp.C), "R_after": float(hp.R), "Psi_after": float(hp.Psi)},
    )


register(
    "altman:example:powered-arc-P1",
    "Altman 1.5: the powered arc P1 by Table 1-4 and by the Cartesian equations of motion",
    980,
    powered_arc_example,
)
register(
    "altman:example:impulse",
    "Altman 1.6: an impulse on O1 by (1-96) to (1-99) and by the exact velocity jump",
    965,
    impulse_example,
)
