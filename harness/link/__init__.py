"""The MAVLink side of the harness: ADS-B and ownship messages, sensor model, receiver, UDP.

Only this package (with the sensor model) touches intruder truth; what leaves it is what a
real ADS-B receiver would have heard.
"""
