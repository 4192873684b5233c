schema_version: 1
name: small_uav_ci
description: >
  A 3-encounter sample of small_uav.yaml for CI (two Cessna 172 encounters, one jet): the
  same class and methods.
methods: [none, dgg, bbo, mdp, mdp3d, bands]
planners:
  dgg: {detection_range_m: 4000}
  bands: {dmod_m: 609.6, hmd_m: 609.6, zthr_m: 76.2, tthr_s: 0, detection_range_m: 8000}
seeds: [1]
encounters:
  - type: generator
    samples: 2
    seed: 7
    ownship: &own
      model: aerosonde
      speed_mps: {uniform: [20, 25]}
      altitude_m: 400
      heading_deg: 0
      pilot:
        controller: energy
        max_heading_rate_dps: 6
        energy:
          control_hz: 60
          min_settling_s: 15
          gains: {roll_kp_ps2: 16, roll_kd_ps: 8, heading_kp_ps2: 4, heading_kd_ps: 4}
    intruder: {model: c172p, speed_mps: {uniform: [50, 60]},
               vertical_speed_mps: {choice: [-2.5, 0, 2.5]}}
    relative_heading_deg: {uniform: [0, 360]}
    horizontal_miss_m: {uniform: [-600, 600]}
    vertical_miss_m: {uniform: [-60, 60]}
    time_to_cpa_s: 60
    after_cpa_s: 30
    detect: &detect {rate_hz: 10, d_safe_m: 609.6, p_na: 0.1, lookahead_s: 60}
  - type: generator
    samples: 1
    seed: 8
    ownship: *own
    intruder: {model: "737", speed_mps: 130, vertical_speed_mps: {choice: [-2.5, 0, 2.5]}}
    relative_heading_deg: {uniform: [0, 360]}
    horizontal_miss_m: {uniform: [-600, 600]}
    vertical_miss_m: {uniform: [-60, 60]}
    time_to_cpa_s: 60
    after_cpa_s: 30
    detect: *detect
