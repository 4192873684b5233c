schema_version: 1
name: ch5_bbo_landing
description: >
  Thesis chapter 5 end to end: the RCAM at 80 m/s from Table 5.3's initial state (x = 1000 m,
  1000 m, level), flown by the sense-and-avoid pilot with the energy-based controller and the
  thesis's measurement noise, on an approach to runway 09 30 km east of the origin: level
  until it meets the 3° glide path at x ≈ 11 km, then down it (the thesis gives no runway;
  Table 5.2's descents are 4.5° and 5.4°, a 3° glide path is the usual one). Three Cessna 172s
  at 60 m/s, level, seen only through ADS-B, cross the RCAM's track at right angles, each
  100 m below where the RCAM flies when it gets there without avoiding that one (inside
  D_safe, so a conflict): Cessna 1 at x = 17000 m, 597 m MSL, 200 s, from the south, 100 m
  below the glide path; Cessna 2 at x = 21500 m, 465 m, 256.5 s, from the north, and
  Cessna 3 at x = 26000 m, 359 m, 312.8 s, from the south, each 100 m below the RCAM's
  return to the descent profile after the one before (measured with seed 5). The BBO
  planner acts on a conflict whose track is within 3750 m (3 km before the crossing), so no
  threat is acted on before x ≈ 14000 m (the thesis's narrative); it plans a path of 20
  waypoints in the 10 km × 1 km longitudinal plane ahead, over each Cessna, towards the
  descent profile's altitude 10 km ahead; once a Cessna is clear with traffic still ahead
  it plans the return down to the descent profile, and once the last one is clear it goes
  around: the approach guidance climbs to the pattern altitude (the initial 1000 m), flies
  a left-hand circuit and lands.
  D_safe = 200 m here: the thesis's only D_safe (1852 m) is wider than its 1000 m planning
  range; 200 m is above the NMAC horizontal radius (152 m), and the planner's safety zones
  (300 m) leave 100 m for the path-following error.
seed: 5
duration_s: 2400
rates: {fdm_hz: 120, pilot_hz: 60, log_hz: 10}
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
runways:
  - id: "09"
    # 30 km east of the origin (ENU (30000, 0, -70): the ground falls away from the tangent plane)
    threshold: {lat_deg: 45.4993551, lon_deg: -73.2161682, alt_msl_m: 0}
    heading_deg: 90
    elevation_m: 0
    length_m: 3000
    width_m: 45
    aim_point_m: 300
aircraft:
  - id: rcam
    role: ownship
    model: rcam
    icao: 0xC0FFEE
    initial: {position: {enu_m: [1000, 0, 1000]}, heading_deg: 90, airspeed_mps: 80}
    pilot:
      type: sense_and_avoid
      controller: energy
      planner:
        type: bbo
        detection_range_m: 3750
        threat_weight: 10
        zone_radius_m: 300
        waypoints: 20
        range_m: 10000
        height_m: 1000
        floor_height_m: 100
        max_path_angle_deg: 6
        population: 30
        generations: 500
        # 2 runs on each encoding: within 0.01 % of the DP optimum on the first plan (6
        # seeds), as the default 8 are, at half the time.
        restarts: 4
        mutation_max: 0.005
        moving: false
        replan_tolerance_m: 300
      energy:
        control_hz: 60
        min_settling_s: 20
        noise: {enabled: true, angle_sigma_rad: 0.01, velocity_sigma_mps: 1.5, filter_tau_s: 1.0}
        approach:
          runway: "09"
          glide_slope_deg: 3
          flare_height_m: 15
          touchdown_sink_rate_mps: 0.5
          approach_airspeed_mps: 80
          touchdown_airspeed_mps: 80
          # The planner's go-around: a climb to 750 m (the avoidance ends near 650 m), whose
          # circuit joins the 3° glide path 14 km out.
          go_around: {pattern_altitude_m: 750, circuit: left}
  - id: cessna1
    role: intruder
    model: c172p
    icao: 0xC17201
    # crossing x = 17000 m at 200 s, from (17000, -12000) m ENU
    initial: {position: {lat_deg: 45.3918224, lon_deg: -73.382908, alt_msl_m: 597}, heading_deg: 0, airspeed_mps: 60}
    pilot: {type: autopilot}
  - id: cessna2
    role: intruder
    model: c172p
    icao: 0xC17202
    # crossing x = 21500 m at 256.5 s, from (21500, 15390) m ENU
    initial: {position: {lat_deg: 45.6381373, lon_deg: -73.3242426, alt_msl_m: 465}, heading_deg: 180, airspeed_mps: 60}
    pilot: {type: autopilot}
  - id: cessna3
    role: intruder
    model: c172p
    icao: 0xC17203
    # crossing x = 26000 m at 312.8 s, from (26000, -18768) m ENU
    initial: {position: {lat_deg: 45.3306507, lon_deg: -73.2683359, alt_msl_m: 359}, heading_deg: 0, airspeed_mps: 60}
    pilot: {type: autopilot}
link:
  sensor: {rate_hz: 5}
detect: {rate_hz: 5, d_safe_m: 200, p_na: 0.1, lookahead_s: 120}
expect:
  completes: true
  landed: true
  no_nmac: true
  min_separation_3d_m: 200
  detection: {all_conflicts_alerted: true}
  control:
    rcam:
      min_elevator_deg: -25
      max_elevator_deg: 10
      min_throttle_deg: 0.5
      max_throttle_deg: 10
      min_pitch_deg: -25
      max_pitch_deg: 30
      max_pitch_rate_dps: 5
      # Not 0: in 2 of 20 seeds (10, 12) the aileron demand passes −25° for three 60 Hz
      # samples (50 ms) when a new plan's small heading correction starts (its smoothing
      # time is short, so the roll acceleration peaks); elevator and throttle never clip.
      # 0.0005 is under 1 sample in 2000 (a run has about 68 000).
      max_saturated_fraction: 0.0005
      min_airspeed_mps: 78
      max_airspeed_mps: 82
  touchdown:
    runway: "09"
    # The autoland box (FAA AC 120-28D): 200-2700 ft beyond the threshold and at most
    # 1.5 m/s of sink (docs/results: 20 seeds against it); 3 m of the box's 8 m off the
    # centreline.
    beyond_threshold_m: [61, 823]
    max_sink_rate_mps: 1.5
    max_centreline_offset_m: 3
    max_bank_deg: 3
