schema_version: 1
name: methods
description: >
  Every method on chapter 4's encounter class: the RCAM UAV at 150 m/s and 3000 m (sense and
  avoid over ADS-B, energy controller, 2°/s turns) against a 737 at 150 m/s, from head-on to
  crossing (the intruder's heading 90–270° from the ownship's), horizontal misses from 0 to
  2 D_safe on either side, the intruder changing its speed by −20, 0 or +20 m/s when 14 km
  away; closest approach 117 s in, as in the thesis. 300 encounters, each flown without
  avoidance, by chapter 4's DGG, chapter 5's BBO, chapter 6's 2-D and 3-D MDPs and DO-365's
  DAA guidance bands, each with no field but its type (DGG with the thesis's 14 km
  detection range and its 1.05 margin, as in ch4_geometry).
methods: [none, dgg, bbo, mdp, mdp3d, bands]
planners:
  dgg: {detection_range_m: 14000, margin: 1.05}
seeds: [1]
logs: nmac
encounters:
  - type: generator
    samples: 100
    seed: 4
    ownship: {model: rcam, speed_mps: 150, altitude_m: 3000, heading_deg: 161}
    intruder: {model: "737", speed_mps: 150, speed_change_mps: {grid: [-20, 0, 20]},
               speed_change_range_m: 14000}
    relative_heading_deg: {uniform: [90, 270]}
    horizontal_miss_m: {uniform: [-3704, 3704]}
    vertical_miss_m: 0
    time_to_cpa_s: 117
    after_cpa_s: 60
