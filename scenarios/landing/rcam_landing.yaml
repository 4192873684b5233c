schema_version: 1
name: rcam_landing
description: >
  The RCAM lands: from 1000 m MSL, 17 km before runway 09 (elevation 100 m) and 300 m
  left of its extended centreline, it joins the centreline, holds its altitude until it meets
  the 3° glide path to the aim point 300 m past the threshold, slows from 80 to 75 m/s, and
  flares from 12 m to touch down at 70 m/s. Flown by the energy-based controller with the
  approach guidance (harness/pilots/approach.py).
seed: 11
duration_s: 330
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
      # 17 km west of the threshold and 300 m north of the centreline, 1000 m MSL.
      position: {lat_deg: 45.5024921, lon_deg: -73.8175139, alt_msl_m: 1000}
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
