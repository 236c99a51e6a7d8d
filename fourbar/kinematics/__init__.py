"""Numeric kinematics on numpy arrays: positions, rates, instant centres, extrema."""
