"""Perception: record types, readers, detectors, calibration, simulator and renderer."""
