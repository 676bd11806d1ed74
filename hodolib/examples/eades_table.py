"""Eades (1972), Table III.1: the small-arc intercept approximation, recomputed row by row.

Eades compares the small-arc intercept velocity (III.28) with "numerical evaluations" in 15
cases: for each the interceptor's eccentricity, the initial relative position, the
differences between the numerical and the approximate intercept speeds (and as
percentages), the transfer time t*, the transfer arc and the initial range. He does not
say how the cases were set up. The reconstruction here reproduces them:

- the target is on a circular orbit of radius ``r_T``; the interceptor, on a coplanar Kepler
  orbit of the printed eccentricity, meets it on that circle at t* (at its perigee for
  e = 0.002, its apogee for e = 0.005, 240° past perigee otherwise);
- ``(x_0, y_0)`` is its relative position t* earlier; the "numerical" intercept velocity is
  its exact relative velocity there, the approximate one (III.28) at that position;
- one parameter, ``r_T``, is fitted to the 15 printed initial positions with the printed
  t* (least absolute deviations, robust to a row whose t* is off).

A row is then read as one interceptor: the t* that reproduces the row's printed position is
fitted, and every other entry is recomputed at that t*. Where the fitted t* differs from the
printed one beyond the printed t*'s rounding, t* is the row's inconsistent entry; where it
does not and another entry is not reproduced, that entry is.
"""

import copy
import functools
import re

import numpy as np

from hodolib.examples.registry import comparison, register
from hodolib.relative import intercept as ic
from hodolib.relative import motion as rm
from hodolib.twobody import conics

__all__ = [
    "COLUMNS",
    "MU_EARTH",
    "PRINTED_ROWS",
    "RANGE_NOT_COMPARED",
    "SPEED_PRECISION",
    "TABLE_ERRATA",
    "half_unit",
    "printed_number",
    "printed_row",
    "recompute_row",
    "t_star_for",
    "table_case",
    "table_iii_1",
]

#: Gravitational parameter of the Earth, km^3/s^2.
MU_EARTH = 398600.4418

#: Column names, in the order of the printed table -- eccentricity, x_0 (m), y_0 (m),
#: delta x dot_0* (m/s), error (%), delta y dot_0* (m/s), error (%), t* (s), transfer arc
#: (deg), r_r0 (km).
COLUMNS = (
    "eccentricity",
    "x_0",
    "y_0",
    "delta_x_dot",
    "error_x_percent",
    "delta_y_dot",
    "error_y_percent",
    "t_star",
    "transfer_arc_deg",
    "r_r0_km",
)

#: Table III.1 as printed (seed ``002_5286e9ca87a33dde.txt``) -- the line of each row, then
#: its entries as typed from it, in the order of :data:`COLUMNS` (``a b/c`` a mixed
#: fraction, ``e`` a power of ten printed as "x 10^"); the arc is printed in degrees and
#: radians, the degrees kept.
_TABLE_TEXT = """
1293 | .002 | 8.333 | -238.75 | -1.22e-4 | .023 | -3.353e-3 | .046 | 31 1/3 | 2 | .2414
1294 | .002 | 52.048 | -594.361 | -2.134e-3 | .154 | -1.9202e-2 | .26 | 75 1/3 | 5 | .5955
1295 | .002 | 207.801 | -1170.739 | -1.707e-2 | .64 | -7.62e-2 | 1.07 | 156 3/4 | 10 | 1.1909
1296 | .005 | -21.031 | 599.847 | +3.048e-4 | .025 | 7.62e-3 | .041 | 31 1/2 | 2 | .5955
1297 | .005 | -131.247 | 1493.523 | +5.182e-3 | .16 | 4.877e-2 | .26 | 78 2/3 | 5 | 1.497
1298 | .005 | -523.952 | 2941.326 | +4.267e-2 | .64 | 1.938e-1 | 1.08 | 159 1/2 | 10 | 2.993
1299 | .04 | 8382.017 | 2729.489 | -2.316e-1 | .08 | 3.322e-2 | .035 | 31 3/4 | 2 | 8.851
1300 | .04 | 20646.3 | 7935.179 | -1.372 | .54 | 2.134e-1 | .17 | 79 1/2 | 5 | 22.128
1301 | .04 | 40162.67 | 19492.304 | -5.364 | 2.3 | 9.144e-1 | .55 | 159 1/2 | 10 | 44.659
1316 | 0.1 | 21656.39 | 7017.42 | -5.791e-1 | .08 | 9.144e-2 | .035 | 32 1/3 | 2 | 22.692
1317 | 0.1 | 53481.53 | 20536.86 | -3.688 | .57 | 5.486e-1 | .18 | 80 1/2 | 5 | 57.293
1318 | 0.1 | 104430.48 | 50968.76 | -14.204 | 2.4 | 2.377 | .55 | 163 1/2 | 10 | 116.195
1319 | 0.2 | 45871.58 | 14737.41 | -1.25 | .09 | 2.012e-1 | .04 | 33 1/3 | 2 | 48.28
1320 | 0.2 | 113821.08 | 43656.9 | -8.23 | .62 | 1.219 | .18 | 84 | 5 | 121.99
1321 | 0.2 | 223806.86 | 110414.33 | -39.014 | 3.2 | 1.219 | .13 | 171 | 11 | 249.45
"""

#: The rows -- ``(seed line, entry texts...)``, parsed from the table as printed.
PRINTED_ROWS = tuple(
    (int(cells[0]), *cells[1:])
    for cells in ([c.strip() for c in line.split("|")] for line in _TABLE_TEXT.strip().splitlines())
)

#: Allowance for the report's numerical intercept speeds, relative to the interceptor's
#: relative speed: four significant figures. The printed differences are differences
#: between those speeds and (III.28); they can be no more precise, and the report states
#: no precision.
SPEED_PRECISION = 1e-4

#: The entries of each row that are not consistent with the rest of it (case number to
#: entry to the finding), with what the row's other entries give instead.
TABLE_ERRATA = {
    2: {
        "t_star": "erratum: the printed t* = 75 1/3 s is inconsistent with the row; its "
        "position, arc and percentages follow from t* = 78.40 s",
    },
    6: {
        "t_star": "erratum: the printed t* = 159 1/2 s (that of case 9) is inconsistent with "
        "the row; its position, arc and percentages follow from t* = 157.34 s",
    },
    11: {
        "t_star": "erratum: the printed t* = 80 1/2 s is inconsistent with the row; its "
        "position, arc and percentages follow from t* = 81.15 s",
        "delta_x_dot": "at the t* of the row's position the printed delta x dot_0* differs by "
        "1.5e-4 of the speed, beyond the four-figure allowance (the percentage is within)",
    },
    14: {
        "delta_x_dot": "erratum: the printed delta x dot_0* = -8.23 m/s is not reproduced "
        "(2.7e-4 of the speed) at the t* that the row's position and printed t* both give",
        "error_x_percent": "erratum: follows the printed delta x dot_0* (.62 % for .597 %)",
    },
    15: {
        "delta_x_dot": "erratum: -39.014 m/s is the difference of an 11.2 deg transfer "
        "(t* = 192 s; the printed arc is 11 deg); the row's position, t* and range are of 10 deg",
        "error_x_percent": "erratum: 3.2 % is -39.014 m/s over the x dot of the row's own 10 deg "
        "transfer, mixing the two",
        "delta_y_dot": "erratum: 1.219 m/s repeats case 14; recomputed 5.02 m/s",
        "error_y_percent": "erratum: .13 % matches neither transfer (.56 % at 10 deg)",
        "transfer_arc_deg": "erratum: the arc of the row's position and t* is 10.0 deg; 11 deg "
        "is that of its delta x dot_0*",
    },
}

#: Why the range column is shown but not compared.
RANGE_NOT_COMPARED = (
    "an open question: in no row is the printed initial range |(x_0, y_0)| of the same row "
    "to its printed digits: they differ by 1e-4 to 1e-2 of it, the small ranges the most; "
    "no reading of the column that reproduces it has been found"
)

_FRACTION = re.compile(r"^([+-]?\d+)(?: (\d+)/(\d+))?$")


def printed_number(text):
    """The value of an entry as printed: a decimal, a power of ten, or a mixed fraction.

    Examples
    --------
    >>> printed_number("31 1/3"), printed_number("-1.22e-4"), printed_number(".046")
    (31.333333333333332, -0.000122, 0.046)
    """
    m = _FRACTION.match(text)
    if m and m.group(2):
        whole, num, den = int(m.group(1)), int(m.group(2)), int(m.group(3))
        return whole + num / den
    return float(text)


def half_unit(text):
    """Half a unit of the last printed digit of an entry (half the step of a fraction).

    Examples
    --------
    >>> half_unit(".046"), half_unit("-1.9202e-2"), half_unit("31 1/3"), half_unit("84")
    (0.0005, 5e-07, 0.16666666666666666, 0.5)
    """
    m = _FRACTION.match(text)
    if m:
        return 0.5 / int(m.group(3)) if m.group(2) else 0.5
    mantissa, _, exponent = text.lower().partition("e")
    decimals = len(mantissa.partition(".")[2])
    return 0.5 * 10.0 ** (int(exponent or 0) - decimals)


def printed_row(case):
    """The printed row of a case (1-15), as numbers keyed by :data:`COLUMNS`.

    Examples
    --------
    >>> printed_row(2)["t_star"]
    75.33333333333333
    """
    if int(case) != case or not 1 <= case <= len(PRINTED_ROWS):
        raise ValueError(f"case must be an integer in 1..{len(PRINTED_ROWS)}; got {case!r}")
    return dict(zip(COLUMNS, map(printed_number, PRINTED_ROWS[case - 1][1:]), strict=True))


def _interceptor_true_anomaly(e):
    # The interceptor meets the target at its perigee (e = 0.002), its apogee (e = 0.005)
    # or 240 deg past perigee (the other cases): the three values that reproduce the table.
    return {0.002: 0.0, 0.005: np.pi}.get(e, 4.0 * np.pi / 3.0)


def _table_case(r_T, e, t_star):
    """Relative state (m, m/s) at t = 0 of an interceptor of eccentricity e that meets the
    circular target at t*, on the target's circle; and the interceptor's arc (deg)."""
    nu = _interceptor_true_anomaly(e)
    p = r_T * (1.0 + e * np.cos(nu))
    # Perigee placed so that the meeting point is on the inertial x axis.
    r_i, v_i = conics.elements_to_state(p, e, 0.0, 0.0, -nu, nu, mu=MU_EARTH)
    r_t, v_t = np.array([r_T, 0.0, 0.0]), np.array([0.0, np.sqrt(MU_EARTH / r_T), 0.0])
    r_i0, v_i0 = conics.propagate_kepler(r_i, v_i, -t_star, mu=MU_EARTH)
    r_t0, v_t0 = conics.propagate_kepler(r_t, v_t, -t_star, mu=MU_EARTH)
    arc = np.degrees(np.arctan2(r_i[1], r_i[0]) - np.arctan2(r_i0[1], r_i0[0]))
    return 1000.0 * rm.inertial_to_rotating(r_i0, v_i0, r_t0, v_t0), float(arc)


def recompute_row(r_T, e, t_star):
    """The entries of a row recomputed for an interceptor of eccentricity ``e`` and a transfer
    time ``t_star`` (s), about a target orbit of radius ``r_T`` (km).

    Returns
    -------
    dict
        The keys of :data:`COLUMNS` (speeds in m/s, positions in m, the arc in degrees, the
        range in km) and ``x_dot_exact``, ``y_dot_exact``, ``x_dot_small_arc``,
        ``y_dot_small_arc``, ``speed``.

    Examples
    --------
    >>> row = recompute_row(6857.77, 0.002, 78.4)
    >>> round(row["transfer_arc_deg"], 2), round(row["error_y_percent"], 3)
    (5.0, 0.257)
    """
    n = np.sqrt(MU_EARTH / r_T**3)
    state, arc = _table_case(r_T, e, t_star)
    approx = ic.small_arc_intercept_velocity(state[:3], t_star, n)
    dx, dy = state[3] - approx[0], state[4] - approx[1]
    return {
        "eccentricity": e,
        "x_0": float(state[0]),
        "y_0": float(state[1]),
        "delta_x_dot": float(dx),
        "error_x_percent": float(100 * abs(dx / state[3])),
        "delta_y_dot": float(dy),
        "error_y_percent": float(100 * abs(dy / state[4])),
        "t_star": float(t_star),
        "transfer_arc_deg": arc,
        "r_r0_km": float(np.hypot(state[0], state[1]) / 1000),
        "x_dot_exact": float(state[3]),
        "y_dot_exact": float(state[4]),
        "x_dot_small_arc": float(approx[0]),
        "y_dot_small_arc": float(approx[1]),
        "speed": float(np.hypot(state[3], state[4])),
    }


def t_star_for(case, key, value):
    """The t* at which an entry of a row, recomputed, takes a given value.

    Parameters
    ----------
    case : int
        1 to 15 (the eccentricity is the row's).
    key : str
        A key of :func:`recompute_row`, monotonic in t* near the row's printed t*.
    value : float
        The value wanted.

    Returns
    -------
    float
        t* (s), found by Brent's method between half and twice the printed t*.

    Examples
    --------
    The printed speed difference of row 15's x column is that of an 11 degree transfer:

    >>> t = t_star_for(15, "delta_x_dot", -39.014)
    >>> round(t), round(recompute_row(table_iii_1()["r_T"], 0.2, t)["transfer_arc_deg"], 1)
    (192, 11.2)
    """
    from scipy.optimize import brentq

    row = printed_row(case)
    r_T = _computed()["r_T"]

    def gap(t):
        return recompute_row(r_T, row["eccentricity"], t)[key] - value

    return float(brentq(gap, 0.5 * row["t_star"], 2.0 * row["t_star"], xtol=1e-10))


def _fit_t_star(r_T, row):
    """The t* whose reconstructed initial position is nearest the row's printed one."""
    from scipy.optimize import minimize_scalar

    target = np.array([row["x_0"], row["y_0"]])

    def miss(t):
        return float(np.hypot(*(_table_case(r_T, row["eccentricity"], t)[0][:2] - target)))

    ts = row["t_star"]
    fit = minimize_scalar(
        miss, bounds=(0.8 * ts, 1.2 * ts), method="bounded", options={"xatol": 1e-9}
    )
    return float(fit.x), miss(fit.x)


@functools.cache
def _computed():
    from scipy.optimize import minimize_scalar

    printed = [printed_row(k) for k in range(1, len(PRINTED_ROWS) + 1)]

    def misfit(r_T):
        total = 0.0
        for p in printed:
            state, _ = _table_case(r_T, p["eccentricity"], p["t_star"])
            # Least absolute deviations: robust to a case whose printed t* is off.
            total += np.hypot(state[0] - p["x_0"], state[1] - p["y_0"]) / np.hypot(
                p["x_0"], p["y_0"]
            )
        return total

    r_T = minimize_scalar(
        misfit, bounds=(6600.0, 7100.0), method="bounded", options={"xatol": 1e-6}
    ).x
    at_printed, at_fitted = [], []
    for p in printed:
        at_printed.append(recompute_row(r_T, p["eccentricity"], p["t_star"]))
        t_fit, residual = _fit_t_star(r_T, p)
        row = recompute_row(r_T, p["eccentricity"], t_fit)
        row["position_residual"] = residual / np.hypot(p["x_0"], p["y_0"])
        at_fitted.append(row)
    return {"r_T": float(r_T), "rows": at_printed, "rows_fitted_t_star": at_fitted}


def table_iii_1():
    """Table III.1 recomputed by the reconstruction (see the module's description).

    Returns
    -------
    dict
        ``r_T`` (km, fitted); ``rows``, for each case the keys of :data:`COLUMNS`
        recomputed with the printed t* (the eccentricity and t* as printed) and
        ``x_dot_exact``, ``y_dot_exact``, ``x_dot_small_arc``, ``y_dot_small_arc``,
        ``speed`` (m/s); and ``rows_fitted_t_star``, the same at the t* fitted to the row's
        printed position, with ``position_residual``, the distance left at that t*
        relative to the printed range. A copy: callers may change it.

    Examples
    --------
    >>> table = table_iii_1()
    >>> round(table["r_T"])
    6858
    >>> round(table["rows"][0]["y_0"], 1), round(table["rows_fitted_t_star"][1]["t_star"], 2)
    (-238.6, 78.4)
    """
    return copy.deepcopy(_computed())


def _tolerances(row, texts):
    speed = row["speed"]
    percent = 100.0 * SPEED_PRECISION * speed
    t = dict(zip(COLUMNS, texts, strict=True))
    return {
        "t_star": half_unit(t["t_star"]),
        "delta_x_dot": SPEED_PRECISION * speed,
        "delta_y_dot": SPEED_PRECISION * speed,
        "error_x_percent": half_unit(t["error_x_percent"]) + percent / abs(row["x_dot_exact"]),
        "error_y_percent": half_unit(t["error_y_percent"]) + percent / abs(row["y_dot_exact"]),
        "transfer_arc_deg": half_unit(t["transfer_arc_deg"]),
    }


_TOLERANCE_REASON = (
    "t*: half the step of the printed fraction; the speed differences: four significant "
    "figures of the report's numerical speeds (1e-4 of the interceptor's relative speed), "
    "the precision they can be held to; the percentages: half a unit of their last printed "
    "digit plus the same allowance as a percentage of the speed component; the arc: half a "
    "degree"
)


def table_case(case):
    """Case ``case`` of Table III.1 (``eades:example:table-III.1-case-NN``), recomputed.

    The row is recomputed at the t* fitted to its printed initial position
    (:func:`table_iii_1`, ``rows_fitted_t_star``): the compared values are t* (the fitted
    against the printed), the speed differences, the percentages and the arc, each with its
    tolerance; the range is shown, not compared (:data:`RANGE_NOT_COMPARED`). The entries
    that the rest of the row does not reproduce are named in ``errata``
    (:data:`TABLE_ERRATA`).

    Parameters
    ----------
    case : int
        1 to 15.

    Examples
    --------
    >>> out = table_case(2)
    >>> out["within_tolerance"]["t_star"], out["within_tolerance"]["error_x_percent"]
    (False, True)
    >>> round(out["computed"]["t_star"], 2), out["errata"]["t_star"][:8]
    (78.4, 'erratum:')
    """
    table = _computed()
    row = table["rows_fitted_t_star"][case - 1]
    texts = PRINTED_ROWS[case - 1][1:]
    printed = printed_row(case)
    tolerance = _tolerances(row, texts)
    return comparison(
        f"eades:example:table-III.1-case-{case:02d}",
        {k: row[k] for k in row if k != "eccentricity"},
        {k: printed[k] for k in tolerance},
        tolerance,
        _TOLERANCE_REASON,
        errata=TABLE_ERRATA.get(case, {}),
        not_compared={"r_r0_km": RANGE_NOT_COMPARED, "printed_r_r0_km": printed["r_r0_km"]},
        case=case,
        eccentricity=printed["eccentricity"],
        printed_position=[printed["x_0"], printed["y_0"]],
        at_printed_t_star={k: v for k, v in table["rows"][case - 1].items()},
        r_T_km=table["r_T"],
        printed_text=dict(zip(COLUMNS, texts, strict=True)),
    )


for _case, (_line, *_) in enumerate(PRINTED_ROWS, start=1):
    register(
        f"eades:example:table-III.1-case-{_case:02d}",
        f"Eades Table III.1 case {_case}: e = {PRINTED_ROWS[_case - 1][1]}, printed arc "
        f"{PRINTED_ROWS[_case - 1][9]} deg; small-arc (III.28) against the exact intercept speeds",
        _line,
        functools.partial(table_case, _case),
    )
