schema_version: 1
name: rcam_go_around
description: >
  A go-around and a second approach: the RCAM starts 8 km before runway 09 (elevation 100 m)
  at 500 m MSL, 200 m right of the extended centreline, and flies rcam_landing's approach,
  but at 60 m above the runway it goes around (the scripted decision height), climbs to
  400 m MSL, flies a left-hand circuit (upwind, crosswind, downwind, base) sized for 70 % of
  its 25° bank limit, joins final below the glide path and lands on the second approach.
seed: 11
duration_s: 720
rates: {fdm_hz: 120, pilot_hz: 60, log_hz: 10}
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 100}   # the threshold of runway 09
runways:
  - id: "09"
    threshold: {enu_m: [0, 0, 0]}
    heading_deg: 90
    elevation_m: 100
    length_m: 3000
    width_m: 45
    aim_point_m: 300
aircraft:
  - id: rcam
    role: ownship
    model: rcam
    initial:
      # 8 km west of the threshold and 200 m south of the centreline, 500 m MSL.
      position: {lat_deg: 45.4981547, lon_deg: -73.7023517, alt_msl_m: 500}
      heading_deg: 90
      airspeed_mps: 80
    pilot:
      type: energy
      control_hz: 60
      approach:
        runway: "09"
        glide_slope_deg: 3
        flare_height_m: 15
        touchdown_sink_rate_mps: 0.5
        approach_airspeed_mps: 75
        touchdown_airspeed_mps: 70
        go_around: {at_height_m: 60, pattern_altitude_m: 400, circuit: left}
expect:
  completes: true
  landed: true
  touchdown:
    runway: "09"
    # The autoland box (FAA AC 120-28D): 200-2700 ft beyond the threshold and at most
    # 1.5 m/s of sink (docs/results: 20 seeds against it); 3 m of the box's 8 m off the
    # centreline.
    beyond_threshold_m: [61, 823]
    max_sink_rate_mps: 1.5
    max_centreline_offset_m: 3
    max_bank_deg: 3
