"""Pilots: fly an aircraft along a prescribed trajectory, without avoidance."""
