"""Busemann's configuration space and optimal impulsive transfer (Culp 1966).

- :mod:`hodolib.busemann.configuration_space` -- the space of coplanar ellipses;
- :mod:`hodolib.busemann.metric_body` -- the metric body, its normal and convex portion;
- :mod:`hodolib.busemann.necessary_condition` -- tangent planes, bitangents, the region of
  Culp's necessary condition;
- :mod:`hodolib.busemann.orbit_variation` -- the elements' rates during an impulse;
- :mod:`hodolib.busemann.multiple_impulse` -- the corner condition and the multiple-impulse
  construction.
"""
