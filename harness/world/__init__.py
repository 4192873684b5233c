"""The simulated world: JSBSim aircraft stepped in lock step in a local ENU frame."""
