format: jb-book
root: intro
parts:
  - caption: Culp (1966), optimal coplanar orbit transfer
    chapters:
      - file: culp/index
        sections:
          - file: culp/01-introduction
          - file: culp/02a-general-approach
          - file: culp/02b-metric-body
          - file: culp/02c-tangent-planes
          - file: culp/02d-bitangents
          - file: culp/02f-variation-of-elements
          - file: culp/03a-results
  - caption: Eades (1972), relative motion of orbiting satellites
    chapters:
      - file: eades/index
        sections:
          - file: eades/A-cartesian-linear-solution
  - caption: Verification
    chapters:
      - file: verification
      - file: errata
      - file: bibliography
      - file: api
