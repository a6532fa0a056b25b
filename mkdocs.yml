site_name: rhes-gym
site_description: A physically honest Gymnasium environment of the regenerative hydraulic electric suspension (Zheng & Gao 2019)
docs_dir: docs
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          options:
            docstring_style: google
            show_source: false
            show_root_heading: true
            heading_level: 2
markdown_extensions:
  - tables
  - admonition
  - toc:
      permalink: true
  - pymdownx.superfences
exclude_docs: |
  *.json
  front/TRIALS.md
  ride_limit/earlier/*/ROUND.md
  ride_limit/conditioned/earlier/*/ROUND.md
not_in_nav: |
  index.md
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Environments:
      - RHES-v0: envs/RHES-v0.md
      - RHESSemiActive-v0: envs/RHESSemiActive-v0.md
  - Guides:
      - Training for a ride limit: guides/ride-limit.md
      - The baselines: guides/baselines.md
      - Many cars and RLlib: SCALING.md
      - Your own car and road: guides/own-car-and-road.md
      - Research features: guides/research-features.md
  - Results: RESULTS.md
  - Physics:
      - The model: MODEL.md
      - Reproduction of the paper: REPRODUCTION.md
      - Accuracy and speed: PERFORMANCE.md
  - Architecture: ARCHITECTURE.md
  - API reference:
      - Environments: reference/envs.md
      - Simulator: reference/simulator.md
      - Baselines: reference/baselines.md
      - Engine and layout: reference/engine.md
      - Ride limit: reference/ride-limit.md
  - Study reports (dated):
      - Control authority: CONTROL.md
      - Evaluation of the shipped controllers: evaluation/EVALUATION.md
      - The learned front: FRONT.md
      - Robustness: evaluation/ROBUSTNESS.md
