"""hodolib: the physics and the verification machinery behind the reproducible edition
of Altman's hodograph report, Culp's thesis on optimal impulsive orbit transfer and
Eades's report on the relative motion of orbiting satellites.

The library is organised by physical concept, not by report:

- :mod:`hodolib.conics` -- conic sections, anomalies, Kepler's equation, elements and state;
- :mod:`hodolib.twobody` -- an independent numerical reference for two-body motion;
- :mod:`hodolib.configuration_space` -- Busemann's configuration space of coplanar orbits;
- :mod:`hodolib.metric_body` -- Busemann's metric body and its convex portion;
- :mod:`hodolib.necessary_condition` -- tangent planes, bitangents, the convex portion's
  boundary: the region satisfying Culp's necessary condition;
- :mod:`hodolib.orbit_variation` -- the elements' rates during an impulse, finite impulses;
- :mod:`hodolib.multiple_impulse` -- the corner condition and Culp's multiple-impulse
  construction, against the four-impulse competitor;
- :mod:`hodolib.relative_motion` -- the Clohessy-Wiltshire solution, intercept, and the
  exact relative motion of two orbiting particles;
- :mod:`hodolib.relative_ellipse` -- the relative-motion ellipse, its drift, the hodograph;
- :mod:`hodolib.shell_coordinates` -- the relative motion in curvilinear shell coordinates;
- :mod:`hodolib.line_of_sight` -- line-of-sight angles between the two particles;
- :mod:`hodolib.intercept` -- ejected objects, two-impulse intercept and rendezvous, the
  small-arc approximation;
- :mod:`hodolib.second_order` -- Eades's second-order correction to the linear solution;
- :mod:`hodolib.thrusting` -- the relative motion of a particle under constant thrust;
- :mod:`hodolib.examples` -- the reports' worked examples, runnable as
  ``python -m hodolib.examples <id>``;
- :mod:`hodolib.verify` -- the three-layer verification records used by the book;
- :mod:`hodolib.ledger` -- the catalogue of report items and the verification ledger;
- :mod:`hodolib.plotting` -- drawing primitives and deterministic figure files.
"""

__version__ = "0.1.0"
