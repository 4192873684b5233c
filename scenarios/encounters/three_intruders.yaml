schema_version: 1
name: three_intruders
description: >
  A Cessna 172 ownship at 55 m/s meets three intruders: another 172 head-on 150 m higher,
  a 172 crossing from the right that turns onto a parallel track, and a 182 overtaking from
  behind that climbs through the ownship's altitude.
seed: 1
duration_s: 180
origin: {lat_deg: 45.5, lon_deg: -73.6, alt_m: 0}
aircraft:
  - id: ownship
    role: ownship
    model: c172p
    initial:
      position: {enu_m: [0, 0, 1000]}
      heading_deg: 0
      airspeed_mps: 55
  - id: head_on
    role: intruder
    model: c172p
    initial:
      position: {enu_m: [100, 11000, 1150]}
      heading_deg: 180
      airspeed_mps: 55
  - id: crossing
    role: intruder
    model: c172p
    initial:
      position: {enu_m: [6000, 5000, 1000]}
      heading_deg: 270
      airspeed_mps: 50
    pilot:
      commands:
        - at_s: 60
          heading_deg: 0
          turn_rate_dps: 3
          turn_direction: right
  - id: overtaker
    role: intruder
    model: c182
    initial:
      position: {enu_m: [-300, -3000, 850]}
      heading_deg: 0
      airspeed_mps: 65
    pilot:
      commands:
        - when_range: {aircraft: ownship, below_m: 2000}
          altitude_m: 1150
          climb_rate_mps: 3
expect:
  no_nmac: true
  min_separation_3d_m: 100
  tracking:
    ownship: {max_heading_error_deg: 1, max_altitude_error_m: 15, max_airspeed_error_mps: 2}
