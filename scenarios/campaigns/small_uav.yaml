schema_version: 1
name: small_uav
description: >
  Every method on a small UAV's encounters: the Aerosonde at 20–25 m/s and 400 m (sense and
  avoid over ADS-B, energy controller, turns at up to 6°/s) against Cessna 172s at 50–60 m/s
  and a faster aircraft (a Boeing 737 at 130 m/s, the 250 kt below 10 000 ft), from every
  direction — head-on, crossing, overtaking the UAV from behind — level, climbing or
  descending at 2.5 m/s through the closest approach, horizontal misses within 2000 ft on
  either side and vertical ones within 200 ft; closest approach 60 s in. Judged against the
  small-UAS well clear (2000 ft, 250 ft: Weinert et al. 2018, ASTM F3442; d_safe 609.6 m)
  beside DO-365's. 200 Cessna and 100 jet encounters, each flown without avoidance, by DGG,
  BBO, the 2-D and 3-D MDPs and the bands (with the small-UAS volume).
methods: [none, dgg, bbo, mdp, mdp3d, bands]
planners:
  dgg: {detection_range_m: 4000}
  bands: {dmod_m: 609.6, hmd_m: 609.6, zthr_m: 76.2, tthr_s: 0, detection_range_m: 8000}
seeds: [1]
logs: nmac
encounters:
  - type: generator
    samples: 200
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
    samples: 100
    seed: 8
    ownship: *own
    intruder: {model: "737", speed_mps: 130, vertical_speed_mps: {choice: [-2.5, 0, 2.5]}}
    relative_heading_deg: {uniform: [0, 360]}
    horizontal_miss_m: {uniform: [-600, 600]}
    vertical_miss_m: {uniform: [-60, 60]}
    time_to_cpa_s: 60
    after_cpa_s: 30
    detect: *detect
