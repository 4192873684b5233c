schema_version: 1
name: methods_ci
description: >
  A 6-encounter sample of methods.yaml for CI: the same class and methods, the closest
  approach 60 s in and 20 s flown past it.
methods: [none, dgg, bbo, mdp, mdp3d, bands]
planners:
  dgg: {detection_range_m: 14000, margin: 1.05}
seeds: [1]
encounters:
  - type: generator
    samples: 2
    seed: 4
    ownship: {model: rcam, speed_mps: 150, altitude_m: 3000, heading_deg: 161}
    intruder: {model: "737", speed_mps: 150, speed_change_mps: {grid: [-20, 0, 20]},
               speed_change_range_m: 14000}
    relative_heading_deg: {uniform: [90, 270]}
    horizontal_miss_m: {uniform: [-3704, 3704]}
    time_to_cpa_s: 60
    after_cpa_s: 20
