schema_version: 1
name: gym_tests
description: >
  The Gymnasium tests' episodes: the Aerosonde at 22 m/s and 400 m against a Cessna 172 at
  55 m/s, head-on and from the right at 90°, 30 m of horizontal miss and none vertical, the
  closest approach 40 s in, 15 s after it; ADS-B with 10 m and 1 m/s of noise (1σ).
methods: [none]
seeds: [1]
encounters:
  - type: generator
    samples: 2
    seed: 3
    ownship:
      model: aerosonde
      speed_mps: 22
      altitude_m: 400
      heading_deg: 0
      pilot:
        controller: energy
        max_heading_rate_dps: 6
        energy:
          control_hz: 60
          min_settling_s: 15
          gains: {roll_kp_ps2: 16, roll_kd_ps: 8, heading_kp_ps2: 4, heading_kd_ps: 4}
    intruder: {model: c172p, speed_mps: 55}
    relative_heading_deg: {grid: [180, 270]}
    horizontal_miss_m: 30
    vertical_miss_m: 0
    time_to_cpa_s: 40
    after_cpa_s: 15
    link: {sensor: {rate_hz: 5, pos_sigma_m: 10, vel_sigma_mps: 1}}
    detect: {rate_hz: 10, d_safe_m: 609.6, p_na: 0.1, lookahead_s: 60}
