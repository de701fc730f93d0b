"""AFTC co-simulation: plant, fault and drive FMUs, a co-simulation master, the AFTC-ISM
paper's controllers, and verification campaigns."""

__version__ = "0.1.0"
