schema_version: 1
name: rcam_sense_avoid_go_around
description: >
  The planner chooses a go-around. The RCAM, flown by the sense-and-avoid pilot, is on final
  approach to runway 09 (8 km out, 500 m MSL, 200 m right of the extended centreline) when a
  Cessna 172, seen only through ADS-B, comes in from the south to cross the final approach
  3 km before the threshold at 200 m MSL, right where the RCAM would be a minute later. The
  differential geometric guidance does not turn off the centreline below 500 m on final: it
  goes around. The approach guidance climbs to the pattern altitude (the initial 500 m MSL),
  flies a left-hand circuit and lands on the second approach, while the planner waits for the
  threat to clear.
seed: 11
duration_s: 780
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
    icao: 0xC0FFEE
    initial:
      # 8 km west of the threshold and 200 m south of the centreline, 500 m MSL.
      position: {lat_deg: 45.4981547, lon_deg: -73.7023517, alt_msl_m: 500}
      heading_deg: 90
      airspeed_mps: 80
    pilot:
      type: sense_and_avoid
      planner: {type: dgg, detection_range_m: 14000, go_around_below_m: 500}
      controller: energy
      energy:
        control_hz: 60
        approach:
          runway: "09"
          glide_slope_deg: 3
          flare_height_m: 15
          touchdown_sink_rate_mps: 0.5
          approach_airspeed_mps: 75
          touchdown_airspeed_mps: 70
  - id: cessna
    role: intruder
    model: c172p
    icao: 0xC172C1
    # Crosses the extended centreline 3 km before the threshold, flying north at 50 m/s.
    initial: {position: {enu_m: [-3000, -3500, 100]}, heading_deg: 0, airspeed_mps: 50}
link:
  sensor: {rate_hz: 5}
detect: {rate_hz: 10, d_safe_m: 1852, p_na: 0.1, lookahead_s: 120}
expect:
  completes: true
  landed: true
  no_nmac: true
  min_separation_3d_m: 250
  detection: {all_conflicts_alerted: true}
  touchdown:
    runway: "09"
    # The autoland box (FAA AC 120-28D): 200-2700 ft beyond the threshold and at most
    # 1.5 m/s of sink (docs/results: 20 seeds against it); 3 m of the box's 8 m off the
    # centreline.
    beyond_threshold_m: [61, 823]
    max_sink_rate_mps: 1.5
    max_centreline_offset_m: 3
    max_bank_deg: 3
