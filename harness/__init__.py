"""JSBSim-backed flight simulation harness for UAV sense and avoid."""

__version__ = "0.1.0"
