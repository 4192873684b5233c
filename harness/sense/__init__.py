"""Sensing in the loop: intruders' ADS-B reports over real UDP, tracks, conflicts, telemetry.

``traffic.TrafficFeed`` is the flight-simulator side: it alone reads intruder truth.
``station.SenseStation`` is the sense-and-avoid side: it sees intruders only through the
datagrams it receives.
"""
