"""Culp (1966), III.b: the sample multiple-impulse maneuver, recomputed.

Culp runs the construction of II.g once, from orbit a and a first impulse, and prints every
intermediate number, eqs. (54)-(74). He integrated the rate equations (40), (41), (43) with
Euler steps of .001 in u and read the corner at b off his Figures 17e-17f and 20. The
recomputation runs the construction of :mod:`hodolib.busemann.multiple_impulse` with the
same Euler steps and with the exact orbit after each finite impulse; and, for the orbit at
d, also from Culp's own printed inputs (57), (60), (61), (62), the way he computed it.
"""

import functools
from typing import NamedTuple

import numpy as np

from hodolib.busemann import multiple_impulse as mi
from hodolib.busemann import orbit_variation as ov
from hodolib.examples.registry import comparison, register

__all__ = [
    "FIGURE_READING",
    "FORMED_FROM",
    "ORBIT_D_INPUTS",
    "READ_OFF_FIGURES",
    "SAMPLE_MANEUVER_INPUT",
    "SAMPLE_MANEUVER_PARTS",
    "SAMPLE_MANEUVER_PRINTED",
    "Printed",
    "orbit_d",
    "orbit_d_from_printed_inputs",
    "sample_maneuver",
    "sample_maneuver_part",
    "sample_maneuver_values",
]


class Printed(NamedTuple):
    """A number as the report prints it."""

    #: The value.
    value: float
    #: Decimals printed (0 for whole degrees).
    decimals: int
    #: The report's equation number.
    equation: str
    #: Line of the seed text (``001_afc19dcc488a5920.txt``) where it is printed.
    line: int


#: Culp (1966), III.b, eqs. (56)-(74) as printed. Angles in degrees, u in units of
#: (μ/L)^(1/2), ℓ in units of L = ℓa.
SAMPLE_MANEUVER_PRINTED = {
    "delta_u_1": Printed(0.437, 3, "56", 837),
    "e_b": Printed(0.523, 3, "57", 841),
    "ell_b": Printed(2.000, 3, "57", 843),
    "theta_1b": Printed(80.0, 0, "58", 848),
    "delta_beta_1": Printed(70.0, 0, "59", 852),
    "theta_2b": Printed(-138.0, 0, "60", 860),  # read off Figure 20
    "psi_2": Printed(172.0, 0, "61", 864),  # read off Figures 17e-17f
    "delta_u_2d": Printed(0.450, 3, "62", 878),
    "e_d": Printed(0.920, 3, "63", 882),
    "ell_d": Printed(1.343, 3, "63", 884),
    "theta_2d": Printed(-173.0, 0, "64", 889),
    "delta_beta_2": Printed(35.0, 0, "65", 893),
    "delta_beta_12d": Printed(105.0, 0, "66", 897),
    "theta_3d": Printed(-24.0, 0, "67", 901),  # read off Figures 19 and 17i
    "psi_3": Printed(174.0, 0, "67", 903),
    "min_esc_a": Printed(0.334, 3, "68", 908),
    "delta_u_2c": Printed(0.134, 3, "69", 918),
    "min_esc_c": Printed(0.237, 3, "70", 922),
    "delta_u_ac": Printed(0.571, 3, "71", 928),
    "e_c": Printed(0.654, 3, "72", 932),
    "ell_c": Printed(1.683, 3, "72", 934),
    "theta_2c": Printed(-155.5, 1, "73", 939),
    "delta_beta_12c": Printed(87.5, 1, "74", 943),
}

#: Values Culp read off his Figures 17, 19 and 20 by eye -- they carry a reading error on top
#: of the printed rounding, one degree (a curve read between grid lines, interpolated
#: between two panels of Figure 17 for e = .523).
READ_OFF_FIGURES = ("theta_2b", "psi_2", "theta_3d", "psi_3")
FIGURE_READING = 1.0

#: Printed values that Culp formed from other printed (rounded) values -- the rotation during
#: the second impulse as the difference of the printed positions, θ* = θ + β being fixed
#: (-138 - (-173) = 35, -138 - (-155.5) = 17.5), and the totals as sums (70 + 35 = 105,
#: 70 + 17.5 = 87.5, .437 + .134 = .571). Each carries the rounding of its ingredients.
FORMED_FROM = {
    "delta_beta_2": ("theta_2b", "theta_2d"),
    "delta_beta_12d": ("delta_beta_1", "theta_2b", "theta_2d"),
    "delta_beta_12c": ("delta_beta_1", "theta_2b", "theta_2c"),
    "delta_u_ac": ("delta_u_1", "delta_u_2c"),
}

#: The printed numbers from which Culp computed the orbit at d -- the second impulse starts
#: on orbit b (57) at the corner (60), (61) he read off his figures ("the second impulse is
#: started with the position and direction given by equations (60) and (61)") and runs
#: for (62).
ORBIT_D_INPUTS = ("e_b", "ell_b", "theta_2b", "psi_2", "delta_u_2d")
_ORBIT_D = ("e_d", "ell_d", "theta_2d")

#: Culp's inputs, eqs. (54)-(55) -- orbit a and the first impulse; L = ℓa.
SAMPLE_MANEUVER_INPUT = {"e": 0.6, "ell": 1.0, "theta_deg": 150.0, "psi_star_deg": 10.0}

#: The examples of III.b -- catalogue id to (seed line, description, printed keys).
SAMPLE_MANEUVER_PARTS = {
    "culp:example:sample-maneuver": (
        815,
        "Culp III.b, eqs. (56)-(74): the whole sample multiple-impulse maneuver",
        tuple(SAMPLE_MANEUVER_PRINTED),
    ),
    "culp:example:sample-maneuver-impulse-1": (
        817,
        "Culp III.b, eqs. (56)-(59): the first impulse, a to b",
        ("delta_u_1", "e_b", "ell_b", "theta_1b", "delta_beta_1"),
    ),
    "culp:example:sample-maneuver-corner": (
        858,
        "Culp III.b, eqs. (60)-(61): the corner at b, read off Figures 20 and 17e-17f",
        ("theta_2b", "psi_2"),
    ),
    "culp:example:sample-maneuver-impulse-2": (
        872,
        "Culp III.b, eqs. (62)-(67): the second impulse, b to d, and the next corner",
        (
            "delta_u_2d",
            "e_d",
            "ell_d",
            "theta_2d",
            "delta_beta_2",
            "delta_beta_12d",
            "theta_3d",
            "psi_3",
        ),
    ),
    "culp:example:sample-maneuver-four-impulse": (
        906,
        "Culp III.b, eqs. (68)-(74): the four-impulse competitor and the point c",
        (
            "min_esc_a",
            "delta_u_2c",
            "min_esc_c",
            "delta_u_ac",
            "e_c",
            "ell_c",
            "theta_2c",
            "delta_beta_12c",
        ),
    ),
}


def _deg(x):
    return float(np.degrees(np.angle(np.exp(1j * float(x)))))


def _half_unit(key):
    return 0.5 * 10.0 ** -SAMPLE_MANEUVER_PRINTED[key].decimals


@functools.cache
def sample_maneuver(method="euler", step=1e-3):
    """Culp's sample maneuver (III.b): the construction of II.g from his orbit a and impulse.

    Parameters
    ----------
    method : {"euler", "exact"}, optional
        Euler's steps of ``step`` in u (the thesis's scheme) or the exact orbit after each
        finite impulse (:func:`hodolib.busemann.multiple_impulse.follow_impulse`).
    step : float, optional
        Euler step in u.

    Returns
    -------
    hodolib.busemann.multiple_impulse.Maneuver
        Two impulses, cached: repeated calls return the same object.

    Examples
    --------
    >>> [arc.end for arc in sample_maneuver("exact").arcs]
    ['mantle', 'bottom']
    """
    inp = SAMPLE_MANEUVER_INPUT
    return mi.multiple_impulse_maneuver(
        inp["e"],
        inp["ell"],
        np.radians(inp["theta_deg"]),
        np.radians(inp["psi_star_deg"]),
        length_unit=inp["ell"],
        method=method,
        step=step,
        max_impulses=2,
    )


@functools.cache
def _values(method, step):
    inp = SAMPLE_MANEUVER_INPUT
    m = sample_maneuver(method, step)
    one, two = m.arcs
    _, u_c, e_c, ell_c, theta_c, beta_c = m.overtaken
    turn_1 = float(np.degrees(one.beta[-1] - one.beta[0]))
    turn_2 = float(np.degrees(two.beta[-1] - two.beta[0]))
    return {
        "delta_u_1": float(one.u[-1]),
        "e_b": float(one.e[-1]),
        "ell_b": float(one.ell[-1]),
        "theta_1b": _deg(one.theta[-1]),
        "delta_beta_1": turn_1,
        "theta_2b": _deg(m.corners[0].theta),
        "psi_2": _deg(m.corners[0].psi_star),
        "delta_u_2d": float(two.u[-1]),
        "e_d": float(two.e[-1]),
        "ell_d": float(two.ell[-1]),
        "theta_2d": _deg(two.theta[-1]),
        "delta_beta_2": turn_2,
        "delta_beta_12d": turn_1 + turn_2,
        "theta_3d": _deg(m.corners[1].theta),
        "psi_3": _deg(m.corners[1].psi_star),
        "min_esc_a": float(mi.minimum_escape_impulse(inp["e"], inp["ell"], length_unit=inp["ell"])),
        "delta_u_2c": u_c,
        "min_esc_c": float(mi.minimum_escape_impulse(e_c, ell_c, length_unit=inp["ell"])),
        "delta_u_ac": float(one.u[-1]) + u_c,
        "e_c": e_c,
        "ell_c": ell_c,
        "theta_2c": _deg(theta_c),
        "delta_beta_12c": float(np.degrees(beta_c - one.beta[0])),
    }


def sample_maneuver_values(method="euler", step=1e-3):
    """Culp's sample maneuver (III.b) by the construction of II.g, in his quantities.

    Parameters
    ----------
    method : {"euler", "exact"}, optional
        Euler's steps of ``step`` in u (the thesis's scheme) or the exact orbit after each
        finite impulse (:func:`hodolib.busemann.multiple_impulse.follow_impulse`).
    step : float, optional
        Euler step in u.

    Returns
    -------
    dict
        The keys of :data:`SAMPLE_MANEUVER_PRINTED`, floats (angles in degrees); a copy.

    Examples
    --------
    >>> v = sample_maneuver_values("exact")
    >>> round(v["delta_u_1"], 3), round(v["e_b"], 3), round(v["delta_u_ac"], 3)
    (0.434, 0.522, 0.572)
    """
    return dict(_values(method, step))


def orbit_d(inputs, method="exact"):
    """The orbit at the end of the second impulse, from given values of Culp's inputs.

    Parameters
    ----------
    inputs : dict
        The keys of :data:`ORBIT_D_INPUTS`: orbit b (``e_b``, ``ell_b``), the corner
        (``theta_2b``, ``psi_2``, degrees) and the magnitude ``delta_u_2d``; arrays
        broadcast.
    method : {"exact", "euler"}
        The finite impulse at once (:func:`hodolib.busemann.orbit_variation.impulse_exact`)
        or Culp's Euler steps of .001
        (:func:`hodolib.busemann.orbit_variation.integrate_impulse`).

    Returns
    -------
    dict
        ``e_d``, ``ell_d``, ``theta_2d`` (degrees, in (-180, 180]).

    Examples
    --------
    >>> inputs = {k: SAMPLE_MANEUVER_PRINTED[k].value for k in ORBIT_D_INPUTS}
    >>> d = orbit_d(inputs)
    >>> round(float(d["e_d"]), 4), round(float(d["ell_d"]), 4), round(float(d["theta_2d"]), 2)
    (0.9192, 1.3439, -172.98)
    """
    if method not in ("exact", "euler"):
        raise ValueError(f"method must be 'exact' or 'euler'; got {method!r}")
    e, ell, theta, psi, du = (np.asarray(inputs[k], dtype=float) for k in ORBIT_D_INPUTS)
    args = (e, ell, np.radians(theta), np.radians(psi), du)
    if method == "exact":
        out = ov.impulse_exact(*args)
    else:
        out = ov.integrate_impulse(*args, method="euler", step=1e-3)
    return {
        "e_d": out.e,
        "ell_d": out.ell,
        "theta_2d": np.degrees(np.angle(np.exp(1j * np.asarray(out.theta)))),
    }


def _input_spread(key):
    """Half a unit of a printed input, and the reading of a figure where it was read."""
    return _half_unit(key), FIGURE_READING if key in READ_OFF_FIGURES else 0.0


@functools.cache
def _orbit_d_sensitivity():
    """|d(e_d, ℓ_d, θ_2,d) / d input| times each input's half unit and reading, from central
    differences of the exact finite impulse at the printed inputs."""
    printed = {k: SAMPLE_MANEUVER_PRINTED[k].value for k in ORBIT_D_INPUTS}
    rounding = {q: 0.0 for q in _ORBIT_D}
    reading = {q: 0.0 for q in _ORBIT_D}
    for k in ORBIT_D_INPUTS:
        half, read = _input_spread(k)
        h = half
        up, down = dict(printed), dict(printed)
        up[k] += h
        down[k] -= h
        hi, lo = orbit_d(up, "exact"), orbit_d(down, "exact")
        for q in _ORBIT_D:
            slope = abs(float(hi[q] - lo[q])) / (2.0 * h)
            rounding[q] += slope * half
            reading[q] += slope * read
    return rounding, reading


def orbit_d_from_printed_inputs():
    """The orbit at d, eqs. (63)-(64), recomputed from Culp's printed inputs.

    Culp started the second impulse on orbit b (57) at the corner (60), (61) he read off his
    figures and ran it for (62), Δu = .450. The same impulse is applied here by his scheme
    (Euler steps of .001, :func:`hodolib.busemann.orbit_variation.integrate_impulse`) and
    exactly (:func:`hodolib.busemann.orbit_variation.impulse_exact`).

    The tolerance is half a unit of the printed result, plus the rounding of the five
    printed inputs propagated to first order (their half units times the sensitivities, by
    central differences of the exact impulse), plus the spread between the two schemes.

    Returns
    -------
    dict
        ``computed`` (``{"euler": ..., "exact": ...}``, keys ``e_d``, ``ell_d``,
        ``theta_2d``), ``printed``, ``difference`` (of the Euler scheme), ``tolerance``,
        ``within_tolerance``, ``propagated_rounding`` (the inputs' share of the tolerance)
        and ``inputs`` (the printed inputs used).

    Examples
    --------
    >>> out = orbit_d_from_printed_inputs()
    >>> round(out["computed"]["exact"]["e_d"], 4), out["printed"]["e_d"]
    (0.9192, 0.92)
    >>> out["within_tolerance"]
    {'e_d': True, 'ell_d': True, 'theta_2d': True}
    """
    inputs = {k: SAMPLE_MANEUVER_PRINTED[k].value for k in ORBIT_D_INPUTS}
    computed = {m: {q: float(v) for q, v in orbit_d(inputs, m).items()} for m in ("euler", "exact")}
    printed = {q: SAMPLE_MANEUVER_PRINTED[q].value for q in _ORBIT_D}
    rounding, _ = _orbit_d_sensitivity()
    tolerance = {
        q: _half_unit(q) + rounding[q] + abs(computed["euler"][q] - computed["exact"][q])
        for q in _ORBIT_D
    }
    difference = {q: computed["euler"][q] - printed[q] for q in _ORBIT_D}
    return {
        "computed": computed,
        "printed": printed,
        "difference": difference,
        "tolerance": {
            "value": tolerance,
            "reason": "half a unit of the printed (63), (64); the half units of the printed "
            "inputs (57), (60), (61), (62) propagated to first order; the spread between "
            "Culp's Euler steps of .001 and the exact impulse",
        },
        "within_tolerance": {q: abs(difference[q]) <= tolerance[q] for q in _ORBIT_D},
        "propagated_rounding": rounding,
        "inputs": inputs,
    }


def _tolerances(keys, euler, exact):
    rounding_d, reading_d = _orbit_d_sensitivity()
    tolerance = {}
    for k in keys:
        half_unit = sum(_half_unit(j) for j in FORMED_FROM.get(k, (k,)))
        reading = FIGURE_READING if k in READ_OFF_FIGURES else 0.0
        # Culp computed the orbit at d from his read corner (60), (61), not from the corner
        # the construction computes: their difference, bounded by the reading and rounding
        # of those inputs, moves d.
        corner = rounding_d[k] + reading_d[k] if k in _ORBIT_D else 0.0
        tolerance[k] = half_unit + reading + corner + abs(euler[k] - exact[k])
    return tolerance


def sample_maneuver_part(item_id):
    """One of the examples of III.b (:data:`SAMPLE_MANEUVER_PARTS`), recomputed.

    The Euler construction (Culp's scheme) is compared with the print; the exact one is
    shown beside it. Tolerance: half a unit in the last printed digit (summed over the
    printed values a printed sum or difference was formed from), plus the discretisation
    error of the Euler steps (``|euler - exact|``: another first-order implementation may
    differ from this one by as much), plus one degree for a value read off a figure, plus,
    for the orbit at d, the reading and rounding of the corner (60), (61) and of (57), (62)
    propagated through the impulse (Culp computed d from his read corner). The orbit at d
    is also recomputed from the printed inputs (:func:`orbit_d_from_printed_inputs`),
    under the key ``from_printed_inputs``.

    Examples
    --------
    >>> out = sample_maneuver_part("culp:example:sample-maneuver-corner")
    >>> out["printed"], round(out["computed"]["exact"]["theta_2b"], 1)
    ({'theta_2b': -138.0, 'psi_2': 172.0}, -137.6)
    """
    _, _, keys = SAMPLE_MANEUVER_PARTS[item_id]
    euler, exact = _values("euler", 1e-3), _values("exact", 1e-3)
    extra = {}
    if "e_d" in keys:
        extra["from_printed_inputs"] = orbit_d_from_printed_inputs()
    return comparison(
        item_id,
        {"euler": {k: euler[k] for k in keys}, "exact": {k: exact[k] for k in keys}},
        {k: SAMPLE_MANEUVER_PRINTED[k].value for k in keys},
        _tolerances(keys, euler, exact),
        "half a unit in the last printed digit (summed over the printed values a printed sum "
        "or difference was formed from), plus the discretisation error of Culp's Euler steps "
        "of .001 in u (|euler - exact|: a first-order scheme, so another implementation of it "
        f"may differ from this one by as much), plus {FIGURE_READING}° for a value read off a "
        "figure, plus, for the orbit at d, the reading and rounding of the corner (60), (61) "
        "and of (57), (62) propagated through the impulse",
        compared="euler",
        printed_lines={k: SAMPLE_MANEUVER_PRINTED[k].line for k in keys},
        **extra,
    )


for _id, (_line, _description, _) in SAMPLE_MANEUVER_PARTS.items():
    register(_id, _description, _line, functools.partial(sample_maneuver_part, _id))
