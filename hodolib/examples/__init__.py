"""The reports' worked examples, recomputed, next to the numbers the reports print.

Each example is registered under its catalogue id and returns a dictionary with

``computed``
    the quantities recomputed by :mod:`hodolib` (for an example computed in the report with
    an approximate scheme, one set per scheme, e.g. ``"euler"`` and ``"exact"``);
``printed``
    the numbers as the report prints them (the reference, typed from the report);
``difference``
    ``computed - printed``, of the same structure as ``computed``;
``tolerance``
    the agreement to expect, with its reasons (see each example).

Run ``python -m hodolib.examples ID`` to print one as JSON, ``--list`` for the ids.
"""

import argparse
import functools
import json
import sys

import numpy as np

from hodolib.busemann import multiple_impulse as mi
from hodolib.relative import intercept, thrusting

__all__ = [
    "EXAMPLES",
    "SAMPLE_MANEUVER_PRINTED",
    "example",
    "sample_maneuver",
    "sample_maneuver_values",
]

#: Culp (1966), III.b, eqs. (56)-(74): value and number of decimals printed. Angles in
#: degrees, u in units of (μ/L)^(1/2), ℓ in units of L = ℓa.
SAMPLE_MANEUVER_PRINTED = {
    "delta_u_1": (0.437, 3),  # (56)
    "e_b": (0.523, 3),  # (57)
    "ell_b": (2.000, 3),  # (57)
    "theta_1b": (80.0, 0),  # (58)
    "delta_beta_1": (70.0, 0),  # (59)
    "theta_2b": (-138.0, 0),  # (60), read off Figure 20
    "psi_2": (172.0, 0),  # (61), read off Figures 17e-17f
    "delta_u_2d": (0.450, 3),  # (62)
    "e_d": (0.920, 3),  # (63)
    "ell_d": (1.343, 3),  # (63)
    "theta_2d": (-173.0, 0),  # (64)
    "delta_beta_2": (35.0, 0),  # (65)
    "delta_beta_12d": (105.0, 0),  # (66)
    "theta_3d": (-24.0, 0),  # (67), read off Figures 19 and 17i
    "psi_3": (174.0, 0),  # (67)
    "min_esc_a": (0.334, 3),  # (68)
    "delta_u_2c": (0.134, 3),  # (69)
    "min_esc_c": (0.237, 3),  # (70)
    "delta_u_ac": (0.571, 3),  # (71)
    "e_c": (0.654, 3),  # (72)
    "ell_c": (1.683, 3),  # (72)
    "theta_2c": (-155.5, 1),  # (73)
    "delta_beta_12c": (87.5, 1),  # (74)
}

#: Values Culp read off his Figures 17, 19 and 20 by eye: they carry a reading error on top
#: of the printed rounding, one degree (a curve read between grid lines, interpolated
#: between two panels of Figure 17 for e = .523).
READ_OFF_FIGURES = ("theta_2b", "psi_2", "theta_3d", "psi_3")
FIGURE_READING = 1.0

#: Printed values that Culp formed from other printed (rounded) values: the rotation during
#: the second impulse as the difference of the printed positions, θ* = θ + β being fixed
#: (-138 - (-173) = 35, -138 - (-155.5) = 17.5), and the totals as sums (70 + 35 = 105,
#: 70 + 17.5 = 87.5, .437 + .134 = .571). Each carries the rounding of its ingredients.
FORMED_FROM = {
    "delta_beta_2": ("theta_2b", "theta_2d"),
    "delta_beta_12d": ("delta_beta_1", "theta_2b", "theta_2d"),
    "delta_beta_12c": ("delta_beta_1", "theta_2b", "theta_2c"),
    "delta_u_ac": ("delta_u_1", "delta_u_2c"),
}

#: Culp's inputs, eqs. (54)-(55): orbit a and the first impulse; L = ℓa.
SAMPLE_MANEUVER_INPUT = {"e": 0.6, "ell": 1.0, "theta_deg": 150.0, "psi_star_deg": 10.0}


def _deg(x):
    return float(np.degrees(np.angle(np.exp(1j * float(x)))))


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
        The keys of :data:`SAMPLE_MANEUVER_PRINTED`, floats (angles in degrees).

    Examples
    --------
    >>> v = sample_maneuver_values("exact")
    >>> round(v["delta_u_1"], 3), round(v["e_b"], 3), round(v["delta_u_ac"], 3)
    (0.434, 0.522, 0.572)
    """
    inp = SAMPLE_MANEUVER_INPUT
    m = sample_maneuver(method, step)
    one, two = m.arcs
    _, u_c, e_c, ell_c, theta_c, beta_c = m.overtaken
    turn_1 = float(np.degrees(one.beta[-1] - one.beta[0]))
    turn_2 = float(np.degrees(two.beta[-1] - two.beta[0]))
    esc_c = float(mi.minimum_escape_impulse(e_c, ell_c, length_unit=inp["ell"]))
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
        "min_esc_c": esc_c,
        "delta_u_ac": float(one.u[-1]) + u_c,
        "e_c": e_c,
        "ell_c": ell_c,
        "theta_2c": _deg(theta_c),
        "delta_beta_12c": float(np.degrees(beta_c - one.beta[0])),
    }


def _half_unit(key):
    return 0.5 * 10.0 ** -SAMPLE_MANEUVER_PRINTED[key][1]


def _sample_maneuver(keys):
    euler, exact = sample_maneuver_values("euler"), sample_maneuver_values("exact")
    printed = {k: SAMPLE_MANEUVER_PRINTED[k][0] for k in keys}
    tolerance = {}
    for k in keys:
        half_unit = sum(_half_unit(j) for j in FORMED_FROM.get(k, (k,)))
        reading = FIGURE_READING if k in READ_OFF_FIGURES else 0.0
        tolerance[k] = half_unit + reading + abs(euler[k] - exact[k])
    return {
        "computed": {"euler": {k: euler[k] for k in keys}, "exact": {k: exact[k] for k in keys}},
        "printed": printed,
        "difference": {
            "euler": {k: euler[k] - printed[k] for k in keys},
            "exact": {k: exact[k] - printed[k] for k in keys},
        },
        "tolerance": {
            "value": tolerance,
            "reason": (
                "half a unit in the last printed digit (summed over the printed values a "
                "printed sum or difference was formed from), plus the discretisation error of "
                "Culp's Euler steps of .001 in u (|euler - exact|: a first-order scheme, so "
                "another implementation of it may differ from this one by as much), plus "
                f"{FIGURE_READING}° for a value read off a figure by eye"
            ),
        },
    }


_PARTS = {
    "culp:example:sample-maneuver": tuple(SAMPLE_MANEUVER_PRINTED),
    "culp:example:sample-maneuver-impulse-1": (
        "delta_u_1",
        "e_b",
        "ell_b",
        "theta_1b",
        "delta_beta_1",
    ),
    "culp:example:sample-maneuver-corner": ("theta_2b", "psi_2"),
    "culp:example:sample-maneuver-impulse-2": (
        "delta_u_2d",
        "e_d",
        "ell_d",
        "theta_2d",
        "delta_beta_2",
        "delta_beta_12d",
        "theta_3d",
        "psi_3",
    ),
    "culp:example:sample-maneuver-four-impulse": (
        "min_esc_a",
        "delta_u_2c",
        "min_esc_c",
        "delta_u_ac",
        "e_c",
        "ell_c",
        "theta_2c",
        "delta_beta_12c",
    ),
}

_EADES_III = {
    "III.4-ex-I": intercept.example_radial_impulse,
    "III.4-ex-II": intercept.example_along_track_impulse,
    "III.4-ex-III": intercept.example_in_plane_impulse,
    "III.4-ex-III-numerical-check": intercept.example_numerical_check,
    "III.4-ex-IV": intercept.example_radial_out_of_plane_impulse,
    "III.4-ex-V": intercept.example_along_track_out_of_plane_impulse,
    "III.4-ex-VI": intercept.example_stop_and_release,
    **{
        f"table-III.1-case-{k:02d}": getattr(intercept, f"example_table_case_{k:02d}")
        for k in range(1, 16)
    },
}

_EADES_V = {
    "V.5.2-tau-xi": thrusting.example_tau_xi,
    "V.5.3-tau-eta": thrusting.example_tau_eta,
    "V.5.4-tau-xi-eta": thrusting.example_tau_xi_eta,
    "V.5.5-tau-xi-zeta": thrusting.example_tau_xi_zeta,
    "V.5.6-tau-eta-zeta": thrusting.example_tau_eta_zeta,
    "V.5.7-tau-all": thrusting.example_tau_all,
}

#: The registry, catalogue id to the function returning the example's dictionary.
EXAMPLES = {key: functools.partial(_sample_maneuver, keys) for key, keys in _PARTS.items()}
EXAMPLES.update({f"eades:example:{key}": fn for key, fn in {**_EADES_III, **_EADES_V}.items()})


def example(item_id):
    """Recompute one worked example.

    Parameters
    ----------
    item_id : str
        A catalogue id among :data:`EXAMPLES`.

    Returns
    -------
    dict
        ``computed``, ``printed``, ``difference`` and ``tolerance``.

    Raises
    ------
    ValueError
        For an id that is not a registered example.

    Examples
    --------
    >>> out = example("culp:example:sample-maneuver-corner")
    >>> out["printed"], round(out["computed"]["exact"]["theta_2b"], 1)
    ({'theta_2b': -138.0, 'psi_2': 172.0}, -137.6)
    >>> example("culp:example:nothing")
    Traceback (most recent call last):
    ...
    ValueError: no worked example 'culp:example:nothing'; available: culp:example:...
    """
    if item_id not in EXAMPLES:
        raise ValueError(f"no worked example {item_id!r}; available: {', '.join(sorted(EXAMPLES))}")
    return EXAMPLES[item_id]()


def main(argv=None):
    """Command line: print a worked example as JSON (exit code 2 for an unknown id)."""
    parser = argparse.ArgumentParser(
        prog="python -m hodolib.examples", description="Recompute a report's worked example."
    )
    parser.add_argument("id", nargs="?", help="catalogue id, e.g. culp:example:sample-maneuver")
    parser.add_argument("--list", action="store_true", help="list the available examples")
    args = parser.parse_args(argv)
    if args.list:
        print("\n".join(sorted(EXAMPLES)))
        return 0
    if args.id is None:
        parser.print_usage(sys.stderr)
        print("error: give an example id or --list", file=sys.stderr)
        return 2
    try:
        out = example(args.id)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(json.dumps(out, indent=2, sort_keys=True))
    return 0
