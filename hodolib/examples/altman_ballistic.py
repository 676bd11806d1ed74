"""Altman, Section 1.3: a ballistic orbit in hodograph parameters (a worked example).

The report prints no numbers for the ballistic hodograph, so this example is the book's:
the reference ellipse O1 (C = 1, R = 0.5, mu = 1) with its apsidal line at Psi = 0.3 rad,
entered as the state at phi = 1 rad. Its hodograph parameters and conic elements come from
the closed forms of Sections 1.2-1.3; the orbit is then integrated over one period from
that state, and the same quantities are measured on the computed motion: the velocity
hodograph as the circle fitted through the computed velocities (centre at the tip of R,
radius C), the apsidal distances as the extreme radii, the period as the return to the
starting point. ``printed`` is empty: the report prints no number to compare with.
"""

import numpy as np
from scipy.optimize import minimize_scalar

from hodolib.examples.registry import comparison, register
from hodolib.hodograph.parameters import hodograph_parameters, hodograph_state, hodograph_to_conic
from hodolib.hodograph.velocity import fit_circle
from hodolib.twobody.integrator import integrate_two_body

__all__ = ["O1_STATE", "ballistic_orbit_example"]

#: The orbit O1 and the point it is entered at, by C, R, Psi (rad), phi (rad) and mu.
O1_STATE = dict(C=1.0, R=0.5, Psi=0.3, phi=1.0, mu=1.0)

_TOL = dict(rtol=1e-13, atol=1e-13)


def ballistic_orbit_example(samples=721):
    """O1 from a state: its hodograph and conic, and the same measured on the integrated orbit.

    Parameters
    ----------
    samples : int, optional
        Points over the period at which the integrated orbit is sampled, >= 8.

    Returns
    -------
    dict
        The output of :func:`hodolib.examples.registry.comparison`, with the measured
        values under ``measured`` and their largest difference from the closed forms
        under ``agreement``.

    Examples
    --------
    >>> out = ballistic_orbit_example()
    >>> round(out["computed"]["period"], 12), out["agreement"] < 1e-9
    (9.673596609249, True)
    >>> ballistic_orbit_example(samples=3)
    Traceback (most recent call last):
    ...
    ValueError: samples must be an integer >= 8; got 3
    """
    if not isinstance(samples, (int, np.integer)) or samples < 8:
        raise ValueError(f"samples must be an integer >= 8; got {samples!r}")
    o = O1_STATE
    r0, v0 = hodograph_state(o["C"], o["R"], o["Psi"], o["phi"], o["mu"])
    hp = hodograph_parameters(r0, v0, o["mu"])
    p, e, a = hodograph_to_conic(hp.C, hp.R, o["mu"])
    period = 2 * np.pi * np.sqrt(a**3 / o["mu"])
    tip = hp.R * np.array([-np.sin(hp.Psi), np.cos(hp.Psi)])
    computed = {
        "C": float(hp.C),
        "R": float(hp.R),
        "Psi": float(hp.Psi),
        "phi": float(hp.phi),
        "e": float(e),
        "p": float(p),
        "a": float(a),
        "r_periapsis": float(p / (1 + e)),
        "r_apoapsis": float(p / (1 - e)),
        "energy_constant": float(hp.h),
        "period": float(period),
        "R_tip_x": float(tip[0]),
        "R_tip_y": float(tip[1]),
    }
    # the measurement: one period of the Cartesian motion; the extreme radii are located
    # by Brent's method on |r(t)| of the integration, between the samples around them
    t = np.linspace(0.0, period, samples)
    r, v = integrate_two_body(r0, v0, t, o["mu"], **_TOL)
    centre, radius, _ = fit_circle(v)
    rn = np.linalg.norm(r, axis=-1)
    measured = {
        "C": float(radius),
        "R_tip_x": float(centre[0]),
        "R_tip_y": float(centre[1]),
        "r_periapsis": _extreme(r0, v0, o["mu"], t, np.argmin(rn), +1.0),
        "r_apoapsis": _extreme(r0, v0, o["mu"], t, np.argmax(rn), -1.0),
        "closure": float(np.linalg.norm(r[-1] - r0) + np.linalg.norm(v[-1] - v0)),
    }
    agreement = max(
        abs(measured[k] - computed[k]) for k in ("C", "R_tip_x", "R_tip_y", "r_periapsis")
    )
    agreement = max(agreement, abs(measured["r_apoapsis"] - computed["r_apoapsis"]))
    agreement = max(agreement, measured["closure"])
    return comparison(
        "altman:example:ballistic-orbit",
        computed,
        {},
        {},
        "the report prints no numbers; the closed forms and the orbit integrated over one "
        "period (DOP853, rtol = atol = 1e-13) agree to the 'agreement' entry",
        agreement=float(agreement),
        measured=measured,
    )


def _extreme(r0, v0, mu, t, k, sign):
    """The smallest (sign +1) or largest (-1) radius of the integrated orbit near sample k.

    At an extreme d|r|/dt = 0, so locating its time to Brent's tolerance (about 1e-8 of
    the bracket) leaves the radius in error by the square of that: rounding level.
    """
    k = int(np.clip(k, 1, len(t) - 2))

    def radius(time):
        r, _ = integrate_two_body(r0, v0, [0.0, time], mu, **_TOL)
        return sign * float(np.linalg.norm(r[-1]))

    found = minimize_scalar(
        radius, bounds=(t[k - 1], t[k + 1]), method="bounded", options={"xatol": 1e-10}
    )
    return sign * float(found.fun)


register(
    "altman:example:ballistic-orbit",
    "Altman 1.3: the orbit O1 from a state, its hodograph and conic, against the integration",
    466,
    ballistic_orbit_example,
)
