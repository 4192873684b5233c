schema_version: 1
name: ch4_weather
description: >
  Chapter 4's first encounter (scenarios/thesis/ch4_s1.yaml) in sampled weather: a steady
  wind from any direction at 0-15 m/s and light or moderate Dryden turbulence (JSBSim's
  MIL-F-8785C model, seeded from each run's seed); without avoidance and with DGG.
methods: [none, dgg]
planners:
  dgg: {detection_range_m: 14000, margin: 1.05}
seeds: [1]
logs: failures
encounters:
  - type: scenario
    path: ../thesis/ch4_s1.yaml
    samples: 20
    seed: 16
    overrides:
      atmosphere.wind.from_deg: {uniform: [0, 359.9]}
      atmosphere.wind.speed_mps: {uniform: [0, 15]}
      atmosphere.turbulence.severity: {choice: [light, moderate]}
