"""Busemann's configuration space and optimal impulsive transfer (Culp 1966).

- :mod:`hodolib.busemann.configuration_space` -- the space of coplanar ellipses;
- :mod:`hodolib.busemann.orbit_curves` -- the physical orbits behind it: states, implicit
  functions, fitted foci, the angles of Culp's notation measured on the vectors;
- :mod:`hodolib.busemann.metric_body` -- the metric body, its normal and convex portion,
  and the body from real impulses with its error estimates;
- :mod:`hodolib.busemann.bitangent` -- the bitangent through a concave point, polished and
  certified;
- :mod:`hodolib.busemann.necessary_condition` -- tangent planes, bitangents, the support
  function, the region of Culp's necessary condition;
- :mod:`hodolib.busemann.orbit_variation` -- the elements' rates during an impulse;
- :mod:`hodolib.busemann.multiple_impulse` -- the corner condition and the multiple-impulse
  construction;
- :mod:`hodolib.busemann.maneuver_cost` -- the cost of a maneuver read off the
  configuration space: to first order from the metric body, exactly along the path;
- :mod:`hodolib.busemann.transfers` -- the references: the characteristic velocity of a
  burn, escape, the classical transfers between circles, Lawden's primer.
"""
