"""The notation the three reports share, symbol by symbol, with the library's names.

Altman (1960s GE report), Culp (1966) and Eades (1972) write the same quantities of a
Kepler orbit in different letters, and some letters mean different things in each: ``l``
is Altman's angular momentum (``l/m``), Culp's major axis ``ℓ = 2a``; ``θ`` is Altman's
flight-path angle, Culp's true anomaly and Eades's position angle; ``e`` is Eades's
eccentric anomaly and the others' eccentricity. :data:`NOTATION` lists every quantity at
least two of the reports use, with each report's symbol (empty where the report has none),
its meaning and the library names that compute it; :func:`notation_table` gives it as the
rows of a table, :func:`resolve` imports a dotted library name.
"""

import importlib
from typing import NamedTuple

__all__ = ["NOTATION", "NotationRow", "notation_markdown", "notation_table", "resolve"]


class NotationRow(NamedTuple):
    """One shared quantity.

    Attributes
    ----------
    quantity : str
        What it is, in words.
    altman : str
        Altman's symbol (LaTeX, without dollars), or "" where he has none.
    culp : str
        Culp's symbol, likewise.
    eades : str
        Eades's symbol, likewise.
    library : tuple of str
        Dotted names in :mod:`hodolib` (a module, a function, a class or a field of one).
    note : str
        Where the letters or conventions differ.
    """

    quantity: str
    altman: str
    culp: str
    eades: str
    library: tuple
    note: str = ""


#: The shared quantities, in the order of a reader meeting them on one orbit.
NOTATION = (
    NotationRow(
        "gravitational parameter",
        r"\mu",
        r"\mu",
        r"\mu",
        ("hodolib.twobody.integrator.two_body_acceleration",),
        "the library's mu everywhere; canonical units mu = 1",
    ),
    NotationRow(
        "time",
        "t",
        "t",
        r"t,\ \varphi_T = n t",
        ("hodolib.relative.motion.dimensionless_state", "hodolib.twobody.conics.propagate_kepler"),
        "Eades's dimensionless time is the angle swept by the circular target",
    ),
    NotationRow(
        "radius (distance from the centre)",
        "r",
        "r",
        "r_j",
        ("hodolib.twobody.conics.radius", "hodolib.busemann.metric_body.position_from_delta"),
    ),
    NotationRow(
        "speed",
        "V",
        "v",
        "V_j",
        ("hodolib.hodograph.velocity.inertial_velocity", "hodolib.twobody.conics.perifocal_state"),
    ),
    NotationRow(
        "polar angle of the radius vector",
        r"\nu",
        r"\theta^* = \theta + \beta",
        r"\psi",
        ("hodolib.hodograph.parameters.HodographParameters.nu",),
        "Culp's position angle (51); Eades's position angle on the reference orbit",
    ),
    NotationRow(
        "true anomaly",
        r"\phi",
        r"\theta",
        r"\varphi",
        (
            "hodolib.hodograph.parameters.HodographParameters.phi",
            "hodolib.twobody.conics.mean_to_true",
        ),
        "Altman's theta and Eades's theta are other angles",
    ),
    NotationRow(
        "argument of periapsis (apse line)",
        r"\Psi",
        r"\beta",
        "",
        (
            "hodolib.hodograph.parameters.HodographParameters.Psi",
            "hodolib.busemann.configuration_space.elements_from_orbit_point",
        ),
    ),
    NotationRow(
        "flight-path angle (velocity above the local horizontal)",
        r"\theta",
        r"\gamma",
        r"\gamma",
        (
            "hodolib.hodograph.parameters.HodographParameters.theta",
            "hodolib.twobody.conics.flight_path_angle",
            "hodolib.busemann.orbit_curves.flight_path_angle",
        ),
        "Eades: the velocity elevation angle",
    ),
    NotationRow(
        "eccentricity",
        "e = R/C",
        "e = f/\\ell",
        r"\epsilon",
        (
            "hodolib.twobody.conics.eccentricity_vector",
            "hodolib.hodograph.parameters.hodograph_to_conic",
        ),
        "Eades's e is the eccentric anomaly",
    ),
    NotationRow(
        "semi-major axis and major axis",
        "a",
        r"\ell = 2a",
        "a",
        (
            "hodolib.twobody.conics.semi_major_axis",
            "hodolib.busemann.configuration_space.orbit_point",
        ),
        "Culp's coordinate of the configuration space is the major axis",
    ),
    NotationRow(
        "semi-latus rectum (orbit parameter)",
        r"p = \mu / C^2",
        r"\tfrac{\ell}{2}(1 - e^2)",
        "P",
        (
            "hodolib.hodograph.parameters.hodograph_to_conic",
            "hodolib.twobody.conics.state_to_elements",
        ),
        "Culp writes it through l and e only",
    ),
    NotationRow(
        "angular momentum per unit mass",
        "l/m = \\mu / C",
        r"\sqrt{\mu \ell (1 - e^2) / 2}",
        "h",
        (
            "hodolib.hodograph.parameters.angular_momentum_constant",
            "hodolib.twobody.conics.angular_momentum",
        ),
        "Altman's l is not Culp's l (the major axis)",
    ),
    NotationRow(
        "energy per unit mass",
        "h/m = 2E/m",
        r"v^2/2 - \mu/r = -\mu/\ell",
        "E",
        ("hodolib.hodograph.parameters.energy_constant", "hodolib.twobody.conics.specific_energy"),
        "Altman's energy constant is twice the energy; Eades's h is the angular momentum",
    ),
    NotationRow(
        "mean motion",
        "n",
        "",
        "n",
        ("hodolib.twobody.conics.mean_motion",),
        "of the circular target, Eades's frame turns at n",
    ),
    NotationRow(
        "velocity parameters (velocity hodograph)",
        r"\bar C,\ \bar R",
        "",
        "",
        (
            "hodolib.hodograph.parameters.hodograph_parameters",
            "hodolib.hodograph.velocity.inertial_hodograph_circle",
        ),
        "Altman only, but the relative-motion hodograph is their difference, rotated",
    ),
    NotationRow(
        "hodograph",
        "velocity and acceleration hodographs of the orbit",
        "",
        "relative-motion hodograph (velocity ellipse)",
        (
            "hodolib.hodograph.velocity.inertial_hodograph_circle",
            "hodolib.hodograph.acceleration.acceleration_hodograph_points",
            "hodolib.relative.ellipse.relative_velocity",
            "hodolib.relative.hodograph_difference.relative_state_from_hodographs",
        ),
        "two different curves under one word",
    ),
    NotationRow(
        "impulse (velocity increment)",
        r"\Delta \bar V",
        r"dv,\ \psi",
        r"\delta v",
        (
            "hodolib.busemann.metric_body.impulse_vector",
            "hodolib.busemann.maneuver_cost.impulse_magnitude",
        ),
        "Culp's psi from the velocity, psi* from the horizontal (52); Eades's is over the "
        "circular speed",
    ),
    NotationRow(
        "characteristic velocity (cost)",
        r"\Delta V",
        r"\int c\, dm/m",
        "",
        (
            "hodolib.busemann.transfers.straight_line_burn",
            "hodolib.busemann.maneuver_cost.first_order_cost",
        ),
        "Culp's eq. (2); Altman's area integral of Section 8",
    ),
    NotationRow(
        "rotating-frame coordinates against polar ones",
        r"r,\ \nu;\ V_r,\ V_\nu",
        "",
        r"x, y, z;\ \xi, \eta, \zeta",
        (
            "hodolib.relative.motion.rotating_frame",
            "hodolib.relative.motion.inertial_to_rotating",
            "hodolib.hodograph.velocity.polar_unit_vectors",
        ),
        "Eades's x is radial like Altman's j_r, y along-track like j_nu",
    ),
    NotationRow(
        "angular speed of the radius vector",
        r"\dot\nu",
        "",
        r"\omega = \dot\varphi_T",
        ("hodolib.relative.motion.rotating_frame",),
    ),
)


def resolve(name):
    """The object a dotted library name refers to (a module, or an attribute of one).

    Parameters
    ----------
    name : str
        ``package.module.attribute[.field]``, starting with ``hodolib``.

    Returns
    -------
    object

    Examples
    --------
    >>> resolve("hodolib.twobody.conics.radius").__name__
    'radius'
    >>> resolve("hodolib.twobody.conics.no_such_thing")
    Traceback (most recent call last):
    ...
    ValueError: 'hodolib.twobody.conics.no_such_thing' does not name an object of hodolib
    """
    if not name.startswith("hodolib."):
        raise ValueError(f"{name!r} must start with 'hodolib.'")
    parts = name.split(".")
    for k in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:k]))
        except ModuleNotFoundError:
            continue
        try:
            for attr in parts[k:]:
                obj = getattr(obj, attr)
        except AttributeError:
            break
        return obj
    raise ValueError(f"{name!r} does not name an object of hodolib")


def notation_table():
    """The rows of :data:`NOTATION` for a table: quantity, three symbols, names, note.

    Symbols are wrapped in ``$...$`` for MyST, library names in backticks.

    Examples
    --------
    >>> header, *rows = notation_table()
    >>> header
    ('quantity', 'Altman', 'Culp', 'Eades', 'library', 'note')
    >>> rows[0][:4]
    ('gravitational parameter', '$\\\\mu$', '$\\\\mu$', '$\\\\mu$')
    """

    def math(s):
        return f"${s}$" if s and "hodograph" not in s else s

    rows = [("quantity", "Altman", "Culp", "Eades", "library", "note")]
    for row in NOTATION:
        rows.append(
            (
                row.quantity,
                math(row.altman),
                math(row.culp),
                math(row.eades),
                ", ".join(f"`{n}`" for n in row.library),
                row.note,
            )
        )
    return rows


def notation_markdown():
    """:func:`notation_table` as a Markdown (MyST) table, ``|`` inside cells escaped.

    Examples
    --------
    >>> lines = notation_markdown().splitlines()
    >>> lines[0]
    '| quantity | Altman | Culp | Eades | library | note |'
    >>> len(lines) == len(NOTATION) + 2
    True
    """

    def row(cells):
        return "| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |"

    header, *rows = notation_table()
    return "\n".join([row(header), row(["---"] * len(header))] + [row(r) for r in rows])
