schema_version: 1
name: ch6_mdp3d_landing
description: >
  Thesis chapter 6.2 end to end: the RCAM from Table 6.2's initial state (x = y = 0, 920 m,
  80 m/s, level, heading north) flies the twelve segments of L1573-L1586 with the
  energy-based controller and the thesis's measurement noise: level for 120 s; a coordinated
  left turn through 85° onto the runway heading (275°), then level; the pitch segments 3-12
  (pitch relative to the trimmed level pitch, rates -0.125, +0.125, -0.125, -0.15, +0.1 °/s to
  -5°, +5°, 0°, -6°, -3°; holds of 24 s at -5°, 8 s at +5°, 60 s level at about 870 m, 30 s at
  -6°); segment 12 ends on the 3° glide path of runway 27, where the approach guidance takes
  over at 675 s and lands. Three Cessna 172s at 60 m/s, level, autopilot, no avoidance, seen
  only through ADS-B: the first crosses from the right during the cruise north (conflict at
  60 s), the second comes head-on along the runway course 200 m below the UAV (260 s), the
  third crosses from the left during the descent, 2 s behind the UAV (625 s). The 3-D grid-MDP planner
  (150 × 150 × 100 cells of 100 × 100 × 10 m, the 9-move forward fan) is placed along the
  course when a threat is first seen, re-solved from the tracks every 5 s and when the conflict
  set changes; its path goes to the plan follower, and after each avoidance the UAV rejoins
  the landing references.
seed: 7
duration_s: 820
rates: {fdm_hz: 120, pilot_hz: 60, log_hz: 5}
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
runways:
  - id: "27"
    # ENU (-47490, 17263): the aim point 5.57 km beyond where segment 12 is at 675 s
    threshold: {lat_deg: 45.6537014, lon_deg: -74.2092884, alt_msl_m: 0}
    heading_deg: 275
    elevation_m: 0
    length_m: 3000
    width_m: 45
    aim_point_m: 300
aircraft:
  - id: rcam
    role: ownship
    model: rcam
    icao: 0xC0FFEE
    initial: {position: {enu_m: [0, 0, 920]}, heading_deg: 0, airspeed_mps: 80}
    pilot:
      type: sense_and_avoid
      controller: energy
      planner:
        type: mdp3d
        d_safe_m: 400
        detection_range_m: 6000
        goal_ahead_m: 3000
        w_cross: 0.02
        w_vertical: 0.01
        window_s: 3
        window_points: 5
        replan_hz: 0.2
        hold_m: 1000       # a detour's widest offset held 1 km past the cells needing it
        floor_m: -200
      energy:
        control_hz: 60
        min_settling_s: 20
        pitch_relative_to_trim: true
        noise: {enabled: true, angle_sigma_rad: 0.01, velocity_sigma_mps: 1.5, filter_tau_s: 1.0}
        heading_changes:
          - {at_s: 120, change_deg: -85}          # segment 2: the coordinated left turn
        pitch_schedule:
          - {t_s: 0, pitch_deg: 0}                # segments 1-2: level
          - {t_s: 310, pitch_deg: 0}
          - {t_s: 350, pitch_deg: -5}             # 3: -0.125 °/s
          - {t_s: 374, pitch_deg: -5}             # 4: hold
          - {t_s: 454, pitch_deg: 5}              # 5: +0.125 °/s
          - {t_s: 462, pitch_deg: 5}              # 6: climb
          - {t_s: 502, pitch_deg: 0}              # 7: -0.125 °/s
          - {t_s: 562, pitch_deg: 0}              # 8: level at about 870 m
          - {t_s: 602, pitch_deg: -6}             # 9: -0.15 °/s
          - {t_s: 632, pitch_deg: -6}             # 10: hold
          - {t_s: 662, pitch_deg: -3}             # 11: +0.1 °/s
          - {t_s: 820, pitch_deg: -3}             # 12: the approach
        approach:
          runway: "27"
          start_s: 675
          glide_slope_deg: 3
          flare_height_m: 15
          touchdown_sink_rate_mps: 0.5
          approach_airspeed_mps: 80
          touchdown_airspeed_mps: 80
  - id: cessna1
    role: intruder
    model: c172p
    icao: 0xC17211
    initial: {position: {lat_deg: 45.5431850, lon_deg: -73.5538661, alt_msl_m: 921.6}, heading_deg: 270.03, airspeed_mps: 60}
    pilot: {type: autopilot}
  - id: cessna2
    role: intruder
    model: c172p
    icao: 0xC17212
    initial: {position: {lat_deg: 45.6356643, lon_deg: -73.9177202, alt_msl_m: 711.9}, heading_deg: 94.97, airspeed_mps: 60}
    pilot: {type: autopilot}
  - id: cessna3
    role: intruder
    model: c172p
    icao: 0xC17213
    initial: {position: {lat_deg: 45.3092571, lon_deg: -74.1332460, alt_msl_m: 596.7}, heading_deg: 5.03, airspeed_mps: 60}
    pilot: {type: autopilot}
link:
  sensor: {rate_hz: 5}
detect: {rate_hz: 10, d_safe_m: 300, p_na: 0.1, lookahead_s: 120}
expect:
  completes: true
  landed: true
  no_nmac: true
  min_separation_3d_m: 300
  control:
    rcam:
      min_pitch_deg: -25
      max_pitch_deg: 30
      max_roll_deg: 25
      max_aileron_deg: 25
      min_elevator_deg: -25
      max_elevator_deg: 10
      max_rudder_deg: 30
      min_throttle_deg: 0.5
      max_throttle_deg: 10
      max_saturated_fraction: 0
  touchdown:
    runway: "27"
    # The autoland box (FAA AC 120-28D): 200-2700 ft beyond the threshold and at most
    # 1.5 m/s of sink (docs/results: 20 seeds against it); 3 m of the box's 8 m off the
    # centreline.
    beyond_threshold_m: [61, 823]
    max_sink_rate_mps: 1.5
    max_centreline_offset_m: 3
    max_bank_deg: 3
