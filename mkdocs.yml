site_name: pkmflex
site_description: >-
  Kinematics, inverse dynamics and flexible deformation of a planar 3-DOF parallel manipulator
  with redundant branches, from symbolically derived, compiled kernels (Chen, Wu, Yu and Wang,
  2013).
docs_dir: docs
site_dir: site
strict: true
theme:
  name: readthedocs
  navigation_depth: 3
hooks:
  - docs/hooks.py
exclude_docs: |
  hooks.py
  figures/*.csv
validation:
  links:
    # links to the repository's files (derive/, benchmarks/, LICENSE, ...) are no site pages
    not_found: info
    anchors: warn
nav:
  - Home: index.md
  - User guide:
      - Kinematics and dynamics: guide/kinematics-dynamics.md
      - The paper's study: guide/paper-study.md
      - Force distributions: guide/force-distributions.md
      - Stiffness: guide/stiffness.md
      - Vibration: guide/vibration.md
      - Motion, simulation and pictures: guide/motion.md
      - Machines of the family: guide/machines.md
      - The command line and its files: guide/command-line.md
      - Workspace maps and design sweeps: guide/workspace-sweeps.md
  - Theory (MODEL.md): theory.md
  - The derivation and its audit: derivation.md
  - The paper audit (errata): audit.md
  - Gallery: gallery.md
  - API reference: api.md
  - Tests, validity and accuracy: tests.md
  - Performance: performance.md
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            heading_level: 3
            members_order: source
            filters: ["!^_"]
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - fenced_code
