"""Altman, Section 4.3: the direct hodograph transforms at one state point, an example of the
book's own.

The report prints no numbers for its transforms, so this example is the book's: the
reference ellipse O1 (C = 1, R = 0.5, mu = 1, Psi = 0) at the true anomaly phi = 2.5 rad,
past the latus rectum, where cos phi < 0 and sin phi > 0. From the position and the slope
of the orbit there, DT1 gives the velocity map point; from it and the slope of the
velocity map, DT2 the acceleration map point; from the position alone, DT3 the same. Each
is compared with the state of the orbit integrated (DOP853) from periapsis to that point;
and the report's printed Cartesian DT2 (eq. 4-46B) is evaluated there, where it gives the
acceleration with the wrong sign (see the erratum of Section 4.3.2). ``printed`` is empty.
"""

import numpy as np

from hodolib.examples.registry import comparison, register
from hodolib.hodograph.complex_maps import (
    dt1_position_to_velocity,
    dt2_velocity_to_acceleration,
    dt3_position_to_acceleration,
    slope_direction,
)
from hodolib.hodograph.parameters import hodograph_state
from hodolib.twobody.conics import mean_motion, true_to_mean
from hodolib.twobody.integrator import integrate_two_body

__all__ = ["POINT", "direct_transforms_example"]

#: The state point, O1 (C, R, mu) at the true anomaly phi.
POINT = dict(C=1.0, R=0.5, mu=1.0, phi=2.5)


def direct_transforms_example():
    """DT1, DT2, DT3 at O1, phi = 2.5, against the integrated state; the printed DT2's sign.

    Examples
    --------
    >>> out = direct_transforms_example()
    >>> out["agreement"] < 1e-9, out["printed_dt2_over_q"]
    (True, -1.0)
    """
    p = POINT
    e = p["R"] / p["C"]
    r0, v0 = hodograph_state(p["C"], p["R"], 0.0, 0.0, p["mu"])
    t = true_to_mean(p["phi"], e) / mean_motion(p["mu"] / p["C"] ** 2, e, p["mu"])
    r, v = integrate_two_body(r0, v0, np.array([t]), p["mu"], rtol=1e-13, atol=1e-13)
    z, vel = complex(r[0, 0], r[0, 1]), complex(v[0, 0], v[0, 1])
    w_true = p["C"] * vel
    q_true = -p["mu"] * z / abs(z) ** 3  # Newton's law at the integrated position
    yprime = vel.imag / vel.real  # the slope of the orbit, dy/dx = ydot/xdot
    w = complex(dt1_position_to_velocity(z, slope_direction(yprime), p["mu"]))
    vprime = np.tan(p["phi"])  # the slope of the velocity circle at phi (eq. 4-37)
    q2 = complex(dt2_velocity_to_acceleration(w, slope_direction(vprime), p["mu"]))
    q3 = complex(dt3_position_to_acceleration(z, p["mu"]))
    u, vv = w.real, w.imag
    printed = (vv - u * vprime) ** 2 / (p["mu"] * (1 + vprime**2) ** 1.5) * (-1 - 1j * vprime)
    agreement = max(abs(w - w_true), abs(q2 - q_true), abs(q3 - q_true))
    return comparison(
        "altman:example:direct-transforms",
        {
            "t": float(t),
            "x": z.real,
            "y": z.imag,
            "y'": float(yprime),
            "u": u,
            "v": vv,
            "v'": float(vprime),
            "ell": q2.real,
            "d": q2.imag,
        },
        {},
        {},
        "the report prints no numbers; DT1, DT2 and DT3 agree with the integrated state "
        "(DOP853, rtol = atol = 1e-13) to the 'agreement' entry",
        agreement=float(agreement),
        printed_dt2_over_q=float(np.round((printed / q_true).real, 12)),
    )


register(
    "altman:example:direct-transforms",
    "Altman 4.3: DT1, DT2, DT3 at one point of O1 (phi = 2.5), and the printed DT2's sign",
    2287,
    direct_transforms_example,
)
