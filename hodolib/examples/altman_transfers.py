"""Altman, Section 8.5: a family of powered transfers, a worked example of the book's own.

The report proposes, without numbers, that the flight time of a powered transfer is
least for the longest acceleration hodograph and its fuel least for the least area 1FF'
between the powered hodograph and the initial one. This example computes the family the
book uses to explore that: from the perigee of the orbit C = 1, R = 0.4 (N8.1), constant
thrust at an angle gamma above the local horizon (exhaust speed 2), three thrust levels
and seven angles, each flight stopped after the central angle 1.5 rad
(:func:`hodolib.hodograph.field_variations.constant_angle_transfer`). The report prints
no number, so ``printed`` is empty.
"""

import numpy as np

from hodolib.examples.registry import comparison, register
from hodolib.hodograph.field_variations import constant_angle_transfer

__all__ = ["FAMILY", "transfer_family", "transfer_family_example"]

#: The family, by initial hodograph state, thrust levels, angles, central angle, exhaust speed.
FAMILY = dict(
    C=1.0,
    R=0.4,
    Psi=0.0,
    phi=0.0,
    thrusts=(0.01, 0.02, 0.04),
    gammas=(-1.2, -0.8, -0.4, 0.0, 0.4, 0.8, 1.2),
    dnu=1.5,
    V_e=2.0,
)


def transfer_family(family=FAMILY, samples=201):
    """Every member's measures: arrays ``thrust, gamma, dt, dv, length, area``, and flights.

    Examples
    --------
    >>> fam = transfer_family(dict(FAMILY, thrusts=(0.02,), gammas=(0.0, 0.4)), samples=51)
    >>> bool(fam["dt"][0] < fam["dt"][1])
    True
    """
    f = family
    rows, flights = [], []
    for thrust in f["thrusts"]:
        for gamma in f["gammas"]:
            out = constant_angle_transfer(
                f["C"],
                f["R"],
                f["Psi"],
                f["phi"],
                thrust,
                gamma,
                f["dnu"],
                V_e=f["V_e"],
                samples=samples,
            )
            rows.append((thrust, gamma, out["dt"], out["dv"], out["length"], out["area"]))
            flights.append(out)
    cols = np.array(rows)
    names = ("thrust", "gamma", "dt", "dv", "length", "area")
    result = {n: cols[:, i] for i, n in enumerate(names)}
    result["flights"] = flights
    return result


def transfer_family_example():
    """The family's table, and at each thrust level the members of least time and fuel.

    Examples
    --------
    >>> out = transfer_family_example()  # doctest: +SKIP
    """
    fam = transfer_family()
    best = {}
    for thrust in FAMILY["thrusts"]:
        sel = fam["thrust"] == thrust
        g = fam["gamma"][sel]
        for what, pick in (
            ("least dt", np.argmin(fam["dt"][sel])),
            ("longest hodograph", np.argmax(fam["length"][sel])),
            ("least dv", np.argmin(fam["dv"][sel])),
            ("least area", np.argmin(fam["area"][sel])),
        ):
            best[f"gamma of {what}, T = {thrust:g}"] = float(g[pick])
    table = {
        k: [float(x) for x in fam[k]] for k in ("thrust", "gamma", "dt", "dv", "length", "area")
    }
    table["m_final"] = [float(f["m"][-1]) for f in fam["flights"]]
    return comparison(
        "altman:example:transfer-family",
        best,
        {},
        {},
        "the report prints no numbers; flights by DOP853 at 1e-11, measures by Simpson's rule",
        table=table,
    )


register(
    "altman:example:transfer-family",
    "Altman 8.5: flight time, fuel, hodograph length and area 1FF' over a transfer family",
    4888,
    transfer_family_example,
)
