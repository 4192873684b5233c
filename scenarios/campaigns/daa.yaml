schema_version: 1
name: daa
description: >
  The six DAIDALUS encounters of scenarios/daa/ (NASA, see its README), imported as they
  are: the ownship flies sense and avoid, each intruder holds its first heading, speed and
  altitude; without avoidance and with DGG.
methods: [none, dgg]
planners:
  dgg: {detection_range_m: 14000, margin: 1.05}
seeds: [1]
logs: failures
encounters:
  - type: daa
    files: ["../daa/*.daa"]
