format: jb-book
root: intro
parts:
  - caption: Culp (1966), optimal coplanar orbit transfer
    chapters:
      - file: culp/index
        sections:
          - file: culp/01-introduction
          - file: culp/01c-configuration-space
          - file: culp/02a-general-approach
          - file: culp/02b-metric-body
          - file: culp/02b-improved-metric-body
          - file: culp/02c-tangent-planes
          - file: culp/02d-bitangents
          - file: culp/02f-variation-of-elements
          - file: culp/02g-multiple-impulse
          - file: culp/03a-results
          - file: culp/03b-sample-maneuver
          - file: culp/03c-conclusion
  - caption: Eades (1972), relative motion of orbiting satellites
    chapters:
      - file: eades/index
        sections:
          - file: eades/01-introduction
          - file: eades/02a-relative-motion-ellipse
          - file: eades/02b-shell-coordinates
          - file: eades/03a-ejected-objects
          - file: eades/03a2-ejected-examples
          - file: eades/03b-intercept-rendezvous
          - file: eades/03c-small-arc-intercept
          - file: eades/04-second-order
          - file: eades/05a-thrusting-intercept
          - file: eades/05b-thrusting-ejected
          - file: eades/06-exact-intercept
          - file: eades/07a-equal-period-orbits
          - file: eades/07b-cusps
          - file: eades/07c-traces
          - file: eades/07d-extreme-inclination-range
          - file: eades/08-concluding-remarks
          - file: eades/A1-linearized-equations
          - file: eades/A2-circular-target-solution
          - file: eades/A3-dimensionless-accuracy
          - file: eades/B-shell-coordinates
          - file: eades/B6-linear-solution
          - file: eades/C-line-of-sight
          - file: eades/D-thrusting
          - file: eades/D6-intercept-thrust
          - file: eades/E-second-order
          - file: eades/E5-second-order-solution
          - file: eades/F-general-relative-motion
          - file: eades/G-euler-angles
          - file: eades/H-relmot
  - caption: Altman, acceleration hodograph analysis of powered orbital trajectories
    chapters:
      - file: altman/index
        sections:
          - file: altman/01a-ballistic-hodograph
          - file: altman/01b-velocity-hodograph
          - file: altman/01c-acceleration-hodograph
          - file: altman/01c2-acceleration-hodograph-cartesian
          - file: altman/01d-powered-flight
          - file: altman/01e-impulsive-thrust
          - file: altman/01f-osculating-hodographs
          - file: altman/01g-powered-hodographs
          - file: altman/02a-variational-formulation
          - file: altman/02a2-transversality-and-canonical-equations
          - file: altman/02b-extremal-conditions
          - file: altman/03-genesis
          - file: altman/03b-time-and-mass-loci
          - file: altman/04a-orbital-hodographs
          - file: altman/04b-direct-transforms
          - file: altman/04c-inverse-transforms
          - file: altman/04c2-research-notes
          - file: altman/05a-time-state
          - file: altman/05b-time-locus-transformation
          - file: altman/05c-hodograph-from-time-locus
          - file: altman/05d-eccentric-anomaly
          - file: altman/05e-involutes
          - file: altman/06a-areal-map
          - file: altman/06b-areal-map-discussion
          - file: altman/07-trajectory-classes
          - file: altman/08a-trajectory-field
          - file: altman/08b-vector-formulas
          - file: altman/08c-parameter-variations
          - file: altman/08d-optimization-criteria
          - file: altman/08e-mass-state-and-curvature
  - caption: Concordance
    chapters:
      - file: concordance
  - caption: Verification
    chapters:
      - file: verification
      - file: errata
      - file: repairs
      - file: bibliography
      - file: api
