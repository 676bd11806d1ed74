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
- :mod:`hodolib.relative_motion` -- the Clohessy-Wiltshire solution, intercept, and the
  exact relative motion of two orbiting particles;
- :mod:`hodolib.verify` -- the three-layer verification records used by the book;
- :mod:`hodolib.ledger` -- the catalogue of report items and the verification ledger;
- :mod:`hodolib.plotting` -- drawing primitives and deterministic figure files.
"""

__version__ = "0.1.0"
