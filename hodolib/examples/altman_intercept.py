"""Altman, Sections 5.3 and 5.5: intercept in time state space, and an orbit from its time
locus; worked examples of the book's own.

The report prints no numbers for these sections, so the examples are the book's: the
intercept of Figure 5-19 (spacecraft 1 on the unit circle, spacecraft 2 on the ellipse C =
0.9, R = 0.4, Psi = 30 deg, timed by their time loci to meet at the first crossing of the
orbits), computed by the time-state conditions, by integrating both spacecraft and by an
independent Lambert solution of the intercept arc; and the hodograph parameters of O1
turned by Psi = 40 deg recovered from its integrated time locus with an unknown epoch
(Section 5.3). ``printed`` is empty.
"""

import numpy as np

from hodolib.examples.registry import comparison, register
from hodolib.hodograph.parameters import hodograph_state
from hodolib.hodograph.time_state import (
    hodograph_from_time_locus,
    intercept_time_gap,
    isochrone_position,
    orbit_crossings,
    passage_time,
)
from hodolib.twobody.integrator import integrate_two_body
from hodolib.twobody.lambert import lambert

__all__ = ["INTERCEPT", "intercept_example", "time_locus_example"]

#: The two orbits of Figure 5-19 as (C, R, Psi), spacecraft 1's periapsis time 0.
INTERCEPT = dict(orbit1=(1.0, 0.0, 0.0), orbit2=(0.9, 0.4, np.radians(30.0)))


def intercept_example():
    """The intercept of Figure 5-19 by time-state conditions, integration and Lambert.

    Examples
    --------
    >>> out = intercept_example()
    >>> round(out["computed"]["t_intercept"], 9), out["agreement"] < 1e-8
    (5.791969909, True)
    """
    o1, o2 = INTERCEPT["orbit1"], INTERCEPT["orbit2"]
    nu = float(orbit_crossings(*o1, *o2)[0])
    t_I = float(passage_time(*o1, 0.0, nu, revolution=1))
    tp2 = t_I - float(passage_time(*o2, 0.0, nu))
    gap = float(intercept_time_gap((*o1, 0.0), (*o2, tp2), nu, revolutions=(1, 0)))
    ends = []
    for orbit, tp in ((o1, 0.0), (o2, tp2)):
        start = isochrone_position(*orbit, tp, 0.0)
        r0, v0 = hodograph_state(*orbit, np.arctan2(start[1], start[0]) - orbit[2])
        ends.append(integrate_two_body(r0, v0, [0.0, 1.0, t_I]))
    crossing = np.array([np.cos(nu), np.sin(nu)])
    v_lambert, _ = lambert(ends[1][0][1], crossing, t_I - 1.0)
    agreement = max(
        abs(gap),
        float(np.linalg.norm(ends[0][0][-1] - ends[1][0][-1])),
        float(np.linalg.norm(v_lambert - ends[1][1][1])),
    )
    computed = {
        "nu_intercept": nu,
        "t_intercept": t_I,
        "t_periapsis_2": tp2,
        "speed_1": float(np.linalg.norm(ends[0][1][-1])),
        "speed_2": float(np.linalg.norm(ends[1][1][-1])),
    }
    return comparison(
        "altman:example:intercept",
        computed,
        {},
        {},
        "the report prints no numbers; the time-state gap, the integrated positions at t_I "
        "(DOP853, 1e-12) and the Lambert velocity against the integrated one agree to the "
        "'agreement' entry",
        agreement=agreement,
    )


def time_locus_example():
    """C, R, Psi of O1 (Psi = 40 deg) from its integrated time locus, epoch unknown.

    Examples
    --------
    >>> out = time_locus_example()
    >>> [round(out["computed"][k], 6) for k in ("C", "R", "Psi_deg")], out["agreement"] < 1e-6
    ([1.0, 0.5, 40.0], True)
    """
    psi, epoch = np.radians(40.0), 3.7
    period = 2 * np.pi * (4 / 3) ** 1.5
    t = np.linspace(epoch, epoch + 1.5 * period, 1501)
    pos, _ = integrate_two_body(*hodograph_state(1.0, 0.5, psi, 0.0), t)
    nu = np.unwrap(np.arctan2(pos[:, 1], pos[:, 0]))
    C, R, Psi = hodograph_from_time_locus(nu, t - epoch)
    computed = {"C": C, "R": R, "Psi_deg": float(np.degrees(Psi))}
    agreement = max(abs(C - 1.0), abs(R - 0.5), abs(Psi - psi))
    return comparison(
        "altman:example:time-locus-apsides",
        computed,
        {},
        {},
        "the report prints no numbers; the parameters recovered from the integrated locus "
        "(DOP853, 1e-12) against the orbit integrated (C = 1, R = 0.5, Psi = 40 deg)",
        agreement=float(agreement),
    )


register(
    "altman:example:intercept",
    "Altman 5.5: an intercept by time-state conditions, by integration and by Lambert",
    3378,
    intercept_example,
)
register(
    "altman:example:time-locus-apsides",
    "Altman 5.3: C, R and Psi of an orbit from its time locus, epoch unknown",
    3246,
    time_locus_example,
)
